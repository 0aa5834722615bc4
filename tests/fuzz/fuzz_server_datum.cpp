// fuzz_server_datum.cpp — libFuzzer target: the robot managers' DatumReader and action parser on any bytes in any chunks.
//
// The first input byte chooses a chunk size (1 to 64 bytes); the rest is fed
// in chunks of it, then finished. It must give the same data and the same
// error as feeding it whole; every datum must write (to_text) as text that
// reads back as one datum written the same; every line must parse as blank,
// an action or malformed, and an action's text must parse again as itself.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "action.hpp"
#include "datum_reader.hpp"

using namespace servers;

[[noreturn]] static void mismatch(const char* what, const std::string& a, const std::string& b) {
  std::fprintf(stderr, "server datum: %s\n  first:  %s\n  second: %s\n", what, a.c_str(), b.c_str());
  std::abort();
}

struct Outcome {
  std::vector<std::string> texts;
  std::string error;
};

static Outcome read_in_chunks(std::string_view text, size_t chunk) {
  DatumReader reader(1 << 20);
  std::vector<Datum> out;
  for (size_t at = 0; at < text.size() && !reader.failed(); at += chunk)
    reader.feed(text.substr(at, chunk), out);
  if (!reader.failed()) reader.finish(out);
  Outcome o;
  for (const Datum& d : out) o.texts.push_back(to_text(d));
  if (reader.failed()) o.error = reader.error();
  return o;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  size_t chunk = 1 + data[0] % 64;
  std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);

  Outcome whole = read_in_chunks(text, text.size() + 1);
  Outcome chunked = read_in_chunks(text, chunk);
  if (whole.error != chunked.error) mismatch("errors differ, whole and in chunks", whole.error, chunked.error);
  if (whole.texts != chunked.texts) mismatch("data differ, whole and in chunks", std::to_string(whole.texts.size()), std::to_string(chunked.texts.size()));
  for (const std::string& t : whole.texts) {
    Outcome again = read_in_chunks(t, t.size() + 1);
    if (!again.error.empty() || again.texts.size() != 1 || again.texts[0] != t)
      mismatch("written datum does not read back", t, again.error.empty() && !again.texts.empty() ? again.texts[0] : again.error);
  }

  for (size_t start = 0; start <= text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    ActionLine line = parse_action_line(text.substr(start, end - start));
    if (line.kind == ActionLine::Kind::Action) {
      std::string t = line.action.text();
      ActionLine again = parse_action_line(t);
      if (again.kind != ActionLine::Kind::Action || again.action.text() != t)
        mismatch("an action's text does not parse as itself", t, again.error);
    }
    start = end + 1;
  }
  return 0;
}
