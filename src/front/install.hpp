// install.hpp — the front end's families, for a program's installer table (core/install.hpp).
#pragma once

#include "core/install.hpp"

namespace ergo {

extern const Layer kFrontLayer;

}  // namespace ergo
