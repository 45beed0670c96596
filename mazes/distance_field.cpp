#include "mazes/distance_field.hpp"

#include "mazes/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <queue>
#include <utility>

namespace evonav::mazes {

namespace {

struct Grid {
  double h;
  int nx, ny;
  Vec2 centre(int i, int j) const { return {(i + 0.5) * h, (j + 0.5) * h}; }
  std::size_t at(int i, int j) const { return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + i; }
};

// Marks blocked every cell whose centre passes `blocked` within the box [lo, hi] (cm), clipped to the grid.
void mark(const Grid& g, std::vector<char>& free, Vec2 lo, Vec2 hi, const std::function<bool(Vec2)>& blocked) {
  const int i0 = std::max(0, static_cast<int>(std::floor(lo.x / g.h))),
            i1 = std::min(g.nx - 1, static_cast<int>(std::ceil(hi.x / g.h)));
  const int j0 = std::max(0, static_cast<int>(std::floor(lo.y / g.h))),
            j1 = std::min(g.ny - 1, static_cast<int>(std::ceil(hi.y / g.h)));
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      if (free[g.at(i, j)] && blocked(g.centre(i, j))) free[g.at(i, j)] = 0;
    }
  }
}

std::vector<char> free_cells(const Maze& m, const Grid& g, double r) {
  std::vector<char> free(static_cast<std::size_t>(g.nx) * g.ny, 1);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const Vec2 c = g.centre(i, j);
      if (c.x < r || c.y < r || c.x > m.width - r || c.y > m.height - r) free[g.at(i, j)] = 0;
    }
  }
  const Vec2 grow{r, r};
  for (const auto& s : m.segments) {
    const Vec2 lo{std::min(s.a.x, s.b.x), std::min(s.a.y, s.b.y)}, hi{std::max(s.a.x, s.b.x), std::max(s.a.y, s.b.y)};
    mark(g, free, lo - grow, hi + grow, [&](Vec2 p) { return distance_to_segment(p, s) < r; });
  }
  for (const auto& b : m.boxes)
    mark(g, free, b.lo - grow, b.hi + grow, [&](Vec2 p) { return signed_distance_to_box(p, b) < r; });
  for (const auto& c : m.circles) {
    const Vec2 reach{c.radius + r, c.radius + r};
    mark(g, free, c.centre - reach, c.centre + reach, [&](Vec2 p) { return signed_distance_to_circle(p, c) < r; });
  }
  return free;
}

// The 16 moves: the 8 neighbours and the 8 knight moves.
struct Move {
  int di, dj;
  double length;  // in cells
};
constexpr int kMoves = 16;
const Move* moves() {
  static const Move m[kMoves] = {{1, 0, 1.0},
                                 {-1, 0, 1.0},
                                 {0, 1, 1.0},
                                 {0, -1, 1.0},
                                 {1, 1, std::sqrt(2.)},
                                 {1, -1, std::sqrt(2.)},
                                 {-1, 1, std::sqrt(2.)},
                                 {-1, -1, std::sqrt(2.)},
                                 {1, 2, std::sqrt(5.)},
                                 {2, 1, std::sqrt(5.)},
                                 {-1, 2, std::sqrt(5.)},
                                 {-2, 1, std::sqrt(5.)},
                                 {1, -2, std::sqrt(5.)},
                                 {2, -1, std::sqrt(5.)},
                                 {-1, -2, std::sqrt(5.)},
                                 {-2, -1, std::sqrt(5.)}};
  return m;
}

std::vector<double> field_of(const Grid& g, const std::vector<char>& free, Vec2 target, double touch) {
  std::vector<double> d(free.size(), DistanceField::kInfinity);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  // Cells near the disc start at their straight-line distance to it.
  const double reach = touch + 2.0 * g.h;
  const int i0 = std::max(0, static_cast<int>(std::floor((target.x - reach) / g.h))),
            i1 = std::min(g.nx - 1, static_cast<int>(std::ceil((target.x + reach) / g.h)));
  const int j0 = std::max(0, static_cast<int>(std::floor((target.y - reach) / g.h))),
            j1 = std::min(g.ny - 1, static_cast<int>(std::ceil((target.y + reach) / g.h)));
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const double r = distance(g.centre(i, j), target);
      if (!free[g.at(i, j)] || r > reach) continue;
      d[g.at(i, j)] = std::max(0.0, r - touch);
      queue.push({d[g.at(i, j)], g.at(i, j)});
    }
  }
  const Move* m = moves();
  while (!queue.empty()) {
    const auto [du, u] = queue.top();
    queue.pop();
    if (du > d[u]) continue;
    const int ui = static_cast<int>(u % static_cast<std::size_t>(g.nx)), uj = static_cast<int>(u / g.nx);
    for (int k = 0; k < kMoves; ++k) {
      const int vi = ui + m[k].di, vj = uj + m[k].dj;
      if (vi < 0 || vj < 0 || vi >= g.nx || vj >= g.ny || !free[g.at(vi, vj)]) continue;
      if (std::abs(m[k].di) + std::abs(m[k].dj) == 3) {  // a knight move: over the two cells beside its line
        const bool tall = std::abs(m[k].dj) == 2;
        const int ai = ui + (tall ? 0 : m[k].di / 2), aj = uj + (tall ? m[k].dj / 2 : 0);
        const int bi = ui + (tall ? m[k].di : m[k].di / 2), bj = uj + (tall ? m[k].dj / 2 : m[k].dj);
        if (!free[g.at(ai, aj)] || !free[g.at(bi, bj)]) continue;
      }
      const double dv = du + m[k].length * g.h;
      if (dv < d[g.at(vi, vj)]) {
        d[g.at(vi, vj)] = dv;
        queue.push({dv, g.at(vi, vj)});
      }
    }
  }
  return d;
}

}  // namespace

DistanceField::DistanceField(const Maze& maze, double radius, double touch_radius, double cell) : cell_(cell) {
  nx_ = std::max(1, static_cast<int>(std::ceil(maze.width / cell)));
  ny_ = std::max(1, static_cast<int>(std::ceil(maze.height / cell)));
  const Grid g{cell, nx_, ny_};
  free_ = free_cells(maze, g, radius);
  for (const auto& t : maze.targets) fields_.push_back(field_of(g, free_, t, touch_radius));
}

double DistanceField::distance(int t, Vec2 p) const {
  const int i = static_cast<int>(std::floor(p.x / cell_)), j = static_cast<int>(std::floor(p.y / cell_));
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return kInfinity;
  const Grid g{cell_, nx_, ny_};
  return fields_[static_cast<std::size_t>(t)][g.at(i, j)] + mazes::distance(p, g.centre(i, j));
}

std::vector<std::shared_ptr<const SharedDistanceField>> shared_fields(const std::vector<Maze>& mazes, double radius,
                                                                      double touch_radius) {
  std::vector<std::shared_ptr<const SharedDistanceField>> out;
  out.reserve(mazes.size());
  for (const auto& m : mazes) out.push_back(std::make_shared<SharedDistanceField>(m, radius, touch_radius));
  return out;
}

}  // namespace evonav::mazes
