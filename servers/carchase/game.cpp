// game.cpp — one frame of a game of CarChase, and its result.
#include "game.hpp"

#include <cmath>

#include <fmt/format.h>

namespace carchase {

Game::Game(const GameConfig& config) : config_(config), world_(make_terrain(config.terrain)) {}

bool Game::queue(std::optional<Command> c) {
  if (!wants_more()) return false;
  commands_.push_back(c);
  return true;
}

FrameOutcome Game::step() {
  FrameOutcome out;
  if (!started_ || over()) return out;
  if (!commands_.empty()) {
    out.performed = commands_.front();
    commands_.pop_front();
    if (out.performed) {
      apply(*out.performed, world_.joyride().controls);
      last_command_ = command_name(*out.performed);
    }
  }
  switch (config_.patrol) {
    case PatrolDriver::Chaser: world_.patrol().controls = chaser_.keys(world_); break;
    case PatrolDriver::Keyboard: world_.patrol().controls = patrol_keys_; break;
    case PatrolDriver::Parked: world_.patrol().controls = Controls{}; break;
  }
  for (double d : world_.step())
    out.reports.push_back(d > 0 ? object_detected_report(d) : object_gone_report());
  if (!out.reports.empty()) last_report_ = out.reports.back();
  if (world_.caught())
    end_ = End::Caught;
  else if (config_.time_limit > 0 && world_.seconds() >= config_.time_limit - 1e-9)
    end_ = End::TimeUp;
  return out;
}

std::string Game::result_line() const {
  const char* why = end_ == End::Caught    ? "the Patrol car touched its rear bumper"
                    : end_ == End::TimeUp ? "the time limit was reached"
                                          : "the game was stopped";
  return fmt::format("JoyRide survived {:.2f} s ({} frames, {} units): {}", world_.seconds(),
                     world_.frame(), std::lround(world_.joyride_distance()), why);
}

}  // namespace carchase
