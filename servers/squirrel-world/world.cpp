// world.cpp — World, and make_world from a seed.
#include "world.hpp"

#include <algorithm>
#include <random>

namespace servers::squirrels {

Heading left_of(Heading h) { return static_cast<Heading>((static_cast<int>(h) + 3) % 4); }
Heading right_of(Heading h) { return static_cast<Heading>((static_cast<int>(h) + 1) % 4); }
int step_x(Heading h) { return h == Heading::East ? 1 : h == Heading::West ? -1 : 0; }
int step_y(Heading h) { return h == Heading::South ? 1 : h == Heading::North ? -1 : 0; }

const char* heading_name(Heading h) {
  switch (h) {
    case Heading::North: return "north";
    case Heading::East: return "east";
    case Heading::South: return "south";
    case Heading::West: return "west";
  }
  return "?";
}

World::World(int columns, int rows)
    : columns_(columns),
      rows_(rows),
      east_(static_cast<size_t>(columns * rows), 0),
      south_(static_cast<size_t>(columns * rows), 0),
      acorns_(static_cast<size_t>(columns * rows), 0) {}

bool World::blocked(Cell c, Heading h) const {
  Cell n = ahead(c, h);
  if (!inside(c) || !inside(n)) return true;
  switch (h) {
    case Heading::East: return east_[index(c)] != 0;
    case Heading::West: return east_[index(n)] != 0;
    case Heading::South: return south_[index(c)] != 0;
    case Heading::North: return south_[index(n)] != 0;
  }
  return true;
}

bool World::build(Cell c, Heading h) {
  if (blocked(c, h)) return false;
  Cell n = ahead(c, h);
  switch (h) {
    case Heading::East: east_[index(c)] = 1; break;
    case Heading::West: east_[index(n)] = 1; break;
    case Heading::South: south_[index(c)] = 1; break;
    case Heading::North: south_[index(n)] = 1; break;
  }
  return true;
}

void World::add_segment(const WallSegment& s) {
  if (s.y0 == s.y1) {   // horizontal, on line y: between rows y-1 and y
    int y = s.y0;
    if (y <= 0 || y >= rows_) return;
    for (int x = std::max(0, std::min(s.x0, s.x1)); x < std::min(columns_, std::max(s.x0, s.x1)); ++x)
      south_[index({x, y - 1})] = 1;
  } else if (s.x0 == s.x1) {   // vertical, on line x: between columns x-1 and x
    int x = s.x0;
    if (x <= 0 || x >= columns_) return;
    for (int y = std::max(0, std::min(s.y0, s.y1)); y < std::min(rows_, std::max(s.y0, s.y1)); ++y)
      east_[index({x - 1, y})] = 1;
  }
}

bool World::take_acorn(Cell c) {
  int& n = acorns_[index(c)];
  if (n == 0) return false;
  --n;
  return true;
}

int World::total_acorns() const {
  int total = 0;
  for (int n : acorns_) total += n;
  return total;
}

std::vector<std::pair<Cell, int>> World::acorn_cells() const {
  std::vector<std::pair<Cell, int>> out;
  for (int y = 0; y < rows_; ++y)
    for (int x = 0; x < columns_; ++x)
      if (int n = acorns_[index({x, y})]) out.push_back({{x, y}, n});
  return out;
}

std::vector<WallSegment> World::wall_units() const {
  std::vector<WallSegment> out;
  for (int y = 0; y < rows_; ++y)
    for (int x = 0; x < columns_; ++x) {
      if (x + 1 < columns_ && east_[index({x, y})]) out.push_back({x + 1, y, x + 1, y + 1});
      if (y + 1 < rows_ && south_[index({x, y})]) out.push_back({x, y + 1, x + 1, y + 1});
    }
  return out;
}

namespace {

// Points in doubled line coordinates (a cell's centre is odd, odd), so that
// every test below is exact integer arithmetic.
struct Point {
  long x, y;
};

long cross(Point o, Point a, Point b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }
int sign(long v) { return (v > 0) - (v < 0); }
bool within(Point p, Point a, Point b) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// Whether the closed segments ab and cd have a point in common.
bool touch(Point a, Point b, Point c, Point d) {
  int d1 = sign(cross(c, d, a)), d2 = sign(cross(c, d, b));
  int d3 = sign(cross(a, b, c)), d4 = sign(cross(a, b, d));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && within(a, c, d)) || (d2 == 0 && within(b, c, d)) ||
         (d3 == 0 && within(c, a, b)) || (d4 == 0 && within(d, a, b));
}

}  // namespace

bool World::clear_line(Cell a, Cell b) const {
  Point pa{2L * a.x + 1, 2L * a.y + 1}, pb{2L * b.x + 1, 2L * b.y + 1};
  int x_lo = std::max(0, std::min(a.x, b.x) - 1), x_hi = std::min(columns_ - 1, std::max(a.x, b.x));
  int y_lo = std::max(0, std::min(a.y, b.y) - 1), y_hi = std::min(rows_ - 1, std::max(a.y, b.y));
  for (int y = y_lo; y <= y_hi; ++y)
    for (int x = x_lo; x <= x_hi; ++x) {
      const int i = index({x, y});
      if (east_[i] && touch(pa, pb, {2L * x + 2, 2L * y}, {2L * x + 2, 2L * y + 2})) return false;
      if (south_[i] && touch(pa, pb, {2L * x, 2L * y + 2}, {2L * x + 2, 2L * y + 2})) return false;
    }
  return true;
}

namespace {

// Uniform integers from a 64-bit Mersenne Twister (whose output the C++
// standard fixes), by rejection, so a seed gives the same world everywhere.
class Dice {
 public:
  explicit Dice(std::uint64_t seed) : engine_(seed) {}
  // Uniform in 0 .. n-1 (n > 0).
  int below(int n) {
    const std::uint64_t range = static_cast<std::uint64_t>(n);
    const std::uint64_t limit = std::mt19937_64::max() - std::mt19937_64::max() % range;
    std::uint64_t v;
    do v = engine_(); while (v >= limit);
    return static_cast<int>(v % range);
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace

World make_world(std::uint64_t seed, const WorldRecipe& r, std::vector<WallSegment>* segments) {
  World w(r.columns, r.rows);
  Dice dice(seed);
  for (int i = 0; i < r.walls; ++i) {
    WallSegment s;
    if (dice.below(2) == 0) {   // horizontal
      int y = 1 + dice.below(r.rows);
      int length = 1 + dice.below(r.columns - 1);
      int x = dice.below(r.columns + 2 - length);
      s = {x, y, x + length, y};
    } else {
      int x = 1 + dice.below(r.columns);
      int length = 1 + dice.below(r.rows - 1);
      int y = dice.below(r.rows + 2 - length);
      s = {x, y, x, y + length};
    }
    w.add_segment(s);
    if (segments) segments->push_back(s);
  }
  for (int i = 0; i < r.acorns; ++i) {
    int x = dice.below(r.columns);
    int y = dice.below(r.rows);
    w.add_acorns({x, y}, 1);
  }
  return w;
}

}  // namespace servers::squirrels
