// pretty.cpp — the pretty-printer (seed: prints on one line).
#include "read/pretty.hpp"

namespace ergo {

void pretty_print(Interp& I, std::string& out, Value v, PrintStyle style, size_t width, size_t start_col) {
  (void)width;
  (void)start_col;
  print_value(I, out, v, style);
}

}  // namespace ergo
