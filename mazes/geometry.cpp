#include "mazes/geometry.hpp"

#include <algorithm>
#include <limits>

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

namespace {

double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

// The sign of the turn a -> b -> c: 1 left, -1 right, 0 collinear.
int turn(Vec2 a, Vec2 b, Vec2 c) {
  const double v = cross(b - a, c - a);
  return v > 0 ? 1 : v < 0 ? -1 : 0;
}

bool on_segment(Vec2 p, const Segment& s) {
  return std::min(s.a.x, s.b.x) <= p.x && p.x <= std::max(s.a.x, s.b.x) && std::min(s.a.y, s.b.y) <= p.y &&
         p.y <= std::max(s.a.y, s.b.y);
}

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

bool segments_meet(const Segment& s, const Segment& t) {
  const int d1 = turn(t.a, t.b, s.a), d2 = turn(t.a, t.b, s.b), d3 = turn(s.a, s.b, t.a), d4 = turn(s.a, s.b, t.b);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && on_segment(s.a, t)) || (d2 == 0 && on_segment(s.b, t)) || (d3 == 0 && on_segment(t.a, s)) ||
         (d4 == 0 && on_segment(t.b, s));
}

double distance_between_segments(const Segment& s, const Segment& t) {
  if (segments_meet(s, t)) return 0.0;
  return std::min({distance_to_segment(s.a, t), distance_to_segment(s.b, t), distance_to_segment(t.a, s),
                   distance_to_segment(t.b, s)});
}

double distance_segment_to_box(const Segment& s, const Box& b) {
  if (signed_distance_to_box(s.a, b) <= 0.0 || signed_distance_to_box(s.b, b) <= 0.0) return 0.0;
  const Vec2 c[4] = {b.lo, {b.hi.x, b.lo.y}, b.hi, {b.lo.x, b.hi.y}};
  double d = kInf;
  for (int i = 0; i < 4; ++i) d = std::min(d, distance_between_segments(s, {c[i], c[(i + 1) % 4]}));
  return d;
}

double ray_to_segment(Vec2 o, Vec2 u, const Segment& s) {
  const Vec2 e = s.b - s.a;
  const double den = cross(u, e);
  const Vec2 w = s.a - o;
  if (den == 0.0) {  // parallel: a wall in line with the ray is met at its nearer end
    if (cross(w, u) != 0.0) return kInf;
    const double ta = dot(w, u), tb = dot(s.b - o, u);
    if (ta < 0.0 && tb < 0.0) return kInf;
    return ta < 0.0 || tb < 0.0 ? 0.0 : std::min(ta, tb);
  }
  const double t = cross(w, e) / den, v = cross(w, u) / den;
  return t >= 0.0 && v >= 0.0 && v <= 1.0 ? t : kInf;
}

double ray_to_circle(Vec2 o, Vec2 u, const Circle& c) {
  const Vec2 w = o - c.centre;
  const double b = dot(w, u), q = dot(w, w) - c.radius * c.radius;
  const double disc = b * b - q;
  if (disc < 0.0) return kInf;
  const double t = -b - std::sqrt(disc);
  return t >= 0.0 ? t : kInf;
}

}  // namespace evonav::mazes
