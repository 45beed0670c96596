#include "mazes/cspace.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <stdexcept>

namespace evonav::mazes {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-7;  // cm: a path may touch a grown obstacle, not enter it
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr int kArcBins = 720;  // arc samples per circle (0.5 degrees)

// A wall, box or disc grown by the robot radius: the centre must keep `reach` from its core.
struct Grown {
  enum Kind { segment, box, disc } kind;
  Segment s{};
  Box b{};
  Vec2 c{};
  double reach = 0.0;
  Vec2 lo{}, hi{};  // bounding box of the grown shape

  double distance(Vec2 p) const {
    switch (kind) {
      case segment: return distance_to_segment(p, s);
      case box: return std::max(0.0, signed_distance_to_box(p, b));
      case disc: return mazes::distance(p, c);
    }
    return kInf;
  }
  double distance(const Segment& t) const {
    switch (kind) {
      case segment: return distance_between_segments(t, s);
      case box: return distance_segment_to_box(t, b);
      case disc: return distance_to_segment(c, t);
    }
    return kInf;
  }
};

// A circle a shortest path may wrap around, with the graph nodes on it.
struct Wrap {
  Vec2 c;
  double rho = 0.0;
  std::vector<int> nodes;
};

struct Node {
  Vec2 p;
  int wrap = -1;  // -1 for a start or a target
  double angle = 0.0;
};

struct Edge {
  int to = 0;
  double length = 0.0;
  double sweep = 0.0;  // signed turn of an arc (radians); 0 for a straight piece
};

class Graph {
 public:
  Graph(const Maze& maze, double r) : maze_(maze), r_(r) {
    const auto grow = [&](Grown g) {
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
    };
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
  }

  // Whether the centre may be at p.
  bool free_point(Vec2 p) const {
    if (!in_border(p)) return false;
    for (const auto& g : grown_) {
      if (p.x < g.lo.x || p.x > g.hi.x || p.y < g.lo.y || p.y > g.hi.y) continue;
      if (g.distance(p) < g.reach - kEps) return false;
    }
    return true;
  }

  // Whether the centre may move along the straight piece p-q.
  bool free_piece(Vec2 p, Vec2 q) const {
    if (!in_border(p) || !in_border(q)) return false;  // the shrunk arena is convex
    const Vec2 lo{std::min(p.x, q.x), std::min(p.y, q.y)}, hi{std::max(p.x, q.x), std::max(p.y, q.y)};
    for (const auto& g : grown_) {
      if (hi.x < g.lo.x || lo.x > g.hi.x || hi.y < g.lo.y || lo.y > g.hi.y) continue;
      if (g.distance(Segment{p, q}) < g.reach - kEps) return false;
    }
    return true;
  }

  int add_point(Vec2 p) {
    nodes_.push_back({p, -1, 0.0});
    edges_.emplace_back();
    return static_cast<int>(nodes_.size()) - 1;
  }

  // Every tangent and arc; `points` are the nodes of the starts and targets.
  void build(const std::vector<int>& points) {
    for (int w = 0; w < static_cast<int>(wraps_.size()); ++w) {
      for (int p : points) point_tangents(p, w);
      for (int v = w + 1; v < static_cast<int>(wraps_.size()); ++v) circle_tangents(w, v);
    }
    for (int w = 0; w < static_cast<int>(wraps_.size()); ++w) arcs(w);
  }

  void join(int a, int b) {
    const double d = mazes::distance(nodes_[a].p, nodes_[b].p);
    edges_[a].push_back({b, d, 0.0});
    edges_[b].push_back({a, d, 0.0});
  }

  // Shortest distances from `source`, with each node's predecessor edge.
  void dijkstra(int source, std::vector<double>& dist, std::vector<int>& from, std::vector<double>& sweep) const {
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
      for (const auto& e : edges_[u]) {
        if (d + e.length < dist[e.to]) {
          dist[e.to] = d + e.length;
          from[e.to] = u;
          sweep[e.to] = e.sweep;
          queue.push({dist[e.to], e.to});
        }
      }
    }
  }

  const Node& node(int i) const { return nodes_[i]; }
  const Wrap& wrap(int w) const { return wraps_[w]; }

 private:
  bool in_border(Vec2 p) const {
    return p.x >= r_ - kEps && p.x <= maze_.width - r_ + kEps && p.y >= r_ - kEps && p.y <= maze_.height - r_ + kEps;
  }

  void add_wrap(Vec2 c, double rho) {
    for (const auto& w : wraps_) {
      if (w.c.x == c.x && w.c.y == c.y && w.rho == rho) return;  // a corner shared by two walls
    }
    wraps_.push_back({c, rho, {}});
  }

  int add_on(int w, double angle) {
    angle = std::fmod(angle, kTwoPi);
    if (angle < 0) angle += kTwoPi;
    const auto& c = wraps_[w];
    nodes_.push_back({c.c + c.rho * Vec2{std::cos(angle), std::sin(angle)}, w, angle});
    edges_.emplace_back();
    const int i = static_cast<int>(nodes_.size()) - 1;
    wraps_[w].nodes.push_back(i);
    return i;
  }

  // A tangent piece from point node p, or between two circles, at the given angles on the circles.
  void try_piece(int from_node, int w, double angle) {
    const auto& c = wraps_[w];
    const Vec2 q = c.c + c.rho * Vec2{std::cos(angle), std::sin(angle)};
    if (!free_piece(nodes_[from_node].p, q)) return;
    join(from_node, add_on(w, angle));
  }
  void try_piece(int w, double aw, int v, double av) {
    const auto& a = wraps_[w];
    const auto& b = wraps_[v];
    const Vec2 p = a.c + a.rho * Vec2{std::cos(aw), std::sin(aw)};
    const Vec2 q = b.c + b.rho * Vec2{std::cos(av), std::sin(av)};
    if (!free_piece(p, q)) return;
    join(add_on(w, aw), add_on(v, av));
  }

  void point_tangents(int p, int w) {
    const auto& c = wraps_[w];
    const Vec2 d = nodes_[p].p - c.c;
    const double len = norm(d);
    if (len <= c.rho) return;  // the point is inside the circle's obstacle: no tangent
    const double phi = std::atan2(d.y, d.x), alpha = std::acos(c.rho / len);
    try_piece(p, w, phi + alpha);
    try_piece(p, w, phi - alpha);
  }

  void circle_tangents(int w, int v) {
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

  // The arcs between neighbouring nodes on circle w that stay out of every other grown obstacle.
  void arcs(int w) {
    auto& c = wraps_[w];
    if (c.nodes.size() < 2) return;
    std::vector<int> blocked(kArcBins + 1, 0);  // prefix counts of blocked sample angles
    for (int k = 0; k < kArcBins; ++k) {
      const double a = (k + 0.5) * kTwoPi / kArcBins;
      blocked[k + 1] = blocked[k] + (free_point(c.c + c.rho * Vec2{std::cos(a), std::sin(a)}) ? 0 : 1);
    }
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
    std::sort(c.nodes.begin(), c.nodes.end(), [&](int x, int y) { return nodes_[x].angle < nodes_[y].angle; });
    const auto n = c.nodes.size();
    for (std::size_t i = 0; i < n; ++i) {  // each node to the next counter-clockwise, the last round to the first
      const int a = c.nodes[i], b = c.nodes[(i + 1) % n];
      const double lo = nodes_[a].angle, hi = nodes_[b].angle + (i + 1 == n ? kTwoPi : 0.0);
      if (blocked_between(lo, hi) > 0) continue;
      const double sweep = hi - lo;
      edges_[a].push_back({b, c.rho * sweep, sweep});
      edges_[b].push_back({a, c.rho * sweep, -sweep});
    }
  }

  const Maze& maze_;
  double r_;
  std::vector<Grown> grown_;
  std::vector<Wrap> wraps_;
  std::vector<Node> nodes_;
  std::vector<std::vector<Edge>> edges_;
};

// Distance along the ray from o in unit direction u to the first wall, box, disc or border side.
double ray_to_wall(const Maze& m, Vec2 o, Vec2 u) {
  double d = kInf;
  for (const auto& s : m.all_segments()) d = std::min(d, ray_to_segment(o, u, s));
  for (const auto& b : m.boxes) {
    const Vec2 c[4] = {b.lo, {b.hi.x, b.lo.y}, b.hi, {b.lo.x, b.hi.y}};
    for (int i = 0; i < 4; ++i) d = std::min(d, ray_to_segment(o, u, {c[i], c[(i + 1) % 4]}));
  }
  for (const auto& c : m.circles) d = std::min(d, ray_to_circle(o, u, c));
  return d;
}

bool line_of_sight(const Maze& m, Vec2 a, Vec2 b) {
  const Segment s{a, b};
  for (const auto& w : m.segments) {
    if (segments_meet(s, w)) return false;
  }
  for (const auto& x : m.boxes) {
    if (distance_segment_to_box(s, x) <= 0.0) return false;
  }
  for (const auto& c : m.circles) {
    if (distance_to_segment(c.centre, s) <= c.radius) return false;
  }
  return true;
}

// The path from the source to node `to` as a polyline, with its bends (the sweep of each arc).
void trace(const Graph& g, int to, const std::vector<int>& from, const std::vector<double>& sweep,
           std::vector<Vec2>& path, std::vector<double>& bends) {
  std::vector<int> chain;
  for (int v = to; v >= 0; v = from[v]) chain.push_back(v);
  std::reverse(chain.begin(), chain.end());
  path.clear();
  bends.clear();
  path.push_back(g.node(chain[0]).p);
  double bend = 0.0;  // consecutive arcs on one circle make one bend
  for (std::size_t i = 1; i < chain.size(); ++i) {
    const double s = sweep[chain[i]];
    if (s != 0.0) {
      const auto& w = g.wrap(g.node(chain[i]).wrap);
      const double a0 = g.node(chain[i - 1]).angle;
      const int pieces = std::max(1, static_cast<int>(std::ceil(std::abs(s) / (5.0 * std::numbers::pi / 180.0))));
      for (int k = 1; k <= pieces; ++k) {
        const double a = a0 + s * k / pieces;
        path.push_back(w.c + w.rho * Vec2{std::cos(a), std::sin(a)});
      }
      bend += s;
    } else {
      if (bend != 0.0) bends.push_back(bend);
      bend = 0.0;
      path.push_back(g.node(chain[i]).p);
    }
  }
  if (bend != 0.0) bends.push_back(bend);
}

// Shortens the polyline by `cut` at its end (the robot touches the target `cut` before reaching it).
void cut_end(std::vector<Vec2>& path, double cut) {
  while (path.size() > 1 && cut > 0.0) {
    const Vec2 a = path[path.size() - 2], b = path.back();
    const double len = distance(a, b);
    if (len > cut) {
      path.back() = b + (cut / len) * (a - b);
      return;
    }
    cut -= len;
    path.pop_back();
  }
}

double narrowest_gap(const Maze& m, const std::vector<Vec2>& path) {
  double gap = kInf;
  const auto chord = [&](Vec2 p, Vec2 u) {
    const Vec2 n{-u.y, u.x};
    gap = std::min(gap, ray_to_wall(m, p, n) + ray_to_wall(m, p, -1.0 * n));
  };
  double carry = 0.0;  // distance to the next sample along the path
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = path[i - 1], d = path[i] - a;
    const double len = norm(d);
    if (len == 0.0) continue;
    const Vec2 u = (1.0 / len) * d;
    for (double t = carry; t <= len; t += 0.5) chord(a + t * u, u);
    carry = 0.5 - std::fmod(len - carry, 0.5);
    if (carry >= 0.5) carry = 0.0;
  }
  return std::isfinite(gap) ? gap : 0.0;
}

}  // namespace

bool MazeCheck::reachable() const {
  return std::all_of(pairs.begin(), pairs.end(), [](const PathCheck& p) { return p.reachable; });
}

std::vector<int> MazeCheck::sealed_starts() const {
  std::vector<int> out;
  for (const auto& p : pairs) {
    const bool any = std::any_of(pairs.begin(), pairs.end(), [&](const PathCheck& q) {
      return q.start == p.start && q.reachable;
    });
    if (!any && std::find(out.begin(), out.end(), p.start) == out.end()) out.push_back(p.start);
  }
  return out;
}

std::vector<int> MazeCheck::unreachable_targets() const {
  std::vector<int> out;
  for (const auto& p : pairs) {
    if (!p.reachable && std::find(out.begin(), out.end(), p.target) == out.end()) out.push_back(p.target);
  }
  std::sort(out.begin(), out.end());
  return out;
}

const PathCheck& MazeCheck::pair(int start, int target) const {
  for (const auto& p : pairs) {
    if (p.start == start && p.target == target) return p;
  }
  throw std::out_of_range(fmt::format("no check of start {} and target {}", start, target));
}

MazeCheck check_maze(const Maze& maze, const CheckOptions& options) {
  const double r = options.radius;
  const double touch = options.touch_radius < 0 ? r : options.touch_radius;
  Graph g(maze, r);
  std::vector<int> points, starts, targets;
  for (const auto& s : maze.starts) starts.push_back(g.add_point(s.position));
  for (const auto& t : maze.targets) targets.push_back(g.add_point(t));
  points = starts;
  points.insert(points.end(), targets.begin(), targets.end());
  for (int s : starts) {
    for (int t : targets) {
      if (g.free_piece(g.node(s).p, g.node(t).p)) g.join(s, t);
    }
  }
  g.build(points);

  MazeCheck out;
  out.wall_count = static_cast<int>(maze.segments.size() + maze.boxes.size() + maze.circles.size());
  std::vector<double> dist, sweep;
  std::vector<int> from;
  for (std::size_t si = 0; si < starts.size(); ++si) {
    g.dijkstra(starts[si], dist, from, sweep);
    for (std::size_t ti = 0; ti < targets.size(); ++ti) {
      PathCheck p;
      p.start = static_cast<int>(si);
      p.target = static_cast<int>(ti);
      p.line_of_sight = line_of_sight(maze, maze.starts[si].position, maze.targets[ti]);
      p.reachable = g.free_point(maze.starts[si].position) && std::isfinite(dist[targets[ti]]);
      if (p.reachable) {
        std::vector<double> bends;
        trace(g, targets[ti], from, sweep, p.path, bends);
        p.shortest_path_cm = std::max(0.0, dist[targets[ti]] - touch);
        cut_end(p.path, touch);
        const double threshold = options.turn_threshold_deg * std::numbers::pi / 180.0;
        for (double b : bends) p.turns += std::abs(b) >= threshold ? 1 : 0;
        p.min_clearance_cm = narrowest_gap(maze, p.path);
      }
      out.pairs.push_back(std::move(p));
    }
  }
  // The free area on a grid of points 0.25 cm apart, each at the centre of its cell.
  const double h = 0.25;
  const int nx = std::max(1, static_cast<int>(std::lround(maze.width / h)));
  const int ny = std::max(1, static_cast<int>(std::lround(maze.height / h)));
  long free = 0;
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      free += g.free_point({(i + 0.5) * maze.width / nx, (j + 0.5) * maze.height / ny}) ? 1 : 0;
    }
  }
  out.free_area_fraction = static_cast<double>(free) / (static_cast<double>(nx) * ny);
  return out;
}

std::vector<bool> reachable_points(const Maze& maze, const std::vector<Vec2>& points, const CheckOptions& options) {
  Graph g(maze, options.radius);
  std::vector<int> nodes, targets, all;
  for (const auto& p : points) nodes.push_back(g.add_point(p));
  for (const auto& t : maze.targets) targets.push_back(g.add_point(t));
  all = nodes;
  all.insert(all.end(), targets.begin(), targets.end());
  for (int s : nodes) {
    for (int t : targets) {
      if (g.free_point(g.node(s).p) && g.free_piece(g.node(s).p, g.node(t).p)) g.join(s, t);
    }
  }
  g.build(all);
  std::vector<bool> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) out[i] = g.free_point(points[i]);
  std::vector<double> dist, sweep;
  std::vector<int> from;
  for (int t : targets) {  // the graph is undirected: a point reaches t when t reaches it
    g.dijkstra(t, dist, from, sweep);
    for (std::size_t i = 0; i < points.size(); ++i) out[i] = out[i] && std::isfinite(dist[nodes[i]]);
  }
  return out;
}

Measures measures_of(const MazeCheck& check, double radius) {
  Measures m;
  m.radius = radius;
  m.reachable = check.reachable();
  const auto& p = check.pairs.front();
  m.shortest_path_cm = p.shortest_path_cm;
  m.min_clearance_cm = p.min_clearance_cm;
  m.turns = p.turns;
  m.line_of_sight = p.line_of_sight;
  m.wall_count = check.wall_count;
  m.free_area_fraction = check.free_area_fraction;
  return m;
}

namespace {

nlohmann::ordered_json path_fields(const PathCheck& p) {
  nlohmann::ordered_json j;
  j["reachable"] = p.reachable;
  j["shortest_path_cm"] = p.reachable ? nlohmann::ordered_json(p.shortest_path_cm) : nlohmann::ordered_json();
  j["min_clearance_cm"] = p.reachable ? nlohmann::ordered_json(p.min_clearance_cm) : nlohmann::ordered_json();
  j["turns"] = p.reachable ? nlohmann::ordered_json(p.turns) : nlohmann::ordered_json();
  j["line_of_sight"] = p.line_of_sight;
  return j;
}
}  // namespace

nlohmann::ordered_json check_json(const std::string& file, const MazeCheck& c) {
  nlohmann::ordered_json j = {{"file", file}};
  const auto first = path_fields(c.pairs.front());
  j["reachable"] = c.reachable();
  for (const char* k : {"shortest_path_cm", "min_clearance_cm", "turns", "line_of_sight"}) j[k] = first[k];
  j["wall_count"] = c.wall_count;
  j["free_area_fraction"] = c.free_area_fraction;
  j["pairs"] = nlohmann::ordered_json::array();
  for (const auto& p : c.pairs) {
    nlohmann::ordered_json e = {{"start", p.start}, {"target", p.target}};
    e.update(path_fields(p));
    j["pairs"].push_back(e);
  }
  return j;
}

std::string unreachable_message(const MazeCheck& check) {
  std::string msg;
  const auto list = [](const std::vector<int>& v) {
    std::string s;
    for (int x : v) s += (s.empty() ? "" : ", ") + std::to_string(x);
    return s;
  };
  const auto sealed = check.sealed_starts();
  if (!sealed.empty()) msg = fmt::format("start {} reaches no target", list(sealed));
  for (int t : check.unreachable_targets()) {
    std::vector<int> from;
    for (const auto& p : check.pairs) {
      if (p.target == t && !p.reachable && std::find(sealed.begin(), sealed.end(), p.start) == sealed.end())
        from.push_back(p.start);
    }
    if (from.empty()) continue;  // named with the sealed starts
    msg += fmt::format("{}target {} cannot be reached from start {}", msg.empty() ? "" : "; ", t, list(from));
  }
  return msg;
}

}  // namespace evonav::mazes
