// view.cpp — drawing a game of CarChase in a terminal.
#include "view.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace carchase {

namespace {

constexpr int kStatusRows = 3;

// The mark for a heading: one of ^ / > \ v / < \ by the nearest eighth.
char heading_mark(double heading) {
  static const char marks[8] = {'^', '/', '>', '\\', 'v', '/', '<', '\\'};
  int octant = static_cast<int>(std::lround((heading < 0 ? heading + 360 : heading) / 45.0)) % 8;
  return marks[octant];
}

struct Map {
  int rows, columns;   // inside the walls
  double half;         // the field's half size

  // The cell of a point of the field, or false when outside.
  bool cell(Vec2 p, int& r, int& c) const {
    c = static_cast<int>(std::floor((p.x + half) / (2 * half) * columns));
    r = static_cast<int>(std::floor((half - p.y) / (2 * half) * rows));
    return r >= 0 && r < rows && c >= 0 && c < columns;
  }
  Vec2 centre(int r, int c) const {
    return {-half + (c + 0.5) * (2 * half) / columns, half - (r + 0.5) * (2 * half) / rows};
  }
};

bool inside(const Box& b, Vec2 p) { return distance(closest_point(b, p), p) < 1e-9; }

std::string paint(char ch, const char* colour, bool color) {
  if (!color || !colour) return std::string(1, ch);
  return fmt::format("\x1b[{}m{}\x1b[0m", colour, ch);
}

}  // namespace

std::vector<std::string> render(const Game& game, const ViewText& text, int rows, int columns,
                                bool color) {
  const World& w = game.world();
  Map map;
  map.rows = std::max(4, rows - kStatusRows - 2);
  map.columns = std::min(columns - 2, 2 * map.rows);
  map.rows = std::min(map.rows, map.columns / 2);
  map.columns = 2 * map.rows;
  map.half = w.terrain().half_size;

  std::vector<std::string> cells(map.rows, std::string(map.columns, ' '));
  std::vector<std::vector<const char*>> colours(map.rows, std::vector<const char*>(map.columns));
  const Box zone = LookAhead::region(w.joyride());
  for (int r = 0; r < map.rows; ++r)
    for (int c = 0; c < map.columns; ++c) {
      Vec2 p = map.centre(r, c);
      for (const Obstacle& o : w.terrain().obstacles)
        if (o.kind == Obstacle::Kind::Rock && inside(o.box, p)) {
          cells[r][c] = '#';
          colours[r][c] = "90";
        }
      if (cells[r][c] == ' ' && inside(zone, p)) {
        cells[r][c] = '.';
        colours[r][c] = "33";
      }
    }
  // A car's letter on its cell, its heading mark on the next cell ahead.
  auto place = [&](const Car& car, char letter, const char* colour) {
    int r, c, ar, ac;
    if (!map.cell(car.position(), r, c)) return;
    for (double d = 1; d < 4 * map.half / map.rows; d += 1) {
      if (!map.cell(car.position() + car.forward() * d, ar, ac)) break;
      if (ar != r || ac != c) {
        cells[ar][ac] = heading_mark(car.heading());
        colours[ar][ac] = colour;
        break;
      }
    }
    cells[r][c] = letter;
    colours[r][c] = colour;
  };
  place(w.patrol(), 'P', "1;34");
  place(w.joyride(), 'J', "1;33");

  std::vector<std::string> lines;
  const std::string edge = "+" + std::string(map.columns, '-') + "+";
  lines.push_back(edge);
  for (int r = 0; r < map.rows; ++r) {
    std::string line = "|";
    for (int c = 0; c < map.columns; ++c) line += paint(cells[r][c], colours[r][c], color);
    lines.push_back(line + "|");
  }
  lines.push_back(edge);
  double gap = distance(w.patrol().position(), w.joyride().position());
  lines.push_back(fmt::format("CarChase  {:.2f} s  JoyRide {:.0f} u/s  Patrol {:.0f} u/s  gap {:.0f}",
                              w.seconds(), w.joyride().speed(), w.patrol().speed(), gap));
  std::string last = game.last_command().empty() ? "none" : game.last_command();
  std::string report = game.last_report().empty() ? "none" : game.last_report();
  lines.push_back(fmt::format("driver: {} | last: {} | report: {}", text.driver, last, report));
  lines.push_back(text.help);
  // The status lines are plain text: cut to the width, so none wraps.
  for (std::size_t i = lines.size() - kStatusRows; i < lines.size(); ++i)
    if (static_cast<int>(lines[i].size()) > columns) lines[i].resize(columns);
  return lines;
}

}  // namespace carchase
