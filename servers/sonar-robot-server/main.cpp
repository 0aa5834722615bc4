// main.cpp — sonar-robot-server: the simulated robot of Section 11.3 over TCP.
#include <chrono>
#include <cmath>
#include <optional>
#include <string>

#include "action_server.hpp"
#include "noise.hpp"
#include "options.hpp"
#include "server_options.hpp"
#include "sonar_manager.hpp"
#include "sonar_robot.hpp"

using namespace servers;

namespace {

OptionSpec spec() {
  return server_option_spec(
      "sonar-robot-server",
      "A simulated robot facing a wall, with a noisy sonar and noisy motors, managed\n"
      "over TCP: it reads sonar-request! and (move! x), one per line, and answers\n"
      "each sonar request with (sonar-response! d).",
      [](OptionSpec& s) {
        s.value("--start", "DISTANCE", "how far from the wall the robot starts (default 7.26)")
            .value("--delay", "SECONDS", "how long each action takes (default 0.5)")
            .value("--seed", "N", "seed of the noise, for runs that repeat (default: random)");
      });
}

}  // namespace

int main(int argc, char** argv) {
  OptionSpec s = spec();
  ParsedOptions o;
  if (std::optional<int> status = read_command_line(s, argc, argv, o)) return *status;
  Result<ServerConfig> config = server_config(o);
  if (!config) return usage_error(s, config.error());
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
  return run_action_server(*config, manager, log);
}
