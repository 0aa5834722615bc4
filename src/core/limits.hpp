// limits.hpp — bounds that turn runaway input into errors: read depth, macro expansion depth.
#pragma once

#include <cstddef>

namespace ergo {

// The reader keeps its own stack, so nesting costs memory, not C++ stack;
// these bounds keep hostile input from using much of it and give a clear
// error instead (docs/reliability.md lists what each input gets).
struct Limits {
  // Nesting depth of the data read from source text: files loaded, text
  // given to the Engine, `read` on file, string and console ports. The
  // command line raises it to kGenerousReadDepth.
  size_t read_depth = 10000;
  // Nesting depth of the data `read` takes from a TCP peer (an online
  // interface's socket port).
  size_t peer_read_depth = 1000;
  // Macro uses expanded one inside the other (a chain of expansions at one
  // place, and expansions within expansions): a macro that expands into a
  // use of itself forever stops with a syntax error here.
  size_t macro_expansion_depth = 100000;
};

// The command line's read depth for -f files, -e text, the REPL.
constexpr size_t kGenerousReadDepth = 10000000;

}  // namespace ergo
