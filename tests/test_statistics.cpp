// Statistics against values worked out by hand and published examples.
#include "trials/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace evonav::trials;

TEST(Statistics, QuantilesInterpolateLinearly) {
  const std::vector<double> v = {7, 1, 3, 5};  // sorted 1 3 5 7
  EXPECT_DOUBLE_EQ(median(v), 4.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 2.5);  // h = 0.75: 1 + 0.75 * 2
  EXPECT_DOUBLE_EQ(quantile(v, 0.75), 5.5);  // h = 2.25: 5 + 0.25 * 2
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 7.0);
  EXPECT_DOUBLE_EQ(median({2, 9, 4}), 4.0);
  EXPECT_THROW(median({}), std::invalid_argument);
}

TEST(Statistics, BoxPlotWhiskersAndOutliers) {
  // 1..9 and 30: q1 = 3.25, q3 = 7.75, IQR 4.5 -> fences -3.5 and 14.5: 30 is an outlier, whiskers 1 and 9.
  const auto b = box_stats({1, 2, 3, 4, 5, 6, 7, 8, 9, 30});
  EXPECT_DOUBLE_EQ(b.q1, 3.25);
  EXPECT_DOUBLE_EQ(b.median, 5.5);
  EXPECT_DOUBLE_EQ(b.q3, 7.75);
  EXPECT_DOUBLE_EQ(b.whisker_lo, 1.0);
  EXPECT_DOUBLE_EQ(b.whisker_hi, 9.0);
  ASSERT_EQ(b.outliers.size(), 1u);
  EXPECT_DOUBLE_EQ(b.outliers[0], 30.0);
  EXPECT_DOUBLE_EQ(b.mean, 7.5);
}

TEST(Statistics, ExactRankSumByHand) {
  // x = {1, 2}, y = {3, 4}: U = 0, the most extreme of C(4, 2) = 6 equally likely splits: p = 2 / 6.
  auto r = wilcoxon_rank_sum({1, 2}, {3, 4});
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.w, 0.0);
  EXPECT_NEAR(r.p, 2.0 / 6.0, 1e-15);
  // x = {1, 2, 3}, y = {4, 5, 6}: p = 2 / C(6, 3) = 0.1; swapping the samples gives U = 9 and the same p.
  EXPECT_NEAR(wilcoxon_rank_sum({1, 2, 3}, {4, 5, 6}).p, 0.1, 1e-15);
  r = wilcoxon_rank_sum({4, 5, 6}, {1, 2, 3});
  EXPECT_DOUBLE_EQ(r.w, 9.0);
  EXPECT_NEAR(r.p, 0.1, 1e-15);
  // x = {1, 3}, y = {2, 4}: U = 1 (3 beats 2). P(U <= 1) = 2 / 6 -> p = 4 / 6.
  EXPECT_NEAR(wilcoxon_rank_sum({1, 3}, {2, 4}).p, 4.0 / 6.0, 1e-15);
}

TEST(Statistics, PublishedExactExample) {
  // R, ?wilcox.test (Hollander & Wolfe): wilcox.test(x, y, alternative = "greater") gives W = 35, p = 0.1272;
  // the two-sided p-value is twice that.
  const std::vector<double> x = {0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46};
  const std::vector<double> y = {1.15, 0.88, 0.90, 0.74, 1.21};
  const auto r = wilcoxon_rank_sum(x, y);
  EXPECT_DOUBLE_EQ(r.w, 35.0);
  EXPECT_TRUE(r.exact);
  EXPECT_NEAR(r.p, 2 * 0.1272, 0.0002);
}

TEST(Statistics, NormalApproximationWithTiesByHand) {
  // x = {1, 2, 2, 3}, y = {2, 3, 4, 5}. Ranks: 1 -> 1; 2,2,2 -> 3; 3,3 -> 5.5; 4 -> 7; 5 -> 8.
  // R_x = 1 + 3 + 3 + 5.5 = 12.5, U = 12.5 - 10 = 2.5. Ties: t = 3 and t = 2: sum(t^3 - t) = 24 + 6 = 30.
  // var = 4*4/12 * (9 - 30 / (8 * 7)) = 16/12 * 8.4642857 = 11.2857143; z = (2.5 - 8 + 0.5) / sqrt(var).
  const auto r = wilcoxon_rank_sum({1, 2, 2, 3}, {2, 3, 4, 5}, /*exact_limit=*/3);
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(r.w, 2.5);
  const double var = 16.0 / 12.0 * (9.0 - 30.0 / 56.0);
  const double z = (2.5 - 8.0 + 0.5) / std::sqrt(var);
  EXPECT_NEAR(r.z, z, 1e-12);
  EXPECT_NEAR(r.p, std::erfc(std::abs(z) / std::sqrt(2.0)), 1e-12);
}

TEST(Statistics, ExactRankSumWithTiesByHand) {
  // x = {1, 1, 1}, y = {2, 2, 3}: mid-ranks 2, 2, 2 | 4.5, 4.5 | 6. x's rank sum 6 is the least of the C(6, 3) = 20
  // ways to pick three of them, and only {2, 2, 2} gives it: the lower tail is 1/20, so p = 2/20.
  const auto r = wilcoxon_rank_sum({1, 1, 1}, {2, 2, 3});
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.w, 0.0);
  EXPECT_NEAR(r.p, 0.1, 1e-15);
}

TEST(Statistics, ExactRankSumWithTiesMatchesEveryPermutation) {
  // x = {1, 2, 2, 3}, y = {2, 3, 4, 5}: mid-ranks 1 | 3 3 3 | 5.5 5.5 | 7 | 8, x's sum 12.5. Every one of the
  // C(8, 4) = 70 ways to pick x's four places, counted here one by one.
  const std::vector<double> ranks = {1, 3, 3, 3, 5.5, 5.5, 7, 8};
  int le = 0, ge = 0, all = 0;
  for (int mask = 0; mask < 256; ++mask) {
    if (__builtin_popcount(mask) != 4) continue;
    double sum = 0;
    for (int k = 0; k < 8; ++k) sum += (mask >> k & 1) ? ranks[k] : 0.0;
    ++all;
    le += sum <= 12.5 ? 1 : 0;
    ge += sum >= 12.5 ? 1 : 0;
  }
  ASSERT_EQ(all, 70);
  const auto r = wilcoxon_rank_sum({1, 2, 2, 3}, {2, 3, 4, 5});
  EXPECT_TRUE(r.exact);
  EXPECT_NEAR(r.p, std::min(1.0, 2.0 * std::min(le, ge) / 70.0), 1e-15);
  // The normal approximation of the same data differs: it is what a larger sample gets.
  EXPECT_GT(std::abs(r.p - wilcoxon_rank_sum({1, 2, 2, 3}, {2, 3, 4, 5}, 3).p), 1e-3);
}

TEST(Statistics, LargeSamplesUseTheNormalApproximation) {
  std::vector<double> x, y;
  for (int i = 0; i < 60; ++i) {
    x.push_back(i * 1.0);
    y.push_back(i * 1.0 + 30.5);
  }
  const auto r = wilcoxon_rank_sum(x, y);
  EXPECT_FALSE(r.exact);
  EXPECT_LT(r.p, 1e-4);
  EXPECT_DOUBLE_EQ(wilcoxon_rank_sum({1, 1, 1}, {1, 1}).p, 1.0);  // all tied
}

TEST(Statistics, HolmAdjustsStepDown) {
  // Sorted 0.01, 0.03, 0.04 of m = 3: 3 * 0.01 = 0.03, max(0.03, 2 * 0.03) = 0.06, max(0.06, 1 * 0.04) = 0.06.
  const auto adj = holm({0.01, 0.04, 0.03});
  EXPECT_NEAR(adj[0], 0.03, 1e-15);
  EXPECT_NEAR(adj[1], 0.06, 1e-15);
  EXPECT_NEAR(adj[2], 0.06, 1e-15);
  EXPECT_EQ(holm({0.6, 0.9})[1], 1.0);  // capped at 1
}

TEST(Statistics, RankBiserialSpansMinusOneToOne) {
  // x all above y: U = nx ny, r = 1; all below: U = 0, r = -1; interleaved 1 3 / 2 4: U = 1, r = 2/4 - 1.
  EXPECT_EQ(rank_biserial(wilcoxon_rank_sum({5, 6, 7}, {1, 2}), 3, 2), 1.0);
  EXPECT_EQ(rank_biserial(wilcoxon_rank_sum({1, 2}, {5, 6, 7}), 2, 3), -1.0);
  EXPECT_EQ(rank_biserial(wilcoxon_rank_sum({1, 3}, {2, 4}), 2, 2), -0.5);
}
