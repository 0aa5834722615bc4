// action_server.hpp — the generic action server: a TCP robot-manager skeleton.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "action.hpp"
#include "log.hpp"

namespace servers {

struct ServerConfig {
  std::string host = "127.0.0.1";   // the address to bind
  std::uint16_t port = 8123;        // 0: any free port (the log says which)
  std::size_t max_line = 64 * 1024; // longer lines are discarded and reported
  bool once = false;                // stop after the first session ends
};

// What the server does in answer to one line: after `delay` (the time the
// action takes), it sends each reply as one line.
struct Response {
  std::vector<std::string> replies;
  std::chrono::milliseconds delay{0};
};

struct SessionInfo {
  int number = 0;     // 1 for the first client, 2 for the next...
  std::string peer;   // "127.0.0.1:54321"
};

// The three steps of a session, called on the server's one thread, in order:
// initialize when a client connects, service for each action it sends (one at
// a time: the next line is read only after the previous response is sent), and
// finalize when the session ends, however it ends. Lines are only ever parsed
// as data (parse_action_line); they are never evaluated.
class ActionHandler {
 public:
  virtual ~ActionHandler() = default;
  virtual void initialize(const SessionInfo&) {}
  virtual Response service(const Action& action, const SessionInfo& session) = 0;
  // A line that is not one action (`why` says what is wrong with it), or that
  // is longer than max_line. The default logs a warning and answers nothing.
  virtual Response malformed(std::string_view why, const SessionInfo& session);
  // `how` says why the session ended: "the client closed the connection", ...
  virtual void finalize(const SessionInfo&, std::string_view /*how*/) {}

  Logger* log = nullptr;   // set by run_action_server
};

// Listens on config.host:config.port and serves one client at a time; a
// client that connects while another is served is told nothing and closed
// (the log says so). Returns the process exit status: 0 after SIGINT/SIGTERM
// or, with config.once, after the first session; 1 when the port cannot be
// bound (already taken, bad address).
int run_action_server(const ServerConfig& config, ActionHandler& handler, Logger& log);

}  // namespace servers
