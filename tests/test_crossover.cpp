// The CPNC crossover hook: class matching on hand-made parents, and which genes each phase may change.
#include "controllers/cpnc.hpp"
#include "evolution/search/nsga2.hpp"

#include <gtest/gtest.h>

using namespace evonav;
using namespace evonav::controllers;

namespace {

class Ops final : public CrossoverOps {
 public:
  explicit Ops(std::uint64_t seed) : rng_(seed) {}
  double uniform() override { return rng_.uniform(); }
  void sbx(double& a, double& b, double lo, double hi) override { evolution::sbx_pair(a, b, lo, hi, 20.0, rng_); }

 private:
  evolution::Rng rng_;
};

// A 3-neuron genome whose neuron j has Kohonen vector = k[j] everywhere, Grossberg (g, g), slope 1.
std::vector<double> genome3(std::array<double, 3> k, double g) {
  const Layout l{3};
  std::vector<double> v(l.count(), g);
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 16; ++i) v[l.first(j, i)] = k[j];
  }
  v[l.slope()] = 1.0;
  return v;
}

std::vector<double> random_cpnc(evolution::Rng& rng, int n) {
  const Layout l{n};
  std::vector<double> v(l.count());
  for (int i = 0; i < l.second_begin(); ++i) v[i] = rng.uniform();
  for (int i = l.second_begin(); i < l.slope(); ++i) v[i] = rng.uniform(-1, 1);
  v[l.slope()] = rng.uniform(0.5, 5);
  return v;
}

}  // namespace

TEST(Crossover, ClassMatchingPairsNearestUnmatchedNeurons) {
  // Parent 1 neurons A=0.1, B=0.5, C=0.9; parent 2 neurons D=0.85, E=0.15, G=0.45.
  // Order A, B, C: A -> E (0.05 away), B -> G, C -> D.
  const Layout l{3};
  const auto p1 = genome3({0.1, 0.5, 0.9}, 0.0), p2 = genome3({0.85, 0.15, 0.45}, 0.0);
  EXPECT_EQ(match_classes(p1, p2, l, {0, 1, 2}), (std::vector<int>{1, 2, 0}));
  // Greedy in the given order: parent 2 = (0.3, 0.32, 0.9); order B(0.5) first takes 0.32, then A(0.1) takes 0.3.
  const auto q2 = genome3({0.3, 0.32, 0.9}, 0.0);
  EXPECT_EQ(match_classes(p1, q2, l, {1, 0, 2}), (std::vector<int>{0, 1, 2}));
  // Order A first: A(0.1) takes 0.3 (index 0), B(0.5) takes 0.32 (index 1).
  EXPECT_EQ(match_classes(p1, q2, l, {0, 1, 2}), (std::vector<int>{0, 1, 2}));
  // Ties go to the lowest index of parent 2.
  const auto t2 = genome3({0.7, 0.3, 0.3}, 0.0);
  EXPECT_EQ(match_classes(genome3({0.3, 0.9, 0.9}, 0.0), t2, l, {0, 1, 2}), (std::vector<int>{1, 0, 2}));
}

TEST(Crossover, Phase2CrossesMatchedNeuronsAndKeepsEachChildsOrder) {
  // Kohonen keep; Grossberg of parent 1 = +0.8, of parent 2 = -0.8. With probability 1 every matched pair is
  // SBX-crossed, so child 1's neuron i and child 2's neuron match[i] receive the pair's two SBX children: their
  // sum equals 0.8 + (-0.8) = 0 (SBX keeps the parents' mean when nothing is clipped).
  ControllerParams p;
  p.neurons = 3;
  p.kohonen_crossover = KohonenCrossover::keep;
  const Layout l{3};
  const auto p1 = genome3({0.1, 0.5, 0.9}, 0.8), p2 = genome3({0.85, 0.15, 0.45}, -0.8);
  const std::vector<int> match = {1, 2, 0};
  int changed = 0;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    auto c1 = p1, c2 = p2;
    CrossoverCall call{p1, p2, c1, c2, 2, 1.0};
    Ops ops(seed);
    cpnc_crossover(p, call, ops);
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 2; ++k) {
        EXPECT_NEAR(c1[l.second(i, k)] + c2[l.second(match[i], k)], 0.0, 1e-12) << seed;
        changed += c1[l.second(i, k)] != 0.8;
      }
      // Kohonen layers untouched, each child in its own parent's neuron order.
      for (int d = 0; d < 16; ++d) {
        EXPECT_EQ(c1[l.first(i, d)], p1[l.first(i, d)]);
        EXPECT_EQ(c2[l.first(i, d)], p2[l.first(i, d)]);
      }
    }
  }
  EXPECT_GT(changed, 50);  // Deb's SBX crosses about half of the gene pairs
}

TEST(Crossover, Phase2SwapExchangesMatchedKohonenVectors) {
  ControllerParams p;
  p.neurons = 3;
  p.kohonen_crossover = KohonenCrossover::swap;
  const Layout l{3};
  const auto p1 = genome3({0.1, 0.5, 0.9}, 0.8), p2 = genome3({0.85, 0.15, 0.45}, -0.8);
  auto c1 = p1, c2 = p2;
  CrossoverCall call{p1, p2, c1, c2, 2, 1.0};
  Ops ops(3);
  cpnc_crossover(p, call, ops);
  EXPECT_EQ(c1[l.first(0, 0)], 0.15);  // A swapped with E
  EXPECT_EQ(c2[l.first(1, 0)], 0.1);
  EXPECT_EQ(c1[l.first(2, 0)], 0.85);  // C with D
  EXPECT_EQ(c2[l.first(0, 0)], 0.9);
}

TEST(Crossover, PairProbabilityZeroChangesNothingButTheSlope) {
  ControllerParams p;
  p.neurons = 3;
  const auto p1 = genome3({0.1, 0.5, 0.9}, 0.8), p2 = genome3({0.85, 0.15, 0.45}, -0.8);
  const Layout l{3};
  auto c1 = p1, c2 = p2;
  CrossoverCall call{p1, p2, c1, c2, 2, 0.0};
  Ops ops(1);
  cpnc_crossover(p, call, ops);
  EXPECT_EQ(std::vector<double>(c1.begin(), c1.begin() + l.slope()),
            std::vector<double>(p1.begin(), p1.begin() + l.slope()));
  EXPECT_EQ(std::vector<double>(c2.begin(), c2.begin() + l.slope()),
            std::vector<double>(p2.begin(), p2.begin() + l.slope()));
}

TEST(Crossover, Phase1PairsGrossbergWeightsByNeuronIndex) {
  // Parent 2 = parent 1 with its Kohonen vectors in another order, and a different Grossberg weight only on
  // neuron 4. Index pairing can then change neuron 4's weights only (SBX leaves equal genes alone); class
  // matching would pair neurons with different weights.
  evolution::Rng rng(3);
  const Layout l{9};
  ControllerParams p;
  auto p1 = random_cpnc(rng, 9);
  auto p2 = p1;
  for (int j = 0; j < 9; ++j) {
    for (int d = 0; d < 16; ++d) p2[l.first(j, d)] = p1[l.first(8 - j, d)];
  }
  p2[l.second(4, 0)] = -p1[l.second(4, 0)];
  int changed4 = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    auto c1 = p1, c2 = p2;
    CrossoverCall call{p1, p2, c1, c2, 1, 1.0};
    Ops ops(seed);
    cpnc_crossover(p, call, ops);
    for (int i = l.second_begin(); i < l.count(); ++i) {
      if (i == l.second(4, 0)) {
        changed4 += c1[i] != p1[i];
        continue;
      }
      EXPECT_EQ(c1[i], p1[i]) << i;
      EXPECT_EQ(c2[i], p2[i]) << i;
    }
  }
  EXPECT_GT(changed4, 5);
}

TEST(Crossover, Phase1NeverChangesAKohonenGene) {
  evolution::Rng rng(17);
  ControllerParams p;
  const Layout l{9};
  int grossberg_changed = 0, slope_changed = 0;
  for (int t = 0; t < 300; ++t) {
    const auto p1 = random_cpnc(rng, 9), p2 = random_cpnc(rng, 9);
    auto c1 = p1, c2 = p2;
    CrossoverCall call{p1, p2, c1, c2, 1, 1.0};
    Ops ops(t);
    cpnc_crossover(p, call, ops);
    for (int i = 0; i < l.second_begin(); ++i) {
      ASSERT_EQ(c1[i], p1[i]);
      ASSERT_EQ(c2[i], p2[i]);
    }
    for (int i = l.second_begin(); i < l.count(); ++i) {
      if (c1[i] != p1[i]) (i == l.slope() ? slope_changed : grossberg_changed)++;
    }
  }
  EXPECT_GT(grossberg_changed, 300 * 18 / 4);
  EXPECT_GT(slope_changed, 300 / 4);  // A14: the slope is crossed too
}

TEST(Crossover, Phase2KeepNeverChangesAKohonenGene) {
  evolution::Rng rng(23);
  ControllerParams p;
  p.kohonen_crossover = KohonenCrossover::keep;
  const Layout l{9};
  for (int t = 0; t < 300; ++t) {
    const auto p1 = random_cpnc(rng, 9), p2 = random_cpnc(rng, 9);
    auto c1 = p1, c2 = p2;
    CrossoverCall call{p1, p2, c1, c2, 2, 0.5};
    Ops ops(1000 + t);
    cpnc_crossover(p, call, ops);
    for (int i = 0; i < l.second_begin(); ++i) {
      ASSERT_EQ(c1[i], p1[i]);
      ASSERT_EQ(c2[i], p2[i]);
    }
  }
}

TEST(Crossover, Phase2SbxChangesKohonenGenesWithinBounds) {
  evolution::Rng rng(29);
  ControllerParams p;  // kohonen_crossover = sbx (A16 default)
  const Layout l{9};
  int changed = 0;
  for (int t = 0; t < 100; ++t) {
    const auto p1 = random_cpnc(rng, 9), p2 = random_cpnc(rng, 9);
    auto c1 = p1, c2 = p2;
    CrossoverCall call{p1, p2, c1, c2, 2, 0.5};
    Ops ops(5000 + t);
    cpnc_crossover(p, call, ops);
    for (int i = 0; i < l.second_begin(); ++i) {
      changed += c1[i] != p1[i];
      ASSERT_GE(c1[i], 0.0);
      ASSERT_LE(c1[i], 1.0);
    }
  }
  EXPECT_GT(changed, 100 * 144 / 8);
}
