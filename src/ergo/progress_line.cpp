// progress_line.cpp — the progress line of a long search on a terminal.
#include "ergo/progress_line.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include "core/interp.hpp"
#include "ergo/bat.hpp"
#include "data/port.hpp"

namespace ergo {

namespace {

// 1234567 -> "1,234,567"
std::string grouped(uint64_t n) {
  std::string digits = std::to_string(n), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

int terminal_width() {
  struct winsize ws{};
  if (::ioctl(2, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) return ws.ws_col;
  return 80;
}

}  // namespace

ProgressLine::ProgressLine(Interp& interp, const char* who, bool wanted)
    : I(interp),
      who_(who),
      enabled_(wanted && !ergo_state(interp).progress_line_live && ::isatty(2) == 1),
      start_(Clock::now()),
      last_draw_(start_) {
  if (enabled_) ergo_state(I).progress_line_live = true;
}

ProgressLine::~ProgressLine() {
  clear();
  if (enabled_) ergo_state(I).progress_line_live = false;
}

void ProgressLine::tick(size_t depth) {
  until_tick_ = kTickSteps;
  if (!enabled_) return;
  uint64_t steps = steps_;
  const std::string& detail = detail_;
  Clock::time_point now = Clock::now();
  double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < 1.0 || now - last_draw_ < std::chrono::milliseconds(250)) return;
  last_draw_ = now;
  std::string text = std::string(who_) + ": " + grouped(steps) + " steps, depth " + std::to_string(depth);
  if (!detail.empty()) text += ", " + detail;
  text += ", " + grouped(uint64_t(double(steps) / elapsed)) + " steps/s, " + std::to_string(int64_t(elapsed)) + " s";
  // Fit in what is left of the terminal's line, so that it never wraps.
  Port& err = error_port(I);
  size_t used = std::max(err.column(), output_port(I).column());
  size_t room = size_t(terminal_width()) > used + 4 ? size_t(terminal_width()) - used - 4 : 0;
  if (text.size() > room) text.resize(room);
  // save the cursor, erase to the end of the line, draw (dim), restore the cursor
  std::string out = "\0337\033[K  \033[2m[" + text + "]\033[0m\0338";
  err.flush();
  output_port(I).flush();
  ssize_t r = ::write(2, out.data(), out.size());
  (void)r;
  shown_ = true;
}

void ProgressLine::clear() {
  if (!shown_) return;
  shown_ = false;
  ssize_t r = ::write(2, "\033[K", 3);
  (void)r;
}

}  // namespace ergo
