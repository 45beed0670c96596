#include "mazes/families.hpp"

#include "io/random.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace evonav::mazes::families {

using io::Rng;

// Coordinates are whole millimetres, so that the files are short and the same everywhere.
double mm(double cm) { return std::round(cm * 10.0) / 10.0; }

namespace {

// A whole number of millimetres in [lo, hi] (cm), drawn as an integer.
double draw_mm(Rng& rng, double lo, double hi) {
  const auto a = static_cast<long long>(std::ceil(lo * 10.0 - 1e-9));
  const auto b = static_cast<long long>(std::floor(hi * 10.0 + 1e-9));
  if (b <= a) return a / 10.0;
  return static_cast<double>(a + static_cast<long long>(rng.below(static_cast<std::uint64_t>(b - a + 1)))) / 10.0;
}

int draw_int(Rng& rng, int n) { return static_cast<int>(rng.below(static_cast<std::uint64_t>(n))); }

// A heading in whole multiples of `step` degrees, in radians.
double draw_heading(Rng& rng, int step) { return (draw_int(rng, 360 / step) * step - 180) * std::numbers::pi / 180.0; }

template <class T>
void shuffle(std::vector<T>& v, Rng& rng) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng.below(i)]);
}

int param_int(const MazeParams& p, const char* k) { return static_cast<int>(p.at(k)); }

// Joins collinear axis-aligned walls that touch end to end, so that a long wall is one segment.
std::vector<Segment> merge_walls(std::vector<Segment> walls) {
  for (auto& s : walls) {
    if (s.b.x < s.a.x || s.b.y < s.a.y) std::swap(s.a, s.b);
  }
  std::sort(walls.begin(), walls.end(), [](const Segment& l, const Segment& r) {
    const bool lv = l.a.x == l.b.x, rv = r.a.x == r.b.x;
    if (lv != rv) return lv;
    if (lv) return std::tie(l.a.x, l.a.y) < std::tie(r.a.x, r.a.y);
    return std::tie(l.a.y, l.a.x) < std::tie(r.a.y, r.a.x);
  });
  std::vector<Segment> out;
  for (const auto& s : walls) {
    if (!out.empty()) {
      auto& last = out.back();
      const bool vertical = s.a.x == s.b.x && last.a.x == last.b.x && s.a.x == last.a.x;
      const bool horizontal = s.a.y == s.b.y && last.a.y == last.b.y && s.a.y == last.a.y;
      if ((vertical && s.a.y <= last.b.y) || (horizontal && s.a.x <= last.b.x)) {
        if (vertical) last.b.y = std::max(last.b.y, s.b.y);
        if (horizontal) last.b.x = std::max(last.b.x, s.b.x);
        continue;
      }
    }
    out.push_back(s);
  }
  return out;
}

// A spanning tree of an nx x ny grid by a depth-first search from a random cell: open[k] for each of the
// (nx - 1) * ny vertical then nx * (ny - 1) horizontal inner edges. Extra edges open with probability `loops`.
std::vector<bool> grid_tree(int nx, int ny, double loops, Rng& rng) {
  const int vertical = (nx - 1) * ny;
  std::vector<bool> open(static_cast<std::size_t>(vertical + nx * (ny - 1)), false);
  const auto v_edge = [&](int i, int j) { return j * (nx - 1) + i; };             // between (i, j) and (i + 1, j)
  const auto h_edge = [&](int i, int j) { return vertical + j * nx + i; };        // between (i, j) and (i, j + 1)
  std::vector<bool> seen(static_cast<std::size_t>(nx * ny), false);
  std::vector<int> stack{draw_int(rng, nx * ny)};
  seen[stack.back()] = true;
  while (!stack.empty()) {
    const int c = stack.back(), i = c % nx, j = c / nx;
    std::vector<std::pair<int, int>> next;  // (cell, edge)
    if (i + 1 < nx && !seen[c + 1]) next.push_back({c + 1, v_edge(i, j)});
    if (j + 1 < ny && !seen[c + nx]) next.push_back({c + nx, h_edge(i, j)});
    if (i > 0 && !seen[c - 1]) next.push_back({c - 1, v_edge(i - 1, j)});
    if (j > 0 && !seen[c - nx]) next.push_back({c - nx, h_edge(i, j - 1)});
    if (next.empty()) {
      stack.pop_back();
      continue;
    }
    const auto [cell, edge] = next[rng.below(next.size())];
    open[edge] = true;
    seen[cell] = true;
    stack.push_back(cell);
  }
  for (std::size_t e = 0; e < open.size(); ++e) {
    if (!open[e] && rng.uniform() < loops) open[e] = true;
  }
  return open;
}

// Steps from cell `from` to every cell through open edges.
std::vector<int> grid_steps(int nx, int ny, const std::vector<bool>& open, int from) {
  const int vertical = (nx - 1) * ny;
  std::vector<int> d(static_cast<std::size_t>(nx * ny), -1);
  std::vector<int> queue{from};
  d[from] = 0;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const int c = queue[q], i = c % nx, j = c / nx;
    const auto go = [&](int to, int edge) {
      if (open[edge] && d[to] < 0) {
        d[to] = d[c] + 1;
        queue.push_back(to);
      }
    };
    if (i + 1 < nx) go(c + 1, j * (nx - 1) + i);
    if (i > 0) go(c - 1, j * (nx - 1) + i - 1);
    if (j + 1 < ny) go(c + nx, vertical + j * nx + i);
    if (j > 0) go(c - nx, vertical + (j - 1) * nx + i);
  }
  return d;
}

// Cells for the starts (a shuffled order) and the targets: target 0 in the cell farthest from start 0, the rest in
// other cells at random.
void place_in_cells(int nx, int ny, const std::vector<bool>& open, int starts, int targets, Rng& rng,
                    std::vector<int>& start_cells, std::vector<int>& target_cells) {
  std::vector<int> cells(static_cast<std::size_t>(nx * ny));
  std::iota(cells.begin(), cells.end(), 0);
  shuffle(cells, rng);
  start_cells.assign(cells.begin(), cells.begin() + starts);
  std::vector<int> rest(cells.begin() + starts, cells.end());
  const auto d = grid_steps(nx, ny, open, start_cells[0]);
  const auto far = std::max_element(rest.begin(), rest.end(), [&](int a, int b) { return d[a] < d[b]; });
  target_cells = {*far};
  rest.erase(far);
  target_cells.insert(target_cells.end(), rest.begin(), rest.begin() + (targets - 1));
}

}  // namespace

bool make_grid(const MazeParams& p, Rng& rng, Maze& m) {
  const double cell = p.at("cell");
  const int nx = std::max(1, static_cast<int>(std::floor(m.width / cell)));
  const int ny = std::max(1, static_cast<int>(std::floor(m.height / cell)));
  const double cw = m.width / nx, ch = m.height / ny;
  const auto open = grid_tree(nx, ny, p.at("loops"), rng);
  std::vector<Segment> walls;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      if (!open[j * (nx - 1) + i]) walls.push_back({{mm((i + 1) * cw), mm(j * ch)}, {mm((i + 1) * cw), mm((j + 1) * ch)}});
    }
  }
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      if (!open[(nx - 1) * ny + j * nx + i])
        walls.push_back({{mm(i * cw), mm((j + 1) * ch)}, {mm((i + 1) * cw), mm((j + 1) * ch)}});
    }
  }
  m.segments = merge_walls(walls);
  std::vector<int> sc, tc;
  place_in_cells(nx, ny, open, param_int(p, "starts"), param_int(p, "targets"), rng, sc, tc);
  const auto centre = [&](int c) { return Vec2{mm((c % nx + 0.5) * cw), mm((c / nx + 0.5) * ch)}; };
  for (int c : sc) m.starts.push_back({centre(c), (draw_int(rng, 4) * 90 - 180) * std::numbers::pi / 180.0});
  for (int c : tc) m.targets.push_back(centre(c));
  return true;
}

namespace {

// Cut positions 0 = c[0] < c[1] < ... < c[n] = length, each inner one moved by up to `jitter` of a part.
std::vector<double> jittered_cuts(double length, int n, double jitter, Rng& rng) {
  std::vector<double> c{0.0};
  const double part = length / n;
  for (int k = 1; k < n; ++k) c.push_back(mm(k * part + draw_mm(rng, -jitter * part, jitter * part)));
  c.push_back(length);
  return c;
}

}  // namespace

bool make_rooms(const MazeParams& p, Rng& rng, Maze& m) {
  const int nx = param_int(p, "rooms_x"), ny = param_int(p, "rooms_y");
  const double door = p.at("door"), jitter = p.at("jitter");
  const auto xs = jittered_cuts(m.width, nx, jitter, rng), ys = jittered_cuts(m.height, ny, jitter, rng);
  const auto open = grid_tree(nx, ny, p.at("loops"), rng);
  std::vector<Segment> walls;
  // A wall from a to b along one axis, with a doorway of width `door` at a random place when `doorway`.
  const auto wall = [&](bool vertical, double at, double a, double b, bool doorway) {
    const auto seg = [&](double u, double v) {
      if (v - u <= 0.0) return;
      walls.push_back(vertical ? Segment{{at, u}, {at, v}} : Segment{{u, at}, {v, at}});
    };
    if (!doorway) return seg(a, b);
    const double lo = draw_mm(rng, a + 2.0, b - 2.0 - door);
    seg(a, lo);
    seg(lo + door, b);
  };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) wall(true, xs[i + 1], ys[j], ys[j + 1], open[j * (nx - 1) + i]);
  }
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i < nx; ++i) wall(false, ys[j + 1], xs[i], xs[i + 1], open[(nx - 1) * ny + j * nx + i]);
  }
  m.segments = merge_walls(walls);
  std::vector<int> sc, tc;
  place_in_cells(nx, ny, open, param_int(p, "starts"), param_int(p, "targets"), rng, sc, tc);
  const double margin = kDefaultClearance + 2.0;
  const auto inside = [&](int c) {
    const int i = c % nx, j = c / nx;
    return Vec2{draw_mm(rng, xs[i] + margin, xs[i + 1] - margin), draw_mm(rng, ys[j] + margin, ys[j + 1] - margin)};
  };
  for (int c : sc) {
    const Vec2 at = inside(c);
    m.starts.push_back({at, draw_heading(rng, 15)});
  }
  for (int c : tc) m.targets.push_back(inside(c));
  return true;
}

namespace {

// A point with at least `room` cm of clearance, drawn in [lo, hi]; false after 1000 draws.
bool free_spot(const Maze& m, Vec2 lo, Vec2 hi, double room, Rng& rng, Vec2& out) {
  for (int k = 0; k < 1000; ++k) {
    out = {draw_mm(rng, lo.x, hi.x), draw_mm(rng, lo.y, hi.y)};
    if (clearance(m, out) > room) return true;
  }
  return false;
}

// One box or disc of size in [lo, hi] cm, inside [a, b].
void add_obstacle(Maze& m, bool disc, double lo, double hi, Vec2 a, Vec2 b, Rng& rng) {
  if (disc) {
    const double r = draw_mm(rng, lo, hi) / 2.0;
    m.circles.push_back({{draw_mm(rng, a.x + r, b.x - r), draw_mm(rng, a.y + r, b.y - r)}, r});
    return;
  }
  const double w = draw_mm(rng, lo, hi), h = draw_mm(rng, lo, hi);
  const Vec2 c{draw_mm(rng, a.x, b.x - w), draw_mm(rng, a.y, b.y - h)};
  m.boxes.push_back({c, {mm(c.x + w), mm(c.y + h)}});
}

bool place_points(Maze& m, const MazeParams& p, Rng& rng, double far) {
  const double room = kDefaultClearance + 1.0;
  const Vec2 lo{room, room}, hi{m.width - room, m.height - room};
  for (int s = 0; s < param_int(p, "starts"); ++s) {
    Vec2 at;
    if (!free_spot(m, lo, hi, room, rng, at)) return false;
    m.starts.push_back({at, draw_heading(rng, 15)});
  }
  for (int t = 0; t < param_int(p, "targets"); ++t) {
    Vec2 at;
    int k = 0;
    do {
      if (!free_spot(m, lo, hi, room, rng, at) || ++k > 1000) return false;
    } while (t == 0 && distance(at, m.starts[0].position) < far);
    m.targets.push_back(at);
  }
  return true;
}

}  // namespace

bool make_pillars(const MazeParams& p, Rng& rng, Maze& m) {
  const double lo = p.at("size_min"), hi = std::max(lo, p.at("size_max"));
  const double area = p.at("density") * m.width * m.height;
  double covered = 0.0;
  for (int k = 0; k < 10'000 && covered < area; ++k) {
    const bool disc = rng.uniform() < p.at("discs");
    add_obstacle(m, disc, lo, hi, {0, 0}, {m.width, m.height}, rng);
    if (disc) {
      covered += std::numbers::pi * m.circles.back().radius * m.circles.back().radius;
    } else {
      const auto& b = m.boxes.back();
      covered += (b.hi.x - b.lo.x) * (b.hi.y - b.lo.y);
    }
  }
  return place_points(m, p, rng, 0.4 * std::hypot(m.width, m.height));
}

bool make_corridors(const MazeParams& p, Rng& rng, Maze& m) {
  const double w = m.width, h = m.height, corridor = p.at("corridor");
  const double length = mm(p.at("length") * w);
  m.segments.push_back({{0, mm(h - corridor)}, {length, mm(h - corridor)}});
  const double size = p.at("obstacle_size");
  for (int k = 0; k < param_int(p, "obstacles"); ++k) {
    add_obstacle(m, rng.coin(), 0.5 * size, size, {0.3 * w, 0.12 * h}, {0.88 * w, h - corridor - 2.0}, rng);
  }
  const int starts = param_int(p, "starts");
  for (int s = 0; s < starts; ++s) {
    const double x = mm(corridor / 2.0 + s * (length - corridor) / std::max(1, starts));
    m.starts.push_back({{std::max(x, kDefaultClearance + 1.0), mm(h - corridor / 2.0)}, 0.0});
  }
  const double room = kDefaultClearance + 1.0;
  for (int t = 0; t < param_int(p, "targets"); ++t) {
    Vec2 at;
    if (!free_spot(m, {0.7 * w, room}, {w - room, 0.3 * h}, room, rng, at)) return false;
    m.targets.push_back(at);
  }
  if (rng.coin()) {  // mirrored: the corridor along the top right, the target bottom left
    for (auto& s : m.segments) s = {{mm(w - s.b.x), s.b.y}, {mm(w - s.a.x), s.a.y}};
    for (auto& b : m.boxes) b = {{mm(w - b.hi.x), b.lo.y}, {mm(w - b.lo.x), b.hi.y}};
    for (auto& c : m.circles) c.centre.x = mm(w - c.centre.x);
    for (auto& t : m.targets) t.x = mm(w - t.x);
    for (auto& s : m.starts) {
      s.position.x = mm(w - s.position.x);
      s.heading = std::numbers::pi;
    }
  }
  return true;
}

}  // namespace evonav::mazes::families
