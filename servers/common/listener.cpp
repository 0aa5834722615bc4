// listener.cpp — Listener: bind, listen, accept one client at a time.
#include "listener.hpp"

#include <chrono>

#include <fmt/format.h>

namespace servers {

namespace asio = boost::asio;
using asio::ip::tcp;
using boost::system::error_code;

std::string endpoint_text(const tcp::endpoint& e) {
  return e.address().to_string() + ":" + std::to_string(e.port());
}

bool Listener::open(const ServerConfig& config, const std::string& what) {
  error_code ec;
  asio::ip::address address = asio::ip::make_address(config.host, ec);
  if (ec) {
    log_.error("cannot listen on {}: not an IP address", config.host);
    return false;
  }
  tcp::endpoint at(address, config.port);
  acceptor_.open(at.protocol(), ec);
  if (!ec) acceptor_.set_option(tcp::acceptor::reuse_address(true), ec);
  if (!ec) acceptor_.bind(at, ec);
  if (!ec) acceptor_.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    std::string why = ec == asio::error::address_in_use
                          ? fmt::format("the port is already taken (is another {} running?)", what)
                          : ec.message();
    log_.error("cannot listen on {}:{}: {}", config.host, config.port, why);
    return false;
  }
  where_ = endpoint_text(acceptor_.local_endpoint(ec));
  log_.notice("listening on {}", where_);
  return true;
}

void Listener::start(Busy busy, Take take) {
  busy_ = std::move(busy);
  take_ = std::move(take);
  accept();
}

void Listener::accept() {
  acceptor_.async_accept([this](error_code ec, tcp::socket socket) {
    if (closed_) return;
    if (ec) {
      if (ec == asio::error::operation_aborted) return;
      log_.warn("accepting a connection failed: {}", ec.message());
      retry_.expires_after(std::chrono::milliseconds(100));
      retry_.async_wait([this](error_code e) {
        if (!e && !closed_) accept();
      });
      return;
    }
    error_code e;
    std::string peer = endpoint_text(socket.remote_endpoint(e));
    if (e) peer = "an unknown peer";
    if (std::optional<std::string> serving = busy_()) {
      log_.warn("refusing a connection from {}: {}", peer, *serving);
      socket.shutdown(tcp::socket::shutdown_both, e);
      socket.close(e);
    } else {
      take_(std::move(socket), peer);
    }
    accept();
  });
}

void Listener::close() {
  closed_ = true;
  error_code ignored;
  acceptor_.close(ignored);
  retry_.cancel();
}

}  // namespace servers
