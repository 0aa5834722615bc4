// fuzz_read_print.cpp — libFuzzer target: every datum the reader accepts is written so that it reads back the same.
//
// For each datum d of the input: write(d) must read back as exactly one datum
// d2 with write(d2) == write(d); display and print of d must not fail. A read
// error in the input is fine (it is malformed); anything else aborts.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_support.hpp"
#include "print/printer.hpp"

using namespace ergo;

static void mismatch(const char* what, const std::string& a, const std::string& b) {
  std::fprintf(stderr, "read/print round trip: %s\n  first:  %s\n  second: %s\n", what, a.c_str(), b.c_str());
  std::abort();
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Interp& I = ergo_fuzz::engine().interp();
  RootedValues read(I.heap);
  ergo_fuzz::read_all(I, std::string_view(reinterpret_cast<const char*>(data), size), read);
  for (Value d : read.vec()) {
    std::string written = print_to_string(I, d, PrintStyle::Write);
    print_to_string(I, d, PrintStyle::Display);
    print_to_string(I, d, PrintStyle::Print);
    RootedValues again(I.heap);
    if (!ergo_fuzz::read_all(I, written, again)) mismatch("written text does not read", written, "");
    if (again.size() != 1) mismatch("written text reads as other than one datum", written, std::to_string(again.size()));
    std::string rewritten = print_to_string(I, again[0], PrintStyle::Write);
    if (rewritten != written) mismatch("written twice differs", written, rewritten);
  }
  return 0;
}
