// seed.cpp — random_seed.
#include "seed.hpp"

#include <random>

namespace servers {

std::uint64_t random_seed() {
  std::random_device rd;
  return (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
}

}  // namespace servers
