// world.hpp — the CarChase world: the terrain, the two cars, collisions, the sensor, the bumper.
#pragma once

#include <set>
#include <vector>

#include "car.hpp"
#include "protocol.hpp"
#include "terrain.hpp"

namespace carchase {

// The JoyRide car's look-ahead sensor (the book's LookAheadScript): a trigger
// box in front of the car, kWidth wide and kReach long from the front of the
// body. When something (a rock, a wall, the Patrol car) comes to touch it, it
// reports the distance from the look-ahead point, the middle of the car's
// front, to the closest point of that thing; when the thing no longer
// touches it, it reports 0. Invariant: inside_ holds the ids of what touched
// the box at the end of the last frame (the Patrol car is kPatrolId).
class LookAhead {
 public:
  static constexpr double kWidth = 8;
  static constexpr double kReach = 50;
  static constexpr int kPatrolId = -1;
  // A report is never below this, so that a touching object is not taken for
  // the 0 that means "clear" (the protocol's least report).
  static constexpr double kMinReport = kMinObjectReport;

  static Box region(const Car& car);

  // The reports of this frame, in order: first 0 for each thing that left,
  // then the distance of each thing that came (in the order of their ids).
  std::vector<double> sense(const Car& joyride, const Car& patrol, const Terrain& terrain);

  const std::set<int>& inside() const { return inside_; }

 private:
  std::set<int> inside_;
};

// Invariant: frame_ counts the frames stepped; once caught() the world no
// longer changes.
class World {
 public:
  explicit World(Terrain terrain);

  const Terrain& terrain() const { return terrain_; }
  Car& joyride() { return joyride_; }
  Car& patrol() { return patrol_; }
  const Car& joyride() const { return joyride_; }
  const Car& patrol() const { return patrol_; }
  const LookAhead& look_ahead() const { return look_ahead_; }

  // One frame with the cars' current controls. Returns the look-ahead
  // reports of the frame.
  std::vector<double> step();

  long frame() const { return frame_; }
  double seconds() const { return frame_ * kFrameSeconds; }
  // The Patrol car touches the JoyRide car's rear bumper.
  bool caught() const { return caught_; }
  // How far the JoyRide car has gone.
  double joyride_distance() const { return joyride_distance_; }

 private:
  void collide(Car& car);

  Terrain terrain_;
  Car joyride_, patrol_;
  LookAhead look_ahead_;
  long frame_ = 0;
  bool caught_ = false;
  double joyride_distance_ = 0;
};

}  // namespace carchase
