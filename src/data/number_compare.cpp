// number_compare.cpp — comparison of reals, zero and sign tests, eqv? and hashing of numbers.
#include <cmath>
#include <cstring>
#include <limits>

#include "data/bignum.hpp"
#include "data/number_util.hpp"

namespace ergo::num {

// ---------------------------------------------------------------------------
// Comparison
// ---------------------------------------------------------------------------

namespace {

inline int cmp3(long double x, long double y) { return x < y ? -1 : x > y ? 1 : 0; }

// Exact a against finite double d, exactly.
int compare_exact_double(Value a, double d) {
  if (a.is_fixnum()) return cmp3((long double)a.as_fixnum(), (long double)d);  // both exact in long double
  if (is_bignum(a)) {
    int c = mpz_cmp_d(ZView(a), d);
    return (c > 0) - (c < 0);
  }
  Mpq x, y;
  mpq_set_value(x, a);
  mpq_set_d(y, d);
  int c = mpq_cmp(x, y);
  return (c > 0) - (c < 0);
}

int compare_exact(Value a, Value b) {
  if (a.is_fixnum() && b.is_fixnum()) return (a.as_fixnum() > b.as_fixnum()) - (a.as_fixnum() < b.as_fixnum());
  if (!is_ratnum(a) && !is_ratnum(b)) {
    int c = mpz_cmp(ZView(a), ZView(b));
    return (c > 0) - (c < 0);
  }
  Mpq x, y;
  mpq_set_value(x, a);
  mpq_set_value(y, b);
  int c = mpq_cmp(x, y);
  return (c > 0) - (c < 0);
}

}  // namespace

int compare(Interp& I, Value a, Value b, const char* who) {
  if (a.is_fixnum() && b.is_fixnum()) return (a.as_fixnum() > b.as_fixnum()) - (a.as_fixnum() < b.as_fixnum());
  Kind ka = kind_of(a), kb = kind_of(b);
  bool is_equality = who[0] == '=' && who[1] == 0;
  if (ka == Kind::NotNumber || kb == Kind::NotNumber)
    throw_wrong_type(I, who, is_equality ? "number?" : "real?", ka == Kind::NotNumber ? a : b);
  if (ka == Kind::Complex || kb == Kind::Complex) {
    if (!is_equality) throw_wrong_type(I, who, "real?", ka == Kind::Complex ? a : b);
    return complex_equal(I, a, b) ? 0 : kUnordered;
  }
  if (ka == Kind::Flonum || kb == Kind::Flonum) {
    if (ka == Kind::Flonum && kb == Kind::Flonum) {
      double x = flonum_value(a), y = flonum_value(b);
      if (std::isnan(x) || std::isnan(y)) return kUnordered;
      return (x > y) - (x < y);
    }
    bool a_is_flo = ka == Kind::Flonum;
    double d = flonum_value(a_is_flo ? a : b);
    Value e = a_is_flo ? b : a;
    if (std::isnan(d)) return kUnordered;
    int c = std::isinf(d) ? (d > 0 ? -1 : 1) : compare_exact_double(e, d);  // exact vs d
    return a_is_flo ? -c : c;
  }
  return compare_exact(a, b);
}

bool num_equal(Interp& I, Value a, Value b, const char* who) { return compare(I, a, b, who) == 0; }

bool is_zero(Interp& I, Value a, const char* who) {
  switch (kind_of(a)) {
    case Kind::Fixnum: return a.as_fixnum() == 0;
    case Kind::Flonum: return flonum_value(a) == 0.0;
    case Kind::Bignum:
    case Kind::Ratnum: return false;
    case Kind::Complex:  // exact complex numbers are never zero
      return is_flonum(complex_real(a)) && flonum_value(complex_real(a)) == 0.0 &&
             flonum_value(complex_imag(a)) == 0.0;
    default: throw_wrong_type(I, who, "number?", a);
  }
}

int sign(Interp& I, Value a, const char* who) {
  switch (kind_of(a)) {
    case Kind::Flonum: {
      double d = flonum_value(a);
      if (std::isnan(d)) return kUnordered;
      return (d > 0) - (d < 0);
    }
    case Kind::NotNumber:
    case Kind::Complex: throw_wrong_type(I, who, "real?", a);
    default: return exact_sign(a);
  }
}

// ---------------------------------------------------------------------------
// eqv? and hashing
// ---------------------------------------------------------------------------

namespace {

bool bignum_eqv(Value a, Value b) {
  int32_t s = bignum_size(a);
  if (s != bignum_size(b)) return false;
  size_t n = size_t(s < 0 ? -s : s);
  return std::memcmp(bignum_limbs(a), bignum_limbs(b), n * sizeof(mp_limb_t)) == 0;
}

inline uint64_t mix64(uint64_t h) {
  h ^= h >> 31;
  h *= 0x9e3779b97f4a7c15ull;
  h ^= h >> 29;
  return h;
}

}  // namespace

bool eqv(Value a, Value b) {
  if (a == b) return true;
  Kind ka = kind_of(a);
  if (ka != kind_of(b)) return false;
  switch (ka) {
    case Kind::Flonum: {
      double x = flonum_value(a), y = flonum_value(b);
      if (std::isnan(x) && std::isnan(y)) return true;
      return x == y && std::signbit(x) == std::signbit(y);
    }
    case Kind::Bignum: return bignum_eqv(a, b);
    case Kind::Ratnum:
      return eqv(ratnum_numerator(a), ratnum_numerator(b)) && eqv(ratnum_denominator(a), ratnum_denominator(b));
    case Kind::Complex:
      return eqv(complex_real(a), complex_real(b)) && eqv(complex_imag(a), complex_imag(b));
    default: return false;  // distinct fixnums
  }
}

uint64_t hash(Value a) {
  switch (kind_of(a)) {
    case Kind::Flonum: {
      double d = flonum_value(a);
      if (std::isnan(d)) d = std::numeric_limits<double>::quiet_NaN();  // every NaN is eqv to every other
      uint64_t h;
      std::memcpy(&h, &d, 8);
      return mix64(h ^ 0xf10a7);
    }
    case Kind::Bignum: {
      int32_t s = bignum_size(a);
      size_t n = size_t(s < 0 ? -s : s);
      const mp_limb_t* limbs = bignum_limbs(a);
      uint64_t h = uint64_t(int64_t(s));
      for (size_t i = 0; i < n; ++i) h = mix64(h ^ limbs[i]);
      return h;
    }
    case Kind::Ratnum: return mix64(hash(ratnum_numerator(a)) * 31 + hash(ratnum_denominator(a)));
    case Kind::Complex: return mix64(hash(complex_real(a)) * 37 + hash(complex_imag(a)));
    default: return a.bits();  // a fixnum (or a non-number): its word is its identity
  }
}

}  // namespace ergo::num
