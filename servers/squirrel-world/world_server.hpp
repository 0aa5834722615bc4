// world_server.hpp — the Squirrel World over TCP: the game, its clock and up to four clients.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>

#include "action_server.hpp"
#include "clock.hpp"
#include "game.hpp"
#include "snapshot.hpp"

namespace servers::squirrels {

// How game time passes.
//   Real:    one clock for all, 80 ticks a second of real time times the speed;
//            an answer is sent when its action's duration has passed on it.
//   Actions: each squirrel has its own clock, which only its actions move: an
//            action takes its duration, and the squirrel's next one starts
//            `pace` ticks after the answer (its time to react: ERGO rests 0.1 s
//            after each action, 8 ticks of the real clock). Answers are sent at
//            once; real time plays no part, so a game goes as fast as its
//            squirrels think, and a squirrel's game does not depend on how busy
//            the machine is. The game's time is that of the squirrel furthest
//            behind; one that reaches the time limit waits for the others.
enum class ClockKind { Real, Actions };

struct WorldSettings {
  std::uint64_t seed = 0;
  ClockKind clock = ClockKind::Real;
  double speed = 1;     // Real: a factor on the clock's 80 ticks a second
  double pace = 8;      // Actions: the ticks between an answer and the next action
  std::chrono::milliseconds idle{10000};   // Actions: no action for this long ends the game
  int players = 1;      // the clock starts when this many clients have connected
  bool trace = false;   // log every action and its answer
};

// Serves the protocol: on connection a client is sent its squirrel's name;
// then every line it sends is one action, answered after the action's
// duration on the game clock (the effect happens at the start). A client
// that disconnects or sends garbage loses its squirrel; so does one whose
// squirrel starves (its connection is closed). The game ends when a squirrel
// wins (once the winning drop is answered), at the time limit, or when no
// squirrel is left in play (with the actions clock, also when nobody has
// acted for `idle`); then every connection is closed and `on_over` is called
// with the result line.
class SquirrelWorld : public ActionHandler {
 public:
  SquirrelWorld(boost::asio::io_context& io, Game& game, const WorldSettings& settings);
  ~SquirrelWorld() override;

  // The server whose sessions this handler serves (set before it listens).
  void attach(ActionServer& server) { server_ = &server; }
  std::function<void(const std::string& result)> on_over;

  // Ends the game at once (a signal, q in the terminal view).
  void stop(const std::string& why);
  bool over() const { return !end_.empty(); }
  const std::string& end_reason() const { return end_; }
  Snapshot snapshot() const;

  std::optional<std::string> refusal(const SessionInfo& s) override;
  void initialize(const SessionInfo& s) override;
  std::vector<std::string> greeting(const SessionInfo& s) override;
  bool ready(const SessionInfo& s) override;
  Response service(const Action& a, const SessionInfo& s) override;
  Response malformed(std::string_view why, const SessionInfo& s) override;
  void finalize(const SessionInfo& s, std::string_view how) override;

 private:
  bool real() const { return settings_.clock == ClockKind::Real; }
  double time_of(int seat) const;   // the squirrel's reading of the clock
  double game_time() const;
  std::vector<double> times() const;
  void start_clock();
  void arm_expiry(int seat);
  void on_expiry(int seat);
  void watch_idle();
  void starved(int seat, Response& r);
  void close_seat(int seat, const std::string& how);
  void maybe_end();
  void end_game(const std::string& why);
  int seat_of(const SessionInfo& s) const;

  boost::asio::io_context& io_;
  Game& game_;
  WorldSettings settings_;
  GameClock clock_;
  bool started_ = false;
  std::vector<double> own_;       // Actions: each squirrel's clock
  GameClock::clock::time_point last_action_{};
  ActionServer* server_ = nullptr;
  std::map<int, int> seats_;      // session number -> seat (squirrel index)
  std::map<int, int> sessions_;   // seat -> session number, while connected
  std::vector<std::unique_ptr<boost::asio::steady_timer>> expiry_timers_;   // Real: one per seat
  boost::asio::steady_timer limit_timer_;   // Real: the time limit; Actions: the idle watch
  bool win_answered_ = false;     // the winner's drop has been answered (or cannot be)
  std::string end_;               // why the game ended; empty while it goes on
  double end_time_ = 0;
  std::vector<double> end_times_;
};

}  // namespace servers::squirrels
