// car.cpp — the physics of one frame of a car.
#include "car.hpp"

#include <algorithm>
#include <cmath>

namespace carchase {

void Car::step() {
  heading_ = angle_difference(heading_ + std::clamp(controls.turn, -1.0, 1.0) * spec_.turn_per_frame, 0);
  double throttle = std::clamp(controls.throttle, -1.0, 1.0);
  velocity_ += forward() * (throttle * spec_.force / spec_.mass * kFrameSeconds);
  velocity_ = velocity_ * std::max(0.0, 1 - spec_.drag * kFrameSeconds);
  position_ += velocity_ * kFrameSeconds;
}

void Car::push_out(const Contact& contact) {
  position_ += contact.normal * contact.depth;
  double into = dot(velocity_, contact.normal);
  if (into < 0) velocity_ -= contact.normal * into;
}

}  // namespace carchase
