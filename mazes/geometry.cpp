#include "mazes/geometry.hpp"

#include <algorithm>

namespace evonav::mazes {

double distance_to_segment(Vec2 p, const Segment& s) {
  const Vec2 ab = s.b - s.a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(dot(p - s.a, ab) / len2, 0.0, 1.0) : 0.0;
  return distance(p, s.a + t * ab);
}

double signed_distance_to_box(Vec2 p, const Box& b) {
  const double dx = std::max(b.lo.x - p.x, p.x - b.hi.x);
  const double dy = std::max(b.lo.y - p.y, p.y - b.hi.y);
  if (dx <= 0.0 && dy <= 0.0) return std::max(dx, dy);  // inside: distance to the nearest side, negated
  return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
}

double signed_distance_to_circle(Vec2 p, const Circle& c) { return distance(p, c.centre) - c.radius; }

}  // namespace evonav::mazes
