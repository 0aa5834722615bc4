// numbers.cpp — the numeric tower's core: errors, predicates, exactness conversions, + - * /.
#include "data/numbers.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>

#include "data/bignum.hpp"
#include "data/number_util.hpp"

namespace ergo::num {

// ---------------------------------------------------------------------------
// Errors
// ---------------------------------------------------------------------------

void throw_divide_by_zero(Interp& I, const char* who) {
  throw_exn(I, ExnKind::DivideByZero, std::string(who) + ": division by zero");
}
void throw_undefined_for(Interp& I, const char* who, Value v) {
  throw_exn(I, ExnKind::DivideByZero, std::string(who) + ": undefined for " + to_string(I, v));
}
void throw_undefined_for2(Interp& I, const char* who, Value a, Value b) {
  throw_exn(I, ExnKind::DivideByZero,
            std::string(who) + ": undefined for values " + to_string(I, a) + " and " + to_string(I, b));
}
void throw_too_large(Interp& I, const char* who) {
  throw_exn(I, ExnKind::OutOfMemory, std::string(who) + ": out of memory");
}

// ---------------------------------------------------------------------------
// Predicates and conversions
// ---------------------------------------------------------------------------

bool is_exact(Value v) {
  if (is_complex(v)) v = complex_real(v);  // both parts have the same exactness
  return kind_of(v) != Kind::Flonum;
}
bool is_exact_integer(Value v) { return v.is_fixnum() || is_bignum(v); }
bool is_integer(Value v) {
  if (is_exact_integer(v)) return true;
  return is_flonum(v) && double_is_integer(flonum_value(v));
}
bool is_rational(Value v) {
  Kind k = kind_of(v);
  if (k == Kind::Flonum) return std::isfinite(flonum_value(v));
  return k != Kind::NotNumber && k != Kind::Complex;
}
bool is_exact_zero(Value v) { return v == Value::fixnum(0); }
bool is_nan(Value v) { return is_flonum(v) && std::isnan(flonum_value(v)); }

Value integer_from_string(Interp& I, std::string_view digits, int radix) {
  std::string text(digits);
  if (!text.empty() && text[0] == '+') text.erase(0, 1);
  Mpz z;
  if (text.empty() || mpz_set_str(z, text.c_str(), radix) != 0)
    throw_contract(I, "integer_from_string", "not an integer: " + std::string(digits));
  return make_integer_from_mpz(I, z);
}

double to_double(Value a) {
  switch (kind_of(a)) {
    case Kind::Fixnum: return double(a.as_fixnum());
    case Kind::Flonum: return flonum_value(a);
    case Kind::Bignum: return integer_to_double(a);
    case Kind::Ratnum: return ratio_to_double(ZView(ratnum_numerator(a)), ZView(ratnum_denominator(a)));
    default: return 0.0;
  }
}

bool to_int64(Value a, int64_t* out) {
  if (a.is_fixnum()) {
    *out = a.as_fixnum();
    return true;
  }
  if (is_bignum(a)) {
    ZView z(a);
    if (mpz_fits_slong_p(z)) {
      *out = mpz_get_si(z);
      return true;
    }
  }
  return false;
}

bool to_uint64(Value a, uint64_t* out) {
  if (a.is_fixnum()) {
    if (a.as_fixnum() < 0) return false;
    *out = uint64_t(a.as_fixnum());
    return true;
  }
  if (is_bignum(a) && bignum_size(a) == 1) {
    *out = bignum_limbs(a)[0];
    return true;
  }
  return false;
}

Value integral_double_to_exact(Interp& I, double d) {
  if (std::fabs(d) < 9.2e18) return make_integer(I, int64_t(d));
  Mpz z;
  mpz_set_d(z, d);  // exact for an integral double
  return make_integer_from_mpz(I, z);
}

Value double_to_exact(Interp& I, double d) {
  if (double_is_integer(d)) return integral_double_to_exact(I, d);
  int e;
  double m = std::frexp(d, &e);  // d = m * 2^e, 0.5 <= |m| < 1
  int64_t mant = int64_t(std::ldexp(m, 53));
  e -= 53;
  while ((mant & 1) == 0) {  // lowest terms: the denominator is a power of two
    mant >>= 1;
    ++e;
  }
  // e < 0 here since d is not an integer.
  Mpz den;
  mpz_setbit(den, mp_bitcnt_t(-e));
  Value num = make_integer(I, mant);
  return make_ratnum_raw(I, num, make_integer_from_mpz(I, den));
}

Value exact_to_inexact(Interp& I, Value a, const char* who) {
  Kind k = kind_of(a);
  if (k == Kind::Flonum) return a;
  if (k == Kind::NotNumber) throw_wrong_type(I, who, "number?", a);
  if (k == Kind::Complex) {
    if (!is_exact(a)) return a;
    return make_cflonum(I, to_cdouble(a));
  }
  return make_flonum(I, to_double(a));
}

Value inexact_to_exact(Interp& I, Value a, const char* who) {
  Kind k = kind_of(a);
  if (k == Kind::NotNumber) throw_wrong_type(I, who, "number?", a);
  if (k == Kind::Complex) {
    if (is_exact(a)) return a;
    Value re = inexact_to_exact(I, complex_real(a), who);
    return make_rectangular(I, re, inexact_to_exact(I, complex_imag(a), who));
  }
  if (k != Kind::Flonum) return a;
  double d = flonum_value(a);
  if (!std::isfinite(d)) throw_contract(I, "exact", "no exact representation for " + flonum_to_string(d));
  return double_to_exact(I, d);
}

// ---------------------------------------------------------------------------
// + - * /
// ---------------------------------------------------------------------------

namespace {

enum class Op { Add, Sub, Mul, Div };

const char* op_name(Op op) {
  switch (op) {
    case Op::Add: return "+";
    case Op::Sub: return "-";
    case Op::Mul: return "*";
    default: return "/";
  }
}

// Both exact; b nonzero when op is Div.
Value exact_arith(Interp& I, Op op, Value a, Value b) {
  Kind ka = kind_of(a), kb = kind_of(b);
  if (is_integer_kind(ka) && is_integer_kind(kb) && op != Op::Div) {
    ZView x(a), y(b);
    Mpz r;
    switch (op) {
      case Op::Add: mpz_add(r, x, y); break;
      case Op::Sub: mpz_sub(r, x, y); break;
      default: mpz_mul(r, x, y); break;
    }
    return make_integer_from_mpz(I, r);
  }
  if (is_integer_kind(ka) && is_integer_kind(kb)) return make_rational_from_mpz(I, ZView(a), ZView(b));
  Mpq x, y, r;
  mpq_set_value(x, a);
  mpq_set_value(y, b);
  switch (op) {
    case Op::Add: mpq_add(r, x, y); break;
    case Op::Sub: mpq_sub(r, x, y); break;
    case Op::Mul: mpq_mul(r, x, y); break;
    case Op::Div: mpq_div(r, x, y); break;
  }
  return make_rational_from_mpq(I, r);
}

Value fixnum_div(Interp& I, int64_t x, int64_t y) {
  if (x % y == 0) return make_integer(I, x / y);
  int64_t g = std::gcd(x, y);
  x /= g;
  y /= g;
  if (y < 0) {
    x = -x;
    y = -y;
  }
  Value num = make_integer(I, x);
  return make_ratnum_raw(I, num, make_integer(I, y));
}

Value arith_slow(Interp& I, Op op, Value a, Value b) {
  Kind ka = kind_of(a), kb = kind_of(b);
  if (ka == Kind::NotNumber) throw_wrong_type(I, op_name(op), "number?", a);
  if (kb == Kind::NotNumber) throw_wrong_type(I, op_name(op), "number?", b);
  if (op == Op::Div && is_exact_zero(b)) throw_divide_by_zero(I, "/");
  if (ka == Kind::Complex || kb == Kind::Complex) return complex_arith(I, op_name(op)[0], a, b);
  if (ka == Kind::Flonum || kb == Kind::Flonum) {
    // The rules of exact zero, then plain floating point.
    switch (op) {
      case Op::Add:
        if (is_exact_zero(a)) return b;
        if (is_exact_zero(b)) return a;
        return make_flonum(I, to_double(a) + to_double(b));
      case Op::Sub:
        if (is_exact_zero(b)) return a;
        if (is_exact_zero(a)) return make_flonum(I, -flonum_value(b));
        return make_flonum(I, to_double(a) - to_double(b));
      case Op::Mul:
        if (is_exact_zero(a) || is_exact_zero(b)) return Value::fixnum(0);
        return make_flonum(I, to_double(a) * to_double(b));
      case Op::Div:
        if (is_exact_zero(a)) return Value::fixnum(0);
        return make_flonum(I, to_double(a) / to_double(b));
    }
  }
  if (op == Op::Div && ka == Kind::Fixnum && kb == Kind::Fixnum) return fixnum_div(I, a.as_fixnum(), b.as_fixnum());
  return exact_arith(I, op, a, b);
}

}  // namespace

namespace {

// The operands as doubles when the operation is plain floating point: both
// flonums, or a flonum and a nonzero fixnum (exact zero has its own rules).
inline bool float_operands(Value a, Value b, double& x, double& y) {
  if (is_flonum(a)) {
    x = flonum_value(a);
    if (is_flonum(b)) {
      y = flonum_value(b);
      return true;
    }
    if (b.is_fixnum() && b != Value::fixnum(0)) {
      y = double(b.as_fixnum());
      return true;
    }
    return false;
  }
  if (is_flonum(b) && a.is_fixnum() && a != Value::fixnum(0)) {
    x = double(a.as_fixnum());
    y = flonum_value(b);
    return true;
  }
  return false;
}

}  // namespace

Value add(Interp& I, Value a, Value b) {
  if (a.is_fixnum() && b.is_fixnum()) return make_integer(I, a.as_fixnum() + b.as_fixnum());
  double x, y;
  if (float_operands(a, b, x, y)) return make_flonum(I, x + y);
  return arith_slow(I, Op::Add, a, b);
}
Value sub(Interp& I, Value a, Value b) {
  if (a.is_fixnum() && b.is_fixnum()) return make_integer(I, a.as_fixnum() - b.as_fixnum());
  double x, y;
  if (float_operands(a, b, x, y)) return make_flonum(I, x - y);
  return arith_slow(I, Op::Sub, a, b);
}
Value mul(Interp& I, Value a, Value b) {
  if (a.is_fixnum() && b.is_fixnum()) {
    int64_t z;
    if (!__builtin_mul_overflow(a.as_fixnum(), b.as_fixnum(), &z)) return make_integer(I, z);
    return arith_slow(I, Op::Mul, a, b);
  }
  double x, y;
  if (float_operands(a, b, x, y)) return make_flonum(I, x * y);
  return arith_slow(I, Op::Mul, a, b);
}
Value div(Interp& I, Value a, Value b) {
  if (a.is_fixnum() && b.is_fixnum() && b.as_fixnum() != 0) return fixnum_div(I, a.as_fixnum(), b.as_fixnum());
  double x, y;
  if (float_operands(a, b, x, y)) return make_flonum(I, x / y);
  return arith_slow(I, Op::Div, a, b);
}

Value add1(Interp& I, Value a) {
  if (kind_of(a) == Kind::NotNumber) throw_wrong_type(I, "add1", "number?", a);
  return add(I, a, Value::fixnum(1));
}
Value sub1(Interp& I, Value a) {
  if (kind_of(a) == Kind::NotNumber) throw_wrong_type(I, "sub1", "number?", a);
  return sub(I, a, Value::fixnum(1));
}

Value negate(Interp& I, Value a, const char* who) {
  switch (kind_of(a)) {
    case Kind::Fixnum: return make_integer(I, -a.as_fixnum());
    case Kind::Flonum: return make_flonum(I, -flonum_value(a));
    case Kind::Bignum: {
      Mpz r;
      mpz_neg(r, ZView(a));
      return make_integer_from_mpz(I, r);
    }
    case Kind::Ratnum: {
      Value num = negate(I, ratnum_numerator(a), who);
      return make_ratnum_raw(I, num, ratnum_denominator(a));
    }
    case Kind::Complex: {
      Value re = negate(I, complex_real(a), who);
      return make_complex_raw(I, re, negate(I, complex_imag(a), who));
    }
    default: throw_wrong_type(I, who, "number?", a);
  }
}

Value abs(Interp& I, Value a, const char* who) {
  switch (kind_of(a)) {
    case Kind::Fixnum: return a.as_fixnum() < 0 ? make_integer(I, -a.as_fixnum()) : a;
    case Kind::Flonum: return std::signbit(flonum_value(a)) ? make_flonum(I, -flonum_value(a)) : a;
    case Kind::Bignum:
    case Kind::Ratnum: return exact_sign(a) < 0 ? negate(I, a, who) : a;
    default: throw_wrong_type(I, who, "real?", a);
  }
}

}  // namespace ergo::num
