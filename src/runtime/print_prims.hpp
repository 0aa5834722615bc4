// print_prims.hpp — the pretty-printing procedures and their parameters.
#pragma once

#include <cstddef>

#include "core/interp.hpp"

namespace ergo {

// The width pretty-print lays values out for: the value of the
// pretty-print-columns parameter (79 unless changed; kPrettyUnlimited for
// 'infinity).
size_t pretty_print_width(Interp& I);

// Print a result as the REPL does: each value of (values ...) that is not
// void on a line of its own, pretty-printed in print style. The REPL lays a
// result out from the current column of the output port; -e and -m start at
// column 0, as Racket's standard output does.
void print_results(Interp& I, Value v, bool from_current_column);

}  // namespace ergo
