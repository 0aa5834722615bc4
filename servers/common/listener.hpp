// listener.hpp — a TCP listener that admits one client at a time (the action servers, the CarChase game).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>   // before Asio, whose awaitable.hpp needs std::exchange

#include <boost/asio.hpp>

#include "action_server.hpp"
#include "log.hpp"

namespace servers {

// "127.0.0.1:8123"
std::string endpoint_text(const boost::asio::ip::tcp::endpoint& e);

// Listens on config.host:config.port on the caller's io_context and hands
// each client that connects to `take`, unless `busy` says (as "already
// serving client 1 (127.0.0.1:5555)") that another is being served: then the
// newcomer is told nothing and closed, and the log says why. A failed accept
// (out of descriptors, say) is retried a little later rather than in a spin.
// Invariant: after close(), no handler is called.
class Listener {
 public:
  using Busy = std::function<std::optional<std::string>()>;
  using Take = std::function<void(boost::asio::ip::tcp::socket, std::string peer)>;

  Listener(boost::asio::io_context& io, Logger& log) : log_(log), acceptor_(io), retry_(io) {}

  // Binds and listens; logs "listening on HOST:PORT" (a notice), or the
  // error ("the port is already taken (is another <what> running?)") and
  // returns false.
  bool open(const ServerConfig& config, const std::string& what);
  // Where it listens, once open.
  const std::string& where() const { return where_; }

  void start(Busy busy, Take take);
  void close();

 private:
  void accept();

  Logger& log_;
  boost::asio::ip::tcp::acceptor acceptor_;
  boost::asio::steady_timer retry_;
  Busy busy_;
  Take take_;
  std::string where_;
  bool closed_ = false;
};

}  // namespace servers
