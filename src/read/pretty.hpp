// pretty.hpp — Racket's pretty-print layout: fit in a width, break lists one element per line.
#pragma once

#include <string>

#include "read/printer.hpp"

namespace ergo {

// Append v laid out for `width` columns, starting at column `start_col`.
// With PrintStyle::Print a leading quote is added as print would.
void pretty_print(Interp& I, std::string& out, Value v, PrintStyle style, size_t width = 79, size_t start_col = 0);

}  // namespace ergo
