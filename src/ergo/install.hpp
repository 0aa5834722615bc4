// install.hpp — the ERGO layer's families, for a program's installer table (core/install.hpp).
#pragma once

#include "core/install.hpp"

namespace ergo {

void register_bat_forms(Interp& I);
void register_scan_primitives(Interp& I);
void register_sampling(Interp& I);

extern const Layer kErgoLayer;

}  // namespace ergo
