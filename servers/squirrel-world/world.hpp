// world.hpp — the Squirrel World's grid: walls on the lines between cells, and acorns.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace servers::squirrels {

// Directions on the screen: north is up, towards y = 0; east is right.
enum class Heading { North, East, South, West };

Heading left_of(Heading h);
Heading right_of(Heading h);
int step_x(Heading h);   // -1, 0 or 1
int step_y(Heading h);
const char* heading_name(Heading h);   // "north", ...

struct Cell {
  int x = 0, y = 0;
  friend bool operator==(Cell a, Cell b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(Cell a, Cell b) { return !(a == b); }
};

inline Cell ahead(Cell c, Heading h) { return {c.x + step_x(h), c.y + step_y(h)}; }

// A straight piece of wall on the grid lines, from (x0,y0) to (x1,y1) in
// line coordinates: line x runs between columns x-1 and x, line y between
// rows y-1 and y; the grid's own boundary is lines 0 and columns (or rows).
struct WallSegment {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  friend bool operator==(const WallSegment& a, const WallSegment& b) {
    return a.x0 == b.x0 && a.y0 == b.y0 && a.x1 == b.x1 && a.y1 == b.y1;
  }
};

// The grid: cells (0,0) .. (columns-1, rows-1), (0,0) at the top left; a wall
// all around; walls inside, each a unit between two neighbouring cells; any
// number of acorns on each cell. Invariant: east_[i] (south_[i]) says whether
// a wall separates cell i = y * columns + x from its east (south) neighbour;
// the boundary walls are not stored (blocked() adds them).
class World {
 public:
  static constexpr int kColumns = 50;
  static constexpr int kRows = 30;

  World(int columns = kColumns, int rows = kRows);

  int columns() const { return columns_; }
  int rows() const { return rows_; }
  bool inside(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < columns_ && c.y < rows_; }

  // Whether a wall (or the edge of the world) is between c and its neighbour towards h.
  bool blocked(Cell c, Heading h) const;
  // Puts a unit of wall between c and its neighbour towards h; false when
  // that way is blocked already (or c is outside).
  bool build(Cell c, Heading h);
  // Puts a straight segment of wall (horizontal or vertical) on the grid
  // lines; the part outside the grid, or on its boundary, changes nothing.
  void add_segment(const WallSegment& s);

  int acorns(Cell c) const { return acorns_[index(c)]; }
  void add_acorns(Cell c, int n) { acorns_[index(c)] += n; }
  bool take_acorn(Cell c);   // false when there is none
  int total_acorns() const;
  // Every cell with acorns, in reading order, with how many.
  std::vector<std::pair<Cell, int>> acorn_cells() const;
  // Every unit of wall inside the grid (not the boundary), in line coordinates.
  std::vector<WallSegment> wall_units() const;

  // Whether the straight line between the centres of a and b touches no wall.
  bool clear_line(Cell a, Cell b) const;

 private:
  int index(Cell c) const { return c.y * columns_ + c.x; }

  int columns_, rows_;
  std::vector<unsigned char> east_, south_;
  std::vector<int> acorns_;
};

// The numbers of a new world (the defaults are the book's).
struct WorldRecipe {
  int columns = World::kColumns;
  int rows = World::kRows;
  int acorns = 24;
  int walls = 4;
};

// A world made from `seed`, the same on every platform: `walls` straight
// segments, each vertical or horizontal with equal chance (a horizontal one
// on line y = 1 + random(rows), of length l = 1 + random(columns - 1), from
// x = random(columns + 2 - l); a vertical one likewise, with rows and columns
// swapped), then `acorns` acorns, each on a cell drawn uniformly.
// `segments`, when given, receives the walls as drawn.
World make_world(std::uint64_t seed, const WorldRecipe& recipe = {},
                 std::vector<WallSegment>* segments = nullptr);

}  // namespace servers::squirrels
