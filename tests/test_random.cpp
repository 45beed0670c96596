// Random streams (SPEC 8): determinism, independence of named streams, ranges, uniformity.
#include "evolution/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace evonav::evolution;

TEST(Random, SameSeedSameSequence) {
  Rng a(123), b(123);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next(), b.next());
}

TEST(Random, StreamsDifferByNameIndexAndSeed) {
  std::set<std::uint64_t> seeds = {stream_seed(1, "tournament", 0, 0), stream_seed(1, "tournament", 1, 0),
                                   stream_seed(1, "tournament", 0, 1), stream_seed(1, "crossover", 0, 0),
                                   stream_seed(2, "tournament", 0, 0)};
  EXPECT_EQ(seeds.size(), 5u);
  EXPECT_EQ(stream_seed(9, "mutation", 4, 2), stream_seed(9, "mutation", 4, 2));
}

TEST(Random, UniformIsInUnitInterval) {
  Rng r(5);
  double lo = 1, hi = 0, sum = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    sum += u;
  }
  // Mean of n uniforms: 0.5 with standard deviation sqrt(1/12/n) = 0.00091; allow 5 sigma.
  EXPECT_NEAR(sum / n, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  EXPECT_LT(lo, 1e-3);
  EXPECT_GT(hi, 1 - 1e-3);
}

TEST(Random, BelowIsUnbiased) {
  Rng r(9);
  const int n = 60000, k = 6;
  std::vector<int> count(k, 0);
  for (int i = 0; i < n; ++i) {
    const auto v = r.below(k);
    ASSERT_LT(v, static_cast<std::uint64_t>(k));
    ++count[v];
  }
  // Each count ~ Binomial(n, 1/6): mean 10000, sd sqrt(n p (1-p)) = 91.3; allow 5 sd.
  for (int c : count) EXPECT_NEAR(c, n / k, 5 * std::sqrt(n * (1.0 / k) * (1 - 1.0 / k)));
}

TEST(Random, NormalHasMeanZeroAndUnitSpread) {
  Rng r(11);
  const int n = 100000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = r.normal();
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    sum2 += z * z;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  // Sampling error: the mean's sd is 1/sqrt(n) = 0.0032, the sample sd's about 1/sqrt(2n) = 0.0022; allow 5 of each.
  EXPECT_NEAR(mean, 0.0, 5 / std::sqrt(n));
  EXPECT_NEAR(sd, 1.0, 5 / std::sqrt(2.0 * n));
}

TEST(Random, NormalHasTheNormalsShareInEveryBandAndTail) {
  // The ziggurat's layers, its wedges and its tail beyond R = 3.44: the share of 10^6 draws in each band against
  // Phi, within 5 binomial standard deviations. Phi(b) - Phi(a) = (erf(b / sqrt 2) - erf(a / sqrt 2)) / 2.
  Rng r(12);
  const int n = 1000000;
  const std::vector<double> edges = {-1e9, -3.5, -3.0, -2.0, -1.0, -0.5, 0.0, 0.5, 1.0, 2.0, 3.0, 3.5, 1e9};
  std::vector<int> count(edges.size() - 1, 0);
  for (int i = 0; i < n; ++i) {
    const double z = r.normal();
    for (std::size_t b = 0; b + 1 < edges.size(); ++b) {
      if (z >= edges[b] && z < edges[b + 1]) ++count[b];
    }
  }
  for (std::size_t b = 0; b + 1 < edges.size(); ++b) {
    const double p = (std::erf(edges[b + 1] / std::sqrt(2.0)) - std::erf(edges[b] / std::sqrt(2.0))) / 2;
    EXPECT_NEAR(count[b] / static_cast<double>(n), p, 5 * std::sqrt(p * (1 - p) / n) + 1e-6)
        << "[" << edges[b] << ", " << edges[b + 1] << ")";
  }
}
