// terminal.hpp — a full-screen terminal to draw on: raw keys, an alternate screen, redraws.
#pragma once

#include <string>
#include <vector>

#include <termios.h>

namespace servers {

// While alive: the output terminal shows an alternate screen without a
// cursor, and the keyboard (if any) is in raw mode (keys arrive one by one,
// unechoed; Ctrl-C still interrupts). The destructor, and restore(), put both
// back as they were; restore() is idempotent.
class Terminal {
 public:
  // out_fd: a terminal to draw on. key_fd: a terminal to read keys from, or -1.
  Terminal(int out_fd, int key_fd);
  ~Terminal();
  Terminal(const Terminal&) = delete;
  Terminal& operator=(const Terminal&) = delete;

  void restore();
  void draw(const std::vector<std::string>& lines);

  // The size of the output terminal (0 when unknown).
  static void size(int fd, int& rows, int& columns);

 private:
  void write_all(const std::string& s);

  int out_fd_, key_fd_;
  bool active_ = false, raw_ = false;
  termios saved_{};
};

}  // namespace servers
