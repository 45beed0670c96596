// Plane geometry in centimetres (SPEC 1): x right, y up, origin at the arena's bottom-left corner.
// Plain double-precision math shared by the maze validator, the engine's checks and the renderer.
#pragma once

#include <cmath>

namespace evonav::mazes {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double norm(Vec2 a) { return std::hypot(a.x, a.y); }
inline double distance(Vec2 a, Vec2 b) { return norm(a - b); }

struct Segment {
  Vec2 a, b;
};
// Axis-aligned solid rectangle.
struct Box {
  Vec2 lo, hi;
};
// Solid disc.
struct Circle {
  Vec2 centre;
  double radius = 0.0;
};

// Distance from p to the closed segment s.
double distance_to_segment(Vec2 p, const Segment& s);
// Signed distance from p to the boundary of a solid: negative inside.
double signed_distance_to_box(Vec2 p, const Box& b);
double signed_distance_to_circle(Vec2 p, const Circle& c);

// Whether two closed segments share a point.
bool segments_meet(const Segment& s, const Segment& t);
// Distance between two closed segments (0 when they meet).
double distance_between_segments(const Segment& s, const Segment& t);
// Distance from the closed segment s to the solid box b (0 when s touches or enters it).
double distance_segment_to_box(const Segment& s, const Box& b);
// Distance along the ray from o in the unit direction u to the segment s; infinity when it misses.
double ray_to_segment(Vec2 o, Vec2 u, const Segment& s);
// Distance along the ray from o in the unit direction u to the circle's boundary (o outside it); infinity when it
// misses.
double ray_to_circle(Vec2 o, Vec2 u, const Circle& c);

}  // namespace evonav::mazes
