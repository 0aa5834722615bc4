// main.cpp — sonar-robot-server: the simulated robot of Section 11.3 over TCP.
#include <chrono>
#include <cmath>
#include <string>

#include "action_server.hpp"
#include "noise.hpp"
#include "options.hpp"
#include "sonar_manager.hpp"
#include "sonar_robot.hpp"

using namespace servers;

namespace {

OptionSpec spec() {
  OptionSpec s("sonar-robot-server",
               "A simulated robot facing a wall, with a noisy sonar and noisy motors, managed\n"
               "over TCP: it reads sonar-request! and (move! x), one per line, and answers\n"
               "each sonar request with (sonar-response! d).");
  s.positional("[PORT]", 0, 1, "the TCP port to listen on (default 8123; 0: any free port)")
      .value("--host", "ADDRESS", "the address to bind (default 127.0.0.1)")
      .value("--start", "DISTANCE", "how far from the wall the robot starts (default 7.26)")
      .value("--delay", "SECONDS", "how long each action takes (default 0.5)")
      .value("--seed", "N", "seed of the noise, for runs that repeat (default: random)")
      .flag("--once", "exit when the first client leaves")
      .value("--max-line", "BYTES", "the longest line accepted (default 65536)")
      .flag("--quiet", "log only warnings and errors");
  return s;
}

int usage_error(const OptionSpec& s, const std::string& message) {
  fmt::print(stderr, "{}: {}\n{} (--help lists the options)\n", s.program(), message,
             s.usage_line());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  OptionSpec s = spec();
  Result<ParsedOptions> parsed = parse_options(s, argc, argv);
  if (!parsed) return usage_error(s, parsed.error());
  const ParsedOptions& o = *parsed;
  if (o.help) {
    fmt::print("{}", s.usage());
    return 0;
  }
  ServerConfig config;
  if (!o.positionals.empty()) {
    Result<std::uint16_t> port = parse_port(o.positionals[0], "PORT");
    if (!port) return usage_error(s, port.error());
    config.port = *port;
  }
  config.host = o.get("--host", config.host);
  config.once = o.has("--once");
  if (o.has("--max-line")) {
    Result<long long> n = parse_integer(o.get("--max-line", ""), "--max-line", 16, 1 << 30);
    if (!n) return usage_error(s, n.error());
    config.max_line = static_cast<std::size_t>(*n);
  }
  double start = SonarRobot::kStartDistance;
  if (o.has("--start")) {
    Result<double> d = parse_real(o.get("--start", ""), "--start", 0, 1e6);
    if (!d) return usage_error(s, d.error());
    start = *d;
  }
  double delay = 0.5;
  if (o.has("--delay")) {
    Result<double> d = parse_real(o.get("--delay", ""), "--delay", 0, 3600);
    if (!d) return usage_error(s, d.error());
    delay = *d;
  }
  std::uint64_t seed = 0;
  if (o.has("--seed")) {
    Result<std::uint64_t> v = parse_seed(o.get("--seed", ""), "--seed");
    if (!v) return usage_error(s, v.error());
    seed = *v;
  } else {
    seed = random_seed();
  }

  Logger log(s.program());
  log.set_quiet(o.has("--quiet"));
  Noise noise(seed);
  SonarRobot robot(noise, start);
  SonarManager manager(robot, std::chrono::milliseconds(std::llround(delay * 1000)));
  log.info("robot {} from the wall; each action takes {} s; noise seed {}", format_real(start),
           format_real(delay), seed);
  return run_action_server(config, manager, log);
}
