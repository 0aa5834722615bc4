// number_complex_math.cpp — sqrt, exp, log and the trigonometric functions of complex flonums (Kahan's branch cuts).
//
// These follow the algorithms Racket CS uses (W. Kahan, "Branch Cuts for
// Complex Elementary Functions", 1986), so that results agree with Racket's
// to the last bit, signed zeros included.
#include <cfloat>
#include <cmath>

#include "data/number_util.hpp"

namespace ergo::num {

namespace {

const double kLog2 = std::log(2.0);
const double kLogOmega = std::log(DBL_MAX);     // exp overflows beyond this
const double kAcoshOmega = std::acosh(DBL_MAX); // cosh and sinh overflow beyond this

CDouble times_i(CDouble z) { return {-z.im, z.re}; }   // z * i
CDouble divided_by_i(CDouble z) { return {z.im, -z.re}; }  // z / i

CDouble cneg(CDouble a) { return {-a.re, -a.im}; }

// sqrt((|x+yi| + |x|) / 2) for x, y >= 0, without overflow.
double half_sum_root(double x, double y) {
  if (x > y) {
    double r = y / x;
    return std::sqrt(x) * std::sqrt(0.5 * (std::sqrt(1.0 + r * r) + 1.0));
  }
  if (x < y) {
    double r = x / y;
    return std::sqrt(y) * std::sqrt(0.5 * (std::sqrt(r * r + 1.0) + r));
  }
  if (x == y) return std::sqrt(x) * std::sqrt(0.5 * (std::sqrt(2.0) + 1.0));
  if (std::isinf(x)) return x;
  if (std::isinf(y)) return y;
  if (std::isnan(x)) return x;
  return y;
}

// exp(z - log 2) - exp(-z)/2 and the cosh analogue, for large |Re z|.
CDouble slow_sinh(CDouble z) {
  auto f = [](CDouble w, CDouble minus_w) {
    CDouble a = cfl_exp({w.re - kLog2, w.im});
    CDouble b = cfl_exp(minus_w);
    return CDouble{a.re - 0.5 * b.re, a.im - 0.5 * b.im};
  };
  if (z.re < 0.0) return cneg(f(cneg(z), z));
  return f(z, cneg(z));
}
CDouble slow_cosh(CDouble z) {
  auto f = [](CDouble w, CDouble minus_w) {
    CDouble a = cfl_exp({w.re - kLog2, w.im});
    CDouble b = cfl_exp(minus_w);
    return CDouble{a.re + 0.5 * b.re, a.im + 0.5 * b.im};
  };
  if (z.re < 0.0) return f(cneg(z), z);
  return f(z, cneg(z));
}

CDouble cfl_tanh(CDouble z) {
  const double theta = kAcoshOmega / 4.0;
  double x = z.re, y = z.im;
  if (std::fabs(x) > theta) return {std::signbit(x) ? -1.0 : 1.0, std::signbit(y) ? -0.0 : 0.0};
  double t = std::tan(y), s = std::sinh(x);
  double beta = 1.0 + t * t, ss = s * s;
  double rho = std::sqrt(1.0 + ss);
  if (std::isinf(t)) return {rho / s, 1.0 / t};
  double k = 1.0 / (1.0 + beta * ss);
  return {beta * rho * s * k, t * k};
}

// (log(1+z) - log(1-z)) / 2
CDouble cfl_atanh(CDouble z) {
  auto f = [](double x, double y) -> CDouble {  // x >= 0
    const double theta = std::sqrt(DBL_MAX) / 4.0, half_pi = std::atan2(1.0, 0.0);
    double ay = std::fabs(y);
    if (x > theta || ay > theta) {
      double re;
      if (1.0e300 < x && 1.0e300 < ay && 9e307 < x + ay) re = 1.0 / (x / ay + ay / x) / ay;
      else if (x >= ay) re = 1.0 / (x + (y / x) * y);
      else {
        double r = x / y;
        re = r / (y + r * x);
      }
      return {re, std::signbit(y) ? half_pi : -half_pi};
    }
    if (x == 1.0) {
      double re;
      if (1e-8 <= ay) re = 0.25 * std::log1p(4.0 * std::pow(y, -2.0));
      else if (1.74e-310 < ay) re = -0.5 * std::log(0.5 * ay);
      else re = std::log(std::sqrt(2.0) / std::sqrt(ay));
      return {re, (half_pi + std::atan(ay / 2.0)) / (std::signbit(y) ? 2.0 : -2.0)};
    }
    double one_minus_x = 1.0 - x, k = ay * ay;
    return {std::log1p(4.0 * x / (one_minus_x * one_minus_x + k)) / 4.0,
            std::atan2(2.0 * y, one_minus_x * (1.0 + x) - k) / -2.0};
  };
  if (std::signbit(z.re)) return cneg(f(-z.re, z.im));
  return f(z.re, -z.im);
}

}  // namespace

CDouble cfl_sqrt(CDouble z) {
  double x = z.re, y = z.im;
  double a = half_sum_root(std::fabs(x), std::fabs(y));
  if (a == 0.0) return {a, y};
  double b = std::isinf(y) ? y : (y / a) * 0.5;
  if (x < 0.0) return {std::fabs(b), std::signbit(y) ? -a : a};
  return {a, b};
}

CDouble cfl_exp(CDouble z) {
  double a = z.re, b = z.im;
  if (b == 0.0) return {std::exp(a), b};
  if (a <= kLogOmega) {
    double e = std::exp(a);
    return {e * std::cos(b), e * std::sin(b)};
  }
  // exp(a) alone would overflow: fold the logarithm of the factor in.
  auto scaled = [a](double f) { return f < 0.0 ? -std::exp(a + std::log(-f)) : std::exp(a + std::log(f)); };
  return {scaled(std::cos(b)), scaled(std::sin(b))};
}

CDouble cfl_log(CDouble z) {
  double x = std::fabs(z.re), y = std::fabs(z.im), re;
  if (x > y) {
    double r = y / x;
    re = std::log(x) + 0.5 * std::log1p(r * r);
  } else if (x < y) {
    double r = x / y;
    re = std::log(y) + 0.5 * std::log1p(r * r);
  } else if (x == y) {
    re = std::log(x) + 0.5 * kLog2;
  } else if (std::isinf(x)) {
    re = x;
  } else if (std::isinf(y)) {
    re = y;
  } else if (std::isnan(x)) {
    re = x;
  } else {
    re = y;
  }
  return {re, std::atan2(z.im, z.re)};
}

CDouble cfl_sin(CDouble z) {
  if (std::fabs(z.im) <= kAcoshOmega)
    return {std::sin(z.re) * std::cosh(z.im), std::cos(z.re) * std::sinh(z.im)};
  return divided_by_i(slow_sinh(times_i(z)));
}

CDouble cfl_cos(CDouble z) {
  if (std::fabs(z.im) <= kAcoshOmega)
    return {std::cos(z.re) * std::cosh(z.im), -(std::sin(z.re) * std::sinh(z.im))};
  return slow_cosh(times_i(z));
}

CDouble cfl_tan(CDouble z) { return divided_by_i(cfl_tanh(times_i(z))); }

namespace {

// 1 - z and 1 + z as Racket computes them: a flonum minus a complex
// number negates the imaginary part; for a real z (a flonum) both stay real
// and so have the imaginary part +0.0.
CDouble one_minus(CDouble z, bool real) { return {1.0 - z.re, real ? 0.0 : -z.im}; }
CDouble one_plus(CDouble z, bool real) { return {1.0 + z.re, real ? 0.0 : z.im}; }

}  // namespace

// `real`: z is a flonum (asin and acos of a real outside [-1, 1]).
CDouble cfl_asin(CDouble z, bool real) {
  CDouble minus = cfl_sqrt(one_minus(z, real)), plus = cfl_sqrt(one_plus(z, real));
  double a = minus.re, b = minus.im, c = plus.re, d = plus.im;
  return {std::atan2(z.re, real ? 0.0 : a * c - b * d), std::asinh(a * d - b * c)};
}

CDouble cfl_acos(CDouble z, bool real) {
  CDouble minus = cfl_sqrt(one_minus(z, real)), plus = cfl_sqrt(one_plus(z, real));
  double a = minus.re, b = minus.im, c = plus.re, d = plus.im;
  return {2.0 * std::atan2(a, c), std::asinh(b * c - a * d)};
}

CDouble cfl_atan(CDouble z) { return divided_by_i(cfl_atanh(times_i(z))); }

}  // namespace ergo::num
