// install.hpp — the text layer's families (reader and printers), for a program's installer table (core/install.hpp).
#pragma once

#include "core/install.hpp"

namespace ergo {

extern const Layer kTextLayer;

}  // namespace ergo
