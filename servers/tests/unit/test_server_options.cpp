// test_server_options.cpp — units of the shared command line of the TCP robot managers.
#include <catch2/catch.hpp>

#include <optional>
#include <vector>

#include "server_options.hpp"

using namespace servers;

namespace {

OptionSpec spec() {
  return server_option_spec("prog", "summary",
                            [](OptionSpec& s) { s.value("--delay", "SECONDS", "d"); });
}

// Parses `args` (after the program name) with read_command_line.
std::optional<int> read(std::vector<const char*> args, ParsedOptions& out) {
  args.insert(args.begin(), "prog");
  return read_command_line(spec(), static_cast<int>(args.size()), args.data(), out);
}

Result<ServerConfig> config(std::vector<const char*> args) {
  ParsedOptions o;
  REQUIRE_FALSE(read(std::move(args), o));
  return server_config(o);
}

}  // namespace

TEST_CASE("the shared options surround the server's own", "[server-options]") {
  OptionSpec s = spec();
  std::string u = s.usage();
  CHECK(s.usage_line() == "usage: prog [options] [PORT]");
  size_t host = u.find("--host"), delay = u.find("--delay"), once = u.find("--once"),
         max_line = u.find("--max-line"), quiet = u.find("--quiet");
  REQUIRE(host != std::string::npos);
  REQUIRE(quiet != std::string::npos);
  CHECK(host < delay);
  CHECK(delay < once);
  CHECK(once < max_line);
  CHECK(max_line < quiet);
}

TEST_CASE("read_command_line: the options, or the exit status of a usage error", "[server-options]") {
  ParsedOptions o;
  CHECK_FALSE(read({"9000", "--delay", "1", "--quiet"}, o));
  CHECK(o.positionals == std::vector<std::string>{"9000"});
  CHECK(o.get("--delay", "") == "1");
  CHECK(o.has("--quiet"));
  ParsedOptions bad;
  std::optional<int> status = read({"--bogus"}, bad);
  REQUIRE(status);
  CHECK(*status == 2);
  CHECK(usage_error(spec(), "a test message") == 2);
}

TEST_CASE("server_config reads PORT, --host, --once and --max-line", "[server-options]") {
  Result<ServerConfig> c = config({});
  REQUIRE(c);
  CHECK(c->port == 8123);
  CHECK(c->host == "127.0.0.1");
  CHECK_FALSE(c->once);
  CHECK(c->max_line == 64 * 1024);
  c = config({"0", "--host", "0.0.0.0", "--once", "--max-line", "100"});
  REQUIRE(c);
  CHECK(c->port == 0);
  CHECK(c->host == "0.0.0.0");
  CHECK(c->once);
  CHECK(c->max_line == 100);
  CHECK(config({"70000"}).error().find("PORT must be between 0 and 65535") == 0);
  CHECK(config({"--max-line", "3"}).error() == "--max-line must be between 16 and 1073741824, not 3");
}
