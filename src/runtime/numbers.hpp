// numbers.hpp — the numeric tower: fixnum, bignum (GMP), ratnum, flonum.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/interp.hpp"

namespace ergo::num {

// Representation: an exact integer is a fixnum when it fits (Value::fits_fixnum)
// and a Bignum otherwise, never both (results are normalised). An exact
// non-integer is a Ratnum in lowest terms with a positive denominator. An
// inexact real is a Flonum. There are no complex numbers.

bool is_number(Value v);
bool is_real(Value v);
bool is_exact(Value v);            // v must be a number
bool is_exact_integer(Value v);
bool is_integer(Value v);          // also integral flonums
bool is_rational(Value v);         // finite reals
inline bool is_flonum(Value v) { return ergo::is_flonum(v); }

Value make_integer(Interp& I, int64_t n);
Value make_unsigned(Interp& I, uint64_t n);
Value make_flonum(Interp& I, double x);
// Exact integer from decimal digits (optional sign).
Value integer_from_string(Interp& I, std::string_view digits, int radix = 10);

// Arithmetic; `who` names the procedure in error messages.
Value add(Interp& I, Value a, Value b);
Value sub(Interp& I, Value a, Value b);
Value mul(Interp& I, Value a, Value b);
Value div(Interp& I, Value a, Value b);     // "/": exact division gives ratnums
Value negate(Interp& I, Value a);
Value quotient(Interp& I, Value a, Value b, const char* who = "quotient");
Value remainder(Interp& I, Value a, Value b, const char* who = "remainder");
Value modulo(Interp& I, Value a, Value b, const char* who = "modulo");
Value expt(Interp& I, Value base, Value exponent);
Value sqrt(Interp& I, Value a);
Value exact_to_inexact(Interp& I, Value a);
Value inexact_to_exact(Interp& I, Value a, const char* who = "inexact->exact");

// Comparison of reals: negative, zero, positive. NaN compares unordered:
// compare() then returns kUnordered.
constexpr int kUnordered = 2;
int compare(Interp& I, Value a, Value b, const char* who);
bool num_equal(Interp& I, Value a, Value b, const char* who);
bool is_zero(Interp& I, Value a, const char* who = "zero?");
int sign(Interp& I, Value a, const char* who);

// eqv? on numbers: same exactness and equal value (NaN eqv NaN).
bool eqv(Value a, Value b);
uint64_t hash(Value a);

double to_double(Value a);               // any real
bool to_int64(Value a, int64_t* out);    // exact integer that fits

// Reading and printing. parse() returns nothing when text is not a number
// (so the reader makes it a symbol).
std::optional<Value> parse(Interp& I, std::string_view text, int radix = 10);
std::string to_string(Interp& I, Value a, int radix = 10);
std::string flonum_to_string(double x);  // Racket spelling: 7.0, 1e+21, +inf.0

void register_primitives(Interp& I);

}  // namespace ergo::num
