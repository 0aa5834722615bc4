// printer.hpp — display, write and print (Racket's three printing styles).
#pragma once

#include <string>
#include <string_view>

#include "core/interp.hpp"

namespace ergo {

// Append the printed form of v to out, as Racket's built-in display, write
// and print do (one line, no width limit). Cycles print with #n= labels.
// With show_sharing (write-shared), every part reached twice gets a label,
// not only the parts of a cycle.
void print_value(Interp& I, std::string& out, Value v, PrintStyle style, bool show_sharing = false);
std::string print_to_string(Interp& I, Value v, PrintStyle style);

// --- pieces for printers of extension types -----------------------------------
// A string literal with Racket's escapes: "a\nb\u0001".
void write_string_literal(std::string& out, const char32_t* s, size_t n);
// A character literal: #\a #\space #\u0001 #\λ.
void write_char_literal(std::string& out, char32_t c);
// A symbol as write shows it: |a b|, |1|, a\|b when it would not read back.
void write_symbol(std::string& out, std::string_view name);
// A keyword as write shows it: #:k, #:|a b|.
void write_keyword(std::string& out, std::string_view name);

// The name Racket gives an anonymous lambda read from a source file: its
// path, completed with the current directory and shortened to "..." and its
// last 19 characters when longer, then ":line:column" (column from 0), as in
// #<procedure:.../basic-elevator.scm:22:2>. Empty when loc is not in a file
// of the file system.
std::string source_location_name(Interp& I, SrcLoc loc);

}  // namespace ergo
