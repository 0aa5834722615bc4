// embedded.hpp — the Scheme libraries of lib/ergo compiled into the binary.
#pragma once

#include <vector>

namespace ergo {

struct EmbeddedLibrary {
  const char* name;  // path relative to lib/, shown in error locations
  const char* text;
};

// In load order (generated at build time from lib/ergo/*.scm; see cmake/embed.cmake).
const std::vector<EmbeddedLibrary>& embedded_libraries();

}  // namespace ergo
