// simplan.hpp — the sequential planner ergo-simplan.
#pragma once

#include "core/interp.hpp"

namespace ergo {

void register_simplan(Interp& I);

}  // namespace ergo
