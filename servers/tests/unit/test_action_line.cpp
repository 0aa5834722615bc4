// test_action_line.cpp — units of parse_action_line and LineSplitter.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "action.hpp"
#include "line_splitter.hpp"

using namespace servers;

TEST_CASE("a line holding one action", "[action]") {
  ActionLine l = parse_action_line("sonar-request!");
  REQUIRE(l.kind == ActionLine::Kind::Action);
  CHECK(l.action.name == "sonar-request!");
  CHECK(l.action.args.empty());

  l = parse_action_line("  (move! -1.5)  ; comment");
  REQUIRE(l.kind == ActionLine::Kind::Action);
  CHECK(l.action.name == "move!");
  REQUIRE(l.action.args.size() == 1);
  CHECK(l.action.args[0].number == -1.5);
  CHECK(l.action.text() == "(move! -1.5)");
}

TEST_CASE("blank lines and comments are Blank", "[action]") {
  CHECK(parse_action_line("").kind == ActionLine::Kind::Blank);
  CHECK(parse_action_line("   \t").kind == ActionLine::Kind::Blank);
  CHECK(parse_action_line("; nothing").kind == ActionLine::Kind::Blank);
}

TEST_CASE("lines that are not one action are Malformed, saying why", "[action]") {
  ActionLine l = parse_action_line("(unbalanced");
  REQUIRE(l.kind == ActionLine::Kind::Malformed);
  CHECK(l.error == "column 1: unbalanced parentheses: the list opened here is never closed");
  l = parse_action_line("42");
  REQUIRE(l.kind == ActionLine::Kind::Malformed);
  CHECK(l.error.find("42 is not an action") != std::string::npos);
  l = parse_action_line("(3 up)");
  CHECK(l.kind == ActionLine::Kind::Malformed);
  l = parse_action_line("()");
  CHECK(l.kind == ActionLine::Kind::Malformed);
  l = parse_action_line("\"string\"");
  CHECK(l.kind == ActionLine::Kind::Malformed);
  l = parse_action_line("(up 3) (down 2)");
  REQUIRE(l.kind == ActionLine::Kind::Malformed);
  CHECK(l.error == "column 8: more than one datum on the line (one action per line)");
}

TEST_CASE("what looks like code is only data", "[action]") {
  ActionLine l = parse_action_line("(eval '(exit))");
  REQUIRE(l.kind == ActionLine::Kind::Action);
  CHECK(l.action.name == "eval");
  CHECK(l.action.text() == "(eval (quote (exit)))");
}

TEST_CASE("abbreviate keeps log lines short", "[action]") {
  CHECK(abbreviate("short") == "short");
  std::string a = abbreviate(std::string(1000, 'x'), 20);
  CHECK(a.size() == 20);
  CHECK(a.substr(17) == "...");
}

TEST_CASE("LineSplitter cuts lines and drops carriage returns", "[lines]") {
  LineSplitter s(100);
  std::vector<LineSplitter::Line> out;
  std::string text = "a\r\nbc\n\nd";
  s.feed(text.data(), text.size(), out);
  REQUIRE(out.size() == 3);
  CHECK(out[0].text == "a");
  CHECK(out[1].text == "bc");
  CHECK(out[2].text.empty());
  auto last = s.finish();
  REQUIRE(last);
  CHECK(last->text == "d");
  CHECK_FALSE(s.finish());
}

TEST_CASE("LineSplitter reassembles lines fed byte by byte", "[lines]") {
  LineSplitter s(100);
  std::vector<LineSplitter::Line> out;
  std::string text = "(move! 2.26)\nsonar-request!\n";
  for (char c : text) s.feed(&c, 1, out);
  REQUIRE(out.size() == 2);
  CHECK(out[0].text == "(move! 2.26)");
  CHECK(out[1].text == "sonar-request!");
}

TEST_CASE("LineSplitter reports an overlong line once and keeps no more than the limit",
          "[lines]") {
  LineSplitter s(10);
  std::vector<LineSplitter::Line> out;
  std::string big(1 << 20, 'x');
  s.feed(big.data(), big.size(), out);
  CHECK(out.empty());
  std::string rest = "yyy\nok\n";
  s.feed(rest.data(), rest.size(), out);
  REQUIRE(out.size() == 2);
  CHECK(out[0].overlong);
  CHECK(out[0].text.empty());
  CHECK(out[0].length == (1u << 20) + 3);
  CHECK_FALSE(out[1].overlong);
  CHECK(out[1].text == "ok");
  // A line of exactly the limit is kept.
  std::string ten = "0123456789\n";
  out.clear();
  s.feed(ten.data(), ten.size(), out);
  REQUIRE(out.size() == 1);
  CHECK_FALSE(out[0].overlong);
}
