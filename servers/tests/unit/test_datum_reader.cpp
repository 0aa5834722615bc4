// test_datum_reader.cpp — units of the servers' datum reader and printer.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "datum_reader.hpp"

using namespace servers;

namespace {

std::vector<Datum> read_all(const std::string& text, std::string* error = nullptr) {
  DatumReader r;
  std::vector<Datum> out;
  bool ok = r.feed(text, out) && r.finish(out);
  if (error) *error = ok ? "" : r.error();
  return out;
}

std::string round_trip(const std::string& text) {
  std::vector<Datum> d = read_all(text);
  REQUIRE(d.size() == 1);
  return to_text(d[0]);
}

}  // namespace

TEST_CASE("atoms are symbols or numbers", "[datum]") {
  std::vector<Datum> d = read_all("sonar-request! 42 -7 2.26 .5 1e-3 3/4 +inf.0 - ... 1+ +");
  REQUIRE(d.size() == 12);
  CHECK(d[0].is_symbol("sonar-request!"));
  CHECK(d[1].is_number());
  CHECK(d[1].integer);
  CHECK(d[1].integer_value == 42);
  CHECK(d[2].integer_value == -7);
  CHECK(d[3].number == Approx(2.26));
  CHECK_FALSE(d[3].integer);
  CHECK(d[4].number == Approx(0.5));
  CHECK(d[5].number == Approx(0.001));
  CHECK(d[6].number == Approx(0.75));
  CHECK(std::isinf(d[7].number));
  CHECK(d[8].is_symbol("-"));
  CHECK(d[9].is_symbol("..."));
  CHECK(d[10].is_symbol("1+"));
  CHECK(d[11].is_symbol("+"));
}

TEST_CASE("an integer too large for long long is still a number, not exact", "[datum]") {
  std::vector<Datum> d = read_all("123456789012345678901234567890");
  REQUIRE(d.size() == 1);
  CHECK(d[0].is_number());
  CHECK_FALSE(d[0].integer);
  CHECK(d[0].number == Approx(1.2345678901234568e29));
}

TEST_CASE("lists, strings, booleans and comments", "[datum]") {
  CHECK(round_trip("(move!   2.5)") == "(move! 2.5)");
  CHECK(round_trip("[up 3]") == "(up 3)");
  CHECK(round_trip("((down 3) (turnoff 3))") == "((down 3) (turnoff 3))");
  CHECK(round_trip("(say \"a \\\"b\\\"\\n\")") == "(say \"a \\\"b\\\"\\n\")");
  CHECK(round_trip("(#t #f #true)") == "(#t #f #t)");
  CHECK(round_trip("; a comment\n(a ; inside\n b)") == "(a b)");
  CHECK(round_trip("()") == "()");
  CHECK(round_trip("'((up 9) (down 4))") == "(quote ((up 9) (down 4)))");
  CHECK(round_trip("''a") == "(quote (quote a))");
  CHECK(round_trip("(a 'b c)") == "(a (quote b) c)");
}

TEST_CASE("positions of data", "[datum]") {
  std::vector<Datum> d = read_all("(a)\n  (b (c))");
  REQUIRE(d.size() == 2);
  CHECK(d[0].line == 1);
  CHECK(d[0].column == 1);
  CHECK(d[1].line == 2);
  CHECK(d[1].column == 3);
  CHECK(d[1].items[1].column == 6);
}

TEST_CASE("text fed in pieces reads as when fed at once", "[datum]") {
  const std::string text = "((down 3) (turnoff 3)) sonar-request! \"s t\" (move! 2.26)";
  for (size_t cut = 0; cut <= text.size(); ++cut) {
    DatumReader r;
    std::vector<Datum> out;
    REQUIRE(r.feed(text.substr(0, cut), out));
    REQUIRE(r.feed(text.substr(cut), out));
    REQUIRE(r.finish(out));
    REQUIRE(out.size() == 4);
    CHECK(to_text(out[0]) == "((down 3) (turnoff 3))");
    CHECK(to_text(out[3]) == "(move! 2.26)");
  }
}

TEST_CASE("malformed text is reported with its position", "[datum]") {
  std::string e;
  read_all("(unbalanced", &e);
  CHECK(e == "1:1: unbalanced parentheses: the list opened here is never closed");
  read_all("(a\n  (b)", &e);
  CHECK(e == "1:1: unbalanced parentheses: the list opened here is never closed");
  read_all("a)", &e);
  CHECK(e == "1:2: unexpected ')' with no list open");
  read_all("(a]", &e);
  CHECK(e.find("1:3: ']' closes the list opened at 1:1") == 0);
  read_all("\"open", &e);
  CHECK(e == "1:1: a string that is never closed");
  read_all("'", &e);
  CHECK(e == "1:1: a quote mark followed by nothing");
  read_all("(a ')", &e);
  CHECK(e == "1:5: a quote mark followed by ')'");
  read_all("`(a)", &e);
  CHECK(e.find("unsupported character '`'") != std::string::npos);
  read_all("#(1 2)", &e);
  CHECK_FALSE(e.empty());
  read_all("(a \x01)", &e);
  CHECK(e == "1:4: unexpected control character 0x01");
}

TEST_CASE("nesting is limited, without recursion", "[datum]") {
  std::string deep(DatumReader::kMaxDepth, '(');
  deep += std::string(DatumReader::kMaxDepth, ')');
  std::string e;
  CHECK(read_all(deep, &e).size() == 1);
  CHECK(e.empty());
  std::string deeper(100000, '(');
  read_all(deeper, &e);
  CHECK(e.find("nested more than 64 deep") != std::string::npos);
}

TEST_CASE("an unfinished datum may span at most max_pending bytes", "[datum]") {
  DatumReader r(100);
  std::vector<Datum> out;
  CHECK(r.feed("(a b) ; a long comment at top level is not counted " + std::string(500, 'x') + "\n",
               out));
  CHECK(out.size() == 1);
  CHECK_FALSE(r.feed("(" + std::string(200, 'y'), out));
  CHECK(r.error().find("a datum longer than 100 bytes") != std::string::npos);
  // After an error the reader stays failed.
  CHECK_FALSE(r.feed("(c)", out));
  CHECK(out.size() == 1);
}

TEST_CASE("string literals escape control characters", "[datum]") {
  CHECK(string_literal("a\x1b[2Jb\n") == "\"a\\x1b;[2Jb\\n\"");
}

TEST_CASE("strings read back as string_literal writes them, \\x escapes too", "[datum]") {
  // found by tests/fuzz/fuzz_server_datum: a NUL in a string was written as
  // \x00; which the reader did not take
  std::string nul_text("say \"a\0b\"", 10);
  std::vector<Datum> d = read_all(nul_text);
  REQUIRE(d.size() == 2);
  CHECK(to_text(d[1]) == "\"a\\x00;b\"");
  CHECK(round_trip(to_text(d[1])) == to_text(d[1]));
  d = read_all("\"\\x3bb; \\x1F600; \\x41;\"");
  REQUIRE(d.size() == 1);
  CHECK(d[0].text == "\xce\xbb \xf0\x9f\x98\x80 A");
  std::string error;
  read_all("\"\\xD800;\"", &error);
  CHECK(error == "1:8: \\xD800; is not a character");
  read_all("\"\\x41\"", &error);
  CHECK(error.find("in a \\x escape, which is hex digits ended by ;") != std::string::npos);
  read_all("\"\\x110000;\"", &error);
  CHECK(error.find("is not a character") != std::string::npos);
  read_all("\"\\x4", &error);
  CHECK(error == "1:1: a string that is never closed");
}

TEST_CASE("reals print so that Scheme reads them back as inexact", "[datum]") {
  CHECK(format_real(7.0) == "7.0");
  CHECK(format_real(7.26) == "7.26");
  CHECK(format_real(0.1) == "0.1");
  CHECK(format_real(-2.5) == "-2.5");
  CHECK(format_real(1e-5).find('e') != std::string::npos);
  CHECK(format_real(HUGE_VAL) == "+inf.0");
  std::vector<Datum> d = read_all(format_real(0.30000000000000004));
  CHECK(d[0].number == 0.30000000000000004);
}
