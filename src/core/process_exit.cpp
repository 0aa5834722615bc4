// process_exit.cpp — exit_process: _Exit, after writing coverage counters in a coverage build.
#include "core/process_exit.hpp"

#include <cstdio>
#include <cstdlib>

#if ERGO_COVERAGE
extern "C" void __gcov_dump(void);
#endif

namespace ergo {

void exit_process(int status) {
  std::fflush(nullptr);
#if ERGO_COVERAGE
  __gcov_dump();
#endif
  std::_Exit(status);
}

}  // namespace ergo
