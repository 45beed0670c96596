// The CTRNN controller: its outputs against a hand computation over three steps of Euler integration with the state
// carried, the state reset at each episode, a time constant of 1 making it a discrete recurrent net, its gene layout
// and bounds, and an evolution run of it that keeps its bytes at 1 and 2 threads.
#include "controllers/ctrnn.hpp"
#include "run_bytes.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace evonav;
using controllers::Inputs;

namespace {

double sig(double z) { return 1.0 / (1.0 + std::exp(-z)); }

// n = 2 neurons: 18 * 2 + 1 + 4 + 2 + 2 = 45 genes. U: neuron 0 reads input 0 with 1.0, neuron 1 reads input 8 with
// -0.5; V: neuron 0 to the left wheel 0.8, neuron 1 to the right wheel -0.6; s = 2; W = [[0.5, 0], [-1, 0.25]];
// theta = (0.1, -0.2); tau = (2, 4).
std::vector<double> hand_genes() {
  std::vector<double> g(45, 0.0);
  g[16 * 0 + 0] = 1.0;
  g[16 * 1 + 8] = -0.5;
  g[32 + 2 * 0 + 0] = 0.8;
  g[32 + 2 * 1 + 1] = -0.6;
  g[36] = 2.0;
  g[37 + 0] = 0.5;   // W[0][0]
  g[37 + 2] = -1.0;  // W[1][0]
  g[37 + 3] = 0.25;  // W[1][1]
  g[41] = 0.1;       // theta
  g[42] = -0.2;
  g[43] = 2.0;  // tau
  g[44] = 4.0;
  return g;
}

controllers::ControllerParams two() {
  controllers::ControllerParams p;
  p.neurons = 2;
  return p;
}

}  // namespace

TEST(Ctrnn, ThreeEulerStepsCarryTheStateAsComputedByHand) {
  controllers::Ctrnn c(hand_genes(), two());
  c.begin_episode(false);
  const double xs[3][2] = {{0.4, 0.8}, {0.0, 0.2}, {1.0, 0.0}};  // (x[0], x[8]) of each step
  double y0 = 0.0, y1 = 0.0;                                     // y_0 = 0
  for (const auto& s : xs) {
    Inputs x{};
    x[0] = s[0];
    x[8] = s[1];
    const double f0 = sig(y0 + 0.1), f1 = sig(y1 - 0.2);
    const double d0 = 0.5 * f0 + 1.0 * s[0], d1 = -1.0 * f0 + 0.25 * f1 - 0.5 * s[1];
    y0 += (d0 - y0) / 2.0;
    y1 += (d1 - y1) / 4.0;
    const auto w = c.act(x);
    EXPECT_NEAR(w.left, sig(2.0 * 0.8 * sig(y0 + 0.1)) - 0.5, 1e-15);
    EXPECT_NEAR(w.right, sig(2.0 * -0.6 * sig(y1 - 0.2)) - 0.5, 1e-15);
  }
  // A new episode starts from y = 0: the first step again gives the first output.
  Inputs x{};
  x[0] = 0.4;
  x[8] = 0.8;
  c.begin_episode(false);
  const double first = (0.5 * sig(0.1) + 0.4) / 2.0;
  EXPECT_NEAR(c.act(x).left, sig(2.0 * 0.8 * sig(first + 0.1)) - 0.5, 1e-15);
}

TEST(Ctrnn, ATimeConstantOfOneMakesItADiscreteRecurrentNet) {
  // With tau = 1 the state is the step's drive: y_{t+1} = W sigma(y_t + theta) + U x_t, a discrete recurrent net.
  auto genes = hand_genes();
  genes[43] = genes[44] = 1.0;
  controllers::Ctrnn c(genes, two());
  c.begin_episode(false);
  Inputs x{};
  x[0] = 0.7;
  c.act(x);
  const double y0 = 0.5 * sig(0.1) + 0.7;  // from y = 0
  x[0] = 0.2;
  const double y0b = 0.5 * sig(y0 + 0.1) + 0.2;
  EXPECT_NEAR(c.act(x).left, sig(2.0 * 0.8 * sig(y0b + 0.1)) - 0.5, 1e-15);
}

TEST(Ctrnn, ItsLayoutAndBoundsComeThroughTheKind) {
  const auto& kind = controllers::KindRegistry::instance().get("ctrnn");
  controllers::ControllerParams p;  // 9 neurons: 163 + 81 + 9 + 9 genes
  EXPECT_EQ(kind.gene_count(p), 262);
  const auto b = kind.bounds(p);
  EXPECT_EQ(b[0].lo, -1.0);    // U
  EXPECT_EQ(b[162].lo, 0.5);   // the slope
  EXPECT_EQ(b[163].lo, -5.0);  // W
  EXPECT_EQ(b[252].hi, 5.0);   // theta's last
  EXPECT_EQ(b[253].lo, 1.0);   // tau
  EXPECT_EQ(b[261].hi, 20.0);
  EXPECT_THROW(kind.build(std::vector<double>(244, 0.5), p), std::invalid_argument);
  auto genes = hand_genes();
  genes[44] = 0.5;  // tau below 1: the Euler step would overshoot
  EXPECT_THROW(controllers::Ctrnn(genes, two()), std::invalid_argument);
}

TEST(Ctrnn, ARunKeepsItsBytesAtOneAndTwoThreads) {
  evonav::testing::expect_run_bytes_at_one_and_two_threads("ctrnn", 4);
}
