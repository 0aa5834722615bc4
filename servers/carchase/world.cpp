// world.cpp — one frame of the CarChase world.
#include "world.hpp"

#include <algorithm>
#include <utility>

namespace carchase {

Box LookAhead::region(const Car& car) {
  return Box{car.front() + car.forward() * (kReach / 2), {kWidth / 2, kReach / 2}, car.heading()};
}

std::vector<double> LookAhead::sense(const Car& joyride, const Car& patrol, const Terrain& terrain) {
  const Box zone = region(joyride);
  const Vec2 eye = joyride.front();
  std::set<int> now;
  std::vector<std::pair<int, Box>> came;
  auto look = [&](int id, const Box& box) {
    if (!overlaps(zone, box)) return;
    now.insert(id);
    if (!inside_.count(id)) came.emplace_back(id, box);
  };
  look(kPatrolId, patrol.body());
  for (const Obstacle& o : terrain.obstacles) look(o.id, o.box);

  std::vector<double> reports;
  for (int id : inside_)
    if (!now.count(id)) reports.push_back(0);
  for (const auto& [id, box] : came)
    reports.push_back(std::max(kMinReport, distance(eye, closest_point(box, eye))));
  inside_ = std::move(now);
  return reports;
}

World::World(Terrain terrain)
    : terrain_(std::move(terrain)),
      joyride_(CarSpec::joyride(), terrain_.joyride_start.position, terrain_.joyride_start.heading),
      patrol_(CarSpec::patrol(), terrain_.patrol_start.position, terrain_.patrol_start.heading) {}

void World::collide(Car& car) {
  for (const Obstacle& o : terrain_.obstacles)
    if (auto c = contact(car.hull(), o.box)) car.push_out(*c);
}

std::vector<double> World::step() {
  if (caught_) return {};
  Vec2 before = joyride_.position();
  joyride_.step();
  patrol_.step();
  // Twice, so that a car in a corner between two obstacles ends clear of both.
  for (int pass = 0; pass < 2; ++pass) {
    collide(joyride_);
    collide(patrol_);
  }
  // The cars' hulls push each other apart; they share what was closing them.
  if (auto c = contact(joyride_.hull(), patrol_.hull())) {
    double closing = std::min(0.0, dot(joyride_.velocity() - patrol_.velocity(), c->normal));
    joyride_.shift(c->normal * (c->depth / 2), c->normal * (-closing / 2));
    patrol_.shift(c->normal * (-c->depth / 2), c->normal * (closing / 2));
    collide(joyride_);
    collide(patrol_);
  }
  joyride_distance_ += distance(before, joyride_.position());
  ++frame_;
  caught_ = overlaps(patrol_.body(), joyride_.rear_bumper());
  return look_ahead_.sense(joyride_, patrol_, terrain_);
}

}  // namespace carchase
