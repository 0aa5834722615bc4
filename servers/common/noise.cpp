// noise.cpp — Noise.
#include "noise.hpp"

#include <cmath>

namespace servers {

double Noise::uniform() {
  // (k + 0.5) / 2^53 for k in [0, 2^53): never 0, never 1.
  std::uint64_t k = engine_() >> 11;
  return (static_cast<double>(k) + 0.5) * 0x1.0p-53;
}

double Noise::gaussian(double mean, double sd) {
  double z;
  if (has_spare_) {
    z = spare_;
    has_spare_ = false;
  } else {
    double u1 = uniform(), u2 = uniform();
    double r = std::sqrt(-2.0 * std::log(u1));
    double t = 2.0 * M_PI * u2;
    z = r * std::cos(t);
    spare_ = r * std::sin(t);
    has_spare_ = true;
  }
  return mean + sd * z;
}

}  // namespace servers
