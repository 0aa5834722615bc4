// test_options.cpp — units of the servers' option parser and value checkers.
#include <catch2/catch.hpp>

#include <vector>

#include "options.hpp"

using namespace servers;

namespace {

OptionSpec spec() {
  OptionSpec s("prog", "summary");
  s.positional("[PORT]", 0, 1, "port").value("--delay", "SECONDS", "d").flag("--once", "o");
  return s;
}

Result<ParsedOptions> parse(std::vector<const char*> args) {
  args.insert(args.begin(), "prog");
  return parse_options(spec(), static_cast<int>(args.size()), args.data());
}

}  // namespace

TEST_CASE("options, values and positionals", "[options]") {
  auto p = parse({"8123", "--delay", "0.25", "--once"});
  REQUIRE(p);
  CHECK(p->positionals == std::vector<std::string>{"8123"});
  CHECK(p->get("--delay", "") == "0.25");
  CHECK(p->has("--once"));
  p = parse({"--delay=1"});
  REQUIRE(p);
  CHECK(p->get("--delay", "") == "1");
  CHECK(p->positionals.empty());
  p = parse({"-h"});
  REQUIRE(p);
  CHECK(p->help);
}

TEST_CASE("bad command lines are refused with a clear message", "[options]") {
  CHECK(parse({"--nope"}).error() == "unknown option --nope");
  CHECK(parse({"-x"}).error() == "unknown option -x");
  CHECK(parse({"--delay"}).error() == "--delay needs a value (SECONDS)");
  CHECK(parse({"--once=yes"}).error() == "--once takes no value");
  CHECK(parse({"1", "2"}).error() == "unexpected argument '2'");
}

TEST_CASE("value checkers", "[options]") {
  CHECK(*parse_port("8123", "PORT") == 8123);
  CHECK(*parse_port("0", "PORT") == 0);
  CHECK_FALSE(parse_port("65536", "PORT"));
  CHECK_FALSE(parse_port("80x", "PORT"));
  CHECK(parse_port("http", "PORT").error().find("PORT must be an integer, not 'http'") == 0);
  CHECK(*parse_real("0.5", "--delay", 0, 10) == 0.5);
  CHECK_FALSE(parse_real("-1", "--delay", 0, 10));
  CHECK_FALSE(parse_real("nan", "--delay", 0, 10));
  CHECK_FALSE(parse_real("", "--delay", 0, 10));
  CHECK(*parse_seed("18446744073709551615", "--seed") == 18446744073709551615ull);
  CHECK_FALSE(parse_seed("-3", "--seed"));
  CHECK((*parse_int_list("3,5", "--buttons", 1, 10) == std::vector<int>{3, 5}));
  CHECK((*parse_int_list("3 5 9", "--buttons", 1, 10) == std::vector<int>{3, 5, 9}));
  CHECK(parse_int_list("", "--buttons", 1, 10)->empty());
  CHECK(parse_int_list("3,3", "--buttons", 1, 10).error() == "--buttons lists 3 twice");
  CHECK_FALSE(parse_int_list("3,11", "--buttons", 1, 10));
}
