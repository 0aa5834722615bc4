// number_util.hpp — helpers shared by the files of the numeric tower (errors, exact views).
#pragma once

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "data/bignum.hpp"
#include "data/numbers.hpp"

namespace ergo::num {

// "who: division by zero" (exn:fail:contract:divide-by-zero).
[[noreturn]] void throw_divide_by_zero(Interp& I, const char* who);
// "who: undefined for <v>" (exn:fail:contract:divide-by-zero), e.g. modulo by 0.0.
[[noreturn]] void throw_undefined_for(Interp& I, const char* who, Value v);
// "who: undefined for values <a> and <b>" (exn:fail:contract:divide-by-zero).
[[noreturn]] void throw_undefined_for2(Interp& I, const char* who, Value a, Value b);
// "who: out of memory" for results too large to build (exn:fail:out-of-memory).
[[noreturn]] void throw_too_large(Interp& I, const char* who);

inline void check_number(Interp& I, const char* who, Value v) {
  if (kind_of(v) == Kind::NotNumber) throw_wrong_type(I, who, "number?", v);
}
inline void check_real(Interp& I, const char* who, Value v) {
  if (!is_real(v)) throw_wrong_type(I, who, "real?", v);
}
inline void check_exact_integer(Interp& I, const char* who, Value v) {
  if (!is_exact_integer(v)) throw_wrong_type(I, who, "exact-integer?", v);
}

inline bool is_exact_kind(Kind k) { return k == Kind::Fixnum || k == Kind::Bignum || k == Kind::Ratnum; }
inline bool is_integer_kind(Kind k) { return k == Kind::Fixnum || k == Kind::Bignum; }

// The sign of an exact number (-1, 0, 1).
inline int exact_sign(Value v) {
  if (is_ratnum(v)) v = ratnum_numerator(v);
  if (v.is_fixnum()) return (v.as_fixnum() > 0) - (v.as_fixnum() < 0);
  int32_t s = bignum_size(v);
  return (s > 0) - (s < 0);
}

// The exact rational value of a finite double.
Value double_to_exact(Interp& I, double d);
// Set q to the exact value of a finite double.
inline void mpq_set_double(mpq_ptr q, double d) { mpq_set_d(q, d); }

// Does the flonum hold an integer (finite, no fraction)?
inline bool double_is_integer(double d) { return std::isfinite(d) && d == std::trunc(d); }

// An exact integer Value from a double that holds an integer.
Value integral_double_to_exact(Interp& I, double d);

// --- complex numbers (number_complex.cpp, number_complex_math.cpp) ---

// A Complex from parts already normalised (see numbers.hpp).
Value make_complex_raw(Interp& I, Value re, Value im);
// + - * / (op is the character) when a or b is complex; both are numbers and
// a divisor is never exact 0.
Value complex_arith(Interp& I, char op, Value a, Value b);
// = when a or b is complex.
bool complex_equal(Interp& I, Value a, Value b);

// A complex flonum as two doubles, for the elementary functions.
struct CDouble {
  double re, im;
};
CDouble to_cdouble(Value z);                // any number; a real has imaginary part 0.0
Value make_cflonum(Interp& I, CDouble z);  // always a Complex (1.0+0.0i stays complex)
CDouble cfl_sqrt(CDouble z);
CDouble cfl_exp(CDouble z);
CDouble cfl_log(CDouble z);
CDouble cfl_sin(CDouble z);
CDouble cfl_cos(CDouble z);
CDouble cfl_tan(CDouble z);
CDouble cfl_asin(CDouble z, bool real);    // real: z is a flonum
CDouble cfl_acos(CDouble z, bool real);
CDouble cfl_atan(CDouble z);

// random and random-seed (random.cpp), registered by register_primitives.
void register_random_primitives(Interp& I);

}  // namespace ergo::num
