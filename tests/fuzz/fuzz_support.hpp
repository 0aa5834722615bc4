// fuzz_support.hpp — what the interpreter's libFuzzer targets share: one Engine per process and reading a whole text.
#pragma once

#include <cstddef>
#include <string_view>

#include "core/heap.hpp"
#include "core/interp.hpp"
#include "ergo/engine.hpp"

namespace ergo_fuzz {

// The process's Engine, made on first use: a heap limit of 512 MB, so that a
// runaway allocation is an out-of-memory error rather than the fuzzer's OOM,
// and the standard input an empty string port, so nothing waits for a terminal.
ergo::Engine& engine();

// Appends every datum of text to out, read as a string port of that name is
// read (depth_limit 0: the Interp's bound). False, with out holding what was
// read before, when the text is not well formed (a Scheme read error).
bool read_all(ergo::Interp& I, std::string_view text, ergo::RootedValues& out,
              size_t depth_limit = 0);

}  // namespace ergo_fuzz
