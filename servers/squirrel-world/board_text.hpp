// board_text.hpp — the terminal view's picture of a game: the grid in text, and the squirrels' lines.
#pragma once

#include <string>
#include <vector>

#include "snapshot.hpp"

namespace servers::squirrels {

// The screen for a snapshot, one string per line:
//   a header (time, speed, seed, the state of the game, the help),
//   the grid: each cell two columns wide, its content then what is east of
//   it; `|` is a wall between columns; `_` marks a wall below a cell (in
//   colour, a wall under an occupied cell is an underline); `.` is an empty
//   cell, a digit the acorns on it (+ for more than 9), ^ > v < a squirrel
//   heading north, east, south or west (* for several on one cell),
//   then one line per squirrel (its energy, its load, what it is doing),
//   then the last `events`.
// With `color`, ANSI colours: each squirrel its own, acorns yellow.
std::vector<std::string> render_board(const Snapshot& s, const std::vector<std::string>& events,
                                      const std::string& help, bool color);

// How many rows and columns render_board needs for a world.
int board_rows(int world_rows, int event_lines);
int board_columns(int world_columns);

// The glyph of a heading: ^ > v <.
char heading_glyph(Heading h);

}  // namespace servers::squirrels
