// printer.hpp — display, write and print (Racket's three printing styles).
#pragma once

#include <string>

#include "core/interp.hpp"

namespace ergo {

enum class PrintStyle {
  Display,  // (display v): strings and characters raw
  Write,    // (write v): readable data
  Print,    // (print v): the REPL style, quoting data that needs it: '(a "b")
};

// Append the printed form of v to out.
void print_value(Interp& I, std::string& out, Value v, PrintStyle style);
std::string print_to_string(Interp& I, Value v, PrintStyle style);

// Pieces reused by the pretty-printer.
void write_string_literal(std::string& out, const char32_t* s, size_t n);
void write_char_literal(std::string& out, char32_t c);
void write_symbol(std::string& out, std::string_view name);
// Does print style need a leading quote for v (and can v be quoted)?
bool print_needs_quote(Value v);
bool print_quotable(Value v);

}  // namespace ergo
