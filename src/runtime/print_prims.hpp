// print_prims.hpp — the pretty-printing procedures and their parameters.
#pragma once

#include <cstddef>

#include "core/interp.hpp"

namespace ergo {

// The width pretty-print lays values out for: the value of the
// pretty-print-columns parameter (79 unless changed; kPrettyUnlimited for
// 'infinity).
size_t pretty_print_width(Interp& I);

// pretty-print, pretty-write, pretty-display, pretty-format, pretty-print-columns.
void register_print_primitives(Interp& I);

}  // namespace ergo
