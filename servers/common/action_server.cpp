// action_server.cpp — run_action_server, on Boost.Asio with one thread.
#include "action_server.hpp"

#include <array>
#include <csignal>
#include <deque>
#include <memory>
#include <optional>

#include <boost/asio.hpp>

#include "line_splitter.hpp"
#include "listener.hpp"

namespace servers {

namespace asio = boost::asio;
using asio::ip::tcp;
using boost::system::error_code;

Response ActionHandler::malformed(std::string_view why, const SessionInfo& session) {
  if (log) log->warn("client {}: ignoring a malformed line: {}", session.number, why);
  return {};
}

namespace {

class Server;

// One client connection. Invariants: at most one asynchronous operation
// (read, timer or write) is pending at a time; lines are served strictly in
// order; end() runs finalize exactly once.
class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(Server& server, tcp::socket socket, SessionInfo info);
  void start();
  void stop(std::string_view how);   // ends the session from outside (shutdown)
  const SessionInfo& info() const { return info_; }

 private:
  void read_more();
  void serve_next();
  void respond(std::chrono::milliseconds delay, std::string text);
  void write(std::string text);
  void end(std::string how);

  Server& server_;
  tcp::socket socket_;
  asio::steady_timer timer_;
  SessionInfo info_;
  LineSplitter splitter_;
  std::deque<LineSplitter::Line> lines_;
  std::array<char, 8192> buffer_{};
  bool eof_ = false;
  bool ended_ = false;
};

class Server {
 public:
  Server(const ServerConfig& config, ActionHandler& handler, Logger& log)
      : config_(config), handler_(handler), log_(log), listener_(io_, log), signals_(io_) {}

  int run();
  void session_ended(const Session& s);

  const ServerConfig& config_;
  ActionHandler& handler_;
  Logger& log_;

 private:
  void accept();
  void shutdown();

  asio::io_context io_;
  Listener listener_;
  asio::signal_set signals_;
  std::shared_ptr<Session> active_;
  int sessions_ = 0;
  bool stopping_ = false;
};

Session::Session(Server& server, tcp::socket socket, SessionInfo info)
    : server_(server),
      socket_(std::move(socket)),
      timer_(socket_.get_executor()),
      info_(std::move(info)),
      splitter_(server.config_.max_line) {}

void Session::start() {
  error_code ec;
  socket_.set_option(tcp::no_delay(true), ec);
  server_.handler_.initialize(info_);
  read_more();
}

void Session::read_more() {
  auto self = shared_from_this();
  socket_.async_read_some(asio::buffer(buffer_), [this, self](error_code ec, std::size_t n) {
    if (ended_) return;
    std::vector<LineSplitter::Line> got;
    if (n > 0) splitter_.feed(buffer_.data(), n, got);
    for (auto& l : got) lines_.push_back(std::move(l));
    if (ec) {
      if (ec == asio::error::eof) {
        eof_ = true;
        if (auto last = splitter_.finish()) lines_.push_back(std::move(*last));
      } else if (ec == asio::error::operation_aborted) {
        return;
      } else {
        end("the connection failed: " + ec.message());
        return;
      }
    }
    serve_next();
  });
}

void Session::serve_next() {
  ActionHandler& h = server_.handler_;
  while (!ended_ && !lines_.empty()) {
    LineSplitter::Line line = std::move(lines_.front());
    lines_.pop_front();
    Response r;
    if (line.overlong) {
      r = h.malformed(fmt::format("a line of {} bytes is longer than the limit of {}",
                                  line.length, splitter_.max_line()),
                      info_);
    } else {
      ActionLine parsed = parse_action_line(line.text);
      if (parsed.kind == ActionLine::Kind::Blank) continue;
      if (parsed.kind == ActionLine::Kind::Malformed)
        r = h.malformed(fmt::format("{}: {}", string_literal(abbreviate(line.text)), parsed.error),
                        info_);
      else
        r = h.service(parsed.action, info_);
    }
    std::string text;
    for (const std::string& reply : r.replies) {
      text += reply;
      text += '\n';
    }
    if (r.delay.count() <= 0 && text.empty()) continue;
    respond(r.delay, std::move(text));   // calls serve_next again when done
    return;
  }
  if (ended_) return;
  if (eof_) {
    end("the client closed the connection");
    return;
  }
  read_more();
}

void Session::respond(std::chrono::milliseconds delay, std::string text) {
  if (delay.count() <= 0) {
    write(std::move(text));
    return;
  }
  auto self = shared_from_this();
  timer_.expires_after(delay);
  timer_.async_wait([this, self, text = std::move(text)](error_code ec) mutable {
    if (ended_ || ec) return;
    if (text.empty())
      serve_next();
    else
      write(std::move(text));
  });
}

// text is not empty.
void Session::write(std::string text) {
  auto self = shared_from_this();
  auto data = std::make_shared<std::string>(std::move(text));
  asio::async_write(socket_, asio::buffer(*data), [this, self, data](error_code ec, std::size_t) {
    if (ended_) return;
    if (ec) {
      end("could not answer the client: " + ec.message());
      return;
    }
    serve_next();
  });
}

void Session::end(std::string how) {
  if (ended_) return;
  ended_ = true;
  error_code ignored;
  timer_.cancel();
  socket_.shutdown(tcp::socket::shutdown_both, ignored);
  socket_.close(ignored);
  server_.handler_.finalize(info_, how);
  server_.log_.info("client {} ({}) is gone: {}", info_.number, info_.peer, how);
  server_.session_ended(*this);
}

void Session::stop(std::string_view how) { end(std::string(how)); }

int Server::run() {
  if (!listener_.open(config_, "server")) return 1;

  signals_.add(SIGINT);
  signals_.add(SIGTERM);
  signals_.async_wait([this](error_code e, int sig) {
    if (e) return;
    log_.info("stopping ({})", sig == SIGINT ? "interrupted" : "terminated");
    shutdown();
  });
  accept();
  io_.run();
  return 0;
}

void Server::accept() {
  listener_.start(
      [this]() -> std::optional<std::string> {
        if (!active_) return std::nullopt;
        return fmt::format("already serving client {} ({})", active_->info().number,
                           active_->info().peer);
      },
      [this](tcp::socket socket, std::string peer) {
        SessionInfo info{++sessions_, peer};
        log_.info("client {} connected from {}", info.number, peer);
        active_ = std::make_shared<Session>(*this, std::move(socket), info);
        active_->start();
      });
}

void Server::session_ended(const Session& s) {
  if (active_.get() == &s) active_.reset();
  if (config_.once && !stopping_) {
    log_.info("stopping after one session (--once)");
    shutdown();
  }
}

void Server::shutdown() {
  if (stopping_) return;
  stopping_ = true;
  error_code ignored;
  listener_.close();
  signals_.cancel(ignored);
  if (active_) {
    std::shared_ptr<Session> s = active_;
    s->stop("the server is stopping");
  }
}

}  // namespace

int run_action_server(const ServerConfig& config, ActionHandler& handler, Logger& log) {
  handler.log = &log;
  std::signal(SIGPIPE, SIG_IGN);   // a vanished peer is an error code, not a signal
  Server server(config, handler, log);
  return server.run();
}

}  // namespace servers
