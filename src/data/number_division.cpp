// number_division.cpp — integer division, gcd/lcm, rounding, numerator and denominator.
#include <cmath>
#include <numeric>

#include "data/bignum.hpp"
#include "data/number_util.hpp"

namespace ergo::num {

// ---------------------------------------------------------------------------
// Integer division
// ---------------------------------------------------------------------------

namespace {

enum class DivOp { Quotient, Remainder, Modulo };

void check_integer_arg(Interp& I, const char* who, Value v) {
  if (!is_integer(v)) throw_wrong_type(I, who, "integer?", v);
}

// Racket's order of checks: quotient and remainder refuse an exact zero
// divisor first, then check the divisor and the dividend; modulo checks the
// dividend, the divisor, then zero. A divisor of exact 1 or -1 gives the
// dividend (negated) as quotient and exact 0 as remainder, even for flonums.
Value integer_division(Interp& I, DivOp op, Value a, Value b, const char* who) {
  if (op == DivOp::Modulo) {
    check_integer_arg(I, who, a);
    check_integer_arg(I, who, b);
  } else {
    if (is_exact_zero(b)) throw_divide_by_zero(I, who);
    check_integer_arg(I, who, b);
    check_integer_arg(I, who, a);
  }
  if (is_exact_zero(b)) throw_divide_by_zero(I, who);
  if (is_flonum(b) && flonum_value(b) == 0.0) throw_undefined_for(I, who, b);
  if (is_exact_zero(a)) return a;
  if (b == Value::fixnum(1) || b == Value::fixnum(-1)) {
    if (op != DivOp::Quotient) return Value::fixnum(0);
    return b == Value::fixnum(1) ? a : negate(I, a);
  }
  if (a.is_fixnum() && b.is_fixnum()) {
    int64_t x = a.as_fixnum(), y = b.as_fixnum();
    switch (op) {
      case DivOp::Quotient: return make_integer(I, x / y);
      case DivOp::Remainder: return Value::fixnum(x % y);
      case DivOp::Modulo: {
        int64_t m = x % y;
        if (m != 0 && ((m < 0) != (y < 0))) m += y;
        return Value::fixnum(m);
      }
    }
  }
  if (is_flonum(a) || is_flonum(b)) {
    double x = to_double(a), y = to_double(b);
    switch (op) {
      case DivOp::Quotient: return make_flonum(I, std::trunc(x / y));
      case DivOp::Remainder: {
        double r = std::fmod(x, y);
        return make_flonum(I, r == 0.0 ? 0.0 : r);
      }
      case DivOp::Modulo: {
        double r = std::fmod(x, y);
        if (r != 0.0 && (std::signbit(r) != std::signbit(y))) r += y;
        return make_flonum(I, r == 0.0 ? 0.0 : r);
      }
    }
  }
  ZView x(a), y(b);
  Mpz r;
  switch (op) {
    case DivOp::Quotient: mpz_tdiv_q(r, x, y); break;
    case DivOp::Remainder: mpz_tdiv_r(r, x, y); break;
    case DivOp::Modulo: mpz_fdiv_r(r, x, y); break;
  }
  return make_integer_from_mpz(I, r);
}

}  // namespace

Value quotient(Interp& I, Value a, Value b, const char* who) {
  return integer_division(I, DivOp::Quotient, a, b, who);
}
Value remainder(Interp& I, Value a, Value b, const char* who) {
  return integer_division(I, DivOp::Remainder, a, b, who);
}
Value modulo(Interp& I, Value a, Value b, const char* who) { return integer_division(I, DivOp::Modulo, a, b, who); }

namespace {

enum class GcdOp { Gcd, Lcm };

// gcd/lcm over rationals: gcd(a/b, c/d) = gcd(a, c) / lcm(b, d) and
// lcm(a/b, c/d) = lcm(a, c) / gcd(b, d); any flonum makes the result inexact.
Value gcd_lcm(Interp& I, GcdOp op, Value a, Value b) {
  const char* who = op == GcdOp::Gcd ? "gcd" : "lcm";
  if (!is_rational(a)) throw_wrong_type(I, who, "rational?", a);
  if (!is_rational(b)) throw_wrong_type(I, who, "rational?", b);
  bool inexact = is_flonum(a) || is_flonum(b);
  if (a.is_fixnum() && b.is_fixnum()) {
    int64_t x = a.as_fixnum(), y = b.as_fixnum();
    if (op == GcdOp::Gcd) return make_integer(I, std::gcd(x, y));
    if (x == 0 || y == 0) return Value::fixnum(0);
    x = x < 0 ? -x : x;
    y = y < 0 ? -y : y;
    int64_t m;
    if (!__builtin_mul_overflow(x / std::gcd(x, y), y, &m)) return make_integer(I, m);
  }
  Mpq x, y;
  if (is_flonum(a)) mpq_set_d(x, flonum_value(a)); else mpq_set_value(x, a);
  if (is_flonum(b)) mpq_set_d(y, flonum_value(b)); else mpq_set_value(y, b);
  Mpq r;
  if (op == GcdOp::Gcd) {
    mpz_gcd(mpq_numref(r.get()), mpq_numref(x.get()), mpq_numref(y.get()));
    mpz_lcm(mpq_denref(r.get()), mpq_denref(x.get()), mpq_denref(y.get()));
  } else {
    mpz_lcm(mpq_numref(r.get()), mpq_numref(x.get()), mpq_numref(y.get()));
    mpz_gcd(mpq_denref(r.get()), mpq_denref(x.get()), mpq_denref(y.get()));
  }
  mpq_canonicalize(r);
  // Inexact: numerator and denominator each become a flonum, then divide.
  if (inexact) return make_flonum(I, mpz_to_double(mpq_numref(r.get())) / mpz_to_double(mpq_denref(r.get())));
  return make_rational_from_mpq(I, r);
}

}  // namespace

Value gcd(Interp& I, Value a, Value b) { return gcd_lcm(I, GcdOp::Gcd, a, b); }
// For integers lcm is nonnegative; for other rationals Racket computes
// (* a (/ b (gcd a b))), which keeps the sign of the product.
Value lcm(Interp& I, Value a, Value b) {
  if (!is_rational(a)) throw_wrong_type(I, "lcm", "rational?", a);
  if (!is_rational(b)) throw_wrong_type(I, "lcm", "rational?", b);
  if (is_integer(a) && is_integer(b)) return gcd_lcm(I, GcdOp::Lcm, a, b);
  Value g = gcd_lcm(I, GcdOp::Gcd, a, b);
  return mul(I, a, div(I, b, g));
}

// ---------------------------------------------------------------------------
// Rounding
// ---------------------------------------------------------------------------

namespace {

enum class RoundOp { Floor, Ceiling, Round, Truncate };

Value round_ratnum(Interp& I, RoundOp op, Value a) {
  ZView num(ratnum_numerator(a)), den(ratnum_denominator(a));
  Mpz r;
  switch (op) {
    case RoundOp::Floor: mpz_fdiv_q(r, num, den); break;
    case RoundOp::Ceiling: mpz_cdiv_q(r, num, den); break;
    case RoundOp::Truncate: mpz_tdiv_q(r, num, den); break;
    case RoundOp::Round: {
      // floor(x + 1/2), except that a tie (denominator 2) goes to the even neighbour.
      Mpz twice_num;
      mpz_mul_2exp(twice_num, num, 1);
      mpz_add(twice_num, twice_num, den);
      Mpz twice_den;
      mpz_mul_2exp(twice_den, den, 1);
      mpz_fdiv_q(r, twice_num, twice_den);
      if (mpz_cmp_ui(den.get(), 2) == 0 && mpz_odd_p(r.get())) mpz_sub_ui(r, r, 1);
      break;
    }
  }
  return make_integer_from_mpz(I, r);
}

Value round_any(Interp& I, RoundOp op, Value a, const char* who) {
  switch (kind_of(a)) {
    case Kind::Fixnum:
    case Kind::Bignum: return a;
    case Kind::Ratnum: return round_ratnum(I, op, a);
    case Kind::Flonum: {
      double d = flonum_value(a), r;
      switch (op) {
        case RoundOp::Floor: r = std::floor(d); break;
        case RoundOp::Ceiling: r = std::ceil(d); break;
        case RoundOp::Truncate: r = std::trunc(d); break;
        default: r = std::nearbyint(d); break;  // the default rounding mode: ties to even
      }
      return r == d ? a : make_flonum(I, r);
    }
    default: throw_wrong_type(I, who, "real?", a);
  }
}

}  // namespace

Value floor(Interp& I, Value a, const char* who) { return round_any(I, RoundOp::Floor, a, who); }
Value ceiling(Interp& I, Value a, const char* who) { return round_any(I, RoundOp::Ceiling, a, who); }
Value round(Interp& I, Value a, const char* who) { return round_any(I, RoundOp::Round, a, who); }
Value truncate(Interp& I, Value a, const char* who) { return round_any(I, RoundOp::Truncate, a, who); }

Value numerator(Interp& I, Value a) {
  switch (kind_of(a)) {
    case Kind::Fixnum:
    case Kind::Bignum: return a;
    case Kind::Ratnum: return ratnum_numerator(a);
    case Kind::Flonum: {
      double d = flonum_value(a);
      if (!std::isfinite(d)) break;
      if (double_is_integer(d)) return a;
      return make_flonum(I, to_double(ratnum_numerator(double_to_exact(I, d))));
    }
    default: break;
  }
  throw_wrong_type(I, "numerator", "rational-number?", a);
}

Value denominator(Interp& I, Value a) {
  switch (kind_of(a)) {
    case Kind::Fixnum:
    case Kind::Bignum: return Value::fixnum(1);
    case Kind::Ratnum: return ratnum_denominator(a);
    case Kind::Flonum: {
      double d = flonum_value(a);
      if (!std::isfinite(d)) break;
      if (double_is_integer(d)) return make_flonum(I, 1.0);
      return make_flonum(I, to_double(ratnum_denominator(double_to_exact(I, d))));
    }
    default: break;
  }
  throw_wrong_type(I, "denominator", "rational-number?", a);
}

}  // namespace ergo::num
