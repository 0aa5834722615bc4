// pretty.hpp — Racket's pretty-print layout: fit in a width, break lists one element per line.
#pragma once

#include <cstddef>
#include <string>

#include "print/printer.hpp"

namespace ergo {

// A width meaning "never break lines" (pretty-print-columns 'infinity).
inline constexpr size_t kPrettyUnlimited = static_cast<size_t>(-1);

// Append v laid out for `width` columns as Racket's pretty-print (style
// Print), pretty-write (Write) or pretty-display (Display) does, starting at
// column `start_col`. No newline is added at the end.
//
// A value that fits on the rest of the line is written on it. Otherwise a
// list is broken with one element per line: aligned under its first element,
// or, when it starts with a symbol of Racket's style table (define, lambda,
// let, if, cond, and, begin, do, case, when, ...), with that form's usual
// indentation. Vectors, hash tables, boxes and transparent structs break the
// same way; 'x and friends stay abbreviated.
void pretty_print(Interp& I, std::string& out, Value v, PrintStyle style, size_t width = 79, size_t start_col = 0);

// Print a result as the REPL does: each value of (values ...) that is not
// void on a line of its own, pretty-printed in print style. The REPL lays a
// result out from the current column of the output port; -e and -m start at
// column 0, as Racket's standard output does.
void print_results(Interp& I, Value v, bool from_current_column);

}  // namespace ergo
