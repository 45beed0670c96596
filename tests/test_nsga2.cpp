// NSGA-II: sorting and crowding on hand-made sets, tournament, survival, and ZDT1-3 hypervolumes.
#include "evolution/random.hpp"
#include "evolution/search/nsga2.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace evonav::evolution;

TEST(Nsga2, DominanceIsStrictInOneObjective) {
  EXPECT_TRUE(dominates({1, 2}, {2, 2}));
  EXPECT_FALSE(dominates({1, 2}, {1, 2}));
  EXPECT_FALSE(dominates({1, 3}, {2, 2}));
  EXPECT_TRUE(dominates({0, 0, 0}, {0, 0, 1}));
}

TEST(Nsga2, SortsHandMadeSetIntoFronts) {
  // Front 0: (1,5) (2,3) (4,1); front 1: (3,4) (5,2); front 2: (6,6). (5,2) is dominated by (4,1) only.
  const std::vector<Objs> pts = {{3, 4}, {1, 5}, {6, 6}, {2, 3}, {5, 2}, {4, 1}};
  std::vector<int> rank;
  const auto fronts = non_dominated_sort(pts, &rank);
  ASSERT_EQ(fronts.size(), 3u);
  EXPECT_EQ(fronts[0], (std::vector<int>{1, 3, 5}));
  EXPECT_EQ(fronts[1], (std::vector<int>{0, 4}));
  EXPECT_EQ(fronts[2], (std::vector<int>{2}));
  EXPECT_EQ(rank, (std::vector<int>{1, 0, 2, 0, 1, 0}));
}

TEST(Nsga2, DuplicatesShareAFront) {
  const std::vector<Objs> pts = {{1, 1}, {1, 1}, {2, 2}};
  const auto fronts = non_dominated_sort(pts);
  EXPECT_EQ(fronts[0], (std::vector<int>{0, 1}));
}

// The fronts by their definition: front k holds the points that no other remaining point dominates once fronts
// 0..k-1 are removed; each front in ascending index order.
std::vector<std::vector<int>> fronts_by_peeling(const std::vector<Objs>& pts) {
  std::vector<std::vector<int>> fronts;
  std::vector<char> left(pts.size(), 1);
  for (std::size_t removed = 0; removed < pts.size();) {
    std::vector<int> front;
    for (std::size_t p = 0; p < pts.size(); ++p) {
      bool dominated = false;
      for (std::size_t q = 0; q < pts.size() && !dominated; ++q) dominated = left[q] && dominates(pts[q], pts[p]);
      if (left[p] && !dominated) front.push_back(static_cast<int>(p));
    }
    for (int p : front) left[static_cast<std::size_t>(p)] = 0;
    removed += front.size();
    fronts.push_back(std::move(front));
  }
  return fronts;
}

TEST(Nsga2, SortEqualsTheDefinitionWithTiesAndEqualPoints) {
  // Two objectives take the sweep, three the pairwise sort; both against peeling. Values from a small grid give
  // ties in one objective, equal points and +-0.
  Rng rng = stream(5, "sort-test");
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 1 + static_cast<int>(rng.below(60));
    const int m = trial % 4 == 3 ? 3 : 2;
    const double grid = trial % 2 == 0 ? 4.0 : 1000.0;
    std::vector<Objs> pts(static_cast<std::size_t>(n), Objs(static_cast<std::size_t>(m)));
    for (auto& p : pts) {
      for (auto& v : p) v = std::floor(rng.uniform() * grid) - (rng.coin() ? 0.0 : grid / 2);
    }
    if (trial % 5 == 0) pts[0][0] = -0.0 * pts[0][0];
    std::vector<int> rank;
    const auto fronts = non_dominated_sort(pts, &rank);
    const auto expected = fronts_by_peeling(pts);
    ASSERT_EQ(fronts, expected) << "trial " << trial;
    for (std::size_t k = 0; k < expected.size(); ++k) {
      for (int p : expected[k]) EXPECT_EQ(rank[static_cast<std::size_t>(p)], static_cast<int>(k));
    }
  }
}

TEST(Nsga2, SortLeavesNanToThePairwiseRule) {
  // A NaN compares false both ways, so dominates() counts it as no worse than anything: (NaN, 1) dominates (0, 2)
  // through the second objective, and (0, 2) dominates (NaN, 3). The sweep would misplace such points, so sets with
  // a NaN take the pairwise sort.
  const double nan = std::nan("");
  const std::vector<Objs> pts = {{nan, 3}, {0, 2}, {nan, 1}};
  EXPECT_EQ(non_dominated_sort(pts), fronts_by_peeling(pts));
  EXPECT_EQ(non_dominated_sort(pts), (std::vector<std::vector<int>>{{2}, {1}, {0}}));
}

TEST(Nsga2, CrowdingDistanceByHand) {
  // Front (0,4) (1,2) (3,1) (4,0): ranges 4 and 4. Inner points: (1,2): (3-0)/4 + (4-1)/4 = 1.5;
  // (3,1): (4-1)/4 + (2-0)/4 = 1.25. Ends are infinite.
  const std::vector<Objs> pts = {{3, 1}, {0, 4}, {4, 0}, {1, 2}};
  const auto d = crowding_distance(pts, {0, 1, 2, 3});
  EXPECT_DOUBLE_EQ(d[0], 1.25);
  EXPECT_TRUE(std::isinf(d[1]));
  EXPECT_TRUE(std::isinf(d[2]));
  EXPECT_DOUBLE_EQ(d[3], 1.5);
}

TEST(Nsga2, ConstantObjectiveAddsNoCrowding) {
  // A SOOP: the held objective is 0 for everyone.
  const std::vector<Objs> pts = {{1, 0}, {2, 0}, {4, 0}};
  const auto fronts = non_dominated_sort(pts);
  ASSERT_EQ(fronts.size(), 3u);  // a total order by the first objective
  const auto d = crowding_distance(pts, {0, 1, 2});
  EXPECT_TRUE(std::isinf(d[0]));
}

TEST(Nsga2, SurvivalKeepsFrontsThenCrowding) {
  // Front 0: 4 points; keep 3: the two ends (infinite) and the larger inner crowding (1,2) with 1.5.
  const std::vector<Objs> pts = {{3, 1}, {0, 4}, {4, 0}, {1, 2}, {5, 5}};
  const auto s = survive(pts, 3);
  std::vector<int> kept = s.index;
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(kept, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(survive(pts, 5).index.size(), 5u);
  EXPECT_EQ(survive(pts, 5).rank.back(), 1);
}

TEST(Nsga2, TournamentPrefersRankThenCrowding) {
  Rng rng(3);
  const std::vector<int> rank = {0, 1};
  const std::vector<double> crowd = {0.1, 9.0};
  for (int i = 0; i < 50; ++i) EXPECT_EQ(tournament(rank, crowd, rng), 0);
  const std::vector<int> same = {0, 0};
  for (int i = 0; i < 50; ++i) EXPECT_EQ(tournament(same, crowd, rng), 1);
  // Equal rank and crowding: a fair coin.
  const std::vector<double> flat = {1.0, 1.0};
  int zeros = 0;
  for (int i = 0; i < 2000; ++i) zeros += tournament(same, flat, rng) == 0;
  EXPECT_NEAR(zeros, 1000, 5 * std::sqrt(2000 * 0.25));
}

TEST(Nsga2, HypervolumeOnHandMadeFronts) {
  // Maximisation with reference (0,0): (1,3) (2,2) (3,1) -> 3 + 2 + 1 = 6 unit squares... staircase area:
  // sorted by f1 desc: (3,1) adds 3*1, (2,2) adds 2*1, (1,3) adds 1*1 -> 6.
  EXPECT_DOUBLE_EQ(hypervolume_max2d({{1, 3}, {2, 2}, {3, 1}}), 6.0);
  EXPECT_DOUBLE_EQ(hypervolume_max2d({{2, 2}}), 4.0);
  EXPECT_DOUBLE_EQ(hypervolume_max2d({{2, 2}, {1, 1}}), 4.0);           // dominated point adds nothing
  EXPECT_DOUBLE_EQ(hypervolume_max2d({{2, 2}, {-1, 5}, {3, 0}}), 4.0);  // outside the reference box
  EXPECT_DOUBLE_EQ(hypervolume_max2d({}), 0.0);
  EXPECT_DOUBLE_EQ(hypervolume_max2d({{0.5, 2.0}, {1.0, 1.0}}), 1.5);
  // Minimisation, reference (1.1, 1.1): two 1.1 x 0.1 strips overlapping in a 0.1 x 0.1 corner.
  EXPECT_NEAR(hypervolume_min2d({{0, 1}, {1, 0}}, {1.1, 1.1}), 0.11 + 0.11 - 0.01, 1e-12);
}

namespace {

// ZDT problems (Zitzler, Deb, Thiele 2000), 30 variables in [0, 1].
Problem zdt(int which) {
  Problem p;
  p.lo.assign(30, 0.0);
  p.hi.assign(30, 1.0);
  p.evaluate = [which](const std::vector<double>& x, Objs& f) {
    double s = 0;
    for (std::size_t i = 1; i < x.size(); ++i) s += x[i];
    const double g = 1 + 9 * s / (x.size() - 1);
    const double r = x[0] / g;
    const double h = which == 1   ? 1 - std::sqrt(r)
                     : which == 2 ? 1 - r * r
                                  : 1 - std::sqrt(r) - r * std::sin(10 * std::numbers::pi * x[0]);
    f = {x[0], g * h};
  };
  return p;
}

// Hypervolume of the true Pareto front (g = 1), from a dense sample of f1 (non-dominated filter handles ZDT3).
double true_hv(int which) {
  std::vector<std::pair<double, double>> pts;
  for (int i = 0; i <= 200000; ++i) {
    const double f1 = i / 200000.0;
    const double f2 = which == 1   ? 1 - std::sqrt(f1)
                      : which == 2 ? 1 - f1 * f1
                                   : 1 - std::sqrt(f1) - f1 * std::sin(10 * std::numbers::pi * f1);
    pts.push_back({f1, f2});
  }
  return hypervolume_min2d(pts, {1.1, 1.1});
}

double run_hv(int which) {
  Nsga2Options o;
  o.population = 100;
  o.generations = 250;
  o.seed = 2026;
  const auto r = nsga2(zdt(which), o);
  std::vector<std::pair<double, double>> pts;
  for (std::size_t i = 0; i < r.f.size(); ++i) {
    if (r.rank[i] == 0) pts.push_back({r.f[i][0], r.f[i][1]});
  }
  return hypervolume_min2d(pts, {1.1, 1.1});
}

}  // namespace

TEST(Nsga2, TrueFrontHypervolumesMatchTheirIntegrals) {
  // ZDT1: 0.11 + int_0^1 (0.1 + sqrt f) df = 0.11 + 0.1 + 2/3; ZDT2: 0.11 + 0.1 + 1/3.
  EXPECT_NEAR(true_hv(1), 0.11 + 0.1 + 2.0 / 3.0, 1e-4);
  EXPECT_NEAR(true_hv(2), 0.11 + 0.1 + 1.0 / 3.0, 1e-4);
}

class Zdt : public ::testing::TestWithParam<int> {};

TEST_P(Zdt, ReachesWithinTwoPercentOfTheTrueFront) {
  const double target = true_hv(GetParam());
  const double got = run_hv(GetParam());
  EXPECT_GT(got, 0.98 * target) << "ZDT" << GetParam() << ": " << got << " vs " << target;
  EXPECT_LE(got, target + 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Problems, Zdt, ::testing::Values(1, 2, 3));

TEST(Nsga2, OddAndTinyPopulationsWork) {
  Nsga2Options o;
  o.population = 3;
  o.generations = 5;
  EXPECT_EQ(nsga2(zdt(1), o).x.size(), 3u);
  o.population = 2;
  EXPECT_EQ(nsga2(zdt(1), o).x.size(), 2u);
  o.population = 1;
  EXPECT_THROW(nsga2(zdt(1), o), std::invalid_argument);
}

TEST(Nsga2, SameSeedSameResult) {
  Nsga2Options o;
  o.population = 20;
  o.generations = 20;
  const auto a = nsga2(zdt(2), o), b = nsga2(zdt(2), o);
  EXPECT_EQ(a.x, b.x);
  o.seed = 99;
  EXPECT_NE(nsga2(zdt(2), o).x, a.x);
}
