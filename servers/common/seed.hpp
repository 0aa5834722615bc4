// seed.hpp — seeds for the servers' random worlds and noise, when none is given.
#pragma once

#include <cstdint>

namespace servers {

// A seed from the system's entropy source, for runs that need not repeat.
std::uint64_t random_seed();

}  // namespace servers
