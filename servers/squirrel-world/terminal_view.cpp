// terminal_view.cpp — TerminalView.
#include "terminal_view.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include "board_text.hpp"

namespace servers::squirrels {

namespace asio = boost::asio;

TerminalView::TerminalView(asio::io_context& io, std::function<Snapshot()> source, bool color)
    : io_(io), source_(std::move(source)), color_(color), keys_(io), timer_(io) {}

TerminalView::~TerminalView() { close(); }

bool TerminalView::open(std::string& error) {
  fd_ = ::open("/dev/tty", O_RDWR | O_CLOEXEC | O_NOCTTY);
  if (fd_ < 0) {
    error = fmt::format("the terminal view needs a terminal (/dev/tty: {})", std::strerror(errno));
    return false;
  }
  // The keys are read through a second opening of the terminal: Asio makes
  // its descriptor non-blocking, which must not affect the drawing.
  int keys = ::open("/dev/tty", O_RDONLY | O_CLOEXEC | O_NOCTTY);
  terminal_ = std::make_unique<Terminal>(fd_, keys >= 0 ? keys : fd_);
  if (keys >= 0) {
    keys_.assign(keys);
    read_keys();
  }
  tick();
  return true;
}

void TerminalView::close() {
  if (!terminal_) return;
  draw();
  timer_.cancel();
  terminal_->restore();   // before its keyboard descriptor closes
  terminal_.reset();
  boost::system::error_code ignored;
  keys_.close(ignored);
  ::close(fd_);
  fd_ = -1;
}

void TerminalView::event(const std::string& line) {
  events_.push_back(line);
  while (events_.size() > kEventLines) events_.pop_front();
}

void TerminalView::draw() {
  if (!terminal_) return;
  Snapshot s = source_();
  int rows = 0, columns = 0;
  Terminal::size(fd_, rows, columns);
  const int need_rows = board_rows(s.rows, kEventLines), need_columns = board_columns(s.columns);
  if (rows > 0 && (rows < need_rows || columns < need_columns)) {
    terminal_->draw({fmt::format("The terminal is {} columns by {} rows; the Squirrel World needs {} by {}.",
                                 columns, rows, need_columns, need_rows),
                     "Enlarge it: the game goes on meanwhile.", fmt::format("time {}; {}", s.time, help_)});
    return;
  }
  std::vector<std::string> events(events_.begin(), events_.end());
  terminal_->draw(render_board(s, events, help_, color_));
}

void TerminalView::tick() {
  draw();
  timer_.expires_after(std::chrono::milliseconds(100));
  timer_.async_wait([this](boost::system::error_code ec) {
    if (!ec && terminal_) tick();
  });
}

void TerminalView::read_keys() {
  keys_.async_read_some(asio::buffer(key_buffer_), [this](boost::system::error_code ec, std::size_t n) {
    if (ec) return;   // closed, or the terminal is gone: no more keys
    for (std::size_t i = 0; i < n; ++i)
      if ((key_buffer_[i] == 'q' || key_buffer_[i] == 'Q') && on_quit) {
        asio::post(io_, on_quit);
        return;
      }
    read_keys();
  });
}

}  // namespace servers::squirrels
