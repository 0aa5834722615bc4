// numbers.hpp — the numeric tower: fixnum, bignum (GMP), ratnum, flonum, complex.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/interp.hpp"

namespace ergo::num {

// Representation (every result is normalised, so each number has exactly one
// representation of its kind):
//  * an exact integer is a fixnum when it fits (Value::fits_fixnum) and a
//    Bignum otherwise (layout in runtime/bignum.hpp);
//  * an exact non-integer is a Ratnum: vals [numerator, denominator], exact
//    integers in lowest terms, the denominator > 1;
//  * an inexact real is a Flonum (an IEEE double);
//  * a non-real number is a Complex: vals [real part, imaginary part], as
//    Racket CS has them: either both parts exact (the imaginary part is then
//    nonzero: make_rectangular turns x+0i into x) or both Flonums (1.0+0.0i
//    is not real). Complex numbers are only ever made by make_rectangular.
//    They live on the slow paths: the fixnum and flonum cases of every
//    operation are tested first and do not look at them.
//
// Exactness follows Racket: an operation on exact arguments is exact; mixing
// in a flonum makes the result inexact, except for the rules of exact zero
// ((* 0 x) is 0 for any x, (+ 0 x) is x itself, (/ 0 x) is 0 for x nonzero,
// (expt x 0) is 1). Comparisons between exact and inexact numbers are exact.
//
// Exact results that would need more than 2^36 bits (expt, arithmetic-shift
// with huge arguments) raise exn:fail:out-of-memory "who: out of memory"
// instead of exhausting the machine.

enum class Kind : uint8_t { Fixnum, Bignum, Ratnum, Flonum, Complex, NotNumber };
inline Kind kind_of(Value v) {
  if (v.is_fixnum()) return Kind::Fixnum;
  if (!v.is_object()) return Kind::NotNumber;
  switch (v.as_object()->type()) {
    case Type::Flonum: return Kind::Flonum;
    case Type::Bignum: return Kind::Bignum;
    case Type::Ratnum: return Kind::Ratnum;
    case Type::Complex: return Kind::Complex;
    default: return Kind::NotNumber;
  }
}

inline bool is_number(Value v) { return kind_of(v) != Kind::NotNumber; }
inline bool is_complex(Value v) { return is_type(v, Type::Complex); }  // a non-real number
inline bool is_real(Value v) { return is_number(v) && !is_complex(v); }
inline Value complex_real(Value z) { return as_generic(z)->vals[0]; }
inline Value complex_imag(Value z) { return as_generic(z)->vals[1]; }
bool is_exact(Value v);            // v must be a number
bool is_exact_integer(Value v);
bool is_integer(Value v);          // also integral flonums
bool is_rational(Value v);         // finite reals
bool is_exact_zero(Value v);
bool is_nan(Value v);              // a NaN flonum
using ergo::is_flonum;             // num::is_flonum names the same predicate

Value make_integer_slow(Interp& I, int64_t n);
inline Value make_integer(Interp& I, int64_t n) {
  return Value::fits_fixnum(n) ? Value::fixnum(n) : make_integer_slow(I, n);
}
Value make_unsigned(Interp& I, uint64_t n);
inline Value make_flonum(Interp& I, double x) { return I.heap.flonum(x); }
// Exact integer from digits in this radix (optional sign); raises on bad text.
Value integer_from_string(Interp& I, std::string_view digits, int radix = 10);

// --- arithmetic (errors name the procedure as Racket does) ---
Value add(Interp& I, Value a, Value b);
Value sub(Interp& I, Value a, Value b);
Value mul(Interp& I, Value a, Value b);
Value div(Interp& I, Value a, Value b);     // "/": exact division gives ratnums
Value add1(Interp& I, Value a);             // errors name add1/sub1
Value sub1(Interp& I, Value a);
Value negate(Interp& I, Value a, const char* who = "-");
Value abs(Interp& I, Value a, const char* who = "abs");
Value quotient(Interp& I, Value a, Value b, const char* who = "quotient");
Value remainder(Interp& I, Value a, Value b, const char* who = "remainder");
Value modulo(Interp& I, Value a, Value b, const char* who = "modulo");
Value gcd(Interp& I, Value a, Value b);     // rationals, as Racket
Value lcm(Interp& I, Value a, Value b);
Value floor(Interp& I, Value a, const char* who = "floor");
Value ceiling(Interp& I, Value a, const char* who = "ceiling");
Value round(Interp& I, Value a, const char* who = "round");   // ties to even
Value truncate(Interp& I, Value a, const char* who = "truncate");
Value numerator(Interp& I, Value a);
Value denominator(Interp& I, Value a);
Value exact_to_inexact(Interp& I, Value a, const char* who = "exact->inexact");
Value inexact_to_exact(Interp& I, Value a, const char* who = "inexact->exact");

// --- complex numbers (number_complex.cpp) ---
// x + yi for reals x and y, normalised: x itself when y is exact 0, both
// parts Flonums when either is one. Errors name `who` (contract real?).
Value make_rectangular(Interp& I, Value x, Value y, const char* who = "make-rectangular");
Value make_polar(Interp& I, Value magnitude, Value angle);
Value real_part(Interp& I, Value z, const char* who = "real-part");   // any number
Value imag_part(Interp& I, Value z, const char* who = "imag-part");   // exact 0 for reals
Value magnitude(Interp& I, Value z);
Value angle(Interp& I, Value z);
Value conjugate(Interp& I, Value z);

// --- transcendental functions and powers (number_math.cpp) ---
Value expt(Interp& I, Value base, Value exponent);
Value sqrt(Interp& I, Value a);
Value integer_sqrt(Interp& I, Value a);
Value exp(Interp& I, Value a);
Value log(Interp& I, Value a);
Value log(Interp& I, Value a, Value base);
Value sin(Interp& I, Value a);
Value cos(Interp& I, Value a);
Value tan(Interp& I, Value a);
Value asin(Interp& I, Value a);
Value acos(Interp& I, Value a);
Value atan(Interp& I, Value a);
Value atan2(Interp& I, Value y, Value x);

// --- bitwise operations on exact integers ---
Value bitwise_and(Interp& I, Value a, Value b);
Value bitwise_ior(Interp& I, Value a, Value b);
Value bitwise_xor(Interp& I, Value a, Value b);
Value bitwise_not(Interp& I, Value a);
Value arithmetic_shift(Interp& I, Value a, Value shift);
int64_t integer_length(Value exact_integer);

// --- comparison of reals: negative, zero, positive; kUnordered with a NaN ---
// The contract in errors is "real?", except for who == "=" ("number?"),
// which also compares complex numbers (0 when equal, else kUnordered).
constexpr int kUnordered = 2;
int compare(Interp& I, Value a, Value b, const char* who);
bool num_equal(Interp& I, Value a, Value b, const char* who);
bool is_zero(Interp& I, Value a, const char* who = "zero?");
// -1, 0 or 1 (kUnordered for NaN); contract real?.
int sign(Interp& I, Value a, const char* who);

// eqv? on numbers: same exactness and equal value (NaN eqv NaN, 0.0 not
// eqv -0.0). hash() agrees with eqv: eqv numbers hash equal.
bool eqv(Value a, Value b);
uint64_t hash(Value a);

double to_double(Value a);               // any real; exact ones correctly rounded
bool to_int64(Value a, int64_t* out);    // exact integer that fits
bool to_uint64(Value a, uint64_t* out);  // nonnegative exact integer that fits

// --- text (number_text.cpp) ---
// parse() returns nothing when text is not a number (so the reader makes it
// a symbol). It accepts the prefixes #e #i #x #o #b #d (one exactness and
// one radix, in either order), integers of any size, ratios, decimals with
// exponents (markers e d f s l; `#` digit placeholders), +inf.0 -inf.0
// +nan.0 -nan.0 (also .f, any case), and complex numbers in rectangular
// (1+2i, -i, 1.5-2.5e3i, +inf.0i) and polar (1@2) notation, with Racket's
// exactness rules (#e and #i apply to both parts). Decimals are correctly rounded.
// `radix` (2..16) is the default radix when no prefix gives one.
std::optional<Value> parse(Interp& I, std::string_view text, int radix = 10);
// Would Racket's reader take this text for a number (also a ratio with a
// zero denominator, which it rejects)? For the printer: such
// symbols need bars. Allocates nothing.
bool is_number_syntax(std::string_view text, int radix = 10);
// Racket's spelling; exact numbers in radix 2..16, flonums always decimal.
std::string to_string(Interp& I, Value a, int radix = 10);
std::string flonum_to_string(double x);  // Racket spelling: 7.0, 1e+21, +inf.0
// (real->decimal-string a digits): a must be rational.
std::string to_decimal_string(Interp& I, Value a, int64_t digits);

// --- pseudo-random numbers (random.cpp): the generator of `random` ---
// The state belongs to the Interp; it is seeded from the clock on first use
// unless random_seed was called. Same algorithm and seeding as Racket, so a
// seed gives the same sequence as in Racket.
double random_real(Interp& I);                 // uniform in (0, 1)
uint64_t random_below(Interp& I, uint64_t n);  // uniform in [0, n); Racket's sequence for n <= kRandomMax
void random_seed(Interp& I, uint32_t seed);    // seed < 2^31
constexpr uint64_t kRandomMax = 4294967087;

void register_primitives(Interp& I);

}  // namespace ergo::num
