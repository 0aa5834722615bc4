// listener.hpp — a TCP listener that admits clients one by one, or refuses them (the action servers, the CarChase game).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>   // before Asio, whose awaitable.hpp needs std::exchange

#include <boost/asio.hpp>

#include "action_server.hpp"
#include "log.hpp"

namespace servers {

// "127.0.0.1:8123"
std::string endpoint_text(const boost::asio::ip::tcp::endpoint& e);

// The line a refused client is sent before it is closed: (refused "why"),
// Scheme data, so that an ERGO program reading it fails naming the reason.
std::string refusal_line(std::string_view why);

// Listens on config.host:config.port on the caller's io_context. For each
// client that connects, `refusal` may give a reason ("already serving client
// 1 (127.0.0.1:5555)"): then the client is sent refusal_line and closed
// (after draining what it sent, so the reason is not lost to a reset), and
// the log says why; otherwise it goes to `take`. A failed accept (out of
// descriptors, say) is retried a little later rather than in a spin.
// Invariant: after close() (which the destructor does), neither callback is
// called again; the pending handlers hold the state they touch.
class Listener {
 public:
  using Refusal = std::function<std::optional<std::string>(const std::string& peer)>;
  using Take = std::function<void(boost::asio::ip::tcp::socket, std::string peer)>;

  Listener(boost::asio::io_context& io, Logger& log);
  ~Listener();
  Listener(const Listener&) = delete;
  Listener& operator=(const Listener&) = delete;

  // Binds and listens; logs "listening on HOST:PORT" (a notice; not when
  // `announce` is false, for a caller that says it in its own words), or the
  // error ("the port is already taken (is another <what> running?)") and
  // returns false.
  bool open(const ServerConfig& config, const std::string& what, bool announce = true);
  // Where it listens, once open: "127.0.0.1:8123", and the port alone.
  const std::string& where() const;
  std::uint16_t port() const;

  // Starts accepting (after open).
  void start(Refusal refusal, Take take);
  void close();

  struct State;

 private:
  std::shared_ptr<State> state_;
};

}  // namespace servers
