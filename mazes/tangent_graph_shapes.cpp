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

namespace {

// Where a row of points may meet a grown shape: `blocked` points are certainly closer to it than the limit, `near`
// ones are left to the exact test.
enum class Row : unsigned char { clear, near, blocked };

// Marks, on the row of points `xs` (ascending), the points in (a, b) blocked (unless near already) and those within
// kMargin of a or b near; with `graze`, every point in [a, b] near.
void mark_row(const std::vector<double>& xs, double a, double b, bool graze, std::vector<Row>& row) {
  constexpr double kMargin = 1e-4;  // cm: far beyond the rounding of the bounds and of the exact distances
  const auto first = [&](double x) {
    return static_cast<std::size_t>(std::lower_bound(xs.begin(), xs.end(), x) - xs.begin());
  };
  const std::size_t lo = first(a - kMargin), hi = first(b + kMargin);
  if (graze || b - a <= 2 * kMargin) {
    for (std::size_t i = lo; i < hi; ++i) row[i] = row[i] == Row::blocked ? Row::blocked : Row::near;
    return;
  }
  const std::size_t in_lo = first(a + kMargin), in_hi = first(b - kMargin);
  for (std::size_t i = lo; i < in_lo; ++i) row[i] = row[i] == Row::blocked ? Row::blocked : Row::near;
  for (std::size_t i = in_lo; i < in_hi; ++i) row[i] = Row::blocked;
  for (std::size_t i = in_hi; i < hi; ++i) row[i] = row[i] == Row::blocked ? Row::blocked : Row::near;
}

}  // namespace

long TangentGraph::free_grid_points(int nx, int ny) const {
  std::vector<double> xs(static_cast<std::size_t>(nx));
  for (int i = 0; i < nx; ++i) xs[static_cast<std::size_t>(i)] = (i + 0.5) * maze_.width / nx;
  std::vector<Row> row(xs.size());
  long free = 0;
  for (int j = 0; j < ny; ++j) {
    const double y = (j + 0.5) * maze_.height / ny;
    std::fill(row.begin(), row.end(), Row::clear);
    for (const auto& g : grown_) {
      if (y < g.lo.y || y > g.hi.y) continue;  // free_point passes over the shape too
      // Every shape but an oblique wall is the set within g.reach of an upright rectangle [lx, hx] x [ly, hy] (a
      // box, an upright or level wall, a disc's centre): on the row, the stretch within half of [lx, hx], where
      // half^2 + dy^2 = limit^2 and dy is the row's distance from [ly, hy].
      Vec2 lo, hi;
      if (g.kind == Grown::box) {
        lo = g.b.lo, hi = g.b.hi;
      } else if (g.kind == Grown::disc) {
        lo = hi = g.c;
      } else if (g.s.a.x == g.s.b.x || g.s.a.y == g.s.b.y) {
        lo = {std::min(g.s.a.x, g.s.b.x), std::min(g.s.a.y, g.s.b.y)};
        hi = {std::max(g.s.a.x, g.s.b.x), std::max(g.s.a.y, g.s.b.y)};
      } else {
        mark_row(xs, g.lo.x, g.hi.x, true, row);  // an oblique wall: every point of its box to the exact test
        continue;
      }
      const double limit = g.reach - kEps;
      const double dy = std::max({lo.y - y, y - hi.y, 0.0});
      const double l2 = limit * limit, d2 = dy * dy;
      if (limit <= 0.0 || d2 > l2 * (1.0 + 1e-9)) continue;  // the row passes clear of it
      const bool graze = d2 >= l2 * (1.0 - 1e-9);            // a row near its tangent: the exact test decides
      const double half = graze ? std::sqrt(std::max(l2 - d2, 0.0)) + 1e-3 : std::sqrt(l2 - d2);
      mark_row(xs, lo.x - half, hi.x + half, graze, row);
    }
    for (int i = 0; i < nx; ++i) {
      const Vec2 p{xs[static_cast<std::size_t>(i)], y};
      switch (row[static_cast<std::size_t>(i)]) {
        case Row::blocked: break;
        case Row::near: free += free_point(p) ? 1 : 0; break;
        case Row::clear: free += in_border(p) ? 1 : 0; break;
      }
    }
  }
  return free;
}

}  // namespace evonav::mazes
