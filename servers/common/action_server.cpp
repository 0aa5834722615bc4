// action_server.cpp — ActionServer and run_action_server, on Boost.Asio with one thread.
#include "action_server.hpp"

#include <array>
#include <csignal>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <utility>  // before Asio, whose C++20 parts use std::exchange

#include <boost/asio.hpp>

#include "datum.hpp"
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

}  // namespace

std::string idle_timeout_line(std::string_view why) { return "(timeout " + string_literal(why) + ")\n"; }

class Session;

struct ActionServer::Impl : std::enable_shared_from_this<ActionServer::Impl> {
  Impl(asio::io_context& io, const ServerConfig& config, ActionHandler& handler, Logger& log)
      : io(io), config(config), handler(handler), log(log), listener(io, log) {}

  void accept();
  void session_ended(const Session& s);
  void shutdown(std::string how);

  asio::io_context& io;
  const ServerConfig config;
  ActionHandler& handler;
  Logger& log;
  Listener listener;
  std::map<int, std::shared_ptr<Session>> active;   // by session number
  std::function<void()> on_stopped;
  int sessions = 0;
  bool stopping = false;
};

// One client connection. Invariants: at most one asynchronous operation
// (read, timer or write) is pending at a time; lines are served strictly in
// order; end() runs finalize exactly once.
class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(std::shared_ptr<ActionServer::Impl> server, tcp::socket socket, SessionInfo info);
  void start();
  void end(std::string how);
  void resume();
  const SessionInfo& info() const { return info_; }

 private:
  void read_more();
  void arm_idle_timer();
  void time_out();
  void serve_next();
  void respond(Response r);
  void write(std::string text, Response r);
  void finish(Response r);

  std::shared_ptr<ActionServer::Impl> server_;
  tcp::socket socket_;
  asio::steady_timer timer_;
  asio::steady_timer idle_;   // runs beside a pending read only (see arm_idle_timer)
  SessionInfo info_;
  LineSplitter splitter_;
  std::deque<LineSplitter::Line> lines_;
  std::array<char, 8192> buffer_{};
  bool eof_ = false;
  bool ended_ = false;
  bool held_ = false;   // waiting for ActionHandler::ready
  bool timing_out_ = false;   // the time-out line is being sent; reads are ignored
};

namespace {

std::string joined_lines(const std::vector<std::string>& replies) {
  std::string text;
  for (const std::string& reply : replies) {
    text += reply;
    text += '\n';
  }
  return text;
}

}  // namespace

Session::Session(std::shared_ptr<ActionServer::Impl> server, tcp::socket socket, SessionInfo info)
    : server_(std::move(server)),
      socket_(std::move(socket)),
      timer_(socket_.get_executor()),
      idle_(socket_.get_executor()),
      info_(std::move(info)),
      splitter_(server_->config.max_line) {}

void Session::start() {
  error_code ec;
  socket_.set_option(tcp::no_delay(true), ec);
  server_->handler.initialize(info_);
  if (ended_) return;
  std::string hello = joined_lines(server_->handler.greeting(info_));
  if (hello.empty())
    read_more();
  else
    write(std::move(hello), Response{});
}

void Session::read_more() {
  auto self = shared_from_this();
  arm_idle_timer();
  socket_.async_read_some(asio::buffer(buffer_), [this, self](error_code ec, std::size_t n) {
    if (ended_ || timing_out_) return;
    idle_.cancel();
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

// The idle timer is the one exception to "one operation at a time": it runs
// only while a read waits for the client, and when it fires the read's
// results are ignored from then on (timing_out_).
void Session::arm_idle_timer() {
  const auto limit = server_->config.idle_timeout;
  if (limit.count() <= 0) return;
  auto self = shared_from_this();
  idle_.expires_after(limit);
  idle_.async_wait([this, self](error_code ec) {
    if (ec || ended_ || timing_out_) return;
    time_out();
  });
}

void Session::time_out() {
  timing_out_ = true;
  const auto limit = server_->config.idle_timeout;
  std::string why = fmt::format("no line from the client for {} s", limit.count() / 1000.0);
  auto self = shared_from_this();
  auto data = std::make_shared<std::string>(idle_timeout_line(why));
  asio::async_write(socket_, asio::buffer(*data), [this, self, data, why](error_code, std::size_t) {
    end("timed out: " + why);
  });
}

void Session::serve_next() {
  ActionHandler& h = server_->handler;
  while (!ended_ && !lines_.empty()) {
    if (!h.ready(info_)) {
      held_ = true;
      return;
    }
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
    if (ended_) return;
    if (r.delay.count() <= 0 && r.replies.empty() && !r.after && !r.close_after) continue;
    respond(std::move(r));   // calls serve_next again when done
    return;
  }
  if (ended_) return;
  if (eof_) {
    end("the client closed the connection");
    return;
  }
  read_more();
}

void Session::resume() {
  if (!held_ || ended_) return;
  held_ = false;
  serve_next();
}

void Session::respond(Response r) {
  if (r.delay.count() <= 0) {
    std::string text = joined_lines(r.replies);
    if (text.empty())
      finish(std::move(r));
    else
      write(std::move(text), std::move(r));
    return;
  }
  auto self = shared_from_this();
  timer_.expires_after(r.delay);
  timer_.async_wait([this, self, r = std::move(r)](error_code ec) mutable {
    if (ended_ || ec) return;
    r.delay = std::chrono::nanoseconds(0);
    respond(std::move(r));
  });
}

// text is not empty.
void Session::write(std::string text, Response r) {
  auto self = shared_from_this();
  auto data = std::make_shared<std::string>(std::move(text));
  asio::async_write(socket_, asio::buffer(*data),
                    [this, self, data, r = std::move(r)](error_code ec, std::size_t) mutable {
                      if (ended_) return;
                      if (ec) {
                        end("could not answer the client: " + ec.message());
                        return;
                      }
                      finish(std::move(r));
                    });
}

// The replies of r are sent: its follow-ups, then the next line.
void Session::finish(Response r) {
  if (r.after) r.after();
  if (ended_) return;
  if (r.close_after) {
    end(*r.close_after);
    return;
  }
  serve_next();
}

void Session::end(std::string how) {
  if (ended_) return;
  ended_ = true;
  error_code ignored;
  timer_.cancel();
  idle_.cancel();
  socket_.shutdown(tcp::socket::shutdown_both, ignored);
  socket_.close(ignored);
  server_->handler.finalize(info_, how);
  server_->log.info("client {} ({}) is gone: {}", info_.number, info_.peer, how);
  server_->session_ended(*this);
}

void ActionServer::Impl::accept() {
  listener.start(
      [this](const std::string& peer) -> std::optional<std::string> {
        if (static_cast<int>(active.size()) >= config.max_clients) {
          const SessionInfo& first = active.begin()->second->info();
          return config.max_clients == 1
                     ? fmt::format("already serving client {} ({})", first.number, first.peer)
                     : fmt::format("already serving {} clients", active.size());
        }
        return handler.refusal(SessionInfo{sessions + 1, peer});
      },
      [this](tcp::socket socket, std::string peer) {
        SessionInfo info{++sessions, peer};
        log.info("client {} connected from {}", info.number, peer);
        auto s = std::make_shared<Session>(shared_from_this(), std::move(socket), info);
        active[info.number] = s;
        s->start();
      });
}

void ActionServer::Impl::session_ended(const Session& s) {
  auto it = active.find(s.info().number);
  if (it != active.end() && it->second.get() == &s) active.erase(it);
  if (config.once && !stopping) {
    log.info("stopping after one session (--once)");
    shutdown("the server is stopping");
  }
}

void ActionServer::Impl::shutdown(std::string how) {
  if (stopping) return;
  stopping = true;
  listener.close();
  std::map<int, std::shared_ptr<Session>> ending = active;   // end() edits `active`
  for (auto& [number, s] : ending) s->end(how);
  if (on_stopped) {
    std::function<void()> f = std::move(on_stopped);
    f();
  }
}

ActionServer::ActionServer(asio::io_context& io, const ServerConfig& config,
                           ActionHandler& handler, Logger& log)
    : impl_(std::make_shared<Impl>(io, config, handler, log)) {
  handler.log = &log;
}

ActionServer::~ActionServer() {
  impl_->on_stopped = nullptr;
  impl_->shutdown("the server is stopping");
}

bool ActionServer::listen() {
  if (!impl_->listener.open(impl_->config, "server")) return false;
  impl_->accept();
  return true;
}

std::uint16_t ActionServer::port() const { return impl_->listener.port(); }

void ActionServer::close_session(int number, std::string how) {
  auto it = impl_->active.find(number);
  if (it == impl_->active.end()) return;
  std::shared_ptr<Session> s = it->second;
  s->end(std::move(how));
}

void ActionServer::resume_all() {
  std::map<int, std::shared_ptr<Session>> waiting = impl_->active;
  for (auto& [number, s] : waiting) {
    std::weak_ptr<Session> w = s;
    asio::post(impl_->io, [w] {
      if (auto live = w.lock()) live->resume();
    });
  }
}

void ActionServer::shutdown(std::string how) { impl_->shutdown(std::move(how)); }

void ActionServer::on_stopped(std::function<void()> f) { impl_->on_stopped = std::move(f); }

int ActionServer::active_sessions() const { return static_cast<int>(impl_->active.size()); }

int run_action_server(const ServerConfig& config, ActionHandler& handler, Logger& log) {
  std::signal(SIGPIPE, SIG_IGN);   // a vanished peer is an error code, not a signal
  asio::io_context io;
  ActionServer server(io, config, handler, log);
  asio::signal_set signals(io);
  server.on_stopped([&signals] {
    error_code ignored;
    signals.cancel(ignored);
  });
  if (!server.listen()) return 1;
  signals.add(SIGINT);
  signals.add(SIGTERM);
  signals.async_wait([&](error_code e, int sig) {
    if (e) return;
    log.info("stopping ({})", sig == SIGINT ? "interrupted" : "terminated");
    server.shutdown("the server is stopping");
  });
  io.run();
  return 0;
}

}  // namespace servers
