// log.hpp — the servers' log: one line per event on standard error.
#pragma once

#include <cstdio>
#include <functional>
#include <string>

#include <fmt/format.h>

namespace servers {

// Writes "PROGRAM: message" lines to stderr, flushed at once so that a log
// read by another process (a test, a terminal) is always up to date.
// Warnings, errors and notices (facts another program may wait for, such as
// the port listened on) are always written; info lines unless quiet.
class Logger {
 public:
  explicit Logger(std::string program) : program_(std::move(program)) {}

  void set_quiet(bool quiet) { quiet_ = quiet; }
  // While set, lines go to `sink` (without the program's name) instead of
  // stderr: a full-screen view that owns the terminal shows them itself.
  void set_sink(std::function<void(const std::string&)> sink) { sink_ = std::move(sink); }
  const std::string& program() const { return program_; }

  template <class... Args>
  void info(fmt::format_string<Args...> f, Args&&... args) {
    if (!quiet_) write("", fmt::format(f, std::forward<Args>(args)...));
  }
  template <class... Args>
  void notice(fmt::format_string<Args...> f, Args&&... args) {
    write("", fmt::format(f, std::forward<Args>(args)...));
  }
  template <class... Args>
  void warn(fmt::format_string<Args...> f, Args&&... args) {
    write("warning: ", fmt::format(f, std::forward<Args>(args)...));
  }
  template <class... Args>
  void error(fmt::format_string<Args...> f, Args&&... args) {
    write("error: ", fmt::format(f, std::forward<Args>(args)...));
  }

 private:
  void write(const char* level, const std::string& message) {
    if (sink_) {
      sink_(level + message);
      return;
    }
    fmt::print(stderr, "{}: {}{}\n", program_, level, message);
    std::fflush(stderr);
  }

  std::string program_;
  std::function<void(const std::string&)> sink_;
  bool quiet_ = false;
};

}  // namespace servers
