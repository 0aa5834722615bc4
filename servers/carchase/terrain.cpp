// terrain.cpp — make_terrain: walls, seeded rocks and the cars' starts.
#include "terrain.hpp"

#include <fmt/format.h>

#include "noise.hpp"

namespace carchase {

namespace {

constexpr double kWallThickness = 2;

double between(servers::Noise& n, double lo, double hi) { return lo + (hi - lo) * n.uniform(); }

Obstacle wall(Vec2 centre, Vec2 half) {
  Obstacle o;
  o.kind = Obstacle::Kind::Wall;
  o.box = Box{centre, half, 0};
  return o;
}

// Whether a rock keeps clear of a start (the rock's bounding circle against
// the clearance circle).
bool clear_of(const Box& rock, Vec2 start) {
  return distance(rock.centre, start) > length(rock.half) + Terrain::kStartClearance;
}

}  // namespace

Terrain make_terrain(const TerrainConfig& config) {
  Terrain t;
  t.seed = config.seed;
  const double h = t.half_size, w = kWallThickness / 2;
  t.obstacles.push_back(wall({0, h + w}, {h + 2 * w, w}));    // north
  t.obstacles.push_back(wall({0, -h - w}, {h + 2 * w, w}));   // south
  t.obstacles.push_back(wall({h + w, 0}, {w, h + 2 * w}));    // east
  t.obstacles.push_back(wall({-h - w, 0}, {w, h + 2 * w}));   // west

  servers::Noise noise(config.seed);
  // The JoyRide car starts in the middle part of the field, the Patrol car
  // far enough from it to give it a head start.
  const double inner = h - 2 * Terrain::kStartClearance;
  t.joyride_start = {{between(noise, -inner / 2, inner / 2), between(noise, -inner / 2, inner / 2)},
                     between(noise, -180, 180)};
  do {
    t.patrol_start = {{between(noise, -inner, inner), between(noise, -inner, inner)},
                      between(noise, -180, 180)};
  } while (distance(t.patrol_start.position, t.joyride_start.position) < Terrain::kStartSeparation);

  int placed = 0;
  for (int attempt = 0; placed < config.rocks && attempt < config.rocks * 50; ++attempt) {
    Box rock;
    rock.half = {between(noise, 4, 20), between(noise, 4, 20)};
    rock.heading = between(noise, 0, 90);
    rock.centre = {between(noise, -h + 10, h - 10), between(noise, -h + 10, h - 10)};
    if (!clear_of(rock, t.joyride_start.position) || !clear_of(rock, t.patrol_start.position))
      continue;
    Obstacle o;
    o.kind = Obstacle::Kind::Rock;
    o.box = rock;
    t.obstacles.push_back(o);
    ++placed;
  }
  for (std::size_t i = 0; i < t.obstacles.size(); ++i) t.obstacles[i].id = static_cast<int>(i);
  return t;
}

std::string describe(const Terrain& t) {
  std::size_t rocks = t.obstacles.size() - 4;
  return fmt::format("{} rock{}, seed {}", rocks, rocks == 1 ? "" : "s", t.seed);
}

}  // namespace carchase
