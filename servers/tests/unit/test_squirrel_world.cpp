// test_squirrel_world.cpp — units of the Squirrel World's grid: walls, sight lines, seeded worlds.
#include <catch2/catch.hpp>

#include <vector>

#include "world.hpp"

using namespace servers::squirrels;

TEST_CASE("the edge of the world blocks every way out", "[squirrel-world]") {
  World w;
  CHECK(w.blocked({0, 0}, Heading::North));
  CHECK(w.blocked({0, 0}, Heading::West));
  CHECK_FALSE(w.blocked({0, 0}, Heading::East));
  CHECK_FALSE(w.blocked({0, 0}, Heading::South));
  CHECK(w.blocked({49, 29}, Heading::East));
  CHECK(w.blocked({49, 29}, Heading::South));
  CHECK_FALSE(w.blocked({49, 29}, Heading::North));
}

TEST_CASE("a built wall blocks both sides of its line, once", "[squirrel-world]") {
  World w;
  CHECK(w.build({3, 4}, Heading::East));
  CHECK(w.blocked({3, 4}, Heading::East));
  CHECK(w.blocked({4, 4}, Heading::West));
  CHECK_FALSE(w.blocked({3, 4}, Heading::North));
  CHECK_FALSE(w.build({4, 4}, Heading::West));   // already there
  CHECK_FALSE(w.build({0, 0}, Heading::North));  // the boundary
  CHECK(w.build({3, 4}, Heading::North));
  CHECK(w.blocked({3, 3}, Heading::South));
  std::vector<WallSegment> units = w.wall_units();
  REQUIRE(units.size() == 2);
  CHECK(units[0] == WallSegment{3, 4, 4, 4});   // between rows 3 and 4, under column 3
  CHECK(units[1] == WallSegment{4, 4, 4, 5});   // between columns 3 and 4, beside row 4
}

TEST_CASE("segments lie on grid lines and are clipped to the grid", "[squirrel-world]") {
  World w;
  w.add_segment({48, 5, 52, 5});   // horizontal on line 5: cells 48 and 49 of rows 4 | 5
  CHECK(w.blocked({48, 4}, Heading::South));
  CHECK(w.blocked({49, 5}, Heading::North));
  CHECK_FALSE(w.blocked({47, 4}, Heading::South));
  w.add_segment({10, 0, 10, 2});   // vertical on line 10: rows 0 and 1 of columns 9 | 10
  CHECK(w.blocked({9, 0}, Heading::East));
  CHECK(w.blocked({10, 1}, Heading::West));
  CHECK_FALSE(w.blocked({9, 2}, Heading::East));
  World b;
  b.add_segment({0, 30, 50, 30});   // on the boundary: nothing new
  b.add_segment({50, 0, 50, 30});
  CHECK(b.wall_units().empty());
}

TEST_CASE("a sight line is cut by a wall it crosses or touches", "[squirrel-world]") {
  World w;
  CHECK(w.clear_line({2, 2}, {8, 5}));
  w.build({4, 3}, Heading::East);   // a unit between (4,3) and (5,3)
  CHECK_FALSE(w.clear_line({2, 3}, {8, 3}));
  CHECK(w.clear_line({2, 2}, {8, 2}));
  CHECK(w.clear_line({5, 5}, {5, 1}));   // beside the wall, not across it
  // A diagonal through the corner where two units of one wall meet is cut.
  World v;
  v.build({0, 0}, Heading::South);
  v.build({1, 0}, Heading::South);
  CHECK_FALSE(v.clear_line({0, 0}, {1, 1}));
  CHECK(v.clear_line({3, 0}, {4, 1}));
}

TEST_CASE("acorns are counted, taken and listed", "[squirrel-world]") {
  World w;
  w.add_acorns({1, 2}, 3);
  CHECK(w.acorns({1, 2}) == 3);
  CHECK(w.take_acorn({1, 2}));
  CHECK_FALSE(w.take_acorn({0, 0}));
  CHECK(w.total_acorns() == 2);
  auto cells = w.acorn_cells();
  REQUIRE(cells.size() == 1);
  CHECK(cells[0].first == Cell{1, 2});
  CHECK(cells[0].second == 2);
}

TEST_CASE("a seed makes the same world every time, within the recipe", "[squirrel-world]") {
  std::vector<WallSegment> a, b, c;
  World one = make_world(42, {}, &a);
  World two = make_world(42, {}, &b);
  World other = make_world(43, {}, &c);
  CHECK(a == b);
  CHECK(one.acorn_cells() == two.acorn_cells());
  CHECK(one.wall_units() == two.wall_units());
  CHECK((a != c || one.acorn_cells() != other.acorn_cells()));
  CHECK(one.total_acorns() == 24);
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    std::vector<WallSegment> s;
    make_world(seed, {}, &s);
    REQUIRE(s.size() == 4);
    for (const WallSegment& w : s) {
      if (w.y0 == w.y1) {   // horizontal: y in 1..30, length 1..49, x in 0..51-length
        int length = w.x1 - w.x0;
        CHECK((w.y0 >= 1 && w.y0 <= 30));
        CHECK((length >= 1 && length <= 49));
        CHECK((w.x0 >= 0 && w.x0 <= 51 - length));
      } else {
        REQUIRE(w.x0 == w.x1);
        int length = w.y1 - w.y0;
        CHECK((w.x0 >= 1 && w.x0 <= 50));
        CHECK((length >= 1 && length <= 29));
        CHECK((w.y0 >= 0 && w.y0 <= 31 - length));
      }
    }
  }
}
