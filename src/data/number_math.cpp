// number_math.cpp — powers, roots, exponentials, logarithms and trigonometry with Racket's exactness rules.
#include <cmath>
#include <optional>

#include "data/bignum.hpp"
#include "data/number_util.hpp"

namespace ergo::num {

namespace {

// Results of exact powers larger than this many bits are refused.
constexpr double kMaxPowerBits = double(int64_t(1) << 36);

// sqrt of a positive exact integer as a double: the double's root when the
// integer fits a double, else the integer root converted.
double integer_sqrt_double(Value n) {
  double d = to_double(n);
  if (std::isfinite(d)) return std::sqrt(d);
  Mpz r;
  mpz_sqrt(r, ZView(n));
  return mpz_to_double(r);
}

// The exact root of a nonnegative exact integer, or nothing.
std::optional<Value> exact_integer_root(Interp& I, Value n) {
  if (n.is_fixnum()) {
    int64_t x = n.as_fixnum();
    int64_t r = int64_t(std::sqrt(double(x)));
    while (r * r > x) --r;
    while ((r + 1) * (r + 1) <= x) ++r;
    if (r * r == x) return Value::fixnum(r);
    return std::nullopt;
  }
  ZView z(n);
  if (!mpz_perfect_square_p(z)) return std::nullopt;
  Mpz r;
  mpz_sqrt(r, z);
  return make_integer_from_mpz(I, r);
}

// log of a positive exact integer, also beyond the range of doubles.
double integer_log(Value n) {
  double d = to_double(n);
  if (std::isfinite(d)) return std::log(d);
  long exponent;
  double mantissa = mpz_get_d_2exp(&exponent, ZView(n));
  return std::log(mantissa) + double(exponent) * std::log(2.0);
}

// base^n for exact base (not 0, 1 or -1) and exact integer n.
Value exact_power(Interp& I, Value base, Value n) {
  int64_t k;
  if (!to_int64(n, &k)) throw_too_large(I, "expt");
  bool reciprocal = k < 0;
  uint64_t e = reciprocal ? uint64_t(0) - uint64_t(k) : uint64_t(k);
  Value result;
  if (is_ratnum(base)) {
    Value num = ratnum_numerator(base), den = ratnum_denominator(base);
    double bits = double(integer_length(num) + integer_length(den)) * double(e);
    if (bits > kMaxPowerBits) throw_too_large(I, "expt");
    Mpz pn, pd;
    mpz_pow_ui(pn, ZView(num), e);
    mpz_pow_ui(pd, ZView(den), e);
    result = make_rational_from_mpz(I, pn, pd);
  } else {
    if (double(integer_length(base)) * double(e) > kMaxPowerBits) throw_too_large(I, "expt");
    Mpz p;
    mpz_pow_ui(p, ZView(base), e);
    result = make_integer_from_mpz(I, p);
  }
  return reciprocal ? div(I, Value::fixnum(1), result) : result;
}

bool is_one_half(Value v) {
  return is_ratnum(v) && ratnum_numerator(v) == Value::fixnum(1) && ratnum_denominator(v) == Value::fixnum(2);
}

bool is_negative_real(Value v) {
  if (is_flonum(v)) return flonum_value(v) < 0;
  return exact_sign(v) < 0;
}

}  // namespace

namespace {

constexpr double kPi = 3.141592653589793;

// sqrt of a nonnegative exact rational: exact when it is a perfect square.
Value exact_nonnegative_sqrt(Interp& I, Value a) {
  if (!is_ratnum(a)) {
    if (auto r = exact_integer_root(I, a)) return *r;
    return make_flonum(I, integer_sqrt_double(a));
  }
  Value num = ratnum_numerator(a), den = ratnum_denominator(a);
  if (auto rn = exact_integer_root(I, num)) {
    if (auto rd = exact_integer_root(I, den)) return make_ratnum_raw(I, *rn, *rd);
  }
  double d = to_double(a);
  if (std::fpclassify(d) == FP_NORMAL) return make_flonum(I, std::sqrt(d));
  return make_flonum(I, integer_sqrt_double(num) / integer_sqrt_double(den));
}

// The exact root of an exact rational that is a perfect square, or nothing.
std::optional<Value> exact_rational_root(Interp& I, Value a) {
  Value r = exact_nonnegative_sqrt(I, a);
  if (is_flonum(r)) return std::nullopt;
  return r;
}

// sqrt of an exact complex number: exact when its root has exact parts,
// else the root of the complex flonum.
Value exact_complex_sqrt(Interp& I, Value z) {
  Value x = complex_real(z), y = complex_imag(z);
  if (auto m = exact_rational_root(I, add(I, mul(I, x, x), mul(I, y, y)))) {
    auto re = exact_rational_root(I, div(I, add(I, *m, x), Value::fixnum(2)));
    auto im = exact_rational_root(I, div(I, sub(I, *m, x), Value::fixnum(2)));
    if (re && im) {
      Value root = make_rectangular(I, *re, exact_sign(y) < 0 ? negate(I, *im) : *im);
      if (num_equal(I, mul(I, root, root), z, "=")) return root;
    }
  }
  return make_cflonum(I, cfl_sqrt(to_cdouble(z)));
}

// sqrt of a negative real as Racket: +yi, exact when y is.
Value sqrt_of_negative(Interp& I, Value a) {
  Value r = sqrt(I, negate(I, a));
  if (is_flonum(r)) return make_complex_raw(I, make_flonum(I, 0.0), r);
  return make_rectangular(I, Value::fixnum(0), r);
}

}  // namespace

Value sqrt(Interp& I, Value a) {
  switch (kind_of(a)) {
    case Kind::Fixnum:
    case Kind::Bignum:
    case Kind::Ratnum:
      if (exact_sign(a) < 0) return sqrt_of_negative(I, a);
      return exact_nonnegative_sqrt(I, a);
    case Kind::Flonum: {
      double d = flonum_value(a);
      if (d < 0) return sqrt_of_negative(I, a);
      return make_flonum(I, std::sqrt(d));
    }
    case Kind::Complex:
      if (is_exact(a)) return exact_complex_sqrt(I, a);
      return make_cflonum(I, cfl_sqrt(to_cdouble(a)));
    default: throw_wrong_type(I, "sqrt", "number?", a);
  }
}

Value integer_sqrt(Interp& I, Value a) {
  if (!is_integer(a)) throw_wrong_type(I, "integer-sqrt", "integer?", a);
  if (is_negative_real(a)) {
    Value r = integer_sqrt(I, negate(I, a));
    return is_flonum(r) ? make_complex_raw(I, make_flonum(I, 0.0), r) : make_rectangular(I, Value::fixnum(0), r);
  }
  if (is_exact_zero(a) || (is_flonum(a) && flonum_value(a) == 0)) return a;  // keeps -0.0
  if (is_flonum(a)) {
    Mpz r;
    mpz_sqrt(r, ZView(integral_double_to_exact(I, flonum_value(a))));
    return make_flonum(I, mpz_to_double(r));
  }
  Mpz r;
  mpz_sqrt(r, ZView(a));
  return make_integer_from_mpz(I, r);
}

namespace {

// exp(e * log(base)): how Racket takes powers that are not exact integer
// powers of exact numbers.
Value expt_by_log(Interp& I, Value base, Value e) { return exp(I, mul(I, e, log(I, base))); }

// base^n by repeated squaring, for an exact complex base and exact integer n.
Value complex_integer_power(Interp& I, Value base, Value n) {
  if (exact_sign(n) < 0) {
    base = div(I, Value::fixnum(1), base);
    n = negate(I, n);
  }
  Value result = Value::fixnum(1);
  for (int64_t bit = integer_length(n) - 1; bit >= 0; --bit) {
    result = mul(I, result, result);
    if (mpz_tstbit(ZView(n), mp_bitcnt_t(bit))) result = mul(I, result, base);
  }
  return result;
}

// Powers with a complex base or exponent (Racket's cases).
Value complex_expt(Interp& I, Value base, Value e) {
  if (is_exact_integer(e)) {
    if (is_exact(base)) return complex_integer_power(I, base, e);
    return expt_by_log(I, base, e);
  }
  if (is_complex(e)) {
    Value re = complex_real(e);
    if (is_exact_zero(base)) {
      if (sign(I, re, "expt") > 0) return base;
      throw_undefined_for2(I, "expt", base, e);
    }
    if (base == Value::fixnum(1)) return base;
    if (is_flonum(base) && flonum_value(base) == 0.0 && is_flonum(re) && !std::signbit(flonum_value(re)))
      return base;  // 0.0 to an inexact power with a nonnegative real part
    if (is_exact(e)) return complex_expt(I, base, exact_to_inexact(I, e));
    return expt_by_log(I, base, e);
  }
  // a complex base, a real exponent that is not an exact integer
  if (is_one_half(e)) return sqrt(I, base);
  if (is_ratnum(e)) {
    Value x = exact_to_inexact(I, e);
    if (!double_is_integer(flonum_value(x))) return expt_by_log(I, base, x);
  }
  return expt_by_log(I, base, e);
}

}  // namespace

Value expt(Interp& I, Value base, Value e) {
  // fast path: a fixnum to a small non-negative fixnum power that fits
  if (base.is_fixnum() && e.is_fixnum() && e.as_fixnum() >= 0 && e.as_fixnum() < 64) {
    // by squaring (the square is taken only while bits remain); any
    // overflow leaves the result to the general path
    int64_t b = base.as_fixnum(), r = 1;
    bool fits = true;
    for (int64_t k = e.as_fixnum(); k > 0 && fits;) {
      if (k & 1) fits = !__builtin_mul_overflow(r, b, &r);
      k >>= 1;
      if (k > 0 && fits) fits = !__builtin_mul_overflow(b, b, &b);
    }
    if (fits && Value::fits_fixnum(r)) return Value::fixnum(r);
  }
  check_number(I, "expt", base);
  check_number(I, "expt", e);
  if (is_exact_zero(e)) return Value::fixnum(1);
  if (is_complex(base) || is_complex(e)) return complex_expt(I, base, e);
  if (is_exact_zero(base)) {
    if (is_flonum(e)) {
      double x = flonum_value(e);
      if (std::isnan(x)) return e;
      if (x == 0) return make_flonum(I, 1.0);
      if (x > 0) return base;
    } else if (exact_sign(e) > 0) {
      return base;
    }
    throw_undefined_for2(I, "expt", base, e);
  }
  if (base == Value::fixnum(1)) return base;
  Kind kb = kind_of(base);
  Kind ke = kind_of(e);
  if (is_integer_kind(ke)) {
    if (kb != Kind::Flonum) {
      if (base == Value::fixnum(-1)) {
        bool odd = e.is_fixnum() ? (e.as_fixnum() & 1) : mpz_odd_p(ZView(e).get());
        return Value::fixnum(odd ? -1 : 1);
      }
      return exact_power(I, base, e);
    }
    return make_flonum(I, std::pow(flonum_value(base), to_double(e)));
  }
  if (is_one_half(e)) return sqrt(I, base);
  if (is_ratnum(e)) {
    // a ratio exponent: as its flonum, unless that is an integer
    Value x = exact_to_inexact(I, e);
    if (double_is_integer(flonum_value(x))) return expt_by_log(I, base, e);
    return expt(I, base, x);
  }
  double b = to_double(base), x = to_double(e);
  if (b < 0 && !double_is_integer(x)) return expt_by_log(I, make_flonum(I, b), e);
  return make_flonum(I, std::pow(b, x));
}

Value exp(Interp& I, Value a) {
  check_number(I, "exp", a);
  if (is_exact_zero(a)) return Value::fixnum(1);
  if (is_complex(a)) return make_cflonum(I, cfl_exp(to_cdouble(a)));
  return make_flonum(I, std::exp(to_double(a)));
}

Value log(Interp& I, Value a) {
  switch (kind_of(a)) {
    case Kind::Fixnum:
    case Kind::Bignum:
      if (a == Value::fixnum(1)) return Value::fixnum(0);
      if (is_exact_zero(a)) throw_divide_by_zero(I, "log");
      if (exact_sign(a) < 0) return make_rectangular(I, log(I, negate(I, a)), make_flonum(I, kPi));
      return make_flonum(I, integer_log(a));
    case Kind::Ratnum: {
      if (exact_sign(a) < 0) return make_rectangular(I, log(I, negate(I, a)), make_flonum(I, kPi));
      double d = to_double(a);
      if (std::fpclassify(d) == FP_NORMAL) return make_flonum(I, std::log(d));
      return make_flonum(I, integer_log(ratnum_numerator(a)) - integer_log(ratnum_denominator(a)));
    }
    case Kind::Flonum: {
      double d = flonum_value(a);
      if (d < 0) return make_complex_raw(I, make_flonum(I, std::log(-d)), make_flonum(I, kPi));
      return make_flonum(I, std::log(d));
    }
    case Kind::Complex:
      if (is_exact(a)) {
        // log|z|^2 / 2 + angle(z) i
        Value x = complex_real(a), y = complex_imag(a);
        Value re = div(I, log(I, add(I, mul(I, x, x), mul(I, y, y))), Value::fixnum(2));
        return make_rectangular(I, re, angle(I, a));
      }
      return make_cflonum(I, cfl_log(to_cdouble(a)));
    default: throw_wrong_type(I, "log", "number?", a);
  }
}

Value log(Interp& I, Value a, Value base) {
  Value la = log(I, a);
  Value lb = log(I, base);
  return div(I, la, lb);
}

namespace {

using DoubleFn = double (*)(double);
using ComplexFn = CDouble (*)(CDouble);
using ArcFn = CDouble (*)(CDouble, bool);

// f applied to a number (cf to a complex one); exact zero gives `at_zero`
// when it is a Value.
Value unary(Interp& I, const char* who, Value a, DoubleFn f, ComplexFn cf, Value at_zero) {
  check_number(I, who, a);
  if (is_exact_zero(a) && !at_zero.is_empty_slot()) return at_zero;
  if (is_complex(a)) return make_cflonum(I, cf(to_cdouble(a)));
  return make_flonum(I, f(to_double(a)));
}

double sin_d(double x) { return std::sin(x); }
double cos_d(double x) { return std::cos(x); }
double tan_d(double x) { return std::tan(x); }
double asin_d(double x) { return std::asin(x); }
double acos_d(double x) { return std::acos(x); }
double atan_d(double x) { return std::atan(x); }

// asin/acos: outside [-1, 1] the result is complex.
Value arc(Interp& I, const char* who, Value a, DoubleFn f, ArcFn cf) {
  check_number(I, who, a);
  if (is_complex(a)) return make_cflonum(I, cf(to_cdouble(a), false));
  double d = to_double(a);
  if (d > 1 || d < -1) return make_cflonum(I, cf({d, 0.0}, true));
  return make_flonum(I, f(d));
}

}  // namespace

Value sin(Interp& I, Value a) { return unary(I, "sin", a, sin_d, cfl_sin, Value::fixnum(0)); }
Value cos(Interp& I, Value a) { return unary(I, "cos", a, cos_d, cfl_cos, Value::fixnum(1)); }
Value tan(Interp& I, Value a) { return unary(I, "tan", a, tan_d, cfl_tan, Value::fixnum(0)); }
Value asin(Interp& I, Value a) {
  if (is_exact_zero(a)) return a;
  return arc(I, "asin", a, asin_d, cfl_asin);
}
Value acos(Interp& I, Value a) {
  if (a == Value::fixnum(1)) return Value::fixnum(0);
  return arc(I, "acos", a, acos_d, cfl_acos);
}
Value atan(Interp& I, Value a) {
  // the poles: exact +i and -i
  if (is_complex(a) && is_exact_zero(complex_real(a)) &&
      (complex_imag(a) == Value::fixnum(1) || complex_imag(a) == Value::fixnum(-1)))
    throw_undefined_for(I, "atan", a);
  return unary(I, "atan", a, atan_d, cfl_atan, Value::fixnum(0));
}

Value atan2(Interp& I, Value y, Value x) {
  check_real(I, "atan", y);
  check_real(I, "atan", x);
  if (is_exact_zero(y)) {
    if (is_exact_zero(x)) throw_undefined_for2(I, "atan2", y, x);
    bool nonnegative = is_flonum(x) ? (!std::signbit(flonum_value(x)) && !std::isnan(flonum_value(x)))
                                    : exact_sign(x) > 0;
    if (nonnegative) return y;
  }
  if (is_exact(y) && is_exact(x) && !(y.is_fixnum() && x.is_fixnum()) && !is_exact_zero(y)) {
    // Exact ratios (Racket takes the angle of x+yi): the arctangent of the
    // exact quotient, reduced to |q| <= 1, then moved to x's half plane.
    constexpr double kHalfPi = 1.5707963267948966;
    if (is_exact_zero(x)) return make_flonum(I, exact_sign(y) > 0 ? kHalfPi : -kHalfPi);
    Value q = div(I, y, x);
    Value magnitude = abs(I, q);
    double t;
    if (compare(I, magnitude, Value::fixnum(1), "atan") > 0)
      t = (exact_sign(q) > 0 ? kHalfPi : -kHalfPi) - std::atan(to_double(div(I, Value::fixnum(1), q)));
    else
      t = std::atan(to_double(q));
    if (exact_sign(x) < 0) t = exact_sign(y) > 0 ? t + kPi : t - kPi;
    return make_flonum(I, t);
  }
  return make_flonum(I, std::atan2(to_double(y), to_double(x)));
}

}  // namespace ergo::num
