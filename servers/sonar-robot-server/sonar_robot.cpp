// sonar_robot.cpp — SonarRobot.
#include "sonar_robot.hpp"

#include <algorithm>
#include <cmath>

namespace servers {

double SonarRobot::sonar_sd(double distance) { return std::max(0.01, distance / 100.0); }

double SonarRobot::move_sd(double x) { return std::abs(x) / 10.0; }

double SonarRobot::sonar() {
  return std::max(0.0, noise_.gaussian(distance_, sonar_sd(distance_)));
}

double SonarRobot::move(double x) {
  double actual = noise_.gaussian(x, move_sd(x));
  double before = distance_;
  distance_ = std::max(0.0, distance_ - actual);
  return before - distance_;
}

}  // namespace servers
