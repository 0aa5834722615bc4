// geometry.hpp — the flat geometry of the CarChase terrain: vectors, boxes, circles.
#pragma once

#include <optional>

namespace carchase {

// The terrain is seen from above: x grows to the east, y to the north, in the
// units of the Unity scene (a car is 4 wide and 8 long). Headings are in
// degrees, clockwise from north, as a Unity rotation about the Y axis: a
// positive turn is a turn to the right.
struct Vec2 {
  double x = 0, y = 0;

  Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  Vec2 operator*(double k) const { return {x * k, y * k}; }
  Vec2& operator+=(Vec2 o) { x += o.x; y += o.y; return *this; }
  Vec2& operator-=(Vec2 o) { x -= o.x; y -= o.y; return *this; }
};

double dot(Vec2 a, Vec2 b);
double length(Vec2 v);
double distance(Vec2 a, Vec2 b);
// The unit vector a heading points along: 0 is north (0, 1), 90 is east (1, 0).
Vec2 heading_vector(double heading_degrees);
// The heading in (-180, 180] of the direction of v (v not zero).
double heading_of(Vec2 v);
// a - b as an angle in (-180, 180]: how far to turn right from b to face a.
double angle_difference(double a, double b);

// A rectangle turned by `heading`: `half.x` is half its width (across the
// heading), `half.y` half its length (along the heading).
struct Box {
  Vec2 centre;
  Vec2 half;
  double heading = 0;

  Vec2 forward() const { return heading_vector(heading); }
  Vec2 right() const { return heading_vector(heading + 90); }
};

// The point of the box (inside or on its edge) closest to p; p itself when p
// is inside.
Vec2 closest_point(const Box& b, Vec2 p);
// Whether two boxes share a point (the separating-axis test).
bool overlaps(const Box& a, const Box& b);

struct Circle {
  Vec2 centre;
  double radius = 0;
};

// When a circle and a box overlap: the unit vector pointing from the box
// out towards the circle's centre, and how deep the circle is inside.
struct Contact {
  Vec2 normal;
  double depth = 0;
};
std::optional<Contact> contact(const Circle& c, const Box& b);
// Between two circles: the normal points from b towards a.
std::optional<Contact> contact(const Circle& a, const Circle& b);

}  // namespace carchase
