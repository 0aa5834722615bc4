// main.cpp — carchase-server: the CarChase game of Chapter 9 without Unity, headless or in a terminal.
//
// The JoyRide car is driven over TCP by an ERGO program, as the Unity game's
// ErgoServer is (the same port and lines); the Patrol car by the scripted
// chaser, by a player at the arrow keys, or by nobody. The game clock starts
// when the first driver connects and runs, --speed times faster than real
// time, until the Patrol car touches the JoyRide car's rear bumper (or the
// time limit); then the result line goes to standard output.
#include <array>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>   // before Asio, whose awaitable.hpp needs std::exchange

#include <boost/asio.hpp>
#include <unistd.h>

#include "driver_link.hpp"
#include "game.hpp"
#include "keyboard.hpp"
#include "log.hpp"
#include "seed.hpp"
#include "options.hpp"
#include "server_options.hpp"
#include "terminal.hpp"
#include "view.hpp"

using namespace carchase;
namespace asio = boost::asio;
using boost::system::error_code;
using Clock = std::chrono::steady_clock;

namespace {

enum class ViewKind { Lines, Terminal };

struct Settings {
  servers::ServerConfig server;
  GameConfig game;
  double speed = 1;
  ViewKind view = ViewKind::Lines;
  bool trace = false;
  bool exit_at_end = false;
};

servers::OptionSpec spec() {
  return servers::server_option_spec(
      "carchase-server",
      "The CarChase game of Chapter 9 without Unity: the JoyRide car is driven by an\n"
      "ERGO program over TCP (the Unity ErgoServer's port and protocol), chased by the\n"
      "Patrol car. The game starts when the first driver connects and ends when the\n"
      "Patrol car touches the JoyRide car's rear bumper; the result goes to stdout.",
      [](servers::OptionSpec& s) {
        s.value("--seed", "N", "the terrain and starts (default: random; the log says which)")
            .value("--rocks", "N", "how many rocks (default 14)")
            .value("--patrol", "WHO", "chaser, keyboard (the terminal view's default) or parked")
            .value("--speed", "FACTOR", "how many times faster than real time the game runs (default 1)")
            .value("--time-limit", "SECONDS", "end the game after this much game time (default: none)")
            .value("--view", "KIND", "terminal (the default on a terminal) or lines (a log on stderr)")
            .flag("--trace", "log where the cars are every game second")
            .flag("--exit-at-end", "in the terminal view, exit at the end rather than wait for q");
      });
}

// Reads the options; an error message, or nothing.
std::optional<std::string> read_settings(const servers::ParsedOptions& o, Settings& st) {
  servers::Result<servers::ServerConfig> config = servers::server_config(o);
  if (!config) return config.error();
  st.server = *config;
  if (o.has("--seed")) {
    servers::Result<std::uint64_t> v = servers::parse_seed(o.get("--seed", ""), "--seed");
    if (!v) return v.error();
    st.game.terrain.seed = *v;
  } else {
    st.game.terrain.seed = servers::random_seed() % 1000000;
  }
  if (o.has("--rocks")) {
    servers::Result<long long> n = servers::parse_integer(o.get("--rocks", ""), "--rocks", 0, 100);
    if (!n) return n.error();
    st.game.terrain.rocks = static_cast<int>(*n);
  }
  if (o.has("--speed")) {
    servers::Result<double> v = servers::parse_real(o.get("--speed", ""), "--speed", 0.1, 100);
    if (!v) return v.error();
    st.speed = *v;
  }
  if (o.has("--time-limit")) {
    servers::Result<double> v = servers::parse_real(o.get("--time-limit", ""), "--time-limit", 0, 1e6);
    if (!v) return v.error();
    st.game.time_limit = *v;
  }
  std::string view = o.get("--view", isatty(1) ? "terminal" : "lines");
  if (view == "terminal")
    st.view = ViewKind::Terminal;
  else if (view == "lines")
    st.view = ViewKind::Lines;
  else
    return "--view: expected terminal or lines, not '" + view + "'";
  if (st.view == ViewKind::Terminal) {
    int rows = 0, columns = 0;
    servers::Terminal::size(1, rows, columns);
    if (!isatty(1)) return "--view terminal needs standard output to be a terminal";
    if (rows < kMinRows || columns < kMinColumns)
      return fmt::format("the terminal ({}x{}) is smaller than the {}x{} the view needs (try --view lines)",
                         columns, rows, kMinColumns, kMinRows);
  }
  std::string patrol = o.get("--patrol", st.view == ViewKind::Terminal ? "keyboard" : "chaser");
  if (patrol == "chaser")
    st.game.patrol = PatrolDriver::Chaser;
  else if (patrol == "keyboard")
    st.game.patrol = PatrolDriver::Keyboard;
  else if (patrol == "parked")
    st.game.patrol = PatrolDriver::Parked;
  else
    return "--patrol: expected chaser, keyboard or parked, not '" + patrol + "'";
  if (st.game.patrol == PatrolDriver::Keyboard && (st.view != ViewKind::Terminal || !isatty(0)))
    return "--patrol keyboard needs the terminal view and a keyboard (standard input a terminal)";
  st.trace = o.has("--trace");
  st.exit_at_end = o.has("--exit-at-end");
  return std::nullopt;
}

// The game on one thread: frames on a timer, the driver's link, the keyboard,
// the view. Invariant: frame k of the game is due at start_ + k * period_
// (wall time), so the game keeps to its speed however the timer wakes.
class Runner {
 public:
  Runner(const Settings& st, servers::Logger& log)
      : st_(st), log_(log), game_(st.game), frame_timer_(io_), signals_(io_),
        link_(io_, st.server, log, handlers()),
        period_(std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>(kFrameSeconds / st.speed))) {}

  int run() {
    if (!link_.listen()) return 1;
    log_.info("{}; the Patrol car is {}; speed x{}", describe(game_.world().terrain()),
              patrol_text(), servers::format_real(st_.speed));
    signals_.add(SIGINT);
    signals_.add(SIGTERM);
    signals_.add(SIGWINCH);
    wait_signal();
    if (st_.view == ViewKind::Terminal) open_terminal();
    redraw();
    io_.run();
    if (term_) term_->restore();
    if (game_.started()) {
      std::fputs((game_.result_line() + "\n").c_str(), stdout);
      std::fflush(stdout);
    } else {
      log_.info("no driver came: the game never started");
    }
    return 0;
  }

 private:
  DriverLink::Handlers handlers() {
    DriverLink::Handlers h;
    h.on_connect = [this](const servers::SessionInfo& s) {
      driver_ = "driver " + std::to_string(s.number) + " connected";
      if (!game_.started()) {
        game_.start();
        log_.info("the game starts");
        start_ = Clock::now();
        schedule(0);
      }
      redraw();
    };
    h.on_line = [this](const servers::SessionInfo&, const DriverLine& d) {
      std::optional<Command> c;
      if (d.kind == DriverLine::Kind::Perform) c = d.command;
      if (!game_.queue(c)) log_.warn("too many commands waiting: dropping one");
    };
    h.on_gone = [this](const servers::SessionInfo& s, const std::string&) {
      driver_ = "waiting on " + link_.where();
      if (st_.server.once && !game_.over()) {
        log_.info("stopping after one driver (--once)");
        finish();
      } else if (!finishing_ && !game_.over()) {
        log_.info("waiting for a new driver (driver {} has gone)", s.number);
      }
      redraw();
    };
    h.can_take = [this] { return game_.wants_more(); };
    return h;
  }

  const char* patrol_text() const {
    switch (st_.game.patrol) {
      case PatrolDriver::Chaser: return "driven by the scripted chaser";
      case PatrolDriver::Keyboard: return "driven from the keyboard";
      case PatrolDriver::Parked: return "parked";
    }
    return "";
  }

  void wait_signal() {
    signals_.async_wait([this](error_code ec, int sig) {
      if (ec) return;
      if (sig == SIGWINCH) {
        redraw();
        wait_signal();
        return;
      }
      log_.info("stopping ({})", sig == SIGINT ? "interrupted" : "terminated");
      finish();
    });
  }

  void schedule(long frame) {
    frame_timer_.expires_at(start_ + period_ * frame);
    frame_timer_.async_wait([this](error_code ec) {
      if (ec || finishing_) return;
      // Catch up with the frames that are due, a bounded number at a time.
      Clock::time_point now = Clock::now();
      for (int n = 0; n < 20 && !game_.over() && start_ + period_ * game_.world().frame() <= now; ++n)
        one_frame();
      link_.resume();
      if (game_.over()) {
        end_of_game();
        return;
      }
      if (now - drawn_ > std::chrono::milliseconds(50)) redraw();
      schedule(game_.world().frame());
    });
  }

  void one_frame() {
    if (st_.game.patrol == PatrolDriver::Keyboard) game_.set_patrol_keys(keys_.controls(Clock::now()));
    FrameOutcome out = game_.step();
    const World& w = game_.world();
    if (out.performed) log_.info("{:.2f} s: JoyRide {}", w.seconds(), command_name(*out.performed));
    for (const std::string& r : out.reports) {
      log_.info("{:.2f} s: look-ahead {}", w.seconds(), r);
      link_.send(r);
    }
    if (st_.trace && w.frame() % static_cast<long>(kFramesPerSecond) == 0) {
      const Car& j = w.joyride();
      const Car& p = w.patrol();
      log_.info("{:.2f} s: JoyRide at ({:.1f}, {:.1f}) heading {:.0f} speed {:.1f}; "
                "Patrol at ({:.1f}, {:.1f}) heading {:.0f} speed {:.1f}",
                w.seconds(), j.position().x, j.position().y, j.heading(), j.speed(),
                p.position().x, p.position().y, p.heading(), p.speed());
    }
  }

  void end_of_game() {
    log_.info("{:.2f} s: {}", game_.world().seconds(),
              game_.end() == Game::End::Caught ? "the Patrol car touched the JoyRide car's rear bumper"
                                               : "the time limit was reached");
    link_.close("the game is over");
    if (term_ && !st_.exit_at_end) {
      result_shown_ = true;   // the result stays on the screen until q
      redraw();
      return;
    }
    finish();
  }

  void finish() {
    if (finishing_) return;
    finishing_ = true;
    error_code ignored;
    frame_timer_.cancel();
    signals_.cancel(ignored);
    link_.close("the game is over");
    if (keyboard_) keyboard_->cancel(ignored);
  }

  void open_terminal() {
    const bool keys = isatty(0);
    term_.emplace(1, keys ? 0 : -1);
    if (isatty(2)) log_.set_quiet(true);   // the log would scribble on the view
    if (keys) {
      keyboard_.emplace(io_, ::dup(0));
      read_keys();
    }
  }

  void read_keys() {
    keyboard_->async_read_some(asio::buffer(key_buffer_), [this](error_code ec, std::size_t n) {
      if (ec) return;
      std::vector<Key> keys;
      parser_.feed(std::string_view(key_buffer_.data(), n), keys);
      for (Key k : keys) {
        if (k == Key::Quit) {
          log_.info("quit from the keyboard");
          finish();
          return;
        }
        keys_.press(k, Clock::now());
      }
      read_keys();
    });
  }

  void redraw() {
    if (!term_) return;
    drawn_ = Clock::now();
    int rows = 0, columns = 0;
    servers::Terminal::size(1, rows, columns);
    if (rows < kMinRows || columns < kMinColumns) return;
    ViewText text;
    text.driver = driver_.empty() ? "waiting on " + link_.where() : driver_;
    if (result_shown_)
      text.help = game_.result_line() + " -- q quits";
    else if (st_.game.patrol == PatrolDriver::Keyboard)
      text.help = "arrows drive the Patrol car (up, down: throttle; left, right: turn; space: let go); q quits";
    else
      text.help = "q quits";
    term_->draw(render(game_, text, rows, columns, true));
  }

  const Settings& st_;
  servers::Logger& log_;
  asio::io_context io_;
  Game game_;
  asio::steady_timer frame_timer_;
  asio::signal_set signals_;
  DriverLink link_;
  Clock::duration period_;
  Clock::time_point start_{}, drawn_{};
  std::optional<servers::Terminal> term_;
  std::optional<asio::posix::stream_descriptor> keyboard_;
  std::array<char, 64> key_buffer_{};
  KeyParser parser_;
  PatrolKeys keys_;
  std::string driver_;
  bool finishing_ = false, result_shown_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  servers::OptionSpec s = spec();
  servers::ParsedOptions o;
  if (std::optional<int> status = servers::read_command_line(s, argc, argv, o)) return *status;
  Settings st;
  if (std::optional<std::string> bad = read_settings(o, st)) return servers::usage_error(s, *bad);
  servers::Logger log(s.program());
  log.set_quiet(o.has("--quiet"));
  std::signal(SIGPIPE, SIG_IGN);
  Runner runner(st, log);
  return runner.run();
}
