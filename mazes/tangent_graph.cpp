#include "mazes/tangent_graph.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>

namespace evonav::mazes {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = TangentGraph::kEps;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr int kArcBins = 720;  // arc samples per circle (0.5 degrees)

// Where the circle (c, rho) meets the line through p along the unit direction u.
void circle_line(Vec2 c, double rho, Vec2 p, Vec2 u, std::vector<Vec2>& out) {
  const Vec2 w = p - c;
  const double b = dot(w, u), disc = b * b - (dot(w, w) - rho * rho);
  if (disc < 0) return;
  const double s = std::sqrt(disc);
  out.push_back(p + (-b - s) * u);
  if (s > 0) out.push_back(p + (-b + s) * u);
}

// Where two circles meet.
void circle_circle(Vec2 c0, double r0, Vec2 c1, double r1, std::vector<Vec2>& out) {
  const Vec2 d = c1 - c0;
  const double len = norm(d);
  if (len == 0.0 || len > r0 + r1 || len < std::abs(r0 - r1)) return;
  const double a = (r0 * r0 - r1 * r1 + len * len) / (2 * len), h2 = r0 * r0 - a * a;
  const Vec2 u = (1.0 / len) * d, m = c0 + a * u, n{-u.y, u.x};
  const double h = std::sqrt(std::max(0.0, h2));
  out.push_back(m + h * n);
  if (h > 0) out.push_back(m - h * n);
}

}  // namespace

TangentGraph::TangentGraph(const Maze& maze, double r) : maze_(maze), r_(r) {
  for (const auto& s : maze.segments) {
    grow({Grown::segment, s, {}, {}, r});
    add_wrap(s.a, r);
    add_wrap(s.b, r);
  }
  for (const auto& b : maze.boxes) {
    grow({Grown::box, {}, b, {}, r});
    for (Vec2 c : {b.lo, Vec2{b.hi.x, b.lo.y}, b.hi, Vec2{b.lo.x, b.hi.y}}) add_wrap(c, r);
  }
  for (const auto& c : maze.circles) {
    grow({Grown::disc, {}, {}, c.centre, c.radius + r});
    add_wrap(c.centre, c.radius + r);
  }
  index_shapes();
}

int TangentGraph::add_node(Node n) {
  nodes_.push_back(n);
  edges_.emplace_back();
  return static_cast<int>(nodes_.size()) - 1;
}

int TangentGraph::add_point(Vec2 p) {
  const int i = add_node({p, -1, 0.0, false});
  points_.push_back(i);
  return i;
}

int TangentGraph::add_target(Vec2 t, double touch) {
  const int i = add_node({t, -1, 0.0, true});
  targets_.emplace_back(i, touch);
  return i;
}

void TangentGraph::add_wrap(Vec2 c, double rho) {
  for (const auto& w : wraps_) {
    if (w.c.x == c.x && w.c.y == c.y && w.rho == rho) return;  // a corner shared by two walls
  }
  wraps_.push_back({c, rho, {}});
}

int TangentGraph::add_on(int w, double angle) {
  angle = std::fmod(angle, kTwoPi);
  if (angle < 0) angle += kTwoPi;
  const auto& c = wraps_[w];
  const int i = add_node({c.c + c.rho * Vec2{std::cos(angle), std::sin(angle)}, w, angle, false});
  wraps_[w].nodes.push_back(i);
  return i;
}

void TangentGraph::join(int a, int b) {
  const double d = mazes::distance(nodes_[a].p, nodes_[b].p);
  edges_[a].push_back({b, d, 0.0});
  edges_[b].push_back({a, d, 0.0});
}

// Into a sink the edge is as long as the way to the target's centre; the caller takes the touch radius off, so that
// a path that heads for the centre keeps the arithmetic of a path to a point.
void TangentGraph::join_sink(int a, int sink) { join(a, sink); }

void TangentGraph::try_piece(int from_node, int w, double angle) {
  const auto& c = wraps_[w];
  const Vec2 q = c.c + c.rho * Vec2{std::cos(angle), std::sin(angle)};
  if (!free_piece(nodes_[from_node].p, q)) return;
  join(from_node, add_on(w, angle));
}

void TangentGraph::try_piece(int w, double aw, int v, double av) {
  const auto& a = wraps_[w];
  const auto& b = wraps_[v];
  const Vec2 p = a.c + a.rho * Vec2{std::cos(aw), std::sin(aw)};
  const Vec2 q = b.c + b.rho * Vec2{std::cos(av), std::sin(av)};
  if (!free_piece(p, q)) return;
  join(add_on(w, aw), add_on(v, av));
}

void TangentGraph::point_tangents(int p, int w) {
  const auto& c = wraps_[w];
  const Vec2 d = nodes_[p].p - c.c;
  const double len = norm(d);
  if (len <= c.rho) return;  // the point is inside the circle's obstacle: no tangent
  const double phi = std::atan2(d.y, d.x), alpha = std::acos(c.rho / len);
  try_piece(p, w, phi + alpha);
  try_piece(p, w, phi - alpha);
}

void TangentGraph::circle_tangents(int w, int v) {
  const auto& a = wraps_[w];
  const auto& b = wraps_[v];
  const Vec2 d = b.c - a.c;
  const double len = norm(d);
  if (len == 0.0) return;
  const double theta = std::atan2(d.y, d.x);
  if (len > std::abs(a.rho - b.rho)) {  // outer tangents: the same normal on both circles
    const double alpha = std::acos((a.rho - b.rho) / len);
    try_piece(w, theta + alpha, v, theta + alpha);
    try_piece(w, theta - alpha, v, theta - alpha);
  }
  if (len > a.rho + b.rho) {  // inner tangents: opposite normals
    const double alpha = std::acos((a.rho + b.rho) / len);
    try_piece(w, theta + alpha, v, theta + alpha + std::numbers::pi);
    try_piece(w, theta - alpha, v, theta - alpha + std::numbers::pi);
  }
}

void TangentGraph::arcs(int w) {
  auto& c = wraps_[w];
  if (c.nodes.size() < 2) return;
  // The sample directions, the same for every circle: computed once.
  static const std::vector<Vec2> directions = [] {
    std::vector<Vec2> d;
    for (int k = 0; k < kArcBins; ++k) {
      const double a = (k + 0.5) * kTwoPi / kArcBins;
      d.push_back({std::cos(a), std::sin(a)});
    }
    return d;
  }();
  std::vector<int> blocked(kArcBins + 1, 0);  // prefix counts of blocked sample angles
  for (int k = 0; k < kArcBins; ++k)
    blocked[k + 1] = blocked[k] + (free_point(c.c + c.rho * directions[static_cast<std::size_t>(k)]) ? 0 : 1);
  // Blocked samples strictly between angles lo < hi (hi may pass 2 pi).
  const auto blocked_between = [&](double lo, double hi) {
    const long first = static_cast<long>(std::floor(lo * kArcBins / kTwoPi - 0.5)) + 1;
    const long last = static_cast<long>(std::ceil(hi * kArcBins / kTwoPi - 0.5)) - 1;
    int count = 0;
    for (long k = first; k <= last;) {  // whole turns of the prefix counts
      const long bin = ((k % kArcBins) + kArcBins) % kArcBins;
      const long run = std::min(last - k + 1, static_cast<long>(kArcBins) - bin);
      count += blocked[bin + run] - blocked[bin];
      k += run;
    }
    return count;
  };
  // The angles where the circle crosses another grown boundary: between two of them it is all free or all blocked, so
  // one point of each piece decides it exactly (the samples alone miss a crossing thinner than their spacing).
  std::vector<double> cuts;
  for (Vec2 q : crossings(c.c, c.rho)) {
    double a = std::atan2(q.y - c.c.y, q.x - c.c.x);
    cuts.push_back(a < 0 ? a + kTwoPi : a);
  }
  std::sort(cuts.begin(), cuts.end());
  std::sort(c.nodes.begin(), c.nodes.end(), [&](int x, int y) { return nodes_[x].angle < nodes_[y].angle; });
  const auto n = c.nodes.size();
  for (std::size_t i = 0; i < n; ++i) {  // each node to the next counter-clockwise, the last round to the first
    const int a = c.nodes[i], b = c.nodes[(i + 1) % n];
    const double lo = nodes_[a].angle, hi = nodes_[b].angle + (i + 1 == n ? kTwoPi : 0.0);
    if (blocked_between(lo, hi) > 0 || !free_between_on(w, cuts, lo, hi)) continue;
    const double sweep = hi - lo;
    edges_[a].push_back({b, c.rho * sweep, sweep});
    edges_[b].push_back({a, c.rho * sweep, -sweep});
  }
}

// Whether circle w is free between angles lo < hi (hi may pass 2 pi), given the sorted angles where it crosses a
// grown boundary: the middle of each piece between crossings is tested.
bool TangentGraph::free_between_on(int w, const std::vector<double>& cuts, double lo, double hi) const {
  const auto& c = wraps_[w];
  double from = lo;
  const auto test = [&](double a, double b) {
    const double m = 0.5 * (a + b);
    return free_point(c.c + c.rho * Vec2{std::cos(m), std::sin(m)});
  };
  for (double turn : {0.0, kTwoPi}) {
    for (double a : cuts) {
      a += turn;
      if (a <= from || a >= hi) continue;
      if (!test(from, a)) return false;
      from = a;
    }
  }
  return test(from, hi);
}

void TangentGraph::arrive(int a, int t) {
  const auto [sink, touch] = targets_[t];
  const Vec2 p = nodes_[a].p, c = nodes_[sink].p;
  const double d = mazes::distance(p, c);
  if (d <= touch) {
    if (free_point(p)) join_sink(a, sink);
    return;
  }
  const Vec2 end = c + (touch / d) * (p - c);  // where the piece enters the touch disc
  if (free_piece(p, end)) join_sink(a, sink);
}

// Circle w's tangent points toward target t, each joined to it where the piece is free up to the touch circle.
void TangentGraph::target_arrivals(int t, int w) {
  const auto [sink, touch] = targets_[t];
  const Vec2 target = nodes_[sink].p;
  const auto& c = wraps_[w];
  const Vec2 d = target - c.c;
  const double len = norm(d);
  if (len <= c.rho) return;  // the target is inside the circle's obstacle: no tangent
  const double phi = std::atan2(d.y, d.x), alpha = std::acos(c.rho / len);
  for (double angle : {phi + alpha, phi - alpha}) {
    const Vec2 q = c.c + c.rho * Vec2{std::cos(angle), std::sin(angle)};
    const double dq = mazes::distance(q, target);
    const bool inside = dq <= touch;
    if (inside ? !free_point(q) : !free_piece(q, target + (touch / dq) * (q - target))) continue;
    join_sink(add_on(w, angle), sink);
  }
}

// Where the circle (t, touch) meets the boundary of a grown wall, box or disc, or of the shrunk arena (a superset:
// the callers keep the points that lie on a boundary).
std::vector<Vec2> TangentGraph::crossings(Vec2 t, double touch) const {
  std::vector<Vec2> cand;
  const double W = maze_.width, H = maze_.height;
  circle_line(t, touch, {r_, 0}, {0, 1}, cand);
  circle_line(t, touch, {W - r_, 0}, {0, 1}, cand);
  circle_line(t, touch, {0, r_}, {1, 0}, cand);
  circle_line(t, touch, {0, H - r_}, {1, 0}, cand);
  const auto offset_lines = [&](Vec2 a, Vec2 b, double m) {
    const Vec2 d = b - a;
    const double len = norm(d);
    if (len == 0.0) return;
    const Vec2 u = (1.0 / len) * d, n{-u.y, u.x};
    circle_line(t, touch, a + m * n, u, cand);
    circle_line(t, touch, a - m * n, u, cand);
  };
  for (const auto& g : grown_) {
    if (t.x + touch < g.lo.x || t.x - touch > g.hi.x || t.y + touch < g.lo.y || t.y - touch > g.hi.y) continue;
    if (g.kind == Grown::segment) {
      offset_lines(g.s.a, g.s.b, g.reach);
      circle_circle(t, touch, g.s.a, g.reach, cand);
      circle_circle(t, touch, g.s.b, g.reach, cand);
    } else if (g.kind == Grown::box) {
      const Vec2 c[4] = {g.b.lo, {g.b.hi.x, g.b.lo.y}, g.b.hi, {g.b.lo.x, g.b.hi.y}};
      for (int i = 0; i < 4; ++i) {
        offset_lines(c[i], c[(i + 1) % 4], g.reach);
        circle_circle(t, touch, c[i], g.reach, cand);
      }
    } else {
      circle_circle(t, touch, g.c, g.reach, cand);
    }
  }
  return cand;
}

// Points of the touch circle on the boundary of a grown wall, box or disc, or of the shrunk arena.
std::vector<Vec2> TangentGraph::touch_corners(Vec2 t, double touch) const {
  const double W = maze_.width, H = maze_.height;
  std::vector<Vec2> out;
  for (Vec2 p : crossings(t, touch)) {
    if (!free_point(p)) continue;
    const bool on_wall = std::any_of(grown_.begin(), grown_.end(), [&](const Grown& g) {
      return std::abs(g.distance(p) - g.reach) <= kEps;
    });
    const bool on_border = std::abs(p.x - r_) <= kEps || std::abs(p.x - (W - r_)) <= kEps ||
                           std::abs(p.y - r_) <= kEps || std::abs(p.y - (H - r_)) <= kEps;
    const bool seen = std::any_of(out.begin(), out.end(), [&](Vec2 q) { return mazes::distance(p, q) <= kEps; });
    if ((on_wall || on_border) && !seen) out.push_back(p);
  }
  return out;
}

void TangentGraph::build() {
  const std::vector<int> starts = points_;
  for (int p : starts) {
    for (int t = 0; t < static_cast<int>(targets_.size()); ++t) arrive(p, t);
  }
  // The corners of each touch region: points with tangents of their own, on their circle where they lie on one.
  for (int t = 0; t < static_cast<int>(targets_.size()); ++t) {
    const auto [sink, touch] = targets_[t];
    for (Vec2 x : touch_corners(nodes_[sink].p, touch)) {
      const int i = add_point(x);
      nodes_[i].corner = true;
      join_sink(i, sink);
      for (int w = 0; w < static_cast<int>(wraps_.size()); ++w) {
        const Vec2 d = x - wraps_[w].c;
        if (std::abs(norm(d) - wraps_[w].rho) <= kEps) join_sink(add_on(w, std::atan2(d.y, d.x)), sink);
      }
    }
  }
  for (int w = 0; w < static_cast<int>(wraps_.size()); ++w) {
    for (int p : points_) point_tangents(p, w);
    for (int t = 0; t < static_cast<int>(targets_.size()); ++t) target_arrivals(t, w);
    for (int v = w + 1; v < static_cast<int>(wraps_.size()); ++v) circle_tangents(w, v);
  }
  for (int w = 0; w < static_cast<int>(wraps_.size()); ++w) arcs(w);
}

void TangentGraph::dijkstra(int source, std::vector<double>& dist, std::vector<int>& from,
                            std::vector<double>& sweep) const {
  const auto n = nodes_.size();
  dist.assign(n, kInf);
  from.assign(n, -1);
  sweep.assign(n, 0.0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[source] = 0.0;
  queue.push({0.0, source});
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[u]) continue;
    if (nodes_[u].sink && u != source) continue;  // a touch region is an end, not a way through
    // A corner is a way into its region or out of it, not a way between two circles.
    const bool onward = !nodes_[u].corner || u == source || nodes_[from[u]].sink;
    for (const auto& e : edges_[u]) {
      if (!onward && !nodes_[e.to].sink) continue;
      if (d + e.length < dist[e.to]) {
        dist[e.to] = d + e.length;
        from[e.to] = u;
        sweep[e.to] = e.sweep;
        queue.push({dist[e.to], e.to});
      }
    }
  }
}

}  // namespace evonav::mazes
