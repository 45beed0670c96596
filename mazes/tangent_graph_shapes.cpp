// The grown obstacles of the tangent graph (every wall, box and disc grown by the robot's radius): their distances,
// and the tests of a point, a piece and a clearance against them, with the cell index that keeps a point's test to
// the shapes near it.
#include "mazes/tangent_graph.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace evonav::mazes {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

constexpr double kEps = TangentGraph::kEps;

double TangentGraph::Grown::distance(Vec2 p) const {
  switch (kind) {
    case segment: return distance_to_segment(p, s);
    case box: return std::max(0.0, signed_distance_to_box(p, b));
    case disc: return mazes::distance(p, c);
  }
  return kInf;
}

bool TangentGraph::Grown::closer_than(Vec2 p, double limit) const {
  double d2 = 0.0;
  switch (kind) {
    case segment: {
      const Vec2 ab = s.b - s.a;
      const double len2 = dot(ab, ab);
      const double t = len2 > 0.0 ? std::clamp(dot(p - s.a, ab) / len2, 0.0, 1.0) : 0.0;
      const Vec2 q = p - (s.a + t * ab);
      d2 = dot(q, q);
      break;
    }
    case box: {
      const double dx = std::max(b.lo.x - p.x, p.x - b.hi.x), dy = std::max(b.lo.y - p.y, p.y - b.hi.y);
      if (dx <= 0.0 && dy <= 0.0) return 0.0 < limit;  // inside: distance 0
      d2 = std::max(dx, 0.0) * std::max(dx, 0.0) + std::max(dy, 0.0) * std::max(dy, 0.0);
      break;
    }
    case disc: {
      const Vec2 q = p - c;
      d2 = dot(q, q);
      break;
    }
  }
  if (limit > 0.0) {
    const double l2 = limit * limit;
    if (d2 < l2 * (1.0 - 1e-9)) return true;
    if (d2 > l2 * (1.0 + 1e-9)) return false;
  }
  return distance(p) < limit;
}

double TangentGraph::Grown::distance(const Segment& t) const {
  switch (kind) {
    case segment: return distance_between_segments(t, s);
    case box: return distance_segment_to_box(t, b);
    case disc: return distance_to_segment(c, t);
  }
  return kInf;
}

constexpr double kBucketCm = 4.0;

int TangentGraph::bucket_x(double x) const {
  return std::clamp(static_cast<int>(std::floor(x / kBucketCm)), 0, bucket_nx_ - 1);
}
int TangentGraph::bucket_y(double y) const {
  return std::clamp(static_cast<int>(std::floor(y / kBucketCm)), 0, bucket_ny_ - 1);
}

void TangentGraph::index_shapes() {
  bucket_nx_ = std::max(1, static_cast<int>(std::ceil(maze_.width / kBucketCm)));
  bucket_ny_ = std::max(1, static_cast<int>(std::ceil(maze_.height / kBucketCm)));
  buckets_.assign(static_cast<std::size_t>(bucket_nx_) * bucket_ny_, {});
  for (int i = 0; i < static_cast<int>(grown_.size()); ++i) {
    const auto& g = grown_[static_cast<std::size_t>(i)];
    for (int by = bucket_y(g.lo.y); by <= bucket_y(g.hi.y); ++by) {
      for (int bx = bucket_x(g.lo.x); bx <= bucket_x(g.hi.x); ++bx)
        buckets_[static_cast<std::size_t>(by) * bucket_nx_ + bx].push_back(i);
    }
  }
}

void TangentGraph::grow(Grown g) {
  const double m = g.reach;
  if (g.kind == Grown::segment) {
    g.lo = {std::min(g.s.a.x, g.s.b.x) - m, std::min(g.s.a.y, g.s.b.y) - m};
    g.hi = {std::max(g.s.a.x, g.s.b.x) + m, std::max(g.s.a.y, g.s.b.y) + m};
  } else if (g.kind == Grown::box) {
    g.lo = {g.b.lo.x - m, g.b.lo.y - m};
    g.hi = {g.b.hi.x + m, g.b.hi.y + m};
  } else {
    g.lo = {g.c.x - m, g.c.y - m};
    g.hi = {g.c.x + m, g.c.y + m};
  }
  grown_.push_back(g);
}

bool TangentGraph::in_border(Vec2 p) const {
  return p.x >= r_ - kEps && p.x <= maze_.width - r_ + kEps && p.y >= r_ - kEps && p.y <= maze_.height - r_ + kEps;
}

bool TangentGraph::free_point(Vec2 p) const {
  if (!in_border(p)) return false;
  // Only the shapes whose boxes meet p's cell can hold p (a box holding p meets its cell, clamped alike).
  for (const int i : buckets_[static_cast<std::size_t>(bucket_y(p.y)) * bucket_nx_ + bucket_x(p.x)]) {
    const auto& g = grown_[static_cast<std::size_t>(i)];
    if (p.x < g.lo.x || p.x > g.hi.x || p.y < g.lo.y || p.y > g.hi.y) continue;
    if (g.closer_than(p, g.reach - kEps)) return false;
  }
  return true;
}

bool TangentGraph::free_piece(Vec2 p, Vec2 q) const {
  if (!in_border(p) || !in_border(q)) return false;  // the shrunk arena is convex
  const Vec2 lo{std::min(p.x, q.x), std::min(p.y, q.y)}, hi{std::max(p.x, q.x), std::max(p.y, q.y)};
  for (const auto& g : grown_) {
    if (hi.x < g.lo.x || lo.x > g.hi.x || hi.y < g.lo.y || lo.y > g.hi.y) continue;
    if (g.distance(Segment{p, q}) < g.reach - kEps) return false;
  }
  return true;
}

double TangentGraph::clearance(Vec2 p) const {
  double d = std::min({p.x, p.y, maze_.width - p.x, maze_.height - p.y});
  for (const auto& g : grown_) d = std::min(d, g.distance(p) - (g.reach - r_));
  return d;
}

}  // namespace evonav::mazes
