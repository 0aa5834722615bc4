// boot.hpp — starting an Interp: run the installer table of this program.
#pragma once

#include <span>

#include "core/install.hpp"

namespace ergo {

// The layers of this program, lowest first: defined by the program's table,
// api/programs/<program>.cpp (ergo.cpp for the ergo program, scheme.cpp for
// the plain Scheme one), which each executable links.
std::span<const Layer* const> program_layers();

// Install every layer of program_layers() into I: the natives of every
// family, then the Scheme files (see core/install.hpp).
void boot(Interp& I);

}  // namespace ergo
