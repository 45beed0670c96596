// CPNC forward pass, winner rule, learning and write-back against hand computations (SPEC 5).
#include "controllers/cpnc.hpp"
#include "io/lanes.hpp"

#include "evolution/random.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace evonav::controllers;

namespace {

double sig(double z) { return 1.0 / (1.0 + std::exp(-z)); }

// Two neurons: W0 = 0.2 everywhere, W1 = 0.8 everywhere, G0 = (0.3, -0.6), G1 = (1.0, 0.5), slope 2.
std::vector<double> two_neurons() {
  std::vector<double> g(16 * 2 + 4 + 1);
  for (int i = 0; i < 16; ++i) g[i] = 0.2;
  for (int i = 16; i < 32; ++i) g[i] = 0.8;
  g[32] = 0.3;
  g[33] = -0.6;
  g[34] = 1.0;
  g[35] = 0.5;
  g[36] = 2.0;
  return g;
}

ControllerParams n(int neurons) {
  ControllerParams p;
  p.neurons = neurons;
  return p;
}

Inputs filled(double v) {
  Inputs x;
  x.fill(v);
  return x;
}

}  // namespace

TEST(Cpnc, GeneLayoutIsA8) {
  const Layout l{9};
  EXPECT_EQ(l.count(), 163);
  EXPECT_EQ(l.first(0, 0), 0);
  EXPECT_EQ(l.first(3, 5), 53);
  EXPECT_EQ(l.first(8, 15), 143);
  EXPECT_EQ(l.second(0, 0), 144);
  EXPECT_EQ(l.second(0, 1), 145);
  EXPECT_EQ(l.second(4, 1), 153);
  EXPECT_EQ(l.second(8, 1), 161);
  EXPECT_EQ(l.slope(), 162);
  EXPECT_EQ(Layout{4}.count(), 16 * 4 + 2 * 4 + 1);
}

TEST(Cpnc, ForwardPassByHand) {
  Cpnc c(two_neurons(), n(2));
  // x = 0.3: ||x - W0||^2 = 16 * 0.01, ||x - W1||^2 = 16 * 0.25 -> neuron 0 wins.
  const auto w = c.act(filled(0.3));
  EXPECT_EQ(c.last_class(), 0);
  EXPECT_DOUBLE_EQ(w.left, sig(2.0 * 0.3) - 0.5);
  EXPECT_DOUBLE_EQ(w.right, sig(2.0 * -0.6) - 0.5);
  const auto w1 = c.act(filled(0.9));
  EXPECT_EQ(c.last_class(), 1);
  EXPECT_DOUBLE_EQ(w1.left, sig(2.0 * 1.0) - 0.5);
  EXPECT_DOUBLE_EQ(w1.right, sig(2.0 * 0.5) - 0.5);
}

TEST(Cpnc, WhichGeneDrivesWhichWheel) {
  // Changing genes[16n + 2j + k] changes wheel k of neuron j only.
  auto g = two_neurons();
  g[16 * 2 + 2 * 1 + 0] = -1.0;  // neuron 1, left wheel
  Cpnc c(g, n(2));
  const auto w1 = c.act(filled(0.9));
  EXPECT_DOUBLE_EQ(w1.left, sig(-2.0) - 0.5);
  EXPECT_DOUBLE_EQ(w1.right, sig(1.0) - 0.5);
  const auto w0 = c.act(filled(0.3));
  EXPECT_DOUBLE_EQ(w0.left, sig(0.6) - 0.5);
}

TEST(Cpnc, TiesGoToTheLowestIndex) {
  // Three neurons: W0 far away, W1 and W2 mirror images about x = 0.5.
  std::vector<double> g(16 * 3 + 6 + 1, 0.0);
  for (int i = 0; i < 16; ++i) {
    g[i] = 1.0;
    g[16 + i] = 0.4;
    g[32 + i] = 0.6;
  }
  g.back() = 1.0;
  Cpnc c(g, n(3));
  c.act(filled(0.5));
  EXPECT_EQ(c.last_class(), 1);
  std::vector<double> equal = two_neurons();
  for (int i = 16; i < 32; ++i) equal[i] = 0.2;  // W1 == W0
  Cpnc tie(equal, n(2));
  tie.act(filled(0.7));
  EXPECT_EQ(tie.last_class(), 0);
}

TEST(Cpnc, DotProductWinnerIsASwitch) {
  ControllerParams p = n(2);
  p.winner = WinnerRule::dot;
  Cpnc c(two_neurons(), p);
  c.act(filled(0.3));  // x.W0 = 16 * 0.06 < x.W1 = 16 * 0.24
  EXPECT_EQ(c.last_class(), 1);
}

TEST(Cpnc, OneLearningStepMovesOnlyTheWinnerByAlphaTimesError) {
  Cpnc c(two_neurons(), n(2));
  Inputs x = filled(0.3);
  x[5] = 0.9;
  c.act(x);
  ASSERT_EQ(c.last_class(), 0);
  c.learn(x, 0);  // alpha_0 = 0.5
  for (int i = 0; i < 16; ++i) EXPECT_DOUBLE_EQ(c.genes()[i], 0.2 + 0.5 * (x[i] - 0.2)) << i;
  for (int i = 16; i < 37; ++i) EXPECT_EQ(c.genes()[i], two_neurons()[i]) << i;  // W1, G and s untouched
  c.act(x);
  c.learn(x, 10);  // alpha_10 = 0.5 exp(-10 / 50)
  const double a = 0.5 * std::exp(-10.0 / 50.0);
  const double w5 = 0.2 + 0.5 * (0.9 - 0.2);
  EXPECT_DOUBLE_EQ(c.genes()[5], w5 + a * (0.9 - w5));
}

TEST(Cpnc, DecayScheduleIsA11) {
  Cpnc c(two_neurons(), n(2));
  EXPECT_DOUBLE_EQ(c.rate(0), 0.5);
  EXPECT_DOUBLE_EQ(c.rate(50), 0.5 * std::exp(-1.0));
  EXPECT_DOUBLE_EQ(c.rate(199), 0.5 * std::exp(-199.0 / 50.0));
  ControllerParams p = n(2);
  p.alpha0 = 0.3;
  p.tau = 10;
  Cpnc d(two_neurons(), p);
  EXPECT_DOUBLE_EQ(d.rate(20), 0.3 * std::exp(-2.0));
}

TEST(Cpnc, LearningStaysWithinBounds) {
  ControllerParams p = n(9);
  p.alpha0 = 1.0;
  evonav::evolution::Rng rng(7);
  std::vector<double> g(163);
  for (auto& v : g) v = rng.uniform();
  Cpnc c(g, p);
  for (int step = 0; step < 500; ++step) {
    Inputs x;
    for (auto& v : x) v = rng.uniform() < 0.3 ? (rng.coin() ? 1.0 : 0.0) : rng.uniform();
    c.act(x);
    c.learn(x, step % 3);
  }
  for (int i = 0; i < 144; ++i) {
    EXPECT_GE(c.genes()[i], 0.0);
    EXPECT_LE(c.genes()[i], 1.0);
  }
}

TEST(Cpnc, WriteBackCopiesTheLearntFirstLayerOnly) {
  Cpnc c(two_neurons(), n(2));
  const Inputs x = filled(0.6);
  c.act(x);
  c.learn(x, 0);
  std::vector<double> genes(37, -7.0);
  c.learnt_genes(genes);
  for (int i = 0; i < 32; ++i) EXPECT_EQ(genes[i], c.genes()[i]);
  for (int i = 32; i < 37; ++i) EXPECT_EQ(genes[i], -7.0);
}

TEST(Cpnc, KindBoundsAndMutableGenes) {
  const auto kind = make_cpnc_kind();
  const auto b = kind->bounds(n(9));
  ASSERT_EQ(b.size(), 163u);
  EXPECT_EQ(b[0].lo, 0.0);
  EXPECT_EQ(b[143].hi, 1.0);
  EXPECT_EQ(b[144].lo, -1.0);
  EXPECT_EQ(b[161].hi, 1.0);
  EXPECT_EQ(b[162].lo, 0.5);
  EXPECT_EQ(b[162].hi, 5.0);
  const auto m = kind->mutable_genes(n(9), 1);
  EXPECT_EQ(std::count(m.begin(), m.end(), true), 19);  // 18 Grossberg + slope
  EXPECT_FALSE(m[143]);
  EXPECT_TRUE(m[144]);
  EXPECT_TRUE(kind->learns());
  EXPECT_THROW(kind->check([] {
    auto p = n(9);
    p.tau = 0;
    return p;
  }()),
               std::invalid_argument);
  EXPECT_THROW(kind->check(n(0)), std::invalid_argument);
}

// ---- SPEC 10 switches (A20-A25) ----

TEST(CpncSwitches, ConscienceHandsTheWinToTheLoserAfterTheDerivedNumberOfLosses) {
  // W0 = 0.2, W1 = 0.8, x = 0.3: squared distances d0 = 16 * 0.01, d1 = 16 * 0.25; neuron 0 is the plain winner
  // of every step. With p_j = 1/2 at the start and p_0 following the plain winner, after t steps
  // p_0 - p_1 = 1 - (1 - beta)^t, so neuron 1 first wins at the smallest t with d1 - d0 < C (1 - (1 - beta)^t).
  auto p = n(2);
  p.winner = WinnerRule::conscience;
  p.alpha0 = 0.0;  // prototypes stay put: only the conscience acts
  const double d0 = 16 * 0.01, d1 = 16 * 0.25;
  int expected = 0;
  while (!(d1 - d0 < p.conscience_c * (1.0 - std::pow(1.0 - p.conscience_beta, expected)))) ++expected;
  ASSERT_EQ(expected, 49);  // C = 10, beta = 0.01: 0.99^t < 0.616 from t = 49 on
  Cpnc c(two_neurons(), p);
  c.begin_episode(true);
  int first = -1;
  for (int t = 0; t < 200 && first < 0; ++t) {
    c.act(filled(0.3));
    c.learn(filled(0.3), t);
    if (c.last_class() == 1) first = t;
  }
  EXPECT_EQ(first, expected);
  // Frozen episodes take the plain Euclidean winner.
  c.begin_episode(false);
  for (int t = 0; t < 200; ++t) {
    c.act(filled(0.3));
    ASSERT_EQ(c.last_class(), 0) << t;
  }
}

TEST(CpncSwitches, ConscienceFrequenciesFollowThePlainWinner) {
  auto p = n(2);
  p.winner = WinnerRule::conscience;
  Cpnc c(two_neurons(), p);
  c.begin_episode(true);
  c.act(filled(0.3));
  ASSERT_EQ(c.frequencies().size(), 2u);
  EXPECT_DOUBLE_EQ(c.frequencies()[0], 0.5 + 0.01 * (1.0 - 0.5));
  EXPECT_DOUBLE_EQ(c.frequencies()[1], 0.5 - 0.01 * 0.5);
}

TEST(CpncSwitches, UnitWinnerEqualsTheDotWinnerOnUnitVectors) {
  evonav::evolution::Rng rng(11);
  const int neurons = 9;
  std::vector<double> genes(Layout{neurons}.count());
  for (auto& v : genes) v = rng.uniform();
  std::vector<double> unit_genes = genes;  // prototypes scaled to unit length by hand
  for (int j = 0; j < neurons; ++j) {
    double n2 = 0;
    for (int i = 0; i < 16; ++i) n2 += genes[16 * j + i] * genes[16 * j + i];
    for (int i = 0; i < 16; ++i) unit_genes[16 * j + i] = genes[16 * j + i] / std::sqrt(n2);
  }
  auto unit = n(neurons);
  unit.normalise = Normalise::unit;
  auto dot = n(neurons);
  dot.winner = WinnerRule::dot;
  const Cpnc a(genes, unit), b(unit_genes, dot);
  for (int trial = 0; trial < 500; ++trial) {
    Inputs x;
    for (auto& v : x) v = rng.uniform() * rng.uniform();
    ASSERT_EQ(a.winner(x), b.winner(x)) << trial;
  }
  // The stored prototypes became unit vectors.
  for (int i = 0; i < 16 * neurons; ++i) EXPECT_NEAR(a.genes()[i], unit_genes[i], 1e-15);
}

TEST(CpncSwitches, UnitZeroInputGoesToTheSmallestPrototypeAndTeachesNothing) {
  auto g = two_neurons();
  for (int i = 0; i < 16; ++i) g[i] = 0.9;  // neuron 0 now has the larger norm
  auto p = n(2);
  p.normalise = Normalise::unit;
  Cpnc c(g, p);
  const auto before = c.genes();
  c.begin_episode(true);
  c.act(filled(0.0));
  EXPECT_EQ(c.last_class(), 1);
  c.learn(filled(0.0), 0);
  EXPECT_EQ(c.genes(), before);
}

TEST(CpncSwitches, NeighbourhoodUpdateMovesEachNeuronByTheFormula) {
  const int neurons = 9;
  std::vector<double> genes(Layout{neurons}.count(), 0.5);
  for (int i = 0; i < 16; ++i) genes[16 * 4 + i] = 0.1;  // neuron 4 (the grid centre) wins x = 0
  for (const auto mode : {Neighbourhood::ring, Neighbourhood::grid}) {
    auto p = n(neurons);
    p.neighbourhood = mode;
    Cpnc c(genes, p);
    const Inputs x = filled(0.0);
    c.act(x);
    ASSERT_EQ(c.last_class(), 4);
    const int step = 10;
    c.learn(x, step);
    // Squared neuron distances from neuron 4 worked out by hand.
    const double ring[9] = {16, 9, 4, 1, 0, 1, 4, 9, 16};
    const double grid[9] = {2, 1, 2, 1, 0, 1, 2, 1, 2};
    const double sigma = p.neighbourhood_sigma0 * std::exp(-step / p.tau);
    const double a = p.alpha0 * std::exp(-step / p.tau);
    for (int j = 0; j < neurons; ++j) {
      const double d2 = mode == Neighbourhood::ring ? ring[j] : grid[j];
      const double h = std::exp(-d2 / (2 * sigma * sigma));
      const double w0 = genes[16 * j];
      EXPECT_NEAR(c.genes()[16 * j + 3], w0 + a * h * (0.0 - w0), 1e-15) << to_string(mode) << " neuron " << j;
    }
  }
}

TEST(CpncSwitches, WithoutNeighbourhoodOnlyTheWinnerLearns) {
  Cpnc c(two_neurons(), n(2));
  c.act(filled(0.3));
  c.learn(filled(0.3), 0);
  EXPECT_DOUBLE_EQ(c.genes()[0], 0.2 + 0.5 * (0.3 - 0.2));
  EXPECT_DOUBLE_EQ(c.genes()[16], 0.8);
}

TEST(CpncSwitches, SmallInitAndKohonenMutationChangeTheKindsHooks) {
  const auto& kind = KindRegistry::instance().get("cpnc");
  auto p = n(9);
  EXPECT_EQ(kind.initial_bounds(p)[0].hi, 1.0);
  EXPECT_EQ(kind.sampled_prototypes(p), 0);
  p.kohonen_init = KohonenInit::small;
  p.kohonen_init_eps = 0.1;
  const auto b = kind.initial_bounds(p);
  EXPECT_EQ(b[143].hi, 0.1);
  EXPECT_EQ(b[144].lo, -1.0);            // Grossberg bounds unchanged
  EXPECT_EQ(kind.bounds(p)[0].hi, 1.0);  // the search bounds stay [0, 1]
  p.kohonen_init = KohonenInit::sampled;
  EXPECT_EQ(kind.sampled_prototypes(p), 9);
  auto m = kind.mutable_genes(p, 2);
  EXPECT_FALSE(m[0]);
  p.kohonen_mutation = true;
  m = kind.mutable_genes(p, 2);
  EXPECT_TRUE(m[0] && m[143] && m[162]);
}

TEST(CpncSwitches, SwitchNamesRoundTripAndUnknownOnesAreNamed) {
  EXPECT_EQ(evonav::io::value_of(kWinnerRuleNames, "conscience", "winner rule"), WinnerRule::conscience);
  EXPECT_EQ(to_string(KohonenInit::sampled), "sampled");
  EXPECT_EQ(evonav::io::value_of(kNormaliseNames, "unit", "normalise"), Normalise::unit);
  EXPECT_EQ(evonav::io::value_of(kAlphaScheduleNames, "lifetime", "alpha_schedule"), AlphaSchedule::lifetime);
  EXPECT_EQ(evonav::io::value_of(kNeighbourhoodNames, "grid", "neighbourhood"), Neighbourhood::grid);
  try {
    evonav::io::value_of(kNeighbourhoodNames, "hex", "neighbourhood");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "neighbourhood 'hex' is unknown (allowed: none, ring, grid)");
  }
}

TEST(CpncSwitches, QuantisationDistanceIsTheWinnersEuclideanDistance) {
  Cpnc c(two_neurons(), n(2));
  c.act(filled(0.3));
  double d2 = 0;
  for (int i = 0; i < 16; ++i) d2 += (0.3 - 0.2) * (0.3 - 0.2);
  EXPECT_DOUBLE_EQ(c.last_distance(), std::sqrt(d2));
  EXPECT_EQ(c.classes(), 2);
}

// The winner search runs two or four neurons at a time (SSE2, AVX2) over a copy of the first layer, in which the
// Euclidean rule holds subnormal weights as 0. At every vector width this processor has, against the definition, summed
// here one neuron at a time in input order over the stored layer: the same winner and the same distance to the bit, for
// layers of 1 to 13 neurons (whole and partial lanes), both winner rules, prototypes with subnormal weights, inputs of
// 0, ordinary inputs and inputs so small that a subnormal weight changes x - w, and after learning has moved prototypes
// (the copy must follow).
TEST(Cpnc, WinnerSearchEqualsTheDefinitionToTheBit) {
  const int native = evonav::io::vector_width();
  for (int width : {2, 4}) {
    if (!evonav::io::set_vector_width(width)) {
      EXPECT_EQ(width, 4) << "SSE2 is always there";
      continue;
    }
    evonav::evolution::Rng rng(12);
    for (int neurons : {1, 3, 4, 5, 8, 9, 13}) {
      for (WinnerRule rule : {WinnerRule::euclidean, WinnerRule::dot}) {
        ControllerParams p = n(neurons);
        p.winner = rule;
        std::vector<double> genes(Layout{neurons}.count());
        const double subnormals[] = {5e-324, 3e-310, 2.2e-308};
        for (double& g : genes)
          g = rng.uniform() < 0.15 ? subnormals[static_cast<int>(rng.uniform() * 3)] : rng.uniform();
        Cpnc c(genes, p);
        for (int step = 0; step < 200; ++step) {
          Inputs x;
          for (double& v : x) v = rng.uniform() < 0.3 ? 0.0 : rng.uniform();
          if (step % 17 == 0) x = filled(0.5);                            // one more case of equal terms
          if (step % 13 == 0) x[step % 16] = step % 2 ? 1e-310 : 4e-295;  // x - w != x for a subnormal w
          const auto& w = c.genes();
          int best = 0;
          double best_score = 0.0;
          for (int j = 0; j < neurons; ++j) {
            double score = 0.0;
            for (int i = 0; i < kInputs; ++i) {
              const double wi = w[Layout{neurons}.first(j, i)];
              if (rule == WinnerRule::euclidean)
                score += (x[i] - wi) * (x[i] - wi);
              else
                score -= x[i] * wi;
            }
            if (j == 0 || score < best_score) {
              best = j;
              best_score = score;
            }
          }
          double d2 = 0.0;
          for (int i = 0; i < kInputs; ++i) {
            const double e = x[i] - w[Layout{neurons}.first(best, i)];
            d2 += e * e;
          }
          EXPECT_EQ(c.winner(x), best) << neurons << " neurons, width " << width << ", step " << step;
          c.act(x);
          ASSERT_EQ(c.last_class(), best) << neurons << " neurons, width " << width << ", step " << step;
          EXPECT_EQ(c.last_distance(), std::sqrt(d2)) << neurons << " neurons, width " << width << ", step " << step;
          c.learn(x, step);  // moves prototype `best`: the next search must see it
        }
      }
    }
  }
  EXPECT_TRUE(evonav::io::set_vector_width(native));
  EXPECT_FALSE(evonav::io::set_vector_width(3));
}
