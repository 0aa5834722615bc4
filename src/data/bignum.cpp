// bignum.cpp — GMP bridge: normalised exact results and correctly rounded conversion to double.
#include "data/bignum.hpp"

#include <cmath>
#include <limits>

#include "data/number_util.hpp"

namespace ergo::num {

Value make_integer_from_mpz(Interp& I, mpz_srcptr z) {
  if (mpz_fits_slong_p(z)) {
    long n = mpz_get_si(z);
    if (Value::fits_fixnum(n)) return Value::fixnum(n);
  }
  size_t n = mpz_size(z);
  if (n > size_t(std::numeric_limits<int32_t>::max() / 8)) throw_too_large(I, "bignum");
  Generic* g = I.heap.make_generic(Type::Bignum, 0, uint32_t(kBignumLimbOffset + n * sizeof(mp_limb_t)));
  int32_t size = mpz_sgn(z) < 0 ? -int32_t(n) : int32_t(n);
  std::memcpy(g->raw(), &size, 4);
  std::memcpy(g->raw() + kBignumLimbOffset, mpz_limbs_read(z), n * sizeof(mp_limb_t));
  return Value::object(g);
}

Value make_integer_slow(Interp& I, int64_t n) {
  mp_limb_t limb = n < 0 ? mp_limb_t(0) - mp_limb_t(n) : mp_limb_t(n);
  mpz_t view;
  mpz_roinit_n(view, &limb, n < 0 ? -1 : n > 0 ? 1 : 0);
  return make_integer_from_mpz(I, view);
}

Value make_unsigned(Interp& I, uint64_t n) {
  if (n <= uint64_t(Value::kFixMax)) return Value::fixnum(int64_t(n));
  mp_limb_t limb = n;
  mpz_t view;
  mpz_roinit_n(view, &limb, 1);
  return make_integer_from_mpz(I, view);
}

Value make_ratnum_raw(Interp& I, Value num, Value den) {
  Generic* g = I.heap.make_generic(Type::Ratnum, 2, 0);
  g->vals[0] = num;
  g->vals[1] = den;
  return Value::object(g);
}

Value make_rational_from_mpq(Interp& I, mpq_srcptr q) {
  Value num = make_integer_from_mpz(I, mpq_numref(q));
  if (mpz_cmp_ui(mpq_denref(q), 1) == 0) return num;
  Value den = make_integer_from_mpz(I, mpq_denref(q));
  return make_ratnum_raw(I, num, den);
}

Value make_rational_from_mpz(Interp& I, mpz_srcptr num, mpz_srcptr den) {
  Mpq q;
  mpz_set(mpq_numref(q.get()), num);
  mpz_set(mpq_denref(q.get()), den);
  mpq_canonicalize(q);
  return make_rational_from_mpq(I, q);
}

void mpq_set_value(mpq_ptr q, Value v) {
  if (is_ratnum(v)) {
    mpz_set(mpq_numref(q), ZView(ratnum_numerator(v)));
    mpz_set(mpq_denref(q), ZView(ratnum_denominator(v)));
  } else {
    mpz_set(mpq_numref(q), ZView(v));
    mpz_set_ui(mpq_denref(q), 1);
  }
}

namespace {

// The double nearest to (q + f) * 2^e, where q > 0 is an integer, 0 <= f < 1
// and f > 0 exactly when `sticky`. Callers give q at least 55 bits whenever
// sticky is set, so the rounding decision sees the true value.
double round_scaled(mpz_srcptr q, bool sticky, long e) {
  long qbits = long(mpz_sizeinbase(q, 2));
  long top = qbits - 1 + e;  // binary exponent of the leading bit
  if (top > 1023) return std::numeric_limits<double>::infinity();
  long precision = top >= -1022 ? 53 : 53 - (-1022 - top);  // subnormals keep fewer bits
  long drop = qbits - precision;
  if (drop <= 0) return std::ldexp(mpz_get_d(q), int(e));  // exact
  Mpz kept;
  mpz_tdiv_q_2exp(kept, q, drop);
  bool half = mpz_tstbit(q, drop - 1);
  bool below_half = sticky || long(mpz_scan1(q, 0)) < drop - 1;
  if (half && (below_half || mpz_odd_p(kept.get()))) mpz_add_ui(kept, kept, 1);
  return std::ldexp(mpz_get_d(kept), int(e + drop));
}

}  // namespace

double mpz_to_double(mpz_srcptr z) {
  int s = mpz_sgn(z);
  if (s == 0) return 0.0;
  if (mpz_sizeinbase(z, 2) <= 53) return mpz_get_d(z);  // exact
  mpz_t magnitude;
  mpz_roinit_n(magnitude, mpz_limbs_read(z), mp_size_t(mpz_size(z)));
  double d = round_scaled(magnitude, false, 0);
  return s < 0 ? -d : d;
}

double integer_to_double(Value v) {
  if (v.is_fixnum()) return double(v.as_fixnum());  // the FPU rounds to nearest
  return mpz_to_double(ZView(v));
}

double ratio_to_double(mpz_srcptr num, mpz_srcptr den) {
  int s = mpz_sgn(num);
  if (s == 0) return 0.0;
  mpz_t a;
  mpz_roinit_n(a, mpz_limbs_read(num), mp_size_t(mpz_size(num)));
  long nb = long(mpz_sizeinbase(a, 2)), db = long(mpz_sizeinbase(den, 2));
  double d;
  if (nb - db > 1100) {
    d = std::numeric_limits<double>::infinity();
  } else if (nb - db < -1100) {
    d = 0.0;
  } else {
    // q = floor(a * 2^shift / den) gets at least 56 bits.
    long shift = 56 - (nb - db);
    Mpz q, r;
    if (shift >= 0) {
      Mpz scaled;
      mpz_mul_2exp(scaled, a, shift);
      mpz_tdiv_qr(q, r, scaled, den);
    } else {
      Mpz scaled_den;
      mpz_mul_2exp(scaled_den, den, -shift);
      mpz_tdiv_qr(q, r, a, scaled_den);
    }
    d = round_scaled(q, mpz_sgn(r.get()) != 0, -shift);
  }
  return s < 0 ? -d : d;
}

}  // namespace ergo::num
