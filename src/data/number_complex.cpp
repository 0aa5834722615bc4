// number_complex.cpp — complex numbers: construction, parts, + - * /, =, magnitude and angle, as Racket CS has them.
#include <cmath>

#include "data/bignum.hpp"
#include "data/number_util.hpp"

namespace ergo::num {

namespace {

// Racket's contract for the parts of a complex number.
void check_real_part(Interp& I, const char* who, Value v) {
  if (!is_real(v)) throw_wrong_type(I, who, "real?", v);
}

Value as_flonum(Interp& I, Value x) { return is_flonum(x) ? x : make_flonum(I, to_double(x)); }

}  // namespace

Value make_complex_raw(Interp& I, Value re, Value im) {
  Generic* g = I.heap.make_generic(Type::Complex, 2, 0);
  g->vals[0] = re;
  g->vals[1] = im;
  return Value::object(g);
}

Value make_cflonum(Interp& I, CDouble z) {
  Value re = make_flonum(I, z.re);
  Value im = make_flonum(I, z.im);
  return make_complex_raw(I, re, im);
}

CDouble to_cdouble(Value z) {
  if (is_complex(z)) return {to_double(complex_real(z)), to_double(complex_imag(z))};
  return {to_double(z), 0.0};
}

Value make_rectangular(Interp& I, Value x, Value y, const char* who) {
  check_real_part(I, who, y);
  check_real_part(I, who, x);
  if (is_flonum(y)) return make_complex_raw(I, as_flonum(I, x), y);
  if (is_exact_zero(y)) return x;
  if (is_flonum(x)) return make_complex_raw(I, x, make_flonum(I, to_double(y)));
  return make_complex_raw(I, x, y);
}

// Racket: a zero angle gives the magnitude itself, a zero magnitude exact 0.
Value make_polar(Interp& I, Value magnitude, Value angle) {
  check_real_part(I, "make-polar", magnitude);
  check_real_part(I, "make-polar", angle);
  if (is_exact_zero(angle)) return magnitude;
  if (is_exact_zero(magnitude)) return magnitude;
  Value re = mul(I, magnitude, cos(I, angle));
  return make_rectangular(I, re, mul(I, magnitude, sin(I, angle)));
}

Value real_part(Interp& I, Value z, const char* who) {
  if (is_complex(z)) return complex_real(z);
  if (!is_number(z)) throw_wrong_type(I, who, "complex-number?", z);
  return z;
}

Value imag_part(Interp& I, Value z, const char* who) {
  if (is_complex(z)) return complex_imag(z);
  if (!is_number(z)) throw_wrong_type(I, who, "complex-number?", z);
  return Value::fixnum(0);
}

Value conjugate(Interp& I, Value z) {
  if (is_complex(z)) return make_rectangular(I, complex_real(z), negate(I, complex_imag(z)));
  if (!is_number(z)) throw_wrong_type(I, "conjugate", "number?", z);
  return z;
}

Value magnitude(Interp& I, Value z) {
  if (!is_complex(z)) {
    if (!is_number(z)) throw_wrong_type(I, "magnitude", "complex-number?", z);
    return abs(I, z, "magnitude");
  }
  Value x = complex_real(z), y = complex_imag(z);
  if (is_flonum(x)) return make_flonum(I, std::hypot(flonum_value(x), flonum_value(y)));
  return sqrt(I, add(I, mul(I, x, x), mul(I, y, y)));
}

Value angle(Interp& I, Value z) {
  constexpr double kPi = 3.141592653589793;
  switch (kind_of(z)) {
    case Kind::Flonum: {
      double d = flonum_value(z);
      if (std::isnan(d)) return z;
      return std::signbit(d) ? make_flonum(I, kPi) : Value::fixnum(0);
    }
    case Kind::Fixnum:
    case Kind::Bignum:
    case Kind::Ratnum: {
      int s = exact_sign(z);
      if (s == 0) throw_divide_by_zero(I, "angle");
      return s < 0 ? make_flonum(I, kPi) : Value::fixnum(0);
    }
    case Kind::Complex: break;
    default: throw_wrong_type(I, "angle", "complex-number?", z);
  }
  Value x = complex_real(z), y = complex_imag(z);
  if (is_flonum(x)) return make_flonum(I, std::atan2(flonum_value(y), flonum_value(x)));
  // Exact parts: the one-argument arctangent of an exact ratio of at most 1
  // in magnitude, moved to the right quadrant (Kahan's cases).
  if (compare(I, abs(I, y), abs(I, x), "angle") > 0)
    return sub(I, make_flonum(I, kPi * (exact_sign(y) < 0 ? -0.5 : 0.5)), atan(I, div(I, x, y)));
  Value t = atan(I, div(I, y, x));
  if (exact_sign(x) < 0) return exact_sign(y) < 0 ? sub(I, t, make_flonum(I, kPi)) : add(I, t, make_flonum(I, kPi));
  return t;
}

// ---------------------------------------------------------------------------
// + - * / where an operand is complex (both are numbers; a divisor is never
// exact 0 here). The parts combine with the real operations, so their
// exactness rules (exact zero, flonum contagion) apply part by part.
// ---------------------------------------------------------------------------

namespace {

// (a+bi)/(c+di) with an inexact part: Smith's algorithm as Racket CS runs
// it for two complex flonums (the quotient d/c is taken when |c| < |d|).
CDouble cfl_divide(CDouble x, CDouble y) {
  double a = x.re, b = x.im, c = y.re, d = y.im;
  if (std::fabs(c) < std::fabs(d)) {
    double r = d / c, den = c + r * d;
    return {(a + b * r) / den, (b - a * r) / den};
  }
  double r = c / d, den = d + r * c;
  return {(a * r + b) / den, (b * r - a) / den};
}

// A real divided by a complex number: Smith's algorithm on the parts.
Value real_over_complex(Interp& I, Value x, Value y) {
  Value c = complex_real(y), d = complex_imag(y);
  int order = compare(I, abs(I, c), abs(I, d), "/");
  if (order != kUnordered && order >= 0) {
    Value r = div(I, d, c);
    Value den = add(I, c, mul(I, r, d));
    Value re = div(I, x, den);
    return make_rectangular(I, re, div(I, negate(I, mul(I, x, r)), den));
  }
  Value r = div(I, c, d);
  Value den = add(I, d, mul(I, r, c));
  Value re = div(I, mul(I, x, r), den);
  return make_rectangular(I, re, div(I, negate(I, x), den));
}

Value complex_over_complex(Interp& I, Value x, Value y) {
  Value a = complex_real(x), b = complex_imag(x), c = complex_real(y), d = complex_imag(y);
  if (is_flonum(a) || is_flonum(c)) return make_cflonum(I, cfl_divide(to_cdouble(x), to_cdouble(y)));
  // exact: (a+bi)(c-di) / (c^2+d^2)
  Value den = add(I, mul(I, c, c), mul(I, d, d));
  Value re = div(I, add(I, mul(I, a, c), mul(I, b, d)), den);
  return make_rectangular(I, re, div(I, sub(I, mul(I, b, c), mul(I, a, d)), den));
}

}  // namespace

Value complex_arith(Interp& I, char op, Value a, Value b) {
  bool ca = is_complex(a), cb = is_complex(b);
  Value ar = ca ? complex_real(a) : a, br = cb ? complex_real(b) : b;
  switch (op) {
    case '+':
      if (ca && cb) return make_rectangular(I, add(I, ar, br), add(I, complex_imag(a), complex_imag(b)));
      return make_rectangular(I, add(I, ar, br), ca ? complex_imag(a) : complex_imag(b));
    case '-':
      if (ca && cb) return make_rectangular(I, sub(I, ar, br), sub(I, complex_imag(a), complex_imag(b)));
      if (ca) return make_rectangular(I, sub(I, ar, b), complex_imag(a));
      return make_rectangular(I, sub(I, a, br), negate(I, complex_imag(b)));
    case '*': {
      if (!ca) return make_rectangular(I, mul(I, a, br), mul(I, a, complex_imag(b)));
      if (!cb) return make_rectangular(I, mul(I, ar, b), mul(I, complex_imag(a), b));
      Value ai = complex_imag(a), bi = complex_imag(b);
      Value re = sub(I, mul(I, ar, br), mul(I, ai, bi));
      return make_rectangular(I, re, add(I, mul(I, ar, bi), mul(I, ai, br)));
    }
    default:
      if (!cb) return make_rectangular(I, div(I, ar, b), div(I, complex_imag(a), b));
      if (!ca) return real_over_complex(I, a, b);
      return complex_over_complex(I, a, b);
  }
}

bool complex_equal(Interp& I, Value a, Value b) {
  return num_equal(I, real_part(I, a), real_part(I, b), "=") && num_equal(I, imag_part(I, a), imag_part(I, b), "=");
}

}  // namespace ergo::num
