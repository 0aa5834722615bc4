// sonar_robot.hpp — the simulated robot of Section 11.3: a noisy sonar and noisy motors.
#pragma once

#include "noise.hpp"

namespace servers {

// A robot on a line facing a wall, `distance` units away (never negative).
// Its sonar reads the distance with Gaussian noise of standard deviation
// max(0.01, distance/100); a move of x units towards the wall really moves it
// x plus Gaussian noise of standard deviation |x|/10 (negative x moves away).
class SonarRobot {
 public:
  static constexpr double kStartDistance = 7.26;

  SonarRobot(Noise& noise, double start = kStartDistance) : noise_(noise), distance_(start) {}

  double distance() const { return distance_; }

  // A sonar reading; never negative.
  double sonar();
  // Moves by about x towards the wall; returns how far it really moved (less
  // than asked when the wall stops it).
  double move(double x);

  static double sonar_sd(double distance);
  static double move_sd(double x);

 private:
  Noise& noise_;
  double distance_;
};

}  // namespace servers
