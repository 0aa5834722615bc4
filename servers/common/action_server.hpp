// action_server.hpp — the generic action server: a TCP robot-manager skeleton.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "action.hpp"
#include "log.hpp"

namespace boost::asio {
class io_context;
}

namespace servers {

struct ServerConfig {
  std::string host = "127.0.0.1";   // the address to bind
  std::uint16_t port = 8123;        // 0: any free port (the log says which)
  std::size_t max_line = 64 * 1024; // longer lines are discarded and reported
  bool once = false;                // stop after the first session ends
  int max_clients = 1;              // sessions served at once; more are refused
  // A client that sends no line for this long, while the server waits for
  // one, is told so and closed (0: wait for ever).
  std::chrono::milliseconds idle_timeout{0};
};

// The line a session's client is sent before the server ends the session
// for its silence: (timeout "why"). Like refusal_line (listener.hpp) it reads
// as Scheme data, so an ERGO program that reads it as an exogenous action
// fails naming the reason.
std::string idle_timeout_line(std::string_view why);

// What the server does in answer to one line: after `delay` (the time the
// action takes), it sends each reply as one line, then calls `after` (if set),
// then ends the session if `close_after` says why it should end.
struct Response {
  std::vector<std::string> replies;
  std::chrono::nanoseconds delay{0};
  std::function<void()> after;
  std::optional<std::string> close_after;
};

struct SessionInfo {
  int number = 0;     // 1 for the first client, 2 for the next...
  std::string peer;   // "127.0.0.1:54321"
};

// The steps of a session, called on the server's one thread, in order:
// refusal when a client connects (a reason closes it at once), initialize,
// greeting (lines sent first), service for each action it sends (one at a
// time: the next line is read only after the previous response is sent), and
// finalize when the session ends, however it ends. Before each line, ready
// is asked; while it says no, the session waits until ActionServer::resume_all.
// Lines are only ever parsed as data (parse_action_line); never evaluated.
class ActionHandler {
 public:
  virtual ~ActionHandler() = default;
  virtual std::optional<std::string> refusal(const SessionInfo&) { return std::nullopt; }
  virtual void initialize(const SessionInfo&) {}
  virtual std::vector<std::string> greeting(const SessionInfo&) { return {}; }
  virtual bool ready(const SessionInfo&) { return true; }
  virtual Response service(const Action& action, const SessionInfo& session) = 0;
  // A line that is not one action (`why` says what is wrong with it), or that
  // is longer than max_line. The default logs a warning and answers nothing.
  virtual Response malformed(std::string_view why, const SessionInfo& session);
  // `how` says why the session ended: "the client closed the connection", ...
  virtual void finalize(const SessionInfo&, std::string_view /*how*/) {}

  Logger* log = nullptr;   // set by ActionServer
};

// Listens on config.host:config.port and serves up to config.max_clients
// clients at once, each in its own session; a client that connects beyond
// that (or that the handler refuses) is sent refusal_line and closed, and the
// log says so (see Listener). With config.idle_timeout, a session whose client stays silent
// that long is sent idle_timeout_line and ended. Runs on the io_context
// it is given, which the caller runs (and may share with other work).
class ActionServer {
 public:
  ActionServer(boost::asio::io_context& io, const ServerConfig& config, ActionHandler& handler,
               Logger& log);
  ~ActionServer();
  ActionServer(const ActionServer&) = delete;
  ActionServer& operator=(const ActionServer&) = delete;

  // Binds and starts accepting; logs "listening on HOST:PORT" (a notice) or
  // why it cannot (the port is taken, a bad address), then returns false.
  bool listen();
  std::uint16_t port() const;

  // Ends one session from outside (finalize runs); no-op if it has ended.
  void close_session(int number, std::string how);
  // Sessions waiting on ActionHandler::ready look again.
  void resume_all();
  // Stops accepting and ends every session, each with `how`; idempotent.
  void shutdown(std::string how);
  // `f` is called once, at the end of the first shutdown.
  void on_stopped(std::function<void()> f);

  int active_sessions() const;

  struct Impl;   // the acceptor and the sessions (action_server.cpp)

 private:
  std::shared_ptr<Impl> impl_;
};

// A whole server on its own io_context: an ActionServer that also stops on
// SIGINT or SIGTERM. Returns the process exit status: 0 after a signal or,
// with config.once, after the first session; 1 when the port cannot be bound.
int run_action_server(const ServerConfig& config, ActionHandler& handler, Logger& log);

}  // namespace servers
