// main.cpp — squirrel-world: the Squirrel World server of the book's Chapter 7.
//
// Up to four squirrel programs connect over TCP and play in a world of acorns
// and walls made from a seed; the game can be watched in the terminal and in
// browsers; at its end one line of data on standard output gives the result.
#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>  // before Asio, whose C++20 parts use std::exchange

#include <unistd.h>

#include <boost/asio.hpp>

#include "action_server.hpp"
#include "game.hpp"
#include "options.hpp"
#include "seed.hpp"
#include "server_options.hpp"
#include "terminal_view.hpp"
#include "web_view.hpp"
#include "world.hpp"
#include "world_server.hpp"

using namespace servers;
using namespace servers::squirrels;

namespace {

OptionSpec spec() {
  return server_option_spec(
      "squirrel-world",
      "The Squirrel World of the book's Chapter 7: up to four squirrel programs connect\n"
      "over TCP, one squirrel each, and play in a 50 by 30 world of acorns and walls.\n"
      "At the end of the game the result is printed on standard output as one line.",
      [](OptionSpec& s) {
        s.value("--seed", "N", "the seed of the world (default: random; the log says which)")
            .value("--clock", "KIND", "real (80 ticks a second, the default) or actions (see the README)")
            .value("--speed", "FACTOR", "how much faster than 80 ticks a second the real clock runs (default 1)")
            .value("--pace", "TICKS", "actions clock: the ticks between an answer and the next action (default 8)")
            .value("--idle", "SECONDS", "actions clock: end the game when nobody acts for this long (default 10)")
            .value("--players", "N", "start the clock when N squirrels have connected (default 1)")
            .value("--time-limit", "TICKS", "end the game at this time (default 100000)")
            .value("--energy", "TICKS", "a squirrel's energy at the start, and at most (default 3000)")
            .value("--view", "LIST", "terminal, web, both or none (default: terminal on a terminal)")
            .value("--web-port", "PORT", "the HTTP port of the browser view (default 8124; 0: any)")
            .flag("--hold", "keep the views after the game, until q or Ctrl-C")
            .flag("--no-color", "draw the terminal view without colours")
            .flag("--trace", "log every action and its answer");
      },
      /*with_once=*/false);
}

struct Views {
  bool terminal = false, web = false;
};

Result<Views> parse_views(const std::string& text) {
  Views v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item == "terminal") v.terminal = true;
    else if (item == "web") v.web = true;
    else if (item == "both") v.terminal = v.web = true;
    else if (item != "none")
      return Result<Views>::failure(fmt::format(
          "--view takes terminal, web, both or none (or a list: terminal,web), not '{}'", item));
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  OptionSpec s = spec();
  ParsedOptions o;
  if (std::optional<int> status = read_command_line(s, argc, argv, o)) return *status;
  Result<ServerConfig> config = server_config(o);
  if (!config) return usage_error(s, config.error());
  config.value().max_clients = 4;

  WorldSettings settings;
  Rules rules;
  if (o.has("--seed")) {
    Result<std::uint64_t> v = parse_seed(o.get("--seed", ""), "--seed");
    if (!v) return usage_error(s, v.error());
    settings.seed = *v;
  } else {
    settings.seed = random_seed();
  }
  if (o.has("--clock")) {
    std::string kind = o.get("--clock", "");
    if (kind == "actions") settings.clock = ClockKind::Actions;
    else if (kind != "real") return usage_error(s, fmt::format("--clock takes real or actions, not '{}'", kind));
  }
  const bool actions_clock = settings.clock == ClockKind::Actions;
  if (actions_clock && o.has("--speed")) return usage_error(s, "--speed is for the real clock, not --clock actions");
  if (!actions_clock && (o.has("--pace") || o.has("--idle")))
    return usage_error(s, "--pace and --idle are for --clock actions");
  if (o.has("--pace")) {
    Result<double> v = parse_real(o.get("--pace", ""), "--pace", 0, 100000);
    if (!v) return usage_error(s, v.error());
    settings.pace = *v;
  }
  if (o.has("--idle")) {
    Result<double> v = parse_real(o.get("--idle", ""), "--idle", 0.1, 86400);
    if (!v) return usage_error(s, v.error());
    settings.idle = std::chrono::milliseconds(std::llround(*v * 1000));
  }
  if (o.has("--speed")) {
    Result<double> v = parse_real(o.get("--speed", ""), "--speed", 0.01, 100000);
    if (!v) return usage_error(s, v.error());
    settings.speed = *v;
  }
  if (o.has("--players")) {
    Result<long long> v = parse_integer(o.get("--players", ""), "--players", 1, 4);
    if (!v) return usage_error(s, v.error());
    settings.players = static_cast<int>(*v);
  }
  if (o.has("--time-limit")) {
    Result<long long> v = parse_integer(o.get("--time-limit", ""), "--time-limit", 1, 1000000000);
    if (!v) return usage_error(s, v.error());
    rules.time_limit = static_cast<double>(*v);
  }
  if (o.has("--energy")) {
    Result<long long> v = parse_integer(o.get("--energy", ""), "--energy", 1, 1000000000);
    if (!v) return usage_error(s, v.error());
    rules.energy = static_cast<double>(*v);
  }
  Views views;
  views.terminal = isatty(1);
  if (o.has("--view")) {
    Result<Views> v = parse_views(o.get("--view", ""));
    if (!v) return usage_error(s, v.error());
    views = *v;
  }
  std::uint16_t web_port = 8124;
  if (o.has("--web-port")) {
    if (!views.web) return usage_error(s, "--web-port is for the browser view: add --view web");
    Result<std::uint16_t> p = parse_port(o.get("--web-port", ""), "--web-port");
    if (!p) return usage_error(s, p.error());
    web_port = *p;
  }
  const bool hold = o.has("--hold");
  settings.trace = o.has("--trace");

  Logger log(s.program());
  log.set_quiet(o.has("--quiet"));
  std::signal(SIGPIPE, SIG_IGN);   // a vanished peer is an error code, not a signal

  std::vector<WallSegment> segments;
  Game game(make_world(settings.seed, WorldRecipe{}, &segments), rules);
  log.notice("seed {}", settings.seed);
  for (const WallSegment& w : segments)
    log.info("a wall from ({} {}) to ({} {})", w.x0, w.y0, w.x1, w.y1);
  log.info("{} acorns; {}; the clock starts with {} squirrel{}", game.world().total_acorns(),
           actions_clock ? fmt::format("the actions clock, pace {}", settings.pace)
                         : fmt::format("speed {}", settings.speed),
           settings.players, settings.players == 1 ? "" : "s");

  boost::asio::io_context io;
  SquirrelWorld world(io, game, settings);
  ActionServer server(io, *config, world, log);
  world.attach(server);

  std::unique_ptr<WebView> web;
  if (views.web) {
    web = std::make_unique<WebView>(io, config->host, web_port,
                                    [&world] { return snapshot_json(world.snapshot()); }, log);
    if (!web->listen()) return 1;
  }
  if (!server.listen()) return 1;

  std::unique_ptr<TerminalView> terminal;
  auto close_views = [&] {
    if (terminal) {
      log.set_sink(nullptr);
      terminal->close();
    }
    if (web) web->close();
  };
  boost::asio::signal_set signals(io, SIGINT, SIGTERM);
  boost::asio::steady_timer linger(io);
  bool finished = false;
  auto finish = [&] {   // after the game (and the views' last picture): leave
    if (finished) return;
    finished = true;
    boost::system::error_code ignored;
    signals.cancel(ignored);
    linger.cancel();
    close_views();
    io.stop();
  };
  world.on_over = [&](const std::string& result) {
    std::fputs((result + "\n").c_str(), stdout);
    std::fflush(stdout);
    if (web) web->publish();
    if (terminal)
      terminal->set_help(hold ? "q quits" : "");
    if (hold) return;
    // A moment for the last answers and the views' last picture to go out.
    linger.expires_after(std::chrono::milliseconds(300));
    linger.async_wait([&](boost::system::error_code ec) {
      if (!ec) finish();
    });
  };
  auto quit = [&](const char* why) {
    if (!world.over()) world.stop(why);
    finish();
  };
  signals.async_wait([&](boost::system::error_code ec, int sig) {
    if (ec) return;
    log.info("stopping ({})", sig == SIGINT ? "interrupted" : "terminated");
    quit("stopped");
  });

  if (views.terminal) {
    terminal = std::make_unique<TerminalView>(io, [&world] { return world.snapshot(); }, !o.has("--no-color"));
    std::string error;
    if (!terminal->open(error)) {
      log.error("{}", error);
      return 1;
    }
    terminal->on_quit = [&] { quit("stopped"); };
    if (isatty(2)) {   // the log would scribble on the board: show it under the board
      log.set_sink([&terminal](const std::string& line) { terminal->event(line); });
      if (web) terminal->event(fmt::format("the browser view is at http://{}:{}/", config->host, web->port()));
      terminal->event(fmt::format("squirrels connect to {}:{}", config->host, server.port()));
    }
  }

  io.run();
  close_views();
  return 0;
}
