// The Elman controller: its outputs against a hand computation over three steps with the state carried, the state
// reset at each episode, the FFNC it is when its recurrent weights are 0, its gene layout and bounds, and an
// evolution run of it that keeps its bytes at 1 and 2 threads.
#include "controllers/elman.hpp"
#include "controllers/ffnc.hpp"
#include "run_bytes.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace evonav;
using controllers::Inputs;

namespace {

double sig(double z) { return 1.0 / (1.0 + std::exp(-z)); }

// n = 2 hidden neurons: 18 * 2 + 1 + 4 = 41 genes. U: neuron 0 reads input 0 with 1.0, neuron 1 reads input 8 with
// -0.5; V: neuron 0 to the left wheel 0.8, neuron 1 to the right wheel -0.6; s = 2; W = [[0.5, 0], [-1, 0.25]].
std::vector<double> hand_genes() {
  std::vector<double> g(41, 0.0);
  g[16 * 0 + 0] = 1.0;
  g[16 * 1 + 8] = -0.5;
  g[32 + 2 * 0 + 0] = 0.8;
  g[32 + 2 * 1 + 1] = -0.6;
  g[36] = 2.0;
  g[37 + 0] = 0.5;   // W[0][0]
  g[37 + 2] = -1.0;  // W[1][0]
  g[37 + 3] = 0.25;  // W[1][1]
  return g;
}

controllers::ControllerParams two() {
  controllers::ControllerParams p;
  p.neurons = 2;
  return p;
}

}  // namespace

TEST(Elman, ThreeStepsCarryTheHiddenStateAsComputedByHand) {
  controllers::Elman e(hand_genes(), two());
  e.begin_episode(false);
  const double xs[3][2] = {{0.4, 0.8}, {0.0, 0.2}, {1.0, 0.0}};  // (x[0], x[8]) of each step
  double h0 = 0.0, h1 = 0.0;                                     // h_0 = 0
  for (const auto& s : xs) {
    Inputs x{};
    x[0] = s[0];
    x[8] = s[1];
    const double n0 = sig(2.0 * (1.0 * s[0] + 0.5 * h0));
    const double n1 = sig(2.0 * (-0.5 * s[1] - 1.0 * h0 + 0.25 * h1));
    h0 = n0;
    h1 = n1;
    const auto w = e.act(x);
    EXPECT_NEAR(w.left, sig(2.0 * 0.8 * h0) - 0.5, 1e-15);
    EXPECT_NEAR(w.right, sig(2.0 * -0.6 * h1) - 0.5, 1e-15);
  }
  // A new episode starts from h = 0: the first step again gives the first output.
  Inputs x{};
  x[0] = 0.4;
  x[8] = 0.8;
  e.begin_episode(false);
  EXPECT_NEAR(e.act(x).left, sig(2.0 * 0.8 * sig(2.0 * 0.4)) - 0.5, 1e-15);
}

TEST(Elman, WithoutRecurrentWeightsItIsTheFfncOfItsFirstGenes) {
  auto genes = hand_genes();
  for (int i = 37; i < 41; ++i) genes[static_cast<std::size_t>(i)] = 0.0;
  controllers::Elman e(genes, two());
  controllers::Ffnc f(std::span<const double>(genes.data(), 37), two());
  e.begin_episode(false);
  for (int t = 0; t < 5; ++t) {
    Inputs x{};
    x[0] = 0.1 * t;
    x[8] = 1.0 - 0.2 * t;
    const auto a = e.act(x), b = f.act(x);
    EXPECT_NEAR(a.left, b.left, 1e-15);
    EXPECT_NEAR(a.right, b.right, 1e-15);
  }
}

TEST(Elman, ItsLayoutAndBoundsComeThroughTheKind) {
  const auto& kind = controllers::KindRegistry::instance().get("elman");
  controllers::ControllerParams p;  // 9 hidden neurons: 163 + 81 genes
  EXPECT_EQ(kind.gene_count(p), 244);
  const auto b = kind.bounds(p);
  EXPECT_EQ(b[162].lo, 0.5);  // the slope
  EXPECT_EQ(b[162].hi, 5.0);
  EXPECT_EQ(b[243].lo, -1.0);
  EXPECT_EQ(b[243].hi, 1.0);
  EXPECT_THROW(kind.build(std::vector<double>(163, 0.5), p), std::invalid_argument);
}

TEST(Elman, ARunKeepsItsBytesAtOneAndTwoThreads) {
  evonav::testing::expect_run_bytes_at_one_and_two_threads("elman", 4);
}
