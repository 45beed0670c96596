// The breeding operator: SBX and polynomial mutation keep the bounds and spread as their distribution index implies,
// and breed_pair draws from its streams in its documented order.
#include "evolution/search/breeding.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace evonav::evolution;

TEST(Breeding, SbxNeverLeavesTheBounds) {
  Rng rng(1);
  for (int i = 0; i < 100000; ++i) {
    double a = rng.uniform(-1, 1), b = rng.uniform(-1, 1);
    if (i % 10 == 0) a = -1.0;  // parents on the bound
    sbx_pair(a, b, -1.0, 1.0, 20.0, rng);
    ASSERT_GE(a, -1.0);
    ASSERT_LE(a, 1.0);
    ASSERT_GE(b, -1.0);
    ASSERT_LE(b, 1.0);
  }
}

TEST(Breeding, SbxSpreadFollowsEta) {
  // Far from the bounds, SBX's spread factor beta = |c2 - c1| / |p2 - p1| has density 0.5 (eta+1) beta^eta on
  // [0, 1] and 0.5 (eta+1) beta^-(eta+2) above: P(beta <= 1) = 1/2, E[beta | beta <= 1] = (eta+1)/(eta+2),
  // and the mean of the children equals the mean of the parents. Half of the pairs are left alone (Deb's 0.5).
  for (double eta : {2.0, 20.0}) {
    Rng rng(11);
    int crossed = 0, contracted = 0;
    double sum_contracting = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
      double a = 0.0, b = 1.0;
      sbx_pair(a, b, -1e6, 1e6, eta, rng);
      if (a == 0.0 && b == 1.0) continue;
      ++crossed;
      ASSERT_NEAR(a + b, 1.0, 1e-9);
      const double beta = std::abs(b - a);
      if (beta <= 1.0) {
        ++contracted;
        sum_contracting += beta;
      }
    }
    EXPECT_NEAR(crossed, n / 2, 5 * std::sqrt(n * 0.25)) << eta;
    EXPECT_NEAR(static_cast<double>(contracted) / crossed, 0.5, 5 * std::sqrt(0.25 / crossed)) << eta;
    const double mean = sum_contracting / contracted;
    const double expect = (eta + 1) / (eta + 2);
    // sd of beta given beta <= 1: sqrt((eta+1)/(eta+3) - expect^2)
    const double sd = std::sqrt((eta + 1) / (eta + 3) - expect * expect);
    EXPECT_NEAR(mean, expect, 5 * sd / std::sqrt(contracted)) << eta;
  }
}

TEST(Breeding, MutationNeverLeavesTheBounds) {
  Rng rng(2);
  for (int i = 0; i < 100000; ++i) {
    const double x = i % 3 == 0 ? 0.5 : (i % 3 == 1 ? 5.0 : rng.uniform(0.5, 5.0));
    const double y = polynomial_mutation(x, 0.5, 5.0, 20.0, rng);
    ASSERT_GE(y, 0.5);
    ASSERT_LE(y, 5.0);
  }
}

TEST(Breeding, MutationSpreadFollowsEta) {
  // At the centre of [0, 1] the perturbation delta has density 0.5 (eta+1) (1 - |delta|)^eta (up to a
  // 0.5^(eta+1) correction from the bounds): E|delta| = 1 / (eta + 2), symmetric about 0.
  for (double eta : {5.0, 20.0}) {
    Rng rng(5);
    const int n = 200000;
    double sum_abs = 0, sum = 0;
    for (int i = 0; i < n; ++i) {
      const double d = polynomial_mutation(0.5, 0.0, 1.0, eta, rng) - 0.5;
      sum_abs += std::abs(d);
      sum += d;
    }
    const double expect = 1.0 / (eta + 2);
    const double sd = std::sqrt(2.0 / ((eta + 2) * (eta + 3)) - expect * expect);  // E d^2 = 2/((eta+2)(eta+3))
    EXPECT_NEAR(sum_abs / n, expect, 5 * sd / std::sqrt(n) + std::pow(0.5, eta + 1)) << eta;
    EXPECT_NEAR(sum / n, 0.0, 5 * std::sqrt(2.0 / ((eta + 2) * (eta + 3)) / n)) << eta;
  }
}

TEST(Breeding, APairDrawsCrossoverThenEachChildsMutationsInOrder) {
  // breed_pair is crossover_pair then mutate(x) then mutate(y): the same draws, one gene after another, as the
  // loops written out here, from a crossover stream and a mutation stream of their own.
  const std::vector<evonav::controllers::GeneBounds> bounds = {{-1, 1}, {0, 2}, {-3, 3}, {5, 6}};
  const std::vector<double> p1 = {-0.5, 0.3, 2.0, 5.2}, p2 = {0.7, 1.9, -1.0, 5.9};
  const Breeding b{0.9, 15.0, 20.0, 0.5};
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    auto x = p1, y = p2;
    Rng cx = stream(seed, "cx"), mut = stream(seed, "mut");
    breed_pair(x, y, bounds, b, cx, mut);
    auto ex = p1, ey = p2;
    Rng ecx = stream(seed, "cx"), emut = stream(seed, "mut");
    if (ecx.uniform() < b.crossover) {
      for (std::size_t i = 0; i < bounds.size(); ++i) sbx_pair(ex[i], ey[i], bounds[i].lo, bounds[i].hi, b.eta_c, ecx);
    }
    for (auto* c : {&ex, &ey}) {
      for (std::size_t i = 0; i < bounds.size(); ++i) {
        if (emut.uniform() < b.mutation)
          (*c)[i] = polynomial_mutation((*c)[i], bounds[i].lo, bounds[i].hi, b.eta_m, emut);
      }
    }
    EXPECT_EQ(x, ex) << seed;
    EXPECT_EQ(y, ey) << seed;
    EXPECT_EQ(cx.uniform(), ecx.uniform()) << seed;  // both streams left where the written-out loops leave them
    EXPECT_EQ(mut.uniform(), emut.uniform()) << seed;
  }
}

TEST(Breeding, AMaskedGeneIsNeverMutatedAndTakesNoDraw) {
  const std::vector<evonav::controllers::GeneBounds> bounds(4, {0.0, 1.0});
  const std::vector<bool> mask = {true, false, true, false};
  std::vector<double> x = {0.5, 0.5, 0.5, 0.5};
  Rng mut = stream(3, "mut"), plain = stream(3, "mut");
  mutate(x, bounds, 1.0, 20.0, mut, &mask);
  EXPECT_EQ(x[1], 0.5);
  EXPECT_EQ(x[3], 0.5);
  // Two genes considered: each one draw to decide, one for the mutation itself.
  for (int i = 0; i < 4; ++i) plain.uniform();
  EXPECT_EQ(mut.uniform(), plain.uniform());
  EXPECT_NE(x[0], 0.5);
  EXPECT_NE(x[2], 0.5);
}
