// keyboard.hpp — the Patrol car at the keyboard: keys from terminal bytes, and the arrow keys' state.
#pragma once

#include <chrono>
#include <string_view>
#include <vector>

#include "car.hpp"

namespace carchase {

enum class Key { Up, Down, Left, Right, Space, Quit };

// Turns the bytes a terminal sends into keys: the arrows as ESC [ A..D or
// ESC O A..D (also w s a d), space, and q to quit; everything else is
// dropped. A sequence cut between two reads is completed by the next.
class KeyParser {
 public:
  void feed(std::string_view bytes, std::vector<Key>& out);

 private:
  int state_ = 0;   // 0: plain; 1: after ESC; 2: after ESC [ or ESC O
};

// A terminal sends key presses, never releases, so the arrows are read as a
// player at a terminal can use them: Up and Down set the throttle (forward,
// backward) until the other or space; Left and Right turn for kTurnHold
// after the last press (the terminal's key repeat keeps a held arrow
// turning); space lets go of everything.
class PatrolKeys {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::milliseconds kTurnHold{500};

  void press(Key k, Clock::time_point now);
  Controls controls(Clock::time_point now) const;

 private:
  double throttle_ = 0;
  double turn_ = 0;
  Clock::time_point turn_until_{};
};

}  // namespace carchase
