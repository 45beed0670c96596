#include "mazes/distance_field.hpp"

#include "mazes/geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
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
template <class Blocked>
void mark(const Grid& g, std::vector<char>& free, Vec2 lo, Vec2 hi, const Blocked& blocked) {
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

// The field of one target by Dijkstra's algorithm on a bucket queue (Dial's): a bucket holds the cells whose
// distance lies in [k h, (k + 1) h), and no move is shorter than h, so no cell of a bucket can shorten another of the
// same bucket and each bucket's cells are final when it is reached. Every distance is the least over paths of the
// sums taken along them, the one fixed point of d(v) = min(start(v), min over moves u -> v of d(u) + length), which
// a binary heap reaches too: the same bits, in fewer operations. A sum that rounds into the bucket being emptied is
// put in that bucket and still taken, so rounding can never lose a shortening.
// Each move as offsets on a grid `w` cells wide: to the cell it reaches and, for a knight move, to the two cells
// beside its line that must be free (the cell itself for the other moves, which is free).
struct Step {
  std::ptrdiff_t to, a, b;
  double length;  // cm
};
std::array<Step, kMoves> padded_steps(int w, double h) {
  std::array<Step, kMoves> steps;
  const Move* m = moves();
  const auto row = static_cast<std::ptrdiff_t>(w);
  for (int k = 0; k < kMoves; ++k) {
    const int di = m[k].di, dj = m[k].dj;
    std::ptrdiff_t a = 0, b = 0;
    if (std::abs(di) + std::abs(dj) == 3) {
      const bool tall = std::abs(dj) == 2;
      a = (tall ? dj / 2 : 0) * row + (tall ? 0 : di / 2);
      b = (tall ? dj / 2 : dj) * row + (tall ? di : di / 2);
    }
    steps[static_cast<std::size_t>(k)] = {dj * row + di, a, b, m[k].length * h};
  }
  return steps;
}

std::vector<double> field_of(const Grid& g, const std::vector<char>& free, Vec2 target, double touch) {
  // The search runs on a copy of the grid with a border of two blocked cells, so that every move and the cells a
  // knight move passes over are fixed offsets, with no bounds to test.
  const int w = g.nx + 4;
  const auto padded = [w](int i, int j) {
    return static_cast<std::size_t>(j + 2) * w + static_cast<std::size_t>(i + 2);
  };
  std::vector<char> open(static_cast<std::size_t>(w) * (g.ny + 4), 0);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) open[padded(i, j)] = free[g.at(i, j)];
  }
  std::vector<double> d(open.size(), DistanceField::kInfinity);
  struct Item {
    double d;
    std::uint32_t cell;
  };
  // A move is at most sqrt(5) cells, so a cell lands at most 3 buckets past the one being emptied (and the start
  // cells within 3 of the first): a ring of 4 buckets is enough; 8 keeps the index a mask.
  constexpr std::size_t kRing = 8;
  std::vector<Item> ring[kRing];
  std::size_t pending = 0;
  std::size_t current = 0;  // the bucket being emptied
  const auto bucket_of = [&](double v) {
    const double k = std::floor(v / g.h);
    return std::max(current, k < 0.0 ? std::size_t{0} : static_cast<std::size_t>(k));
  };
  const auto push = [&](double v, std::size_t cell) {
    ring[bucket_of(v) % kRing].push_back({v, static_cast<std::uint32_t>(cell)});
    ++pending;
  };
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
      d[padded(i, j)] = std::max(0.0, r - touch);
      push(d[padded(i, j)], padded(i, j));
    }
  }
  const auto steps = padded_steps(w, g.h);
  for (; pending > 0; ++current) {
    auto& bucket = ring[current % kRing];
    for (std::size_t n = 0; n < bucket.size(); ++n) {  // the bucket may grow while it is emptied
      const Item item = bucket[n];
      --pending;
      const std::ptrdiff_t u = item.cell;
      if (item.d > d[static_cast<std::size_t>(u)]) continue;  // shortened since it was put here
      for (const Step& st : steps) {
        const auto v = static_cast<std::size_t>(u + st.to);
        if (!open[v] || !open[static_cast<std::size_t>(u + st.a)] || !open[static_cast<std::size_t>(u + st.b)])
          continue;
        const double dv = item.d + st.length;
        if (dv < d[v]) {
          d[v] = dv;
          push(dv, v);
        }
      }
    }
    bucket.clear();
  }
  std::vector<double> out(free.size());
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) out[g.at(i, j)] = d[padded(i, j)];
  }
  return out;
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
