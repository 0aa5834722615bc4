// process_exit.hpp — ending the process at once, coverage counters included.
#pragma once

namespace ergo {

// Ends the process with status without running destructors or atexit
// handlers (other threads may still be blocked inside the interpreter). A
// coverage build (ERGO_COVERAGE) writes its counters first. The caller has
// flushed what must be flushed.
[[noreturn]] void exit_process(int status);

}  // namespace ergo
