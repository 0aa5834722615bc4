// fuzz_eval.cpp — libFuzzer target: evaluating any text within a step budget ends with a value or an error, never a crash.
//
// The input's data are evaluated as one body, (let () datum ... (void)), so
// its definitions stay local and one input does not change the globals the
// next sees. Each input gets a budget of 20000 steps, a read depth of 1000
// and a macro expansion depth of 1000. Inputs naming anything that touches the
// world outside (files, processes, sockets, exit, threads and blocking waits,
// eval, which could reach any of those), as
// written or as read, are skipped: the fuzzer's business is
// the evaluator, not the file system.
#include <array>
#include <cctype>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "print/printer.hpp"

using namespace ergo;

static bool touches_the_world(std::string_view text) {
  static constexpr std::array<std::string_view, 26> kDenied = {
      "exit", "system", "process", "file", "directory", "tcp", "udp", "sleep", "thread",
      "eval", "load", "require", "namespace", "env", "sync", "channel", "semaphore", "evt",
      "custodian", "plumber", "shell", "ffi", "online", "interface", "break", "alarm"};
  std::string lower(text);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (std::string_view word : kDenied)
    if (lower.find(word) != std::string::npos) return true;
  return false;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  Engine& engine = ergo_fuzz::engine();
  Interp& I = engine.interp();
  static const bool limited = [&] {
    engine.set_read_depth_limit(1000);
    engine.set_macro_expansion_limit(1000);
    return true;
  }();
  (void)limited;
  {
    // Only text that reads as whole data: then the body below is closed
    // where we close it. The names are checked as written (write), so that
    // |exit|, ex\x69;t and #!fold-case EXIT are seen for what they are.
    RootedValues body(I.heap);
    if (!ergo_fuzz::read_all(I, text, body)) return 0;
    std::string written;
    for (Value d : body.vec()) print_value(I, written, d, PrintStyle::Write);
    if (touches_the_world(text) || touches_the_world(written)) return 0;
  }
  std::string program = "(let ()\n";
  program.append(text);
  program.append("\n(void))");
  engine.set_fuel(20000);
  engine.eval(program, false);
  engine.clear_fuel();
  return 0;
}
