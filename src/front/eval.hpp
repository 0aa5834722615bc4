// eval.hpp — evaluating data, strings and files: read, compile, run.
#pragma once

#include <string>
#include <string_view>

#include "core/interp.hpp"

namespace ergo {

// Compile and run one datum at top level (a top-level begin is spliced, so
// macros it defines apply to its later forms). A datum that may contain
// itself (one built by a program, or read with a datum label) is first
// checked for cycles outside quote; the reader tells when one cannot.
Value eval(Interp& I, Value datum, bool may_be_cyclic = true);
// Read and evaluate every datum of a string; the value of the last one.
Value eval_string(Interp& I, std::string_view text, std::string_view source_name = "string");
// Read and evaluate every datum of a file; the value of the last one. The
// file's directory is the base of the include and load it does.
Value load_file(Interp& I, const std::string& path);
// The forms of the files named by (include "file" ...).
Value include_forms(Interp& I, Value form);

// eval and load.
void register_eval_primitives(Interp& I);

}  // namespace ergo
