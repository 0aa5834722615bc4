// terminal_view.hpp — the live view in a terminal: the board redrawn ten times a second, q to quit.
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>

#include "snapshot.hpp"
#include "terminal.hpp"

namespace servers::squirrels {

// Draws on the controlling terminal (/dev/tty), so that standard output
// stays free for the result line; reads its keys there too. Invariant: the
// terminal is in raw mode on the alternate screen exactly while open.
class TerminalView {
 public:
  TerminalView(boost::asio::io_context& io, std::function<Snapshot()> source, bool color);
  ~TerminalView();

  // Takes over the terminal; false (with `error` saying why) when there is none.
  bool open(std::string& error);
  // Draws the last picture and gives the terminal back; idempotent.
  void close();

  void event(const std::string& line);   // shown under the board (the last few)
  void set_help(std::string help) { help_ = std::move(help); }
  std::function<void()> on_quit;         // q was pressed

  static constexpr int kEventLines = 2;

 private:
  void draw();
  void tick();
  void read_keys();

  boost::asio::io_context& io_;
  std::function<Snapshot()> source_;
  bool color_;
  int fd_ = -1;
  std::unique_ptr<Terminal> terminal_;
  boost::asio::posix::stream_descriptor keys_;
  boost::asio::steady_timer timer_;
  std::deque<std::string> events_;
  std::string help_ = "q quits";
  char key_buffer_[16] = {};
};

}  // namespace servers::squirrels
