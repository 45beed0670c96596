#include "evolution/search/nsga2.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace evonav::evolution {

bool dominates(const Objs& a, const Objs& b) {
  bool better = false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k] > b[k]) return false;
    better = better || a[k] < b[k];
  }
  return better;
}

namespace {

// The fronts of a rank vector, each in ascending index order (as the general sort below builds them).
std::vector<std::vector<int>> fronts_of(const std::vector<int>& rank) {
  std::vector<std::vector<int>> fronts;
  for (int p = 0; p < static_cast<int>(rank.size()); ++p) {
    if (rank[p] >= static_cast<int>(fronts.size())) fronts.resize(static_cast<std::size_t>(rank[p]) + 1);
    fronts[static_cast<std::size_t>(rank[p])].push_back(p);
  }
  return fronts;
}

// Two objectives without NaN: a sweep in (first, second) order, O(n log n + n * fronts) instead of n^2 dominance
// tests. Every point before p in that order is no worse in the first objective, so a different one dominates p
// iff it is no worse in the second. The smallest second objective of each front so far never decreases from one
// front to the next (each member of front k + 1 has a dominator in front k), so p belongs to the first front
// whose smallest second objective exceeds p's. Equal points are one step: they do not dominate each other.
std::vector<int> ranks_two_objectives(const std::vector<Objs>& objs) {
  const int n = static_cast<int>(objs.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  const auto less = [&](int a, int b) {
    return objs[a][0] != objs[b][0] ? objs[a][0] < objs[b][0] : objs[a][1] < objs[b][1];
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<int> rank(n, 0);
  std::vector<double> lowest;  // per front so far: its smallest second objective
  for (int i = 0; i < n;) {
    const double second = objs[order[i]][1];
    const int k = static_cast<int>(std::upper_bound(lowest.begin(), lowest.end(), second) - lowest.begin());
    if (k == static_cast<int>(lowest.size())) lowest.push_back(second);
    lowest[k] = std::min(lowest[k], second);
    int j = i;
    for (; j < n && !less(order[i], order[j]); ++j) rank[order[j]] = k;  // order[i] and its equals
    i = j;
  }
  return rank;
}

bool two_objectives_without_nan(const std::vector<Objs>& objs) {
  return std::all_of(objs.begin(), objs.end(),
                     [](const Objs& o) { return o.size() == 2 && !std::isnan(o[0]) && !std::isnan(o[1]); });
}

}  // namespace

std::vector<std::vector<int>> non_dominated_sort(const std::vector<Objs>& objs, std::vector<int>* rank_out) {
  const int n = static_cast<int>(objs.size());
  if (n > 0 && two_objectives_without_nan(objs)) {
    auto rank = ranks_two_objectives(objs);
    auto fronts = fronts_of(rank);
    if (rank_out) *rank_out = std::move(rank);
    return fronts;
  }
  std::vector<std::vector<int>> dominated(n);
  std::vector<int> count(n, 0), rank(n, 0);
  std::vector<std::vector<int>> fronts(1);
  for (int p = 0; p < n; ++p) {
    for (int q = p + 1; q < n; ++q) {
      if (dominates(objs[p], objs[q])) {
        dominated[p].push_back(q);
        ++count[q];
      } else if (dominates(objs[q], objs[p])) {
        dominated[q].push_back(p);
        ++count[p];
      }
    }
  }
  for (int p = 0; p < n; ++p) {
    if (count[p] == 0) fronts[0].push_back(p);
  }
  for (std::size_t i = 0; i < fronts.size() && !fronts[i].empty(); ++i) {
    std::vector<int> next;
    for (int p : fronts[i]) {
      rank[p] = static_cast<int>(i);
      for (int q : dominated[p]) {
        if (--count[q] == 0) next.push_back(q);
      }
    }
    std::sort(next.begin(), next.end());
    if (!next.empty()) fronts.push_back(std::move(next));
  }
  if (fronts.back().empty()) fronts.pop_back();
  if (rank_out) *rank_out = std::move(rank);
  return fronts;
}

std::vector<double> crowding_distance(const std::vector<Objs>& objs, const std::vector<int>& front) {
  const int m = static_cast<int>(front.size());
  std::vector<double> d(m, 0.0);
  if (m == 0) return d;
  const double inf = std::numeric_limits<double>::infinity();
  if (m <= 2) return std::vector<double>(m, inf);
  std::vector<int> order(m);
  for (std::size_t k = 0; k < objs[front[0]].size(); ++k) {
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return objs[front[a]][k] < objs[front[b]][k]; });
    const double lo = objs[front[order.front()]][k], hi = objs[front[order.back()]][k];
    if (!(hi > lo)) continue;  // constant objective (e.g. the held one of a SOOP): no information
    d[order.front()] = inf;
    d[order.back()] = inf;
    for (int i = 1; i + 1 < m; ++i) {
      d[order[i]] += (objs[front[order[i + 1]]][k] - objs[front[order[i - 1]]][k]) / (hi - lo);
    }
  }
  return d;
}

int tournament(const std::vector<int>& rank, const std::vector<double>& crowding, Rng& rng) {
  const auto n = static_cast<std::uint64_t>(rank.size());
  const int a = static_cast<int>(rng.below(n));
  int b = static_cast<int>(rng.below(n - 1));
  if (b >= a) ++b;  // two distinct members
  if (rank[a] != rank[b]) return rank[a] < rank[b] ? a : b;
  if (crowding[a] != crowding[b]) return crowding[a] > crowding[b] ? a : b;
  return rng.coin() ? a : b;
}

void rank_and_crowding(const std::vector<Objs>& objs, std::vector<int>& rank, std::vector<double>& crowding) {
  const auto fronts = non_dominated_sort(objs, &rank);
  crowding.assign(objs.size(), 0.0);
  for (const auto& f : fronts) {
    const auto d = crowding_distance(objs, f);
    for (std::size_t i = 0; i < f.size(); ++i) crowding[f[i]] = d[i];
  }
}

Survivors survive(const std::vector<Objs>& objs, int n) {
  if (n > static_cast<int>(objs.size()))
    throw std::invalid_argument("survive: " + std::to_string(n) + " survivors asked of " + std::to_string(objs.size()) +
                                " candidates");
  Survivors s;
  const auto fronts = non_dominated_sort(objs, &s.candidate_rank);
  const auto& rank = s.candidate_rank;
  for (const auto& f : fronts) {
    const auto d = crowding_distance(objs, f);
    std::vector<int> order(f.size());
    std::iota(order.begin(), order.end(), 0);
    const int room = n - static_cast<int>(s.index.size());
    if (static_cast<int>(f.size()) > room) {
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return d[a] > d[b]; });
      order.resize(room);
    }
    for (int i : order) {
      s.index.push_back(f[i]);
      s.rank.push_back(rank[f[i]]);
      s.crowding.push_back(d[i]);
    }
    if (static_cast<int>(s.index.size()) == n) break;
  }
  return s;
}

double hypervolume_max2d(std::vector<std::pair<double, double>> pts, std::pair<double, double> ref) {
  // Sweep by the first objective, best first; each point adds the strip above the best second objective so far.
  std::erase_if(pts, [&](const auto& p) { return !(p.first > ref.first && p.second > ref.second); });
  std::sort(pts.begin(), pts.end(),
            [](const auto& a, const auto& b) { return a.first != b.first ? a.first > b.first : a.second > b.second; });
  double area = 0.0, best2 = ref.second;
  for (const auto& [f1, f2] : pts) {
    if (f2 > best2) {
      area += (f1 - ref.first) * (f2 - best2);
      best2 = f2;
    }
  }
  return area;
}

double hypervolume_min2d(std::vector<std::pair<double, double>> pts, std::pair<double, double> ref) {
  for (auto& p : pts) p = {-p.first, -p.second};
  return hypervolume_max2d(std::move(pts), {-ref.first, -ref.second});
}

Nsga2Result nsga2(const Problem& problem, const Nsga2Options& o) {
  const int nv = static_cast<int>(problem.lo.size());
  if (o.population < 2)
    throw std::invalid_argument("nsga2: population = " + std::to_string(o.population) + " must be >= 2");
  if (nv == 0 || problem.hi.size() != problem.lo.size())
    throw std::invalid_argument("nsga2: " + std::to_string(problem.lo.size()) + " lower and " +
                                std::to_string(problem.hi.size()) + " upper bounds (need the same count, at least 1)");
  const Breeding breeding{o.crossover_probability, o.eta_c, o.eta_m,
                          o.mutation_probability < 0 ? 1.0 / nv : o.mutation_probability};
  std::vector<controllers::GeneBounds> bounds;
  for (int v = 0; v < nv; ++v) bounds.push_back({problem.lo[v], problem.hi[v]});
  struct Member {
    std::vector<double> x;
    Objs f;
  };
  Rng init = stream(o.seed, "initial");
  std::vector<Member> pop(o.population, Member{std::vector<double>(nv), Objs(problem.objectives)});
  for (auto& m : pop) {
    for (int v = 0; v < nv; ++v) m.x[v] = init.uniform(problem.lo[v], problem.hi[v]);
    problem.evaluate(m.x, m.f);
  }
  for (int g = 1; g <= o.generations; ++g) {
    std::vector<Rng> sel = {stream(o.seed, "tournament", g)};
    Rng cx = stream(o.seed, "crossover", g), mut = stream(o.seed, "mutation", g);
    GenerationHooks<Member> hooks;
    hooks.objectives = [](const Member& m) { return m.f; };
    hooks.vary = [&](const Member&, const Member&, Member& c1, Member& c2, int) {
      breed_pair(c1.x, c2.x, bounds, breeding, cx, mut);
    };
    hooks.evaluate = [&](std::vector<std::vector<Member>>& kids) {
      for (auto& k : kids[0]) problem.evaluate(k.x, k.f);
    };
    next_generation(pop, {{0, o.population}}, sel, hooks);
  }
  Nsga2Result r;
  for (auto& m : pop) {
    r.x.push_back(std::move(m.x));
    r.f.push_back(std::move(m.f));
  }
  std::vector<double> crowd;
  rank_and_crowding(r.f, r.rank, crowd);
  return r;
}

}  // namespace evonav::evolution
