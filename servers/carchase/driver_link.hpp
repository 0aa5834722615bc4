// driver_link.hpp — the JoyRide car's TCP server: one ERGO driver at a time, lines in, reports out.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <utility>   // before Asio, whose awaitable.hpp needs std::exchange

#include <boost/asio.hpp>

#include "action_server.hpp"
#include "listener.hpp"
#include "log.hpp"
#include "protocol.hpp"

namespace carchase {

// Listens where the Unity ErgoServer does (127.0.0.1:8123 unless told
// otherwise) and serves one driver at a time on the caller's io_context: a
// driver that connects while another drives is closed at once. The lines
// the driver sends are read by a DriverStream, and each but the blank ones
// handed to on_line; a garbage line ends the session. When a session ends,
// however it ends, on_gone is called and the next driver may connect.
// Reports are sent only to a connected driver (a report no one hears is
// dropped); a driver that lets kMaxUnsent bytes of reports pile up unread is
// dropped. While can_take() is false (the game's queue is full), lines wait
// and reading pauses until resume(): no line is lost.
class DriverLink {
 public:
  static constexpr std::size_t kMaxUnsent = 1 << 20;

  struct Handlers {
    std::function<void(const servers::SessionInfo&)> on_connect;
    std::function<void(const servers::SessionInfo&, const DriverLine&)> on_line;
    std::function<void(const servers::SessionInfo&, const std::string& how)> on_gone;
    std::function<bool()> can_take;
  };

  DriverLink(boost::asio::io_context& io, servers::ServerConfig config, servers::Logger& log,
             Handlers handlers);
  ~DriverLink();

  // Binds and starts accepting; false (logged) when the port cannot be bound.
  bool listen();
  // "127.0.0.1:8123", once listening.
  const std::string& where() const { return listener_.where(); }

  bool connected() const;
  void send(const std::string& line);
  void resume();
  // Stops accepting and ends the session in progress.
  void close(const std::string& how);

 private:
  class Session;
  void session_ended(Session* s);

  servers::ServerConfig config_;
  servers::Logger& log_;
  Handlers handlers_;
  servers::Listener listener_;
  std::shared_ptr<Session> active_;
  int sessions_ = 0;
};

}  // namespace carchase
