// main.cpp — elevator-server: the robot manager of Section 6.1, a simulated elevator.
//
// It reads the actions of the basic elevator, (up n), (down n) and
// (turnoff n), on standard input, as ERGO prints them, and animates them in
// the terminal: the shaft, the floor numbers, the call buttons, the moving
// car; q quits. When standard output is not a terminal (or with --lines), it
// prints one line per completed action instead.
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <deque>
#include <string>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include "elevator.hpp"
#include "elevator_input.hpp"
#include "log.hpp"
#include "options.hpp"
#include "render.hpp"
#include "terminal.hpp"

using namespace servers;

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;   // set by the signal handler only
volatile std::sig_atomic_t g_resized = 0;

extern "C" void on_stop(int sig) { g_stop_signal = sig; }
extern "C" void on_resize(int) { g_resized = 1; }

void install_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;   // no SA_RESTART: poll() returns EINTR and the loop sees the flag
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGHUP, &sa, nullptr);
  sa.sa_handler = on_resize;
  sigaction(SIGWINCH, &sa, nullptr);
}

struct Settings {
  ElevatorConfig config;
  double speed = 2.0;          // floors per second
  bool lines = false;
  bool exit_when_done = false;
};

// Reads standard input; returns how many bytes (0 at its end, -1 on error).
ssize_t read_stdin(char* buf, size_t size) {
  for (;;) {
    ssize_t n = ::read(0, buf, size);
    if (n >= 0 || errno != EINTR) return n;
    if (g_stop_signal) return -1;
  }
}

// Line mode: one line per completed action on stdout.
int run_lines(const Settings& s, Logger& log) {
  Elevator shown(s.config);
  ElevatorInput input(s.config);
  log.info("the car is at floor {}; {}", shown.floor(), shown.buttons_text());
  std::vector<ElevatorAction> actions;
  std::vector<char> buf(1 << 16);
  bool open = true;
  while (open) {
    ssize_t n = read_stdin(buf.data(), buf.size());
    if (n < 0) {
      log.error("cannot read standard input: {}", g_stop_signal ? "interrupted" : std::strerror(errno));
      return 1;
    }
    bool ok = n == 0 ? input.finish(actions) : input.feed({buf.data(), static_cast<size_t>(n)}, actions);
    for (const ElevatorAction& a : actions) {
      bool was_on = shown.buttons().count(a.floor) > 0;
      shown.apply(a);
      std::fputs((shown.completion_line(a, was_on) + "\n").c_str(), stdout);
    }
    std::fflush(stdout);
    actions.clear();
    if (!ok) {
      log.error("{}", input.error());
      return 1;
    }
    open = n > 0 && !input.complete();
  }
  if (input.actions_read() == 0) log.warn("no actions on standard input");
  return 0;
}

// Before the animation, when the keyboard is standard input: the actions are
// typed first, in the terminal's ordinary line mode.
bool read_typed_actions(ElevatorInput& input, std::deque<ElevatorAction>& queue, Logger& log) {
  fmt::print(stderr, "Type the actions, as one list like ((up 10) (down 2)), or one per line\n"
                     "ending with Ctrl-D:\n");
  std::vector<ElevatorAction> got;
  std::vector<char> buf(4096);
  for (;;) {
    ssize_t n = read_stdin(buf.data(), buf.size());
    if (n < 0) return false;
    bool ok = n == 0 ? input.finish(got) : input.feed({buf.data(), static_cast<size_t>(n)}, got);
    queue.insert(queue.end(), got.begin(), got.end());
    got.clear();
    if (!ok) {
      log.error("{}", input.error());
      return false;
    }
    if (n == 0 || input.complete()) return true;
  }
}

// Terminal mode: the animation.
int run_terminal(const Settings& s, Logger& log) {
  using clock = std::chrono::steady_clock;
  const bool stdin_tty = isatty(0);
  ElevatorInput input(s.config);
  std::deque<ElevatorAction> queue;
  if (stdin_tty && !read_typed_actions(input, queue, log)) return 1;
  if (stdin_tty && queue.empty()) {
    log.warn("no actions were typed");
    return 0;
  }
  int key_fd = stdin_tty ? 0 : ::open("/dev/tty", O_RDONLY | O_CLOEXEC);
  bool input_open = !stdin_tty;

  install_handlers();
  Terminal term(1, key_fd);
  Elevator shown(s.config);
  Frame frame;
  frame.car = shown.floor();
  frame.buttons = shown.buttons();
  frame.status = "waiting for actions on standard input";
  const std::string help = key_fd >= 0 ? "q quits" : "Ctrl-C quits";
  std::deque<Frame> frames;
  ElevatorAction current;
  clock::time_point frame_end = clock::now();
  clock::time_point exit_at{};
  bool exiting = false;
  int done = 0;
  std::vector<char> buf(1 << 16);
  bool redraw = true;

  auto start_frame = [&](clock::time_point now) {
    frame = frames.front();
    frame_end = now + std::chrono::duration_cast<clock::duration>(
                          std::chrono::duration<double>(frame.seconds));
    if (frame.completes) {
      shown.apply(current);
      ++done;
    }
    redraw = true;
  };

  for (;;) {
    if (g_stop_signal) {
      term.restore();
      log.info("stopped by a signal after {} action{}", done, done == 1 ? "" : "s");
      return 128 + g_stop_signal;
    }
    if (g_resized) {
      g_resized = 0;
      redraw = true;
    }
    clock::time_point now = clock::now();
    for (;;) {
      if (!frames.empty() && now >= frame_end) {
        frames.pop_front();
        if (!frames.empty()) start_frame(now);
        continue;
      }
      if (frames.empty() && !queue.empty()) {
        current = queue.front();
        queue.pop_front();
        std::vector<Frame> f = frames_for(shown, current, s.speed);
        frames.assign(f.begin(), f.end());
        start_frame(now);
        continue;
      }
      break;
    }
    const bool all_done = !input_open && queue.empty() && frames.empty();
    if (all_done && !exiting) {
      frame.status = fmt::format("done: {} action{}; the car is at floor {}", done,
                                 done == 1 ? "" : "s", shown.floor());
      redraw = true;
      if (key_fd < 0 || s.exit_when_done) {
        exiting = true;
        exit_at = now + std::chrono::milliseconds(static_cast<int>(1500 / s.speed) + 500);
      }
    }
    if (exiting && now >= exit_at) break;
    if (redraw) {
      term.draw(render(shown.floors(), frame, all_done && !exiting ? "q quits" : help, true));
      redraw = false;
    }

    int timeout = -1;
    if (!frames.empty())
      timeout = static_cast<int>(
          std::chrono::ceil<std::chrono::milliseconds>(frame_end - now).count());
    else if (exiting)
      timeout = static_cast<int>(
          std::chrono::ceil<std::chrono::milliseconds>(exit_at - now).count());
    pollfd fds[2];
    int nfds = 0, in_slot = -1, key_slot = -1;
    if (input_open) {
      in_slot = nfds;
      fds[nfds++] = pollfd{0, POLLIN, 0};
    }
    if (key_fd >= 0) {
      key_slot = nfds;
      fds[nfds++] = pollfd{key_fd, POLLIN, 0};
    }
    int r = ::poll(fds, static_cast<nfds_t>(nfds), timeout);
    if (r < 0) {
      if (errno == EINTR) continue;
      term.restore();
      log.error("poll failed: {}", std::strerror(errno));
      return 1;
    }
    if (in_slot >= 0 && (fds[in_slot].revents & (POLLIN | POLLHUP | POLLERR))) {
      ssize_t n = read_stdin(buf.data(), buf.size());
      if (n < 0) {
        if (g_stop_signal) continue;
        term.restore();
        log.error("cannot read standard input: {}", std::strerror(errno));
        return 1;
      }
      std::vector<ElevatorAction> got;
      bool ok = n == 0 ? input.finish(got) : input.feed({buf.data(), static_cast<size_t>(n)}, got);
      queue.insert(queue.end(), got.begin(), got.end());
      if (!ok) {
        term.restore();
        log.error("{}", input.error());
        return 1;
      }
      if (n == 0 || input.complete()) {
        input_open = false;
        if (input.actions_read() == 0) {
          term.restore();
          log.warn("no actions on standard input");
          return 0;
        }
      }
    }
    if (key_slot >= 0 && (fds[key_slot].revents & (POLLIN | POLLHUP | POLLERR))) {
      char keys[16];
      ssize_t n = ::read(key_fd, keys, sizeof keys);
      if (n <= 0 && errno != EINTR) {
        key_fd = -1;   // the keyboard is gone: finish without it
      }
      for (ssize_t i = 0; i < n; ++i) {
        if (keys[i] == 'q' || keys[i] == 'Q') {
          term.restore();
          log.info("quit after {} action{}; the car is at floor {}; {}", done,
                   done == 1 ? "" : "s", shown.floor(), shown.buttons_text());
          return 0;
        }
      }
    }
  }
  term.restore();
  log.info("{} action{} done; the car is at floor {}; {}", done, done == 1 ? "" : "s",
           shown.floor(), shown.buttons_text());
  return 0;
}

OptionSpec spec() {
  OptionSpec s("elevator-server",
               "Reads elevator actions, (up n) (down n) (turnoff n), on standard input, as one\n"
               "list or one after another, and animates them in the terminal (q quits). When\n"
               "standard output is not a terminal, prints one line per completed action.");
  s.value("--floors", "N", "how many floors the building has (default 10)")
      .value("--floor", "N", "the floor the car starts on (default 7)")
      .value("--buttons", "LIST", "the call buttons on at the start (default 3,5; \"\" for none)")
      .value("--speed", "FLOORS", "floors per second of the animation (default 2)")
      .flag("--lines", "print lines even on a terminal")
      .flag("--exit-when-done", "end the animation after the last action instead of waiting for q")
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
  Settings st;
  if (o.has("--floors")) {
    Result<long long> n = parse_integer(o.get("--floors", ""), "--floors", 2, 99);
    if (!n) return usage_error(s, n.error());
    st.config.floors = static_cast<int>(*n);
  }
  if (o.has("--floor")) {
    Result<long long> n = parse_integer(o.get("--floor", ""), "--floor", 1, st.config.floors);
    if (!n) return usage_error(s, n.error());
    st.config.start_floor = static_cast<int>(*n);
  }
  if (o.has("--buttons")) {
    Result<std::vector<int>> b = parse_int_list(o.get("--buttons", ""), "--buttons", 1, st.config.floors);
    if (!b) return usage_error(s, b.error());
    st.config.buttons = *b;
  }
  if (o.has("--speed")) {
    Result<double> v = parse_real(o.get("--speed", ""), "--speed", 0.1, 100);
    if (!v) return usage_error(s, v.error());
    st.speed = *v;
  }
  if (auto bad = check_config(st.config)) return usage_error(s, *bad);
  st.lines = o.has("--lines");
  st.exit_when_done = o.has("--exit-when-done");
  Logger log(s.program());
  log.set_quiet(o.has("--quiet"));

  if (!st.lines && isatty(1)) {
    int rows = 0, columns = 0;
    Terminal::size(1, rows, columns);
    if (rows >= render_rows(st.config.floors) && columns >= 30) return run_terminal(st, log);
    log.warn("the terminal ({} rows) is too small for {} floors ({} rows needed): printing lines",
             rows, st.config.floors, render_rows(st.config.floors));
  }
  return run_lines(st, log);
}
