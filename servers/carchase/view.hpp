// view.hpp — the terminal view of a game: the field seen from above and three status lines.
#pragma once

#include <string>
#include <vector>

#include "game.hpp"

namespace carchase {

// What the view says beside the world: who drives the JoyRide car, and the
// help line (or the result, once the game is over).
struct ViewText {
  std::string driver;
  std::string help;
};

// The screen for `rows` by `columns`: the field as a square map (two columns
// a row, as terminal cells are twice as tall as wide) with its walls, the
// rocks (#), the look-ahead zone (.), the JoyRide car (J) and the Patrol car
// (P), each with a mark for its heading on the cell in front; then the time
// and speeds, the driver and the last command and report, and the help.
// With `color`, ANSI colours. Needs kMinRows by kMinColumns.
std::vector<std::string> render(const Game& game, const ViewText& text, int rows, int columns,
                                bool color);

constexpr int kMinRows = 16;
constexpr int kMinColumns = 60;

}  // namespace carchase
