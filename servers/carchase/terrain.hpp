// terrain.hpp — the CarChase terrain: a square field, its boundary walls and its rocks.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geometry.hpp"

namespace carchase {

// An obstacle: one of the four walls round the field or a rock (in the Unity
// scene, a cube turned and sunk into the plane). Seen from above, a box.
struct Obstacle {
  enum class Kind { Wall, Rock };
  Kind kind = Kind::Rock;
  Box box;
  int id = 0;   // its index in Terrain::obstacles
};

// Where a car starts.
struct Placement {
  Vec2 position;
  double heading = 0;
};

// The field is the square |x|, |y| <= half_size (the Unity plane of scale
// (50, 1, 50) is 500 units across), walled in. Invariants: obstacles[i].id ==
// i; the four walls come first; no rock lies within kStartClearance of a
// car's start, and the two starts are at least kStartSeparation apart.
struct Terrain {
  static constexpr double kHalfSize = 250;
  static constexpr double kStartClearance = 30;
  static constexpr double kStartSeparation = 200;

  double half_size = kHalfSize;
  std::vector<Obstacle> obstacles;
  Placement joyride_start, patrol_start;
  std::uint64_t seed = 0;
};

struct TerrainConfig {
  std::uint64_t seed = 1;
  int rocks = 14;   // how many rocks to place
};

// The terrain of a seed: the same rocks and starts for the same seed on
// every platform (the draws come from servers::Noise).
Terrain make_terrain(const TerrainConfig& config);

// "14 rocks, seed 7": for the log.
std::string describe(const Terrain& t);

}  // namespace carchase
