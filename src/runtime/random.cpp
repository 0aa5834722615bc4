// random.cpp — the pseudo-random generator (L'Ecuyer's MRG32k3a, seeded as Racket does) and random/random-seed.
#include <chrono>

#include "data/number_util.hpp"

namespace ergo::num {

// MRG32k3a combines two multiple recursive generators:
//   x1[n] = (1403580 * x1[n-2] - 810728 * x1[n-3]) mod m1
//   x2[n] = (527612 * x2[n-1] - 1370589 * x2[n-3]) mod m2
// and outputs (x1[n] - x2[n]) mod m1, a value in [0, m1). State arrays keep
// the newest value first. Every intermediate fits an int64 exactly, so the
// integer arithmetic here gives the same numbers as a double-based version.
namespace {

constexpr int64_t kM1 = 4294967087;  // 2^32 - 209
constexpr int64_t kM2 = 4294944443;  // 2^32 - 22853
constexpr double kNorm = 2.328306549295728e-10;  // 1 / (m1 + 1)

// p mod m in [0, m) for |p| < 2^53, without an integer division: p is
// exact as a double, so the quotient estimate is off by at most one.
inline int64_t mod_m(int64_t p, int64_t m, double inv_m) {
  int64_t k = int64_t(double(p) * inv_m);
  p -= k * m;
  if (p < 0) p += m;
  if (p >= m) p -= m;
  return p;
}

int64_t next_output(RandomState& s) {
  int64_t p1 = mod_m(1403580 * s.x1[1] - 810728 * s.x1[2], kM1, 1.0 / double(kM1));
  s.x1[2] = s.x1[1];
  s.x1[1] = s.x1[0];
  s.x1[0] = p1;
  int64_t p2 = mod_m(527612 * s.x2[0] - 1370589 * s.x2[2], kM2, 1.0 / double(kM2));
  s.x2[2] = s.x2[1];
  s.x2[1] = s.x2[0];
  s.x2[0] = p2;
  int64_t y = p1 - p2;
  return y < 0 ? y + kM1 : y;
}

// One step of the seeding generator: returns a value below `modulus` made
// from two 16-bit outputs of x <- 30903 * (x & 0xffff) + (x >> 16).
int64_t seed_step(uint64_t& x, int64_t modulus) {
  uint64_t y1 = x & 0xffff;
  x = 30903 * y1 + (x >> 16);
  uint64_t y2 = x & 0xffff;
  x = 30903 * y2 + (x >> 16);
  return int64_t(((y1 << 16) + y2) % uint64_t(modulus));
}

// Mix 16 bits of seed into every state value. The first value of each
// component must stay nonzero, hence its "1 + ... mod (m - 1)".
void seed_half(RandomState& s, uint64_t x) {
  auto mix = [&](int64_t& slot, int64_t modulus, bool nonzero) {
    int64_t z = seed_step(x, nonzero ? modulus - 1 : modulus);
    int64_t sum = (slot + z) & 0xffffffff;
    slot = nonzero ? 1 + sum % (modulus - 1) : sum % modulus;
  };
  mix(s.x1[0], kM1, true);
  mix(s.x1[1], kM1, false);
  mix(s.x1[2], kM1, false);
  mix(s.x2[0], kM2, true);
  mix(s.x2[1], kM2, false);
  mix(s.x2[2], kM2, false);
}

void seed_state(RandomState& s, uint64_t seed) {
  s.x1[0] = 1062452522;
  s.x1[1] = 2961816100;
  s.x1[2] = 342112271;
  s.x2[0] = 2854655037;
  s.x2[1] = 3321940838;
  s.x2[2] = 3542344109;
  seed_half(s, seed & 0xffff);
  seed_half(s, (seed >> 16) & 0xffff);
  s.seeded = true;
}

RandomState& state(Interp& I) {
  RandomState& s = I.random_state;
  if (!s.seeded) {
    auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                  std::chrono::system_clock::now().time_since_epoch())
                  .count();
    seed_state(s, uint64_t(ms) & 0xffffffff);
  }
  return s;
}

}  // namespace

double random_real(Interp& I) { return (double(next_output(state(I))) + 1.0) * kNorm; }

uint64_t random_below(Interp& I, uint64_t n) {
  RandomState& s = state(I);
  if (n == 0) return 0;  // (n == 1 still draws, as Racket does)
  if (n > kRandomMax) {
    // Beyond Racket's range (C++ callers only): two outputs make a number
    // below m1^2 < 2^64, with the same rejection of the partial top bucket.
    constexpr uint64_t kSpan = uint64_t(kM1) * uint64_t(kM1);
    uint64_t limit = kSpan - kSpan % n;
    for (;;) {
      uint64_t x = uint64_t(next_output(s)) * uint64_t(kM1) + uint64_t(next_output(s));
      if (x < limit) return x % n;
    }
  }
  int64_t q = kM1 / int64_t(n);
  int64_t limit = q * int64_t(n);  // reject the top partial bucket: every result equally likely
  for (;;) {
    int64_t x = next_output(s);
    if (x < limit) return uint64_t(x / q);
  }
}

void random_seed(Interp& I, uint32_t seed) { seed_state(I.random_state, seed); }

namespace {

constexpr const char* kRandomRangeContract = "(or/c (integer-in 1 4294967087) pseudo-random-generator?)";

Value p_random(Interp& I, Value* args, int argc) {
  if (argc == 0) return make_flonum(I, random_real(I));
  if (argc == 1) {
    uint64_t n;
    if (!to_uint64(args[0], &n) || n < 1 || n > kRandomMax) throw_wrong_type(I, "random", kRandomRangeContract, args[0]);
    return make_unsigned(I, random_below(I, n));
  }
  // There are no generator objects: a third argument (Racket's generator) is refused.
  if (argc == 3) throw_wrong_type_at(I, "random", "pseudo-random-generator?", 2, args, argc);
  if (!is_exact_integer(args[0])) throw_wrong_type_at(I, "random", "exact-integer?", 0, args, argc);
  if (!is_exact_integer(args[1]))
    throw_wrong_type_at(I, "random", "(or/c exact-integer? pseudo-random-generator?)", 1, args, argc);
  if (compare(I, args[1], args[0], "random") <= 0) {
    std::string contract = "(>/c " + to_string(I, args[0]) + ")";
    throw_wrong_type_at(I, "random", contract, 1, args, argc);
  }
  Value range = sub(I, args[1], args[0]);
  uint64_t n;
  if (!to_uint64(range, &n) || n > kRandomMax)
    throw_contract(I, "random", "difference between arguments is greater than 4294967087\n  min: " +
                                    to_string(I, args[0]) + "\n  max: " + to_string(I, args[1]));
  return add(I, args[0], make_unsigned(I, random_below(I, n)));
}

Value p_random_seed(Interp& I, Value* args, int) {
  uint64_t k;
  if (!to_uint64(args[0], &k) || k > 0x7fffffff)
    throw_wrong_type(I, "random-seed", "(integer-in 0 (sub1 (expt 2 31)))", args[0]);
  random_seed(I, uint32_t(k));
  return kVoid;
}

const PrimDef kRandomPrims[] = {
    {"random", p_random, 0, 3},
    {"random-seed", p_random_seed, 1, 1},
};

}  // namespace

void register_random_primitives(Interp& I) { I.define_primitives(kRandomPrims); }

}  // namespace ergo::num
