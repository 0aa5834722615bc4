// test_carchase_world.cpp — units of the CarChase geometry, terrain, car physics, look-ahead sensor and bumper.
#include <catch2/catch.hpp>

#include <cmath>

#include "carchase/terrain.hpp"
#include "carchase/world.hpp"

using namespace carchase;


namespace {

// An empty field, the JoyRide car at `joyride` heading north, the Patrol far away.
Terrain open_field(Vec2 joyride = {0, 0}, Vec2 patrol = {200, -200}) {
  Terrain t;
  t.joyride_start = {joyride, 0};
  t.patrol_start = {patrol, 0};
  return t;
}

Obstacle rock(Vec2 centre, Vec2 half, double heading = 0) {
  Obstacle o;
  o.kind = Obstacle::Kind::Rock;
  o.box = Box{centre, half, heading};
  return o;
}

void add(Terrain& t, Obstacle o) {
  o.id = static_cast<int>(t.obstacles.size());
  t.obstacles.push_back(o);
}

}  // namespace

TEST_CASE("headings: 0 is north, 90 east; differences wrap", "[carchase][geometry]") {
  CHECK(heading_vector(0).y == Approx(1));
  CHECK(heading_vector(90).x == Approx(1));
  CHECK(heading_of({-1, 0}) == Approx(-90));
  CHECK(angle_difference(10, 350) == Approx(20));
  CHECK(angle_difference(350, 10) == Approx(-20));
  CHECK(angle_difference(180, -180) == Approx(0).margin(1e-9));
}

TEST_CASE("boxes: closest points and overlaps, turned or not", "[carchase][geometry]") {
  Box b{{0, 0}, {2, 4}, 0};
  Vec2 p = closest_point(b, {10, 0});
  CHECK(p.x == Approx(2));
  CHECK(p.y == Approx(0).margin(1e-9));
  CHECK(distance(closest_point(b, {1, 1}), Vec2{1, 1}) == Approx(0));   // inside
  Box turned{{0, 0}, {2, 4}, 90};   // now 8 wide, 4 tall
  CHECK(closest_point(turned, {10, 0}).x == Approx(4));
  CHECK(overlaps(b, Box{{3.9, 0}, {2, 2}, 0}));
  CHECK_FALSE(overlaps(b, Box{{4.1, 0}, {2, 2}, 0}));
  // A box turned 45 degrees whose bounding squares overlap but the boxes do not.
  CHECK_FALSE(overlaps(Box{{0, 0}, {1, 1}, 45}, Box{{2.2, 2.2}, {1, 1}, 45}));
  CHECK(overlaps(Box{{0, 0}, {1, 1}, 45}, Box{{1.2, 1.2}, {1, 1}, 45}));
}

TEST_CASE("circles against boxes: the way out and how deep", "[carchase][geometry]") {
  Box wall{{0, 0}, {10, 1}, 0};
  auto c = contact(Circle{{0, 3}, 3}, wall);
  REQUIRE(c);
  CHECK(c->normal.y == Approx(1));
  CHECK(c->depth == Approx(1));
  CHECK_FALSE(contact(Circle{{0, 5}, 3}, wall));
  auto inside = contact(Circle{{0, -0.5}, 3}, wall);   // centre inside: out by the nearer side
  REQUIRE(inside);
  CHECK(inside->normal.y == Approx(-1));
  CHECK(inside->depth == Approx(3.5));
}

TEST_CASE("a terrain is the same for the same seed, with clear starts", "[carchase][terrain]") {
  TerrainConfig config;
  config.seed = 7;
  Terrain a = make_terrain(config), b = make_terrain(config);
  config.seed = 8;
  Terrain c = make_terrain(config);
  REQUIRE(a.obstacles.size() == 4 + 14);
  bool same = true, differ = false;
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    same = same && a.obstacles[i].box.centre.x == b.obstacles[i].box.centre.x &&
           a.obstacles[i].box.heading == b.obstacles[i].box.heading;
    differ = differ || a.obstacles[i].box.centre.x != c.obstacles[i].box.centre.x;
    CHECK(a.obstacles[i].id == static_cast<int>(i));
  }
  CHECK(same);
  CHECK(differ);
  CHECK(distance(a.joyride_start.position, a.patrol_start.position) >= Terrain::kStartSeparation);
  for (const Obstacle& o : a.obstacles) {
    if (o.kind != Obstacle::Kind::Rock) continue;
    CHECK(distance(closest_point(o.box, a.joyride_start.position), a.joyride_start.position) >
          Terrain::kStartClearance);
    CHECK(std::fabs(o.box.centre.x) < Terrain::kHalfSize);
  }
  CHECK(describe(a) == "14 rocks, seed 7");
}

TEST_CASE("a car at full throttle tends to force / drag; a turn is its degrees a frame", "[carchase][car]") {
  Car car(CarSpec::joyride(), {0, 0}, 0);
  car.controls.throttle = 1;
  for (int i = 0; i < 60 * 20; ++i) car.step();
  CHECK(car.speed() == Approx(CarSpec::joyride().top_speed()).epsilon(0.02));
  CHECK(car.position().y > 500);
  CHECK(std::fabs(car.position().x) < 1e-6);
  car.controls.turn = 1;
  double before = car.heading();
  car.step();
  CHECK(angle_difference(car.heading(), before) == Approx(0.6));
  CHECK(CarSpec::patrol().top_speed() == Approx(80 / 0.75));
  // Without force the car slows down by the drag.
  car.controls = Controls{};
  double v = car.speed();
  car.step();
  CHECK(car.speed() == Approx(v * (1 - 0.75 / 60)));
}

TEST_CASE("a car turned on the spot drifts: its velocity keeps its direction", "[carchase][car]") {
  Car car(CarSpec::joyride(), {0, 0}, 0);
  car.controls.throttle = 1;
  for (int i = 0; i < 300; ++i) car.step();
  car.controls.turn = 1;
  for (int i = 0; i < 150; ++i) car.step();   // 90 degrees of turn
  CHECK(car.heading() == Approx(90));
  double moving = heading_of(car.velocity());
  CHECK(moving > 10);
  CHECK(moving < 85);
}

TEST_CASE("a car against a rock stops there and slides off", "[carchase][world]") {
  Terrain t = open_field();
  add(t, rock({0, 30}, {20, 5}));
  World w(t);
  w.joyride().controls.throttle = 1;
  for (int i = 0; i < 60 * 4; ++i) w.step();
  CHECK(w.joyride().position().y == Approx(30 - 5 - Car::kHullRadius).margin(0.01));
  CHECK(w.joyride().speed() < 1);
}

TEST_CASE("the look-ahead reports a rock coming into it, then 0 when it leaves", "[carchase][world]") {
  Terrain t = open_field();
  add(t, rock({0, 100}, {5, 5}));
  World w(t);
  w.joyride().controls.throttle = 1;
  std::vector<double> reports;
  double at = 0;
  for (int i = 0; i < 60 * 3 && reports.empty(); ++i) {
    reports = w.step();
    at = w.joyride().front().y;
  }
  REQUIRE(reports.size() == 1);
  // It comes in at the far end of the zone: at the reach from the front.
  CHECK(reports[0] == Approx(95 - at).margin(0.01));
  CHECK(reports[0] <= LookAhead::kReach);
  CHECK(reports[0] > LookAhead::kReach - 2);
  CHECK(w.look_ahead().inside().count(0) == 1);   // the rock, the only obstacle
  // Turn away: the rock leaves the zone.
  w.joyride().controls.throttle = 0;
  w.joyride().controls.turn = 1;
  std::vector<double> later;
  for (int i = 0; i < 60 * 3 && later.empty(); ++i) later = w.step();
  REQUIRE(later.size() == 1);
  CHECK(later[0] == 0);
  CHECK(w.look_ahead().inside().empty());
}

TEST_CASE("the look-ahead sees the Patrol car, and a touching object is not 0", "[carchase][world]") {
  Terrain t = open_field({0, 0}, {0, 8});   // the Patrol car's rear touches the JoyRide's front
  World w(t);
  std::vector<double> r = w.step();
  REQUIRE(r.size() == 1);
  CHECK(r[0] == LookAhead::kMinReport);
  CHECK(w.look_ahead().inside().count(LookAhead::kPatrolId) == 1);
}

TEST_CASE("the Patrol car touching the rear bumper ends the world; touching the front does not", "[carchase][world]") {
  {
    World w(open_field({0, 0}, {0, -30}));
    w.patrol().controls.throttle = 1;
    int frames = 0;
    while (!w.caught() && frames < 600) {
      w.step();
      ++frames;
    }
    CHECK(w.caught());
    double gap = distance(w.patrol().position(), w.joyride().position());
    CHECK(gap <= Car::kLength + Car::kBumperDepth + 0.5);
    Vec2 where = w.patrol().position();
    w.step();
    CHECK(w.patrol().position().y == where.y);   // nothing moves once caught
  }
  {
    World w(open_field({0, 0}, {0, 30}));
    w.patrol().controls.throttle = -1;   // backs into the JoyRide car's front
    for (int i = 0; i < 300; ++i) w.step();
    CHECK_FALSE(w.caught());
    CHECK(distance(w.patrol().position(), w.joyride().position()) >= 2 * Car::kHullRadius - 0.01);
  }
}
