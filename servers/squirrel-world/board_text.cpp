// board_text.cpp — render_board.
#include "board_text.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace servers::squirrels {

namespace {

const char* const kSquirrelColors[] = {"\x1b[1;31m", "\x1b[1;36m", "\x1b[1;32m", "\x1b[1;35m"};
const char* const kAcornColor = "\x1b[33m";
const char* const kUnderline = "\x1b[4m";
const char* const kReset = "\x1b[0m";

struct Cellar {   // what the grid knows about one cell
  int acorns = 0;
  int squirrel = -1;    // the first squirrel in play on it
  int squirrels = 0;
  bool east = false, south = false;
};

std::string header(const Snapshot& s, const std::string& help) {
  std::string state;
  if (!s.end.empty())
    state = s.winner ? fmt::format("game over: {} wins", *s.winner) : fmt::format("game over ({})", s.end);
  else if (!s.started)
    state = fmt::format("waiting for {} more squirrel{}", s.waiting, s.waiting == 1 ? "" : "s");
  else
    state = "playing";
  return fmt::format("Squirrel World  time {} of {}  {}  seed {}  {}  {}", s.time, s.time_limit,
                     clock_text(s), s.seed, state, help);
}

std::string squirrel_line(const Snapshot& s, int i, bool color) {
  const SquirrelView& q = s.squirrels[i];
  const int width = 20;
  int filled = std::clamp(q.percent * width / 100, 0, width);
  std::string bar = std::string(filled, '#') + std::string(width - filled, ' ');
  std::string glyph(1, heading_glyph(q.heading));
  if (color) glyph = kSquirrelColors[i % 4] + glyph + kReset;
  std::string where = q.fate == Fate::Absent ? std::string("-") : fmt::format("({} {})", q.cell.x, q.cell.y);
  return fmt::format("{} {:<6} {:<12} at {:<7} energy [{}] {:>3}%  carrying {}  eaten {}  actions {:>5}  {}",
                     glyph, q.name, fate_name(q.fate), where, bar, q.percent, q.carrying, q.eaten,
                     q.actions, q.doing);
}

}  // namespace

char heading_glyph(Heading h) {
  switch (h) {
    case Heading::North: return '^';
    case Heading::East: return '>';
    case Heading::South: return 'v';
    case Heading::West: return '<';
  }
  return '?';
}

int board_rows(int world_rows, int event_lines) { return 2 + world_rows + 4 + event_lines; }
int board_columns(int world_columns) { return 1 + 2 * world_columns; }

std::vector<std::string> render_board(const Snapshot& s, const std::vector<std::string>& events,
                                      const std::string& help, bool color) {
  const int cols = s.columns, rows = s.rows;
  std::vector<Cellar> cells(static_cast<size_t>(cols * rows));
  auto at = [&](int x, int y) -> Cellar& { return cells[static_cast<size_t>(y * cols + x)]; };
  for (const auto& [c, n] : s.acorns) at(c.x, c.y).acorns = n;
  for (const WallSegment& w : s.walls) {
    if (w.x0 == w.x1 && w.x0 > 0 && w.x0 < cols) at(w.x0 - 1, w.y0).east = true;
    if (w.y0 == w.y1 && w.y0 > 0 && w.y0 < rows) at(w.x0, w.y0 - 1).south = true;
  }
  for (int x = 0; x < cols; ++x) at(x, rows - 1).south = true;
  for (int y = 0; y < rows; ++y) at(cols - 1, y).east = true;
  for (int i = 0; i < static_cast<int>(s.squirrels.size()); ++i) {
    const SquirrelView& q = s.squirrels[i];
    if (q.fate != Fate::Playing && q.fate != Fate::Won) continue;
    Cellar& c = at(q.cell.x, q.cell.y);
    if (c.squirrels++ == 0) c.squirrel = i;
  }

  std::vector<std::string> out;
  out.push_back(header(s, help));
  out.push_back(" " + std::string(static_cast<size_t>(2 * cols - 1), '_') + " ");
  for (int y = 0; y < rows; ++y) {
    std::string line = "|";
    for (int x = 0; x < cols; ++x) {
      const Cellar& c = at(x, y);
      std::string content, style;
      if (c.squirrels > 0) {
        content = c.squirrels > 1 ? "*" : std::string(1, heading_glyph(s.squirrels[c.squirrel].heading));
        style = kSquirrelColors[c.squirrel % 4];
      } else if (c.acorns > 0) {
        content = c.acorns > 9 ? "+" : std::to_string(c.acorns);
        style = kAcornColor;
      } else {
        content = c.south ? "_" : ".";
      }
      if (color && c.south && !style.empty()) style += kUnderline;
      line += color && !style.empty() ? style + content + kReset : content;
      const bool wall_runs_on = c.south && x + 1 < cols && at(x + 1, y).south;
      line += c.east ? '|' : wall_runs_on ? '_' : ' ';
    }
    out.push_back(std::move(line));
  }
  for (int i = 0; i < static_cast<int>(s.squirrels.size()); ++i) out.push_back(squirrel_line(s, i, color));
  for (const std::string& e : events) out.push_back(e);
  return out;
}

}  // namespace servers::squirrels
