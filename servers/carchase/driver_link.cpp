// driver_link.cpp — DriverLink, on Boost.Asio, on the game's one thread.
#include "driver_link.hpp"

#include <array>
#include <deque>
#include <iterator>
#include <optional>
#include <vector>


namespace carchase {

namespace asio = boost::asio;
using asio::ip::tcp;
using boost::system::error_code;

// One driver's connection. Invariants: at most one read and one write are
// pending, and no read while pending_ holds lines (so at most one read's
// lines wait); unsent_ counts the bytes queued and not yet written; end()
// runs on_gone exactly once, and after it no handler touches the link.
class DriverLink::Session : public std::enable_shared_from_this<Session> {
 public:
  Session(DriverLink& link, tcp::socket socket, servers::SessionInfo info)
      : link_(link), socket_(std::move(socket)), info_(std::move(info)),
        stream_(link.config_.max_line) {}

  const servers::SessionInfo& info() const { return info_; }

  void start() {
    error_code ec;
    socket_.set_option(tcp::no_delay(true), ec);
    read_more();
  }

  void send(const std::string& line) {
    if (ended_) return;
    unsent_ += line.size() + 1;
    if (unsent_ > kMaxUnsent) {
      end("it has not read its last megabyte of reports");
      return;
    }
    queue_.push_back(line + "\n");
    if (!writing_) write_next();
  }

  void resume() {
    if (paused_ && !ended_) {
      paused_ = false;
      serve_pending();
    }
  }

  void end(const std::string& how) {
    if (ended_) return;
    ended_ = true;
    error_code ignored;
    socket_.shutdown(tcp::socket::shutdown_both, ignored);
    socket_.close(ignored);
    link_.log_.info("driver {} ({}) is gone: {}", info_.number, info_.peer, how);
    if (link_.handlers_.on_gone) link_.handlers_.on_gone(info_, how);
    link_.session_ended(this);
  }

 private:
  void read_more() {
    auto self = shared_from_this();
    socket_.async_read_some(asio::buffer(buffer_), [this, self](error_code ec, std::size_t n) {
      if (ended_ || ec == asio::error::operation_aborted) return;
      std::vector<DriverLine> lines;
      if (n > 0) stream_.feed(buffer_.data(), n, lines);
      if (ec == asio::error::eof) {
        stream_.finish(lines);
        closed_ = "the driver closed the connection";
      } else if (ec) {
        closed_ = "the connection failed: " + ec.message();
      }
      pending_.insert(pending_.end(), std::make_move_iterator(lines.begin()),
                      std::make_move_iterator(lines.end()));
      serve_pending();
    });
  }

  // Hands on the lines read, while the game takes them; then reads more, or
  // ends the session when the driver has closed its end.
  void serve_pending() {
    while (!pending_.empty()) {
      DriverLine& d = pending_.front();
      const bool takes = d.kind == DriverLine::Kind::Perform || d.kind == DriverLine::Kind::Ignored;
      if (takes && link_.handlers_.can_take && !link_.handlers_.can_take()) {
        paused_ = true;
        return;
      }
      DriverLine line = std::move(d);
      pending_.pop_front();
      switch (line.kind) {
        case DriverLine::Kind::Blank: continue;
        case DriverLine::Kind::Garbage:
          link_.log_.warn("driver {} sent garbage ({}): closing the connection", info_.number, line.why);
          end("it sent garbage");
          return;
        case DriverLine::Kind::Ignored:
          link_.log_.warn("driver {}: ignoring {}", info_.number, line.why);
          break;
        case DriverLine::Kind::Perform: break;
      }
      if (link_.handlers_.on_line) link_.handlers_.on_line(info_, line);
      if (ended_) return;
    }
    if (closed_)
      end(*closed_);
    else
      read_more();
  }

  void write_next() {
    if (queue_.empty() || ended_) {
      writing_ = false;
      return;
    }
    writing_ = true;
    auto self = shared_from_this();
    asio::async_write(socket_, asio::buffer(queue_.front()), [this, self](error_code ec, std::size_t n) {
      if (ended_) return;
      if (ec) {
        end("could not send a report: " + ec.message());
        return;
      }
      unsent_ -= n;
      queue_.pop_front();
      write_next();
    });
  }

  DriverLink& link_;
  tcp::socket socket_;
  servers::SessionInfo info_;
  DriverStream stream_;
  std::array<char, 4096> buffer_{};
  std::deque<DriverLine> pending_;          // read, not yet handed on
  std::optional<std::string> closed_;       // how the driver's end closed, once it has
  std::deque<std::string> queue_;
  std::size_t unsent_ = 0;
  bool writing_ = false, paused_ = false, ended_ = false;
};

DriverLink::DriverLink(asio::io_context& io, servers::ServerConfig config, servers::Logger& log,
                       Handlers handlers)
    : config_(std::move(config)), log_(log), handlers_(std::move(handlers)), listener_(io, log) {}

DriverLink::~DriverLink() {
  if (std::shared_ptr<Session> s = active_) s->end("the game is closing");
}

bool DriverLink::listen() {
  if (!listener_.open(config_, "game")) return false;
  listener_.start(
      [this](const std::string&) -> std::optional<std::string> {
        if (!active_) return std::nullopt;
        return refusal_reason(active_->info().number, active_->info().peer);
      },
      [this](tcp::socket socket, std::string peer) {
        servers::SessionInfo info{++sessions_, peer};
        log_.info("driver {} connected from {}", info.number, peer);
        active_ = std::make_shared<Session>(*this, std::move(socket), info);
        if (handlers_.on_connect) handlers_.on_connect(info);
        active_->start();
      });
  return true;
}

void DriverLink::session_ended(Session* s) {
  if (active_.get() == s) active_.reset();
}

bool DriverLink::connected() const { return active_ != nullptr; }

// A copy of active_ keeps the session alive while it ends itself.
void DriverLink::send(const std::string& line) {
  if (std::shared_ptr<Session> s = active_) s->send(line);
}

void DriverLink::resume() {
  if (std::shared_ptr<Session> s = active_) s->resume();
}

void DriverLink::close(const std::string& how) {
  listener_.close();
  if (active_) {
    std::shared_ptr<Session> s = active_;
    s->end(how);
  }
}

}  // namespace carchase
