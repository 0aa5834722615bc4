// embedded.hpp — the Scheme files of lib/ compiled into the binary.
#pragma once

#include <string_view>

namespace ergo {

// The text of lib/<name> (such as "ergo/prelude.scm"), or null when it is
// not embedded (generated at build time from lib/ergo/*.scm; see
// cmake/embed.cmake).
const char* embedded_file(std::string_view name);

}  // namespace ergo
