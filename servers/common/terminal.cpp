// terminal.cpp — Terminal.
#include "terminal.hpp"

#include <cerrno>

#include <sys/ioctl.h>
#include <unistd.h>

namespace servers {

Terminal::Terminal(int out_fd, int key_fd) : out_fd_(out_fd), key_fd_(key_fd) {
  if (key_fd_ >= 0 && tcgetattr(key_fd_, &saved_) == 0) {
    termios raw = saved_;
    raw.c_lflag &= ~(ICANON | ECHO);
    raw.c_cc[VMIN] = 1;
    raw.c_cc[VTIME] = 0;
    raw_ = tcsetattr(key_fd_, TCSANOW, &raw) == 0;
  }
  write_all("\x1b[?1049h\x1b[?25l\x1b[2J");
  active_ = true;
}

Terminal::~Terminal() { restore(); }

void Terminal::restore() {
  if (!active_) return;
  active_ = false;
  write_all("\x1b[0m\x1b[?25h\x1b[?1049l");
  if (raw_) tcsetattr(key_fd_, TCSANOW, &saved_);
  raw_ = false;
}

// Each row is cleared before its line is written, and the rows below the
// frame after it, from the start of the next row: clearing after a line as
// wide as the terminal would erase its last character. No newline follows
// the last row of the terminal (it would scroll the first line away).
void Terminal::draw(const std::vector<std::string>& lines) {
  int rows = 0, columns = 0;
  size(out_fd_, rows, columns);
  std::string s = "\x1b[H";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i > 0) s += "\r\n";
    s += "\x1b[K";
    s += lines[i];
  }
  if (rows <= 0 || lines.size() < static_cast<std::size_t>(rows)) s += "\r\n\x1b[J";
  write_all(s);
}

void Terminal::write_all(const std::string& s) {
  const char* p = s.data();
  size_t left = s.size();
  while (left > 0) {
    ssize_t n = ::write(out_fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return;
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
}

void Terminal::size(int fd, int& rows, int& columns) {
  winsize w{};
  if (ioctl(fd, TIOCGWINSZ, &w) == 0) {
    rows = w.ws_row;
    columns = w.ws_col;
  } else {
    rows = columns = 0;
  }
}

}  // namespace servers
