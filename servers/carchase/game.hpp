// game.hpp — a game of CarChase: the world, who drives the Patrol car, the driver's commands, the end.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "chaser.hpp"
#include "protocol.hpp"
#include "world.hpp"

namespace carchase {

// Who drives the Patrol car: the scripted chaser, a player at the keyboard,
// or nobody (it stays where it is).
enum class PatrolDriver { Chaser, Keyboard, Parked };

struct GameConfig {
  TerrainConfig terrain;
  PatrolDriver patrol = PatrolDriver::Chaser;
  double time_limit = 0;   // game seconds; 0: none
};

// What one frame did: the command the JoyRide car performed (at most one a
// frame, as the Unity ErgoServer hands on one line a frame; none when the
// frame's line was one the car ignores) and the sensor's reports, as lines
// to send to the driver.
struct FrameOutcome {
  std::optional<Command> performed;
  std::vector<std::string> reports;
};

// Invariants: the clock (the world's frames) runs only between start() and
// the end; the JoyRide car keeps its controls from one driver to the next,
// as the Unity car does, and the commands of a driver that has gone are
// still performed; at most kMaxQueued commands wait (nullopt for a line the
// car ignores, which takes its frame as in the Unity game).
class Game {
 public:
  static constexpr std::size_t kMaxQueued = 64;
  enum class End { None, Caught, TimeUp };

  explicit Game(const GameConfig& config);

  // The clock starts when the first driver connects.
  void start() { started_ = true; }
  bool started() const { return started_; }

  // A command from the driver (nullopt: a line the car ignores), taken at
  // the next frames in order, one a frame; false (and dropped) when
  // kMaxQueued wait already.
  bool queue(std::optional<Command> c);
  bool wants_more() const { return commands_.size() < kMaxQueued; }

  // The Patrol car's keys, when a player drives it.
  void set_patrol_keys(Controls keys) { patrol_keys_ = keys; }

  // One frame; nothing before start() or after the end.
  FrameOutcome step();

  End end() const { return end_; }
  bool over() const { return end_ != End::None; }
  // "JoyRide survived 23.47 s (1408 frames, 812 units): the Patrol car touched its rear bumper"
  std::string result_line() const;

  const World& world() const { return world_; }
  const GameConfig& config() const { return config_; }
  // The last command performed and the last report, for the view.
  const std::string& last_command() const { return last_command_; }
  const std::string& last_report() const { return last_report_; }

 private:
  GameConfig config_;
  World world_;
  Chaser chaser_;
  Controls patrol_keys_;
  std::deque<std::optional<Command>> commands_;
  bool started_ = false;
  End end_ = End::None;
  std::string last_command_, last_report_;
};

}  // namespace carchase
