// render.hpp — the elevator's animation: its frames and how each is drawn.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "elevator.hpp"

namespace servers {

// One picture of the animation, shown for `seconds`. `completes`: the action
// is done once this frame is shown (the state it shows is the state after).
struct Frame {
  int car = 1;
  std::set<int> buttons;
  int highlight = 0;     // a button being turned off, or 0
  std::string status;
  double seconds = 0;
  bool completes = false;
};

// The frames of one checked action done from state `before`, at `speed`
// floors per second: the car passes every floor on its way; a button blinks,
// then goes off. The last frame completes the action.
std::vector<Frame> frames_for(const Elevator& before, const ElevatorAction& a, double speed);

// The screen for a frame: the floor numbers, the call buttons, the shaft with
// the car, and the status and help lines. With `color`, ANSI colours (blue
// numbers, red buttons, a highlighted car); without, plain text.
std::vector<std::string> render(int floors, const Frame& f, const std::string& help, bool color);

// How many lines and columns render() needs.
int render_rows(int floors);
int render_columns();

}  // namespace servers
