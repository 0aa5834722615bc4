// car.hpp — a CarChase car: its body, its controls and the physics of one frame.
#pragma once

#include "geometry.hpp"

namespace carchase {

// The game advances in frames of 1/60 s of game time; the book's scripts
// give their forces and turns per frame.
constexpr double kFramesPerSecond = 60;
constexpr double kFrameSeconds = 1.0 / kFramesPerSecond;

// What a car's script asks of it each frame, as the Unity scripts do:
// `throttle` scales the forward force (1 forward, -1 backward, 0 none),
// `turn` the turn (1 right, -1 left, 0 straight). Both lie in [-1, 1].
struct Controls {
  double throttle = 0;
  double turn = 0;
};

// The constants of a car: the force of full throttle and the degrees of a
// full turn per frame (the book's JoyRide: 35 and 0.6; Patrol: 80 and 0.4),
// and the Rigidbody's mass and drag (1 and 0.75 for both).
struct CarSpec {
  double force = 35;
  double turn_per_frame = 0.6;
  double mass = 1;
  double drag = 0.75;

  static CarSpec joyride() { return {35, 0.6, 1, 0.75}; }
  static CarSpec patrol() { return {80, 0.4, 1, 0.75}; }
  // The speed full throttle tends to (force / (mass * drag)).
  double top_speed() const { return force / (mass * drag); }
};

// A car is a body of 4 by 8 seen from above. It turns on the spot, as a
// Unity transform does; its velocity keeps its own direction and only the
// force (along the heading) and the drag change it, so a fast car drifts
// through a turn. Against obstacles it is a round hull of radius kHullRadius.
class Car {
 public:
  static constexpr double kWidth = 4;
  static constexpr double kLength = 8;
  static constexpr double kHullRadius = 3;
  static constexpr double kBumperDepth = 1.5;   // the trigger behind the body

  Car(CarSpec spec, Vec2 position, double heading)
      : spec_(spec), position_(position), heading_(heading) {}

  // One frame: turn, push, drag, move (collisions are the world's business).
  void step();

  const CarSpec& spec() const { return spec_; }
  Vec2 position() const { return position_; }
  double heading() const { return heading_; }
  Vec2 velocity() const { return velocity_; }
  double speed() const { return length(velocity_); }
  Vec2 forward() const { return heading_vector(heading_); }
  // The speed along the heading (negative when the car moves backwards).
  double forward_speed() const { return dot(velocity_, forward()); }

  Controls controls;

  Box body() const { return Box{position_, {kWidth / 2, kLength / 2}, heading_}; }
  Circle hull() const { return Circle{position_, kHullRadius}; }
  // The middle of the front of the body, where the look-ahead sensor sits.
  Vec2 front() const { return position_ + forward() * (kLength / 2); }
  // The JoyRide car's rear-bumper trigger: a thin box just behind the body.
  Box rear_bumper() const {
    return Box{position_ - forward() * (kLength / 2 + kBumperDepth / 2),
               {kWidth / 2, kBumperDepth / 2}, heading_};
  }

  // Moves the car out of an obstacle by `contact` (whose normal points out of
  // the obstacle) and takes away the part of its velocity into it.
  void push_out(const Contact& contact);
  // Moves the car by `d` and adds `dv` to its velocity (collisions between the cars).
  void shift(Vec2 d, Vec2 dv) {
    position_ += d;
    velocity_ += dv;
  }

 private:
  CarSpec spec_;
  Vec2 position_;
  double heading_;
  Vec2 velocity_;
};

}  // namespace carchase
