// clock.hpp — the game clock: 80 ticks a second of real time, times a speed factor.
#pragma once

#include <chrono>

namespace servers::squirrels {

// Reads the game time, in ticks (fractional, so that no rounding builds up),
// from the steady clock. Invariant: before start() it reads 0; after, it reads
// (real time since start) * kTicksPerSecond * speed.
class GameClock {
 public:
  using clock = std::chrono::steady_clock;
  static constexpr double kTicksPerSecond = 80;

  explicit GameClock(double speed) : speed_(speed) {}

  void start() {
    origin_ = clock::now();
    started_ = true;
  }
  bool started() const { return started_; }
  double speed() const { return speed_; }

  double now() const { return started_ ? ticks_between(origin_, clock::now()) : 0; }

  // The real time the clock reads `ticks` (after start()).
  clock::time_point when(double ticks) const {
    return origin_ + std::chrono::duration_cast<clock::duration>(
                         std::chrono::duration<double>(ticks / (kTicksPerSecond * speed_)));
  }

  // How long `ticks` of game time last in real time.
  std::chrono::nanoseconds real(double ticks) const {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::chrono::duration<double>(ticks / (kTicksPerSecond * speed_)));
  }

 private:
  double ticks_between(clock::time_point a, clock::time_point b) const {
    return std::chrono::duration<double>(b - a).count() * kTicksPerSecond * speed_;
  }

  double speed_;
  clock::time_point origin_{};
  bool started_ = false;
};

}  // namespace servers::squirrels
