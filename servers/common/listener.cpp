// listener.cpp — Listener: bind, listen, accept or refuse each client.
#include "listener.hpp"

#include <array>
#include <chrono>

#include <fmt/format.h>

#include "datum.hpp"

namespace servers {

namespace asio = boost::asio;
using asio::ip::tcp;
using boost::system::error_code;

std::string endpoint_text(const tcp::endpoint& e) {
  return e.address().to_string() + ":" + std::to_string(e.port());
}

std::string refusal_line(std::string_view why) { return "(refused " + string_literal(why) + ")\n"; }

namespace {

// A refused connection: the reason is sent, the sending side shut, and what
// the client had already sent is drained (up to a second), so that closing
// does not reset the connection before the client reads the reason.
class Refused : public std::enable_shared_from_this<Refused> {
 public:
  Refused(tcp::socket socket, std::string line)
      : socket_(std::move(socket)), timer_(socket_.get_executor()), line_(std::move(line)) {}
  void start() {
    auto self = shared_from_this();
    asio::async_write(socket_, asio::buffer(line_), [this, self](error_code ec, std::size_t) {
      error_code ignored;
      if (ec) return close();
      socket_.shutdown(tcp::socket::shutdown_send, ignored);
      timer_.expires_after(std::chrono::seconds(1));
      timer_.async_wait([this, self](error_code e) {
        if (!e) close();
      });
      drain();
    });
  }

 private:
  void drain() {
    auto self = shared_from_this();
    socket_.async_read_some(asio::buffer(buffer_), [this, self](error_code ec, std::size_t) {
      if (ec) return close();
      drain();
    });
  }
  void close() {
    error_code ignored;
    timer_.cancel();
    socket_.close(ignored);
  }
  tcp::socket socket_;
  asio::steady_timer timer_;
  std::string line_;
  std::array<char, 4096> buffer_{};
};


}  // namespace

struct Listener::State : std::enable_shared_from_this<Listener::State> {
  State(asio::io_context& io, Logger& log) : log(log), acceptor(io), retry(io) {}

  void accept() {
    auto self = shared_from_this();
    acceptor.async_accept([this, self](error_code ec, tcp::socket socket) {
      if (closed) return;
      if (ec) {
        if (ec == asio::error::operation_aborted) return;
        log.warn("accepting a connection failed: {}", ec.message());
        retry.expires_after(std::chrono::milliseconds(100));
        retry.async_wait([this, self](error_code e) {
          if (!e && !closed) accept();
        });
        return;
      }
      error_code e;
      std::string peer = endpoint_text(socket.remote_endpoint(e));
      if (e) peer = "an unknown peer";
      if (std::optional<std::string> why = refusal(peer)) {
        log.warn("refusing a connection from {}: {}", peer, *why);
        std::make_shared<Refused>(std::move(socket), refusal_line(*why))->start();
      } else {
        take(std::move(socket), peer);
      }
      if (!closed) accept();
    });
  }

  Logger& log;
  tcp::acceptor acceptor;
  asio::steady_timer retry;
  Refusal refusal;
  Take take;
  std::string where;
  bool closed = false;
};

Listener::Listener(asio::io_context& io, Logger& log) : state_(std::make_shared<State>(io, log)) {}

Listener::~Listener() { close(); }

bool Listener::open(const ServerConfig& config, const std::string& what, bool announce) {
  State& s = *state_;
  error_code ec;
  asio::ip::address address = asio::ip::make_address(config.host, ec);
  if (ec) {
    s.log.error("cannot listen on {}: not an IP address", config.host);
    return false;
  }
  tcp::endpoint at(address, config.port);
  s.acceptor.open(at.protocol(), ec);
  if (!ec) s.acceptor.set_option(tcp::acceptor::reuse_address(true), ec);
  if (!ec) s.acceptor.bind(at, ec);
  if (!ec) s.acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    std::string why = ec == asio::error::address_in_use
                          ? fmt::format("the port is already taken (is another {} running?)", what)
                          : ec.message();
    s.log.error("cannot listen on {}:{}: {}", config.host, config.port, why);
    return false;
  }
  s.where = endpoint_text(s.acceptor.local_endpoint(ec));
  if (announce) s.log.notice("listening on {}", s.where);
  return true;
}

const std::string& Listener::where() const { return state_->where; }

std::uint16_t Listener::port() const {
  error_code ec;
  tcp::endpoint e = state_->acceptor.local_endpoint(ec);
  return ec ? 0 : e.port();
}

void Listener::start(Refusal refusal, Take take) {
  state_->refusal = std::move(refusal);
  state_->take = std::move(take);
  state_->accept();
}

void Listener::close() {
  State& s = *state_;
  if (s.closed) return;
  s.closed = true;
  error_code ignored;
  s.acceptor.close(ignored);
  s.retry.cancel();
}

}  // namespace servers
