// fuzz_support.cpp — the Engine the fuzz targets share, and reading all the data of a text.
#include "fuzz_support.hpp"

#include <string>

#include "core/error.hpp"
#include "data/port.hpp"
#include "read/reader.hpp"

namespace ergo_fuzz {

ergo::Engine& engine() {
  static ergo::Engine* e = [] {
    auto* made = new ergo::Engine;  // never destroyed: the process ends with the fuzzer
    made->interp().heap.set_memory_limit(size_t(512) << 20);
    made->eval("(current-input-port (open-input-string \"\"))", false);
    return made;
  }();
  return *e;
}

bool read_all(ergo::Interp& I, std::string_view text, ergo::RootedValues& out, size_t depth_limit) {
  ergo::StringInputPort port{std::string(text), "fuzz"};
  if (depth_limit) port.set_read_depth_limit(depth_limit);
  ergo::Reader reader(I, port, 0);
  try {
    for (;;) {
      ergo::Value d = reader.read();
      if (d.is_eof()) return true;
      out.push_back(d);
    }
  } catch (ergo::SchemeError&) {
    I.inflight.set(ergo::kFalse);
    return false;
  }
}

}  // namespace ergo_fuzz
