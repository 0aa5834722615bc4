// sampling.cpp — the book's random generators (UNIFORM-GEN ...) and densities (UNIFORM ...) of Section 11.3.1.
#include <cmath>

#include "core/interp.hpp"
#include "data/equal.hpp"
#include "data/numbers.hpp"

namespace ergo {

namespace {

// Every generator draws from the generator of `random` (so random-seed makes
// it reproducible), one uniform number in (0, 1) per draw:
//   (UNIFORM-GEN x y)        x + (y - x) u
//   (GAUSSIAN-GEN m s)       m + s sqrt(-2 log u1) cos(2 pi u2)   (Box-Muller; u1 drawn first)
//   (DISCRETE-GEN v1 p1 ...) the first vi whose cumulative probability exceeds u
//   (BINARY-GEN p)           u < p
// The densities give the relative likelihood of a value z:
//   (UNIFORM z x y)          1/(y - x) when x < z < y, else 0.0
//   (GAUSSIAN z m s)         exp(-((z - m)/s)^2 / 2) / (s sqrt(2 pi))
//   (DISCRETE z v1 p1 ...)   the pi of the first vi equal? to z, else 0.0
//   (BINARY z p)             p when z is true, else 1 - p

constexpr double kTwoPi = 6.283185307179586;

double real_arg(Interp& I, const char* who, Value* a, int i, int argc) {
  Value x = a[i];
  if (x.is_fixnum()) return double(x.as_fixnum());
  if (is_flonum(x)) return flonum_value(x);
  if (!num::is_real(x)) throw_wrong_type_at(I, who, "real?", i, a, argc);
  return num::to_double(x);
}

Value p_uniform_gen(Interp& I, Value* a, int n) {
  double x = real_arg(I, "UNIFORM-GEN", a, 0, n), y = real_arg(I, "UNIFORM-GEN", a, 1, n);
  return I.heap.flonum(x + (y - x) * num::random_real(I));
}

Value p_gaussian_gen(Interp& I, Value* a, int n) {
  double m = real_arg(I, "GAUSSIAN-GEN", a, 0, n), s = real_arg(I, "GAUSSIAN-GEN", a, 1, n);
  double u1 = num::random_real(I);
  double u2 = num::random_real(I);
  return I.heap.flonum(m + s * (std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2)));
}

void check_pairs(Interp& I, const char* who, Value* a, int from, int n) {
  if ((n - from) % 2 != 0 || n - from == 0)
    throw_contract(I, who, "expects values each followed by its probability");
  for (int i = from + 1; i < n; i += 2)
    if (!num::is_real(a[i])) throw_wrong_type_at(I, who, "real?", i, a, n);
}

Value p_discrete_gen(Interp& I, Value* a, int n) {
  check_pairs(I, "DISCRETE-GEN", a, 0, n);
  double u = num::random_real(I);
  double cum = 0;
  for (int i = 0; i + 1 < n; i += 2) {
    cum += real_arg(I, "DISCRETE-GEN", a, i + 1, n);
    if (u < cum) return a[i];
  }
  return a[n - 2];
}

Value p_binary_gen(Interp& I, Value* a, int n) {
  double p = real_arg(I, "BINARY-GEN", a, 0, n);
  return Value::boolean(num::random_real(I) < p);
}

Value p_uniform(Interp& I, Value* a, int n) {
  double z = real_arg(I, "UNIFORM", a, 0, n), x = real_arg(I, "UNIFORM", a, 1, n), y = real_arg(I, "UNIFORM", a, 2, n);
  return I.heap.flonum(x < z && z < y ? 1.0 / (y - x) : 0.0);
}

Value p_gaussian(Interp& I, Value* a, int n) {
  double z = real_arg(I, "GAUSSIAN", a, 0, n), m = real_arg(I, "GAUSSIAN", a, 1, n), s = real_arg(I, "GAUSSIAN", a, 2, n);
  double d = (z - m) / s;
  return I.heap.flonum(std::exp(-0.5 * (d * d)) / (s * std::sqrt(kTwoPi)));
}

Value p_discrete(Interp& I, Value* a, int n) {
  check_pairs(I, "DISCRETE", a, 1, n);
  for (int i = 1; i + 1 < n; i += 2)
    if (equal(I, a[0], a[i])) return a[i + 1];
  return I.heap.flonum(0.0);
}

Value p_binary(Interp& I, Value* a, int n) {
  if (!num::is_real(a[1])) throw_wrong_type_at(I, "BINARY", "real?", 1, a, n);
  if (a[0].is_true()) return a[1];
  return I.heap.flonum(1.0 - real_arg(I, "BINARY", a, 1, n));
}

const PrimDef kSamplingPrims[] = {
    {"UNIFORM-GEN", p_uniform_gen, 2, 2},
    {"GAUSSIAN-GEN", p_gaussian_gen, 2, 2},
    {"DISCRETE-GEN", p_discrete_gen, 2, -1},
    {"BINARY-GEN", p_binary_gen, 1, 1},
    {"UNIFORM", p_uniform, 3, 3},
    {"GAUSSIAN", p_gaussian, 3, 3},
    {"DISCRETE", p_discrete, 3, -1},
    {"BINARY", p_binary, 2, 2},
};

}  // namespace

void register_sampling(Interp& I) { I.define_primitives(kSamplingPrims); }

}  // namespace ergo
