// numbers.cpp — the numeric tower's core: predicates, arithmetic, division, rounding, comparison, eqv/hash.
#include "runtime/numbers.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>

#include "read/printer.hpp"
#include "runtime/bignum.hpp"
#include "runtime/number_util.hpp"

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
void throw_complex(Interp& I, const char* who, Value v) {
  throw_exn(I, ExnKind::Contract,
            std::string(who) + ": complex results are not supported\n  given: " + to_string(I, v));
}
void throw_complex2(Interp& I, const char* who, const char* name_a, Value a, const char* name_b, Value b) {
  throw_exn(I, ExnKind::Contract,
            std::string(who) + ": complex results are not supported\n  " + name_a + ": " + to_string(I, a) + "\n  " +
                name_b + ": " + to_string(I, b));
}
void throw_too_large(Interp& I, const char* who) {
  throw_exn(I, ExnKind::OutOfMemory, std::string(who) + ": out of memory");
}

// ---------------------------------------------------------------------------
// Predicates and conversions
// ---------------------------------------------------------------------------

bool is_exact(Value v) { return kind_of(v) != Kind::Flonum; }
bool is_exact_integer(Value v) { return v.is_fixnum() || is_bignum(v); }
bool is_integer(Value v) {
  if (is_exact_integer(v)) return true;
  return is_flonum(v) && double_is_integer(flonum_value(v));
}
bool is_rational(Value v) {
  Kind k = kind_of(v);
  if (k == Kind::Flonum) return std::isfinite(flonum_value(v));
  return k != Kind::NotNumber;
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
  return make_flonum(I, to_double(a));
}

Value inexact_to_exact(Interp& I, Value a, const char* who) {
  Kind k = kind_of(a);
  if (k == Kind::NotNumber) throw_wrong_type(I, who, "number?", a);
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

// ---------------------------------------------------------------------------
// Integer division
// ---------------------------------------------------------------------------

namespace {

enum class DivOp { Quotient, Remainder, Modulo };

void check_integer_arg(Interp& I, const char* who, Value v) {
  if (!is_integer(v)) throw_wrong_type(I, who, "integer?", v);
}

Value integer_division(Interp& I, DivOp op, Value a, Value b, const char* who) {
  check_integer_arg(I, who, a);
  check_integer_arg(I, who, b);
  if (is_exact_zero(b)) throw_divide_by_zero(I, who);
  if (is_flonum(b) && flonum_value(b) == 0.0) throw_undefined_for(I, who, b);
  if (is_exact_zero(a)) return a;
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
  if (inexact) return make_flonum(I, ratio_to_double(mpq_numref(r.get()), mpq_denref(r.get())));
  return make_rational_from_mpq(I, r);
}

}  // namespace

Value gcd(Interp& I, Value a, Value b) { return gcd_lcm(I, GcdOp::Gcd, a, b); }
Value lcm(Interp& I, Value a, Value b) { return gcd_lcm(I, GcdOp::Lcm, a, b); }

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
  if (ka == Kind::NotNumber || kb == Kind::NotNumber) {
    const char* contract = (who[0] == '=' && who[1] == 0) ? "number?" : "real?";
    throw_wrong_type(I, who, contract, ka == Kind::NotNumber ? a : b);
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
    case Kind::NotNumber: throw_wrong_type(I, who, "real?", a);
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
    default: return a.bits();  // a fixnum (or a non-number): its word is its identity
  }
}

// ---------------------------------------------------------------------------
// Bitwise operations
// ---------------------------------------------------------------------------

namespace {

enum class BitOp { And, Ior, Xor };

Value bitwise(Interp& I, BitOp op, Value a, Value b) {
  const char* who = op == BitOp::And ? "bitwise-and" : op == BitOp::Ior ? "bitwise-ior" : "bitwise-xor";
  check_exact_integer(I, who, a);
  check_exact_integer(I, who, b);
  if (a.is_fixnum() && b.is_fixnum()) {
    int64_t x = a.as_fixnum(), y = b.as_fixnum();
    return Value::fixnum(op == BitOp::And ? (x & y) : op == BitOp::Ior ? (x | y) : (x ^ y));
  }
  Mpz r;
  switch (op) {
    case BitOp::And: mpz_and(r, ZView(a), ZView(b)); break;
    case BitOp::Ior: mpz_ior(r, ZView(a), ZView(b)); break;
    case BitOp::Xor: mpz_xor(r, ZView(a), ZView(b)); break;
  }
  return make_integer_from_mpz(I, r);
}

}  // namespace

Value bitwise_and(Interp& I, Value a, Value b) { return bitwise(I, BitOp::And, a, b); }
Value bitwise_ior(Interp& I, Value a, Value b) { return bitwise(I, BitOp::Ior, a, b); }
Value bitwise_xor(Interp& I, Value a, Value b) { return bitwise(I, BitOp::Xor, a, b); }

Value bitwise_not(Interp& I, Value a) {
  check_exact_integer(I, "bitwise-not", a);
  if (a.is_fixnum()) return Value::fixnum(~a.as_fixnum());
  Mpz r;
  mpz_com(r, ZView(a));
  return make_integer_from_mpz(I, r);
}

// Shifts whose result would exceed this many bits are refused (out of memory).
constexpr int64_t kMaxResultBits = int64_t(1) << 36;

Value arithmetic_shift(Interp& I, Value a, Value shift) {
  check_exact_integer(I, "arithmetic-shift", a);
  check_exact_integer(I, "arithmetic-shift", shift);
  if (is_exact_zero(a)) return a;
  int64_t n;
  if (!to_int64(shift, &n)) {  // a huge shift
    if (exact_sign(shift) < 0) return Value::fixnum(exact_sign(a) < 0 ? -1 : 0);
    throw_too_large(I, "arithmetic-shift");
  }
  if (a.is_fixnum()) {
    int64_t x = a.as_fixnum();
    if (n <= 0) return Value::fixnum(n <= -63 ? (x < 0 ? -1 : 0) : (x >> -n));
    if (n < 62) {
      int64_t shifted = int64_t(uint64_t(x) << n);
      if ((shifted >> n) == x && Value::fits_fixnum(shifted)) return Value::fixnum(shifted);
    }
  }
  Mpz r;
  if (n >= 0) {
    if (integer_length(a) + n > kMaxResultBits) throw_too_large(I, "arithmetic-shift");
    mpz_mul_2exp(r, ZView(a), mp_bitcnt_t(n));
  } else {
    mpz_fdiv_q_2exp(r, ZView(a), mp_bitcnt_t(-n));  // floor: -5 >> 1 is -3
  }
  return make_integer_from_mpz(I, r);
}

int64_t integer_length(Value a) {
  if (a.is_fixnum()) {
    int64_t x = a.as_fixnum();
    uint64_t u = x < 0 ? ~uint64_t(x) : uint64_t(x);
    return u == 0 ? 0 : 64 - __builtin_clzll(u);
  }
  ZView z(a);
  if (mpz_sgn(z.get()) >= 0) return int64_t(mpz_sizeinbase(z, 2));
  Mpz c;  // for a negative n, the length of -n - 1
  mpz_com(c, z);
  return mpz_sgn(c.get()) == 0 ? 0 : int64_t(mpz_sizeinbase(c, 2));
}

}  // namespace ergo::num
