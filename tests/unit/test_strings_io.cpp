// test_strings_io.cpp — unit tests of the regexp engine, the Unicode tables and the port layer.
#include <catch2/catch.hpp>

#include <poll.h>
#include <unistd.h>

#include <cstring>

#include "data/port.hpp"
#include "data/regex_engine.hpp"
#include "data/unicode.hpp"

using namespace ergo;

namespace {

std::u32string u32(const char* s) { return utf8_decode(s); }

// The span of group g of the leftmost match of pattern in subject, as
// "start,end", "none" for a non-participating group, or "no match".
std::string match(const char* pattern, const char* subject, size_t group = 0, bool px = true) {
  auto prog = rx::compile(u32(pattern), px);
  std::u32string s = u32(subject);
  std::vector<ptrdiff_t> spans;
  if (!rx::search(*prog, s.data(), 0, 0, s.size(), spans)) return "no match";
  if (spans[2 * group] < 0) return "none";
  return std::to_string(spans[2 * group]) + "," + std::to_string(spans[2 * group + 1]);
}

std::string compile_error(const char* pattern, bool px = true) {
  try {
    rx::compile(u32(pattern), px);
  } catch (rx::CompileError& e) {
    return e.message;
  }
  return "compiled";
}

// A port reading from a pipe whose write end stays open.
struct Pipe {
  int fds[2];
  Pipe() { REQUIRE(::pipe(fds) == 0); }
  ~Pipe() {
    ::close(fds[1]);
  }
  void send(const char* s) { REQUIRE(::write(fds[1], s, std::strlen(s)) == ssize_t(std::strlen(s))); }
};

}  // namespace

TEST_CASE("regexp engine: leftmost-first matching", "[regexp]") {
  CHECK(match("a|ab", "xab") == "1,2");
  CHECK(match("(?:a|ab)c", "abc") == "0,3");
  CHECK(match("a*", "baaa") == "0,0");
  CHECK(match("a+", "baaa") == "1,4");
  CHECK(match("a+?", "baaa") == "1,2");
  CHECK(match("<.*>", "<a><b>") == "0,6");
  CHECK(match("<.*?>", "<a><b>") == "0,3");
  CHECK(match("(a)|b", "b", 1) == "none");
  CHECK(match("(\\d+)-(\\d+)", "tel 12-345", 2) == "7,10");
}

TEST_CASE("regexp engine: anchors, lookaround, backreferences", "[regexp]") {
  CHECK(match("^b", "ab") == "no match");
  CHECK(match("(?m:^b)", "a\nb") == "2,3");
  CHECK(match("a$", "a\n") == "no match");
  CHECK(match("a(?=b)", "ab") == "0,1");
  CHECK(match("a(?!b)", "ab") == "no match");
  CHECK(match("(?<=a|bc)d", "bcd") == "2,3");
  CHECK(match("(?<!a)b", "ab cb") == "4,5");
  CHECK(match("(ab)\\1", "xabab") == "1,5");
  CHECK(match("(a)?\\1b", "b") == "no match");
  CHECK(match("(?>a+)ab", "aaab") == "no match");
  CHECK(match("(a)?(?(1)a|b)", "b") == "0,1");
  CHECK(match("\\ba", "ba a") == "3,4");
}

TEST_CASE("regexp engine: classes and case folding", "[regexp]") {
  CHECK(match("[a-c]+", "xbcay") == "1,4");
  CHECK(match("[^[:space:]]+", "ab cd") == "0,2");
  CHECK(match("\\p{Ll}+", "abcD") == "0,3");
  CHECK(match("(?i:é)", "É") == "0,1");
  CHECK(match("(?i:[^a])", "A") == "no match");
  CHECK(match("\\w+", "héllo") == "0,1");
  CHECK(match("\\d", "d1", 0, false) == "0,1");  // regexp syntax: \d is a literal d
}

TEST_CASE("regexp engine: counted repetition", "[regexp]") {
  CHECK(match("a{2,3}", "aaaa") == "0,3");
  CHECK(match("a{2,3}?", "aaaa") == "0,2");
  CHECK(match("a{,2}", "aaa") == "0,2");
  CHECK(match("a{3,2}", "aaa") == "no match");
  std::string many(2000, 'b');
  many = "x" + many + "y";
  CHECK(match("x(?:b){2000}y", many.c_str()) == "0,2002");
  CHECK(match("x(?:b){2001}y", many.c_str()) == "no match");
  CHECK(match("x(?:b){1000,}y", many.c_str()) == "0,2002");
}

TEST_CASE("regexp engine: long subjects do not recurse", "[regexp]") {
  std::string big(1000000, 'a');
  CHECK(match("^(a|b)*$", big.c_str()) == "0,1000000");
  CHECK(match("(?:a|b)*c", (big + "c").c_str()) == "0,1000001");
}

TEST_CASE("regexp engine: syntax errors use Racket's words", "[regexp]") {
  CHECK(compile_error("(") == "missing closing parenthesis in pattern");
  CHECK(compile_error(")") == "unmatched `)` in pattern");
  CHECK(compile_error("a**") == "nested `*` in patten");
  CHECK(compile_error("(a*)*") == "`*`, `+`, or `{...}` operand could be empty");
  CHECK(compile_error("(?<=a*)b") == "lookbehind pattern does not match a bounded length");
  CHECK(compile_error("[z-a]") == "invalid range within square brackets in pattern");
  CHECK(compile_error("\\q") == "illegal alphabetic escape");
  CHECK(compile_error("\\q", false) == "compiled");
  CHECK(compile_error("a{", false) == "compiled");
}

TEST_CASE("unicode tables agree with Racket on samples", "[unicode]") {
  using namespace unicode;
  CHECK(std::string(kCategoryNames[category(U'a')]) == "ll");
  CHECK(std::string(kCategoryNames[category(U'中')]) == "lo");
  CHECK(std::string(kCategoryNames[category(0x378)]) == "cn");
  CHECK(std::string(kCategoryNames[category(0xd800)]) == "cs");
  CHECK(has(0x345, kAlphabetic));
  CHECK(has(U'½', kNumeric));
  CHECK(has(0xa0, kWhitespace));
  CHECK(!has(U'a', kWhitespace));
  CHECK(upcase(U'ǆ') == U'Ǆ');
  CHECK(titlecase(U'ǆ') == U'ǅ');
  CHECK(foldcase(U'Σ') == U'σ');
  CHECK(string_upcase(U"straße") == U"STRASSE");
  CHECK(string_downcase(U"ΣΑΣ ΑΣ") == U"σας ας");
  CHECK(string_titlecase(U"hello wORLD it's 3rd-time") == U"Hello World It's 3Rd-Time");
}

TEST_CASE("ports: utf-8 decoding, peeking and line counting", "[port]") {
  StringInputPort p(std::string("λx\nb"));
  CHECK(p.peek_char() == 0x3bb);
  CHECK(p.read_char() == 0x3bb);
  CHECK(p.peek_byte_at(1) == '\n');
  CHECK(p.read_char() == 'x');
  CHECK(p.read_char() == '\n');
  CHECK(p.line() == 2);
  CHECK(p.read_char() == 'b');
  CHECK(p.read_char() == -1);
  CHECK(p.read_char() == -1);
  StringInputPort bad(std::string("\xff" "a"));
  CHECK(bad.read_char() == 0xfffd);
  CHECK(bad.read_char() == 'a');
}

TEST_CASE("ports: a pipe held open is read only as far as needed", "[port]") {
  Pipe pipe;
  FdPort in("pipe", pipe.fds[0], Port::kInput, true);
  pipe.send("ab");
  CHECK(in.read_char() == 'a');
  CHECK(in.char_ready());
  CHECK(in.read_char() == 'b');
  CHECK(!in.char_ready());  // nothing more yet, and no end of file
  pipe.send("c");
  CHECK(in.read_char() == 'c');
}

TEST_CASE("ports: reading the input first flushes the tied output", "[port]") {
  Pipe input, output;
  FdPort in("in", input.fds[0], Port::kInput, true);
  FdPort out("out", output.fds[1], Port::kOutput, false);
  in.set_flush_before_input(&out);
  out.write("prompt> ");
  char buf[16];
  pollfd p{output.fds[0], POLLIN, 0};
  CHECK(::poll(&p, 1, 0) == 0);  // still buffered
  input.send("y\n");
  CHECK(in.read_char() == 'y');
  REQUIRE(::poll(&p, 1, 0) == 1);
  ssize_t n = ::read(output.fds[0], buf, sizeof buf);
  CHECK(std::string(buf, size_t(n)) == "prompt> ");
  ::close(output.fds[0]);
}

TEST_CASE("ports: output columns and string collection", "[port]") {
  StringOutputPort out;
  out.write("ab");
  CHECK(out.column() == 2);
  out.write("c\nλ");
  CHECK(out.column() == 1);
  out.write_char(U'é');
  CHECK(out.contents() == "abc\nλé");
}
