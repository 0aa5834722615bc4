// test_carchase_protocol_cases.cpp — carchase-server against the protocol cases the Unity ErgoServer passes too.
#include <catch2/catch.hpp>

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "carchase/protocol.hpp"
#include "listener.hpp"

using namespace carchase;

namespace {

// A token of a case line (tests/carchase/protocol-cases.txt, whose header
// says the format): a word, or the bytes of a quoted chunk.
struct Token {
  std::string word;
  std::optional<std::string> bytes;
};

std::vector<Token> tokens(const std::string& line) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    if (line[i] == ' ' || line[i] == '\t') {
      ++i;
      continue;
    }
    if (line[i] != '"') {
      std::size_t start = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
      out.push_back({line.substr(start, i - start), std::nullopt});
      continue;
    }
    std::string bytes;
    for (++i;; ++i) {
      if (i >= line.size()) FAIL("an unfinished string in: " << line);
      char c = line[i];
      if (c == '"') {
        ++i;
        break;
      }
      if (c != '\\') {
        bytes += c;
        continue;
      }
      char e = line[++i];
      switch (e) {
        case 'n': bytes += '\n'; break;
        case 'r': bytes += '\r'; break;
        case 't': bytes += '\t'; break;
        case '\\': bytes += '\\'; break;
        case '"': bytes += '"'; break;
        case 'x':
          bytes += static_cast<char>(std::stoi(line.substr(i + 1, 2), nullptr, 16));
          i += 2;
          break;
        default: FAIL("an unknown escape \\" << e << " in: " << line);
      }
    }
    if (i < line.size() && line[i] == '*') {
      std::size_t start = ++i;
      while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) ++i;
      std::string once = bytes;
      for (int k = std::stoi(line.substr(start, i - start)); k > 1; --k) bytes += once;
    }
    out.push_back({"", bytes});
  }
  return out;
}

// What the game takes from the chunks a driver sends before it closes, read
// as DriverLink reads them (a DriverStream with the default line limit).
std::string taken(const std::vector<std::string>& chunks) {
  DriverStream stream(64 * 1024);
  std::vector<DriverLine> lines;
  for (const std::string& c : chunks) stream.feed(c.data(), c.size(), lines);
  stream.finish(lines);
  std::string out;
  for (const DriverLine& d : lines) {
    const char* what = nullptr;
    switch (d.kind) {
      case DriverLine::Kind::Blank: continue;
      case DriverLine::Kind::Perform: what = command_name(d.command); break;
      case DriverLine::Kind::Ignored: what = "ignored"; break;
      case DriverLine::Kind::Garbage: what = "garbage"; break;
    }
    out += (out.empty() ? "" : " ") + std::string(what);
  }
  return out;
}

}  // namespace

TEST_CASE("the protocol cases: the lines taken and the reports, as the Unity ErgoServer gives them",
          "[carchase][protocol]") {
  std::ifstream file(CARCHASE_PROTOCOL_CASES);
  REQUIRE(file);
  int cases = 0;
  for (std::string line; std::getline(file, line);) {
    if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') continue;
    INFO(line);
    std::vector<Token> t = tokens(line);
    std::size_t arrow = 0;
    while (arrow < t.size() && t[arrow].word != "=>") ++arrow;
    REQUIRE(arrow > 0);
    REQUIRE(arrow < t.size());
    if (t[0].word == "send") {
      std::vector<std::string> chunks;
      for (std::size_t i = 1; i < arrow; ++i) chunks.push_back(t[i].bytes.value());
      std::string expected;
      for (std::size_t i = arrow + 1; i < t.size(); ++i) expected += (expected.empty() ? "" : " ") + t[i].word;
      CHECK(taken(chunks) == expected);
    } else {
      REQUIRE(arrow + 2 == t.size());
      REQUIRE(t[arrow + 1].bytes);
      if (t[0].word == "gone") {
        REQUIRE(arrow == 1);
        CHECK(object_gone_report() == *t[arrow + 1].bytes);
      } else if (t[0].word == "refused") {
        REQUIRE(arrow == 3);
        CHECK(servers::refusal_line(refusal_reason(std::stoi(t[1].word), t[2].word)) ==
              *t[arrow + 1].bytes + "\n");
      } else {
        REQUIRE(t[0].word == "object");
        REQUIRE(arrow == 2);
        CHECK(object_detected_report(std::strtod(t[1].word.c_str(), nullptr)) == *t[arrow + 1].bytes);
      }
    }
    ++cases;
  }
  CHECK(cases >= 20);
}

TEST_CASE("a line over the limit is garbage before its end comes", "[carchase][protocol]") {
  DriverStream stream(16);
  std::vector<DriverLine> lines;
  std::string text = "go!\n" + std::string(17, 'x');
  stream.feed(text.data(), text.size(), lines);
  REQUIRE(lines.size() == 2);
  CHECK(lines[1].kind == DriverLine::Kind::Garbage);
  CHECK(lines[1].why == "a line longer than the limit of 16 bytes");
  CHECK(stream.garbage());
  stream.feed("stop!\n", 6, lines);
  stream.finish(lines);
  CHECK(lines.size() == 2);
}
