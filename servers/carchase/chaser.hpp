// chaser.hpp — the scripted Patrol driver: it chases the JoyRide car as a player at the arrow keys would.
#pragma once

#include "car.hpp"
#include "world.hpp"

namespace carchase {

// Each frame, the chaser chooses the Patrol car's arrow keys (each axis -1, 0
// or 1, as Input.GetAxis gives for keys) from what a player sees on the
// screen: it steers for a point just behind the JoyRide car's rear bumper,
// led by where the car will be on the curve it is turning along; it keeps
// the throttle on while the turn it needs fits the gap and brakes otherwise
// (so it can catch a car that stops rather than circle round it); it steers
// round the rocks and walls in its path and backs away when stuck. It has no
// randomness: the same world gives the same keys.
class Chaser {
 public:
  // How far ahead the chaser looks for obstacles, and how long it backs away.
  static constexpr double kProbe = 30;
  static constexpr int kBackOffFrames = 45;

  Controls keys(const World& world);

 private:
  double last_prey_heading_ = 0;   // the JoyRide car's heading a frame ago
  bool have_last_ = false;
  int stuck_frames_ = 0;
  int backing_frames_ = 0;
  double backing_turn_ = 1;
};

}  // namespace carchase
