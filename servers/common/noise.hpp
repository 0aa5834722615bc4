// noise.hpp — a seeded source of Gaussian noise, the same on every platform.
#pragma once

#include <cstdint>
#include <random>

#include "seed.hpp"

namespace servers {

// Gaussian samples from a 64-bit Mersenne Twister (whose output the C++
// standard fixes) by the Box–Muller transform written out here, so that a
// seed gives the same samples whatever the standard library. Invariant:
// `spare_` holds the second sample of the last pair when has_spare_.
class Noise {
 public:
  explicit Noise(std::uint64_t seed) : engine_(seed) {}

  // Uniform in the open interval (0, 1), from the top 53 bits of the engine.
  double uniform();
  // A sample of the normal distribution N(mean, sd^2); sd == 0 gives mean.
  double gaussian(double mean, double sd);

 private:
  std::mt19937_64 engine_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace servers
