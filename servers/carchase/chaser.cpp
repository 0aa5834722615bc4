// chaser.cpp — the scripted Patrol driver.
#include "chaser.hpp"

#include <algorithm>
#include <cmath>

namespace carchase {

namespace {

// Whether a car's hull, moved to `at`, would touch an obstacle (with a margin).
bool blocked(const Terrain& terrain, Vec2 at, double margin) {
  Circle c{at, Car::kHullRadius + margin};
  for (const Obstacle& o : terrain.obstacles)
    if (contact(c, o.box)) return true;
  return false;
}

// How far the way is clear from `from` along `heading`, up to `reach`.
double clearance(const Terrain& terrain, Vec2 from, double heading, double reach) {
  Vec2 dir = heading_vector(heading);
  for (double d = 4; d <= reach; d += 4)
    if (blocked(terrain, from + dir * d, 1)) return d;
  return reach;
}

double key(double x) { return x > 0 ? 1 : x < 0 ? -1 : 0; }

// Where a car moving at `velocity` gets in `seconds` while its course turns
// `degrees_per_second`: along the chord of the arc.
Vec2 arc_displacement(Vec2 velocity, double degrees_per_second, double seconds) {
  double half = degrees_per_second * seconds / 2 * 3.14159265358979323846 / 180;
  double shrink = std::fabs(half) < 1e-6 ? 1 : std::sin(half) / half;
  double course = length(velocity) > 1e-9 ? heading_of(velocity) : 0;
  return heading_vector(course + degrees_per_second * seconds / 2) *
         (length(velocity) * seconds * shrink);
}

}  // namespace

Controls Chaser::keys(const World& world) {
  const Car& me = world.patrol();
  const Car& prey = world.joyride();
  const Terrain& terrain = world.terrain();
  Controls c;

  if (backing_frames_ > 0) {
    --backing_frames_;
    c.throttle = -1;
    c.turn = backing_turn_;
    return c;
  }

  // The target: behind the bumper, led by where the car will be when reached,
  // on the arc it is turning along.
  double prey_turn = have_last_ ? angle_difference(prey.heading(), last_prey_heading_) : 0;
  last_prey_heading_ = prey.heading();
  have_last_ = true;
  Vec2 target = prey.rear_bumper().centre - prey.forward() * 3;
  double gap = distance(target, me.position());
  double lead = std::min(1.5, gap / std::max(30.0, me.speed()));
  target += arc_displacement(prey.velocity(), prey_turn * kFramesPerSecond, lead);
  Vec2 to = target - me.position();
  double bearing = length(to) > 1e-6 ? angle_difference(heading_of(to), me.heading()) : 0;

  // Steering: for the target, unless the way ahead is blocked; then to the
  // side that is clearer.
  double want = bearing;
  double ahead = clearance(terrain, me.position(), me.heading(), kProbe);
  double target_reach = std::min(kProbe, length(to));
  if (ahead < target_reach) {
    double left = clearance(terrain, me.position(), me.heading() - 35, kProbe);
    double right = clearance(terrain, me.position(), me.heading() + 35, kProbe);
    want = right > left ? 90 : right < left ? -90 : (bearing >= 0 ? 90 : -90);
  }
  c.turn = std::fabs(want) > 2 ? key(want) : 0;

  // Throttle: fast enough to get there, slow enough that the turn it needs
  // fits in the gap (a turn at speed v has radius v / turn rate; a target
  // at distance D and bearing b needs a radius below D / (2 sin b)).
  constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180;
  double turn_rate = me.spec().turn_per_frame * kFramesPerSecond * kRadiansPerDegree;
  double off = std::fabs(bearing);
  double sine = off >= 90 ? 1 : std::max(0.05, std::sin(off * kRadiansPerDegree));
  double fitting = std::max(2.0, turn_rate * length(to) / (2 * sine));
  c.throttle = me.forward_speed() > fitting ? -1 : 1;
  if (ahead < 12 && me.forward_speed() > 15) c.throttle = -1;

  // Stuck against something with the throttle on: back away, turning.
  if (c.throttle > 0 && me.speed() < 2)
    ++stuck_frames_;
  else
    stuck_frames_ = 0;
  if (stuck_frames_ > 30) {
    stuck_frames_ = 0;
    backing_frames_ = kBackOffFrames;
    backing_turn_ = c.turn != 0 ? -c.turn : 1;
  }
  return c;
}

}  // namespace carchase
