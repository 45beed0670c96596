#include "mazes/cspace.hpp"

#include "mazes/tangent_graph.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace evonav::mazes {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A5: the touch radius of a check, the robot's radius when none is given.
double touch_of(const CheckOptions& o) { return o.touch_radius < 0 ? o.radius : o.touch_radius; }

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
void trace(const TangentGraph& g, int to, const std::vector<int>& from, const std::vector<double>& sweep,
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
    const Vec2 at = g.node(chain[i]).p, was = g.node(chain[i - 1]).p;
    if (s == 0.0 && at.x == was.x && at.y == was.y) continue;  // two nodes at one place: no piece, no break in a bend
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

// Whether a disc of radius c can go from `start` to within `touch` of `target` without entering a wall.
bool passes(const Maze& maze, Vec2 start, Vec2 target, double touch, double c) {
  TangentGraph g(maze, c);
  const int s = g.add_point(start), t = g.add_target(target, touch);
  if (!g.free_point(start)) return false;
  g.build();
  std::vector<double> dist, sweep;
  std::vector<int> from;
  g.dijkstra(s, dist, from, sweep);
  return std::isfinite(dist[t]);
}

// Half the distance between every two walls, boxes, discs and border sides: the radii at which a gap between two of
// them closes, where the widest way's narrowest point usually lies.
std::vector<double> closing_radii(const Maze& maze) {
  std::vector<Segment> sides = maze.all_segments();  // the walls and the border
  std::vector<double> out;
  const auto n = sides.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) out.push_back(distance_between_segments(sides[i], sides[j]) / 2);
    for (const auto& b : maze.boxes) out.push_back(distance_segment_to_box(sides[i], b) / 2);
    for (const auto& c : maze.circles) out.push_back((distance_to_segment(c.centre, sides[i]) - c.radius) / 2);
  }
  for (std::size_t i = 0; i < maze.boxes.size(); ++i) {
    const auto& b = maze.boxes[i];
    const Vec2 k[4] = {b.lo, {b.hi.x, b.lo.y}, b.hi, {b.lo.x, b.hi.y}};
    for (std::size_t j = i + 1; j < maze.boxes.size(); ++j) {
      double d = kInf;
      for (int e = 0; e < 4; ++e) d = std::min(d, distance_segment_to_box({k[e], k[(e + 1) % 4]}, maze.boxes[j]));
      out.push_back(d / 2);
    }
    for (const auto& c : maze.circles) out.push_back((signed_distance_to_box(c.centre, b) - c.radius) / 2);
  }
  for (std::size_t i = 0; i < maze.circles.size(); ++i) {
    for (std::size_t j = i + 1; j < maze.circles.size(); ++j) {
      const auto &a = maze.circles[i], &c = maze.circles[j];
      out.push_back((distance(a.centre, c.centre) - a.radius - c.radius) / 2);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// The search of widest_clearance below, for a reachability predicate `passes_at` (monotone: true up to a radius,
// false above it) over lo < hi with passes_at(hi) false and the gap radii in (lo, hi): first over the radii, then, where
// the start or the touch region is narrower than the next gap, by bisection to 1e-7 cm. `largest_true` receives the
// largest radius the search found passing (-infinity when none).
double widest_search(double lo, double hi, const std::vector<double>& radii,
                     const std::function<bool(double)>& passes_at, double& largest_true) {
  largest_true = -kInf;
  const auto probe = [&](double c) {
    const bool ok = passes_at(c);
    if (ok) largest_true = std::max(largest_true, c);
    return ok;
  };
  std::size_t first = 0, last = radii.size();  // radii[first..last) are undecided
  while (first < last) {
    const std::size_t mid = first + (last - first) / 2;
    if (probe(radii[mid])) {
      lo = radii[mid];
      first = mid + 1;
    } else {
      hi = radii[mid];
      last = mid;
    }
  }
  if (!probe(lo + 1e-7)) return 2 * lo;  // a gap that closes at lo
  while (hi - lo > 1e-7) {
    const double mid = 0.5 * (lo + hi);
    (probe(mid) ? lo : hi) = mid;
  }
  return 2 * lo;
}

// Twice the largest clearance that a way from the start to the touch region keeps all the way (the widest path's
// narrowest point). Reachability for a disc of radius c falls as c grows, so the answer is found by a search on c
// (widest_search), over the radii at which a gap closes (exact where a gap is the narrowest point, as a door is) and
// then by bisection. Each step of it builds a tangent graph; most mazes' narrowest point is the start itself, so the
// search is first run on that guess (every radius below the start's clearance passes) and its one deciding step, the
// largest radius it took as passing, checked exactly. Reachability being monotone in c, a search whose every step
// agrees with the exact one takes the same steps and gives the same bits; when the check fails, the exact search runs.
double widest_clearance(const Maze& maze, Vec2 start, Vec2 target, double touch, double r) {
  double lo = r, hi = TangentGraph(maze, r).clearance(start);
  if (hi <= lo) return 2 * lo;
  const auto exact = [&](double c) { return passes(maze, start, target, touch, c); };
  if (exact(hi)) return 2 * hi;
  std::vector<double> radii;
  for (double c : closing_radii(maze)) {
    if (c > lo && c < hi) radii.push_back(c);
  }
  // A false step of the guess is exact already: it is at or past hi, which does not pass.
  double largest = -kInf;
  const double guessed = widest_search(lo, hi, radii, [hi](double c) { return c < hi; }, largest);
  if (largest == -kInf || exact(largest)) return guessed;
  return widest_search(lo, hi, radii, exact, largest);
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
  const double touch = touch_of(options);
  TangentGraph g(maze, r);
  std::vector<int> starts, targets;
  for (const auto& s : maze.starts) starts.push_back(g.add_point(s.position));
  for (const auto& t : maze.targets) targets.push_back(g.add_target(t, touch));
  g.build();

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
        if (options.clearances == CheckOptions::Clearances::every_pair)
          p.min_clearance_cm = widest_clearance(maze, maze.starts[si].position, maze.targets[ti], touch, r);
      }
      out.pairs.push_back(std::move(p));
    }
  }
  // The free area on a grid of points 0.25 cm apart, each at the centre of its cell.
  if (options.free_area) {
    const double h = 0.25;
    const int nx = std::max(1, static_cast<int>(std::lround(maze.width / h)));
    const int ny = std::max(1, static_cast<int>(std::lround(maze.height / h)));
    out.free_area_fraction = static_cast<double>(g.free_grid_points(nx, ny)) / (static_cast<double>(nx) * ny);
  }
  return out;
}
std::vector<bool> reachable_points(const Maze& maze, const std::vector<Vec2>& points, const CheckOptions& options) {
  const double touch = touch_of(options);
  TangentGraph g(maze, options.radius);
  std::vector<int> nodes, targets;
  for (const auto& p : points) nodes.push_back(g.add_point(p));
  for (const auto& t : maze.targets) targets.push_back(g.add_target(t, touch));
  g.build();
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

double min_clearance(const Maze& maze, int start, int target, const CheckOptions& options) {
  return widest_clearance(maze, maze.starts.at(start).position, maze.targets.at(target), touch_of(options),
                          options.radius);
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
