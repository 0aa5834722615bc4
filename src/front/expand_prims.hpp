// expand_prims.hpp — registration of the macro-expansion primitives.
#pragma once

#include "core/interp.hpp"

namespace ergo {

void register_expand_primitives(Interp& I);

}  // namespace ergo
