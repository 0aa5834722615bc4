// geometry.cpp — vectors, boxes and circles of the CarChase terrain.
#include "geometry.hpp"

#include <algorithm>
#include <cmath>

namespace carchase {

namespace {

constexpr double kPi = 3.14159265358979323846;

double radians(double degrees) { return degrees * kPi / 180.0; }

// The box's corners, in order around it.
void corners(const Box& b, Vec2 out[4]) {
  Vec2 f = b.forward() * b.half.y, r = b.right() * b.half.x;
  out[0] = b.centre + f + r;
  out[1] = b.centre + f - r;
  out[2] = b.centre - f - r;
  out[3] = b.centre - f + r;
}

// Whether the projections of the two boxes on `axis` are apart.
bool separated_on(Vec2 axis, const Vec2 a[4], const Vec2 b[4]) {
  double amin = dot(a[0], axis), amax = amin, bmin = dot(b[0], axis), bmax = bmin;
  for (int i = 1; i < 4; ++i) {
    double pa = dot(a[i], axis), pb = dot(b[i], axis);
    amin = std::min(amin, pa);
    amax = std::max(amax, pa);
    bmin = std::min(bmin, pb);
    bmax = std::max(bmax, pb);
  }
  return amax < bmin || bmax < amin;
}

}  // namespace

double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
double length(Vec2 v) { return std::hypot(v.x, v.y); }
double distance(Vec2 a, Vec2 b) { return length(a - b); }

Vec2 heading_vector(double heading_degrees) {
  double r = radians(heading_degrees);
  return {std::sin(r), std::cos(r)};
}

double heading_of(Vec2 v) { return std::atan2(v.x, v.y) * 180.0 / kPi; }

double angle_difference(double a, double b) {
  double d = std::fmod(a - b, 360.0);
  if (d <= -180) d += 360;
  if (d > 180) d -= 360;
  return d;
}

Vec2 closest_point(const Box& b, Vec2 p) {
  Vec2 f = b.forward(), r = b.right(), d = p - b.centre;
  double along = std::clamp(dot(d, f), -b.half.y, b.half.y);
  double across = std::clamp(dot(d, r), -b.half.x, b.half.x);
  return b.centre + f * along + r * across;
}

bool overlaps(const Box& a, const Box& b) {
  Vec2 ca[4], cb[4];
  corners(a, ca);
  corners(b, cb);
  const Vec2 axes[4] = {a.forward(), a.right(), b.forward(), b.right()};
  for (Vec2 axis : axes)
    if (separated_on(axis, ca, cb)) return false;
  return true;
}

std::optional<Contact> contact(const Circle& c, const Box& b) {
  Vec2 near = closest_point(b, c.centre);
  Vec2 d = c.centre - near;
  double dist = length(d);
  if (dist > 1e-9) {
    if (dist >= c.radius) return std::nullopt;
    return Contact{d * (1.0 / dist), c.radius - dist};
  }
  // The centre is inside the box: leave by the nearest side.
  Vec2 f = b.forward(), r = b.right(), rel = c.centre - b.centre;
  double along = dot(rel, f), across = dot(rel, r);
  double out_along = b.half.y - std::fabs(along), out_across = b.half.x - std::fabs(across);
  if (out_along < out_across) return Contact{f * (along < 0 ? -1.0 : 1.0), out_along + c.radius};
  return Contact{r * (across < 0 ? -1.0 : 1.0), out_across + c.radius};
}

std::optional<Contact> contact(const Circle& a, const Circle& b) {
  Vec2 d = a.centre - b.centre;
  double dist = length(d), reach = a.radius + b.radius;
  if (dist >= reach) return std::nullopt;
  Vec2 normal = dist > 1e-9 ? d * (1.0 / dist) : Vec2{1, 0};
  return Contact{normal, reach - dist};
}

}  // namespace carchase
