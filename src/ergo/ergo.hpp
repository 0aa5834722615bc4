// ergo.hpp — installs the ERGO language into an Interp.
#pragma once

#include "core/interp.hpp"

namespace ergo {

// Fluents, actions, programs, ergo-do and the planners.
void register_ergo(Interp& I);

}  // namespace ergo
