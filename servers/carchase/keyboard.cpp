// keyboard.cpp — KeyParser and PatrolKeys.
#include "keyboard.hpp"

namespace carchase {

void KeyParser::feed(std::string_view bytes, std::vector<Key>& out) {
  for (char ch : bytes) {
    if (state_ == 1) {
      state_ = (ch == '[' || ch == 'O') ? 2 : 0;
      if (state_ == 2) continue;
    } else if (state_ == 2) {
      state_ = 0;
      switch (ch) {
        case 'A': out.push_back(Key::Up); break;
        case 'B': out.push_back(Key::Down); break;
        case 'C': out.push_back(Key::Right); break;
        case 'D': out.push_back(Key::Left); break;
        default:
          // Another sequence (a function key: ESC [ 1 5 ~): skip its parameters.
          if ((ch >= '0' && ch <= '9') || ch == ';') state_ = 2;
          break;
      }
      continue;
    }
    switch (ch) {
      case '\x1b': state_ = 1; break;
      case 'w': case 'W': out.push_back(Key::Up); break;
      case 's': case 'S': out.push_back(Key::Down); break;
      case 'a': case 'A': out.push_back(Key::Left); break;
      case 'd': case 'D': out.push_back(Key::Right); break;
      case ' ': out.push_back(Key::Space); break;
      case 'q': case 'Q': out.push_back(Key::Quit); break;
      default: break;
    }
  }
}

void PatrolKeys::press(Key k, Clock::time_point now) {
  switch (k) {
    case Key::Up: throttle_ = 1; break;
    case Key::Down: throttle_ = -1; break;
    case Key::Left:
    case Key::Right:
      turn_ = k == Key::Right ? 1 : -1;
      turn_until_ = now + kTurnHold;
      break;
    case Key::Space:
      throttle_ = 0;
      turn_ = 0;
      break;
    case Key::Quit: break;
  }
}

Controls PatrolKeys::controls(Clock::time_point now) const {
  Controls c;
  c.throttle = throttle_;
  c.turn = now < turn_until_ ? turn_ : 0;
  return c;
}

}  // namespace carchase
