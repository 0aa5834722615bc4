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

void Terminal::draw(const std::vector<std::string>& lines) {
  std::string s = "\x1b[H";
  for (const std::string& l : lines) {
    s += l;
    s += "\x1b[K\r\n";
  }
  s += "\x1b[J";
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
