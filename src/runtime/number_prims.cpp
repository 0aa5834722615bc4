// number_prims.cpp — the Scheme procedures of the numeric tower (arithmetic, predicates, conversions, text).
#include <cmath>

#include "data/bignum.hpp"
#include "data/number_util.hpp"

namespace ergo::num {

namespace {

// --- n-ary arithmetic ---------------------------------------------------------

Value p_add(Interp& I, Value* a, int n) {
  Value r = Value::fixnum(0);
  for (int i = 0; i < n; ++i) r = add(I, r, a[i]);
  return r;
}
Value p_mul(Interp& I, Value* a, int n) {
  Value r = Value::fixnum(1);
  for (int i = 0; i < n; ++i) r = mul(I, r, a[i]);
  return r;
}
Value p_sub(Interp& I, Value* a, int n) {
  if (n == 1) return negate(I, a[0]);
  Value r = a[0];
  for (int i = 1; i < n; ++i) r = sub(I, r, a[i]);
  return r;
}
Value p_div(Interp& I, Value* a, int n) {
  if (n == 1) return div(I, Value::fixnum(1), a[0]);
  Value r = a[0];
  for (int i = 1; i < n; ++i) r = div(I, r, a[i]);
  return r;
}

// Racket checks every argument of a comparison, even after the answer is known.
template <typename Test>
Value compare_chain(Interp& I, Value* a, int n, const char* who, Test test) {
  bool is_equality = who[0] == '=' && who[1] == 0;
  for (int i = 0; i < n; ++i)
    if (is_equality ? !is_number(a[i]) : !is_real(a[i])) throw_wrong_type(I, who, is_equality ? "number?" : "real?", a[i]);
  bool result = true;
  for (int i = 0; i + 1 < n && result; ++i) {
    int c = compare(I, a[i], a[i + 1], who);
    result = c != kUnordered && test(c);
  }
  return Value::boolean(result);
}
Value p_lt(Interp& I, Value* a, int n) { return compare_chain(I, a, n, "<", [](int c) { return c < 0; }); }
Value p_gt(Interp& I, Value* a, int n) { return compare_chain(I, a, n, ">", [](int c) { return c > 0; }); }
Value p_le(Interp& I, Value* a, int n) { return compare_chain(I, a, n, "<=", [](int c) { return c <= 0; }); }
Value p_ge(Interp& I, Value* a, int n) { return compare_chain(I, a, n, ">=", [](int c) { return c >= 0; }); }
Value p_eq(Interp& I, Value* a, int n) { return compare_chain(I, a, n, "=", [](int c) { return c == 0; }); }

// max/min: a NaN anywhere gives NaN; any flonum makes the result inexact;
// between equal values the later one wins (so (max 0.0 -0.0) is -0.0).
Value extremum(Interp& I, Value* a, int n, const char* who, bool want_max) {
  bool inexact = false, nan = false;
  for (int i = 0; i < n; ++i) {
    check_real(I, who, a[i]);
    if (is_flonum(a[i])) {
      inexact = true;
      if (std::isnan(flonum_value(a[i]))) nan = true;
    }
  }
  if (nan) return make_flonum(I, NAN);
  Value best = a[0];
  for (int i = 1; i < n; ++i) {
    int c = compare(I, best, a[i], who);
    if (want_max ? c <= 0 : c >= 0) best = a[i];
  }
  return inexact ? exact_to_inexact(I, best) : best;
}
Value p_max(Interp& I, Value* a, int n) { return extremum(I, a, n, "max", true); }
Value p_min(Interp& I, Value* a, int n) { return extremum(I, a, n, "min", false); }

Value p_add1(Interp& I, Value* a, int) { return add1(I, a[0]); }
Value p_sub1(Interp& I, Value* a, int) { return sub1(I, a[0]); }
Value p_abs(Interp& I, Value* a, int) { return abs(I, a[0]); }
Value p_magnitude(Interp& I, Value* a, int) { return magnitude(I, a[0]); }
Value p_angle(Interp& I, Value* a, int) { return angle(I, a[0]); }
Value p_make_rectangular(Interp& I, Value* a, int) { return make_rectangular(I, a[0], a[1]); }
Value p_make_polar(Interp& I, Value* a, int) { return make_polar(I, a[0], a[1]); }
Value p_real_part(Interp& I, Value* a, int) { return real_part(I, a[0]); }
Value p_imag_part(Interp& I, Value* a, int) { return imag_part(I, a[0]); }
Value p_conjugate(Interp& I, Value* a, int) { return conjugate(I, a[0]); }
Value p_square(Interp& I, Value* a, int) {
  check_number(I, "square", a[0]);
  return mul(I, a[0], a[0]);
}
Value p_sqr(Interp& I, Value* a, int) {
  check_number(I, "sqr", a[0]);
  return mul(I, a[0], a[0]);
}

// --- integer division ----------------------------------------------------------

Value p_quotient(Interp& I, Value* a, int) { return quotient(I, a[0], a[1]); }
Value p_remainder(Interp& I, Value* a, int) { return remainder(I, a[0], a[1]); }
Value p_modulo(Interp& I, Value* a, int) { return modulo(I, a[0], a[1]); }
Value p_quotient_remainder(Interp& I, Value* a, int) {
  const char* who = "quotient/remainder";
  if (!is_integer(a[0])) throw_wrong_type(I, who, "integer?", a[0]);
  if (!is_integer(a[1])) throw_wrong_type(I, who, "integer?", a[1]);
  if (is_exact_zero(a[1])) throw_divide_by_zero(I, "$quotient-remainder");  // Racket's wording
  if (is_flonum(a[1]) && flonum_value(a[1]) == 0.0) throw_undefined_for(I, "remainder", a[1]);
  Value both[2] = {quotient(I, a[0], a[1], who), remainder(I, a[0], a[1], who)};
  return I.make_values(both, 2);
}
// (gcd x) and (lcm x) are |x|; with more arguments the fold starts from the
// first one itself (lcm of non-integers keeps a sign).
Value p_gcd(Interp& I, Value* a, int n) {
  if (n == 0) return Value::fixnum(0);
  Value r = gcd(I, a[0], a[0]);
  for (int i = 1; i < n; ++i) r = gcd(I, r, a[i]);
  return r;
}
Value p_lcm(Interp& I, Value* a, int n) {
  if (n == 0) return Value::fixnum(1);
  if (n == 1) return lcm(I, a[0], a[0]);
  Value r = a[0];
  for (int i = 1; i < n; ++i) r = lcm(I, r, a[i]);
  return r;
}

// --- rounding and parts ---------------------------------------------------------

Value p_floor(Interp& I, Value* a, int) { return floor(I, a[0]); }
Value p_ceiling(Interp& I, Value* a, int) { return ceiling(I, a[0]); }
Value p_round(Interp& I, Value* a, int) { return round(I, a[0]); }
Value p_truncate(Interp& I, Value* a, int) { return truncate(I, a[0]); }

Value exact_rounded(Interp& I, Value x, const char* who, Value (*fn)(Interp&, Value, const char*)) {
  if (!is_rational(x)) throw_wrong_type(I, who, "rational?", x);
  return inexact_to_exact(I, fn(I, x, who), who);
}
Value p_exact_round(Interp& I, Value* a, int) { return exact_rounded(I, a[0], "exact-round", round); }
Value p_exact_floor(Interp& I, Value* a, int) { return exact_rounded(I, a[0], "exact-floor", floor); }
Value p_exact_ceiling(Interp& I, Value* a, int) { return exact_rounded(I, a[0], "exact-ceiling", ceiling); }
Value p_exact_truncate(Interp& I, Value* a, int) { return exact_rounded(I, a[0], "exact-truncate", truncate); }

Value p_numerator(Interp& I, Value* a, int) { return numerator(I, a[0]); }
Value p_denominator(Interp& I, Value* a, int) { return denominator(I, a[0]); }

Value p_sgn(Interp& I, Value* a, int) {
  Value x = a[0];
  check_real(I, "sgn", x);
  if (is_flonum(x)) {
    double d = flonum_value(x);
    if (std::isnan(d) || d == 0) return x;
    return make_flonum(I, d > 0 ? 1.0 : -1.0);
  }
  return Value::fixnum(exact_sign(x));
}

// --- exactness ---------------------------------------------------------------------

Value p_exact_to_inexact(Interp& I, Value* a, int) { return exact_to_inexact(I, a[0]); }
Value p_inexact_to_exact(Interp& I, Value* a, int) { return inexact_to_exact(I, a[0]); }
Value p_inexact(Interp& I, Value* a, int) { return exact_to_inexact(I, a[0], "inexact"); }
Value p_exact(Interp& I, Value* a, int) { return inexact_to_exact(I, a[0], "exact"); }

// --- powers, roots, transcendental functions --------------------------------------

Value p_expt(Interp& I, Value* a, int) { return expt(I, a[0], a[1]); }
Value p_sqrt(Interp& I, Value* a, int) { return sqrt(I, a[0]); }
Value p_integer_sqrt(Interp& I, Value* a, int) { return integer_sqrt(I, a[0]); }
Value p_exp(Interp& I, Value* a, int) { return exp(I, a[0]); }
Value p_log(Interp& I, Value* a, int n) { return n == 1 ? log(I, a[0]) : log(I, a[0], a[1]); }
Value p_sin(Interp& I, Value* a, int) { return sin(I, a[0]); }
Value p_cos(Interp& I, Value* a, int) { return cos(I, a[0]); }
Value p_tan(Interp& I, Value* a, int) { return tan(I, a[0]); }
Value p_asin(Interp& I, Value* a, int) { return asin(I, a[0]); }
Value p_acos(Interp& I, Value* a, int) { return acos(I, a[0]); }
Value p_atan(Interp& I, Value* a, int n) { return n == 1 ? atan(I, a[0]) : atan2(I, a[0], a[1]); }

// --- predicates ----------------------------------------------------------------------

Value p_number_p(Interp&, Value* a, int) { return Value::boolean(is_number(a[0])); }
Value p_real_p(Interp&, Value* a, int) { return Value::boolean(is_real(a[0])); }
Value p_rational_p(Interp&, Value* a, int) { return Value::boolean(is_rational(a[0])); }
Value p_integer_p(Interp&, Value* a, int) { return Value::boolean(is_integer(a[0])); }
Value p_exact_integer_p(Interp&, Value* a, int) { return Value::boolean(is_exact_integer(a[0])); }
Value p_exact_nonnegative_integer_p(Interp&, Value* a, int) {
  return Value::boolean(is_exact_integer(a[0]) && exact_sign(a[0]) >= 0);
}
Value p_exact_positive_integer_p(Interp&, Value* a, int) {
  return Value::boolean(is_exact_integer(a[0]) && exact_sign(a[0]) > 0);
}
Value p_flonum_p(Interp&, Value* a, int) { return Value::boolean(is_flonum(a[0])); }
Value p_single_flonum_p(Interp&, Value*, int) { return kFalse; }
// Racket's fixnums on 64-bit machines are 61 bits wide: [-2^60, 2^60 - 1].
Value p_fixnum_p(Interp&, Value* a, int) {
  constexpr int64_t kRacketFixMax = (int64_t(1) << 60) - 1;
  return Value::boolean(a[0].is_fixnum() && a[0].as_fixnum() <= kRacketFixMax && a[0].as_fixnum() >= -kRacketFixMax - 1);
}
Value p_byte_p(Interp&, Value* a, int) {
  return Value::boolean(a[0].is_fixnum() && a[0].as_fixnum() >= 0 && a[0].as_fixnum() <= 255);
}
Value p_exact_p(Interp& I, Value* a, int) {
  check_number(I, "exact?", a[0]);
  return Value::boolean(is_exact(a[0]));
}
Value p_inexact_p(Interp& I, Value* a, int) {
  check_number(I, "inexact?", a[0]);
  return Value::boolean(!is_exact(a[0]));
}
Value p_inexact_real_p(Interp&, Value* a, int) { return Value::boolean(is_flonum(a[0])); }
// On complex numbers (Racket refuses them) as R7RS: true when either part is.
Value p_nan_p(Interp& I, Value* a, int) {
  if (is_complex(a[0])) return Value::boolean(is_nan(complex_real(a[0])) || is_nan(complex_imag(a[0])));
  check_real(I, "nan?", a[0]);
  return Value::boolean(is_nan(a[0]));
}
bool is_infinity(Value x) { return is_flonum(x) && std::isinf(flonum_value(x)); }
Value p_infinite_p(Interp& I, Value* a, int) {
  if (is_complex(a[0])) return Value::boolean(is_infinity(complex_real(a[0])) || is_infinity(complex_imag(a[0])));
  check_real(I, "infinite?", a[0]);
  return Value::boolean(is_infinity(a[0]));
}
Value p_zero_p(Interp& I, Value* a, int) { return Value::boolean(is_zero(I, a[0])); }
Value p_positive_p(Interp& I, Value* a, int) { return Value::boolean(sign(I, a[0], "positive?") == 1); }
Value p_negative_p(Interp& I, Value* a, int) { return Value::boolean(sign(I, a[0], "negative?") == -1); }

bool is_odd(Interp& I, Value x, const char* who) {
  if (x.is_fixnum()) return x.as_fixnum() & 1;
  if (!is_integer(x)) throw_wrong_type(I, who, "integer?", x);
  if (is_flonum(x)) return std::fmod(flonum_value(x), 2.0) != 0;
  return mpz_odd_p(ZView(x).get());
}
Value p_odd_p(Interp& I, Value* a, int) { return Value::boolean(is_odd(I, a[0], "odd?")); }
Value p_even_p(Interp& I, Value* a, int) { return Value::boolean(!is_odd(I, a[0], "even?")); }

// racket/math's integer predicates accept any value and integral flonums.
Value p_natural_p(Interp&, Value* a, int) { return Value::boolean(is_exact_integer(a[0]) && exact_sign(a[0]) >= 0); }
int real_sign(Value x) { return is_flonum(x) ? (flonum_value(x) > 0) - (flonum_value(x) < 0) : exact_sign(x); }
Value p_positive_integer_p(Interp&, Value* a, int) { return Value::boolean(is_integer(a[0]) && real_sign(a[0]) > 0); }
Value p_negative_integer_p(Interp&, Value* a, int) { return Value::boolean(is_integer(a[0]) && real_sign(a[0]) < 0); }
Value p_nonnegative_integer_p(Interp&, Value* a, int) {
  return Value::boolean(is_integer(a[0]) && real_sign(a[0]) >= 0);
}
Value p_nonpositive_integer_p(Interp&, Value* a, int) {
  return Value::boolean(is_integer(a[0]) && real_sign(a[0]) <= 0);
}

// --- bitwise ---------------------------------------------------------------------------

Value p_bitwise_and(Interp& I, Value* a, int n) {
  Value r = Value::fixnum(-1);
  for (int i = 0; i < n; ++i) r = bitwise_and(I, r, a[i]);
  return r;
}
Value p_bitwise_ior(Interp& I, Value* a, int n) {
  Value r = Value::fixnum(0);
  for (int i = 0; i < n; ++i) r = bitwise_ior(I, r, a[i]);
  return r;
}
Value p_bitwise_xor(Interp& I, Value* a, int n) {
  Value r = Value::fixnum(0);
  for (int i = 0; i < n; ++i) r = bitwise_xor(I, r, a[i]);
  return r;
}
Value p_bitwise_not(Interp& I, Value* a, int) { return bitwise_not(I, a[0]); }
Value p_arithmetic_shift(Interp& I, Value* a, int) { return arithmetic_shift(I, a[0], a[1]); }
Value p_integer_length(Interp& I, Value* a, int) {
  check_exact_integer(I, "integer-length", a[0]);
  return Value::fixnum(integer_length(a[0]));
}
Value p_bitwise_bit_set_p(Interp& I, Value* a, int) {
  check_exact_integer(I, "bitwise-bit-set?", a[0]);
  if (!is_exact_integer(a[1]) || exact_sign(a[1]) < 0)
    throw_wrong_type(I, "bitwise-bit-set?", "exact-nonnegative-integer?", a[1]);
  int64_t bit;
  if (!to_int64(a[1], &bit)) return Value::boolean(exact_sign(a[0]) < 0);
  return Value::boolean(mpz_tstbit(ZView(a[0]), mp_bitcnt_t(bit)));
}

// --- text ------------------------------------------------------------------------------

Value p_number_to_string(Interp& I, Value* a, int n) {
  check_number(I, "number->string", a[0]);
  int radix = 10;
  if (n == 2) {
    Value r = a[1];
    if (!(r == Value::fixnum(2) || r == Value::fixnum(8) || r == Value::fixnum(10) || r == Value::fixnum(16)))
      throw_wrong_type(I, "number->string", "(or/c 2 8 10 16)", r);
    radix = int(r.as_fixnum());
  }
  if (!is_exact(a[0]) && radix != 10)
    throw_contract(I, "number->string", "inexact numbers can only be printed in base 10\n  number: " +
                                            to_string(I, a[0]) + "\n  requested base: " + std::to_string(radix));
  return I.make_string(to_string(I, a[0], radix));
}

Value p_string_to_number(Interp& I, Value* a, int n) {
  if (!is_string(a[0])) throw_wrong_type(I, "string->number", "string?", a[0]);
  int radix = 10;
  if (n == 2) {
    int64_t r;
    if (!to_int64(a[1], &r) || r < 2 || r > 16) throw_wrong_type(I, "string->number", "(integer-in 2 16)", a[1]);
    radix = int(r);
  }
  std::string text;
  const char32_t* d = string_data(a[0]);
  for (size_t i = 0, len = string_length(a[0]); i < len; ++i) {
    if (d[i] >= 0x80) return kFalse;  // numbers are ASCII
    text += char(d[i]);
  }
  auto v = parse(I, text, radix);
  return v ? *v : kFalse;
}

Value p_real_to_decimal_string(Interp& I, Value* a, int n) {
  if (!is_rational(a[0])) throw_wrong_type(I, "real->decimal-string", "rational?", a[0]);
  int64_t digits = 2;
  if (n == 2 && (!to_int64(a[1], &digits) || digits < 0))
    throw_wrong_type(I, "real->decimal-string", "exact-nonnegative-integer?", a[1]);
  return I.make_string(to_decimal_string(I, a[0], digits));
}

const PrimDef kNumberPrims[] = {
    {"+", p_add, 0, -1},
    {"*", p_mul, 0, -1},
    {"-", p_sub, 1, -1},
    {"/", p_div, 1, -1},
    {"<", p_lt, 1, -1},
    {">", p_gt, 1, -1},
    {"<=", p_le, 1, -1},
    {">=", p_ge, 1, -1},
    {"=", p_eq, 1, -1},
    {"max", p_max, 1, -1},
    {"min", p_min, 1, -1},
    {"add1", p_add1, 1, 1},
    {"sub1", p_sub1, 1, 1},
    {"abs", p_abs, 1, 1},
    {"magnitude", p_magnitude, 1, 1},
    {"angle", p_angle, 1, 1},
    {"make-rectangular", p_make_rectangular, 2, 2},
    {"make-polar", p_make_polar, 2, 2},
    {"real-part", p_real_part, 1, 1},
    {"imag-part", p_imag_part, 1, 1},
    {"conjugate", p_conjugate, 1, 1},
    {"square", p_square, 1, 1},
    {"sqr", p_sqr, 1, 1},
    {"quotient", p_quotient, 2, 2},
    {"remainder", p_remainder, 2, 2},
    {"modulo", p_modulo, 2, 2},
    {"quotient/remainder", p_quotient_remainder, 2, 2},
    {"gcd", p_gcd, 0, -1},
    {"lcm", p_lcm, 0, -1},
    {"floor", p_floor, 1, 1},
    {"ceiling", p_ceiling, 1, 1},
    {"round", p_round, 1, 1},
    {"truncate", p_truncate, 1, 1},
    {"exact-round", p_exact_round, 1, 1},
    {"exact-floor", p_exact_floor, 1, 1},
    {"exact-ceiling", p_exact_ceiling, 1, 1},
    {"exact-truncate", p_exact_truncate, 1, 1},
    {"numerator", p_numerator, 1, 1},
    {"denominator", p_denominator, 1, 1},
    {"sgn", p_sgn, 1, 1},
    {"exact->inexact", p_exact_to_inexact, 1, 1},
    {"inexact->exact", p_inexact_to_exact, 1, 1},
    {"exact", p_exact, 1, 1},
    {"inexact", p_inexact, 1, 1},
    {"real->double-flonum", p_inexact, 1, 1},
    {"expt", p_expt, 2, 2},
    {"sqrt", p_sqrt, 1, 1},
    {"integer-sqrt", p_integer_sqrt, 1, 1},
    {"exp", p_exp, 1, 1},
    {"log", p_log, 1, 2},
    {"sin", p_sin, 1, 1},
    {"cos", p_cos, 1, 1},
    {"tan", p_tan, 1, 1},
    {"asin", p_asin, 1, 1},
    {"acos", p_acos, 1, 1},
    {"atan", p_atan, 1, 2},
    {"number?", p_number_p, 1, 1},
    {"complex?", p_number_p, 1, 1},
    {"real?", p_real_p, 1, 1},
    {"rational?", p_rational_p, 1, 1},
    {"integer?", p_integer_p, 1, 1},
    {"exact-integer?", p_exact_integer_p, 1, 1},
    {"exact-nonnegative-integer?", p_exact_nonnegative_integer_p, 1, 1},
    {"exact-positive-integer?", p_exact_positive_integer_p, 1, 1},
    {"natural?", p_natural_p, 1, 1},
    {"positive-integer?", p_positive_integer_p, 1, 1},
    {"negative-integer?", p_negative_integer_p, 1, 1},
    {"nonnegative-integer?", p_nonnegative_integer_p, 1, 1},
    {"nonpositive-integer?", p_nonpositive_integer_p, 1, 1},
    {"flonum?", p_flonum_p, 1, 1},
    {"double-flonum?", p_flonum_p, 1, 1},
    {"single-flonum?", p_single_flonum_p, 1, 1},
    {"inexact-real?", p_inexact_real_p, 1, 1},
    {"fixnum?", p_fixnum_p, 1, 1},
    {"byte?", p_byte_p, 1, 1},
    {"exact?", p_exact_p, 1, 1},
    {"inexact?", p_inexact_p, 1, 1},
    {"nan?", p_nan_p, 1, 1},
    {"infinite?", p_infinite_p, 1, 1},
    {"zero?", p_zero_p, 1, 1},
    {"positive?", p_positive_p, 1, 1},
    {"negative?", p_negative_p, 1, 1},
    {"odd?", p_odd_p, 1, 1},
    {"even?", p_even_p, 1, 1},
    {"bitwise-and", p_bitwise_and, 0, -1},
    {"bitwise-ior", p_bitwise_ior, 0, -1},
    {"bitwise-xor", p_bitwise_xor, 0, -1},
    {"bitwise-not", p_bitwise_not, 1, 1},
    {"arithmetic-shift", p_arithmetic_shift, 2, 2},
    {"integer-length", p_integer_length, 1, 1},
    {"bitwise-bit-set?", p_bitwise_bit_set_p, 2, 2},
    {"number->string", p_number_to_string, 1, 2},
    {"string->number", p_string_to_number, 1, 2},
    {"real->decimal-string", p_real_to_decimal_string, 1, 2},
};

}  // namespace

void register_primitives(Interp& I) {
  I.define_primitives(kNumberPrims);
  I.define_global("pi", make_flonum(I, 3.141592653589793));
  register_random_primitives(I);
}

}  // namespace ergo::num
