// FFNC forward pass against a hand computation (SPEC 5).
#include "controllers/ffnc.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

using namespace evonav::controllers;

namespace {
double sig(double z) { return 1.0 / (1.0 + std::exp(-z)); }
}  // namespace

TEST(Ffnc, ForwardPassByHand) {
  // n = 2. U row 0 = 0.1; U row 1 = -0.2 on the IR inputs, 0.3 on the target inputs.
  // V: neuron 0 -> (left 0.5, right -1), neuron 1 -> (left -0.4, right 0.2); slope 1.5.
  std::vector<double> g(37);
  for (int i = 0; i < 16; ++i) g[i] = 0.1;
  for (int i = 0; i < 16; ++i) g[16 + i] = i < 8 ? -0.2 : 0.3;
  g[32] = 0.5;
  g[33] = -1.0;
  g[34] = -0.4;
  g[35] = 0.2;
  g[36] = 1.5;
  ControllerParams p;
  p.neurons = 2;
  Ffnc f(g, p);
  Inputs x;
  for (int i = 0; i < 16; ++i) x[i] = i < 8 ? 0.5 : 0.25;
  const double h0 = sig(1.5 * (0.1 * 8 * 0.5 + 0.1 * 8 * 0.25));
  const double h1 = sig(1.5 * (-0.2 * 8 * 0.5 + 0.3 * 8 * 0.25));
  const auto w = f.act(x);
  EXPECT_NEAR(w.left, sig(1.5 * (0.5 * h0 - 0.4 * h1)) - 0.5, 1e-15);
  EXPECT_NEAR(w.right, sig(1.5 * (-1.0 * h0 + 0.2 * h1)) - 0.5, 1e-15);
  EXPECT_EQ(f.last_class(), -1);
}

TEST(Ffnc, ZeroWeightsGiveStandStill) {
  std::vector<double> g(163, 0.0);
  g[162] = 3.0;
  Ffnc f(g, ControllerParams{});
  Inputs x;
  x.fill(0.7);
  const auto w = f.act(x);
  // h = 0.5 each, V = 0 -> o = sigma(0) = 0.5 -> wheels 0.
  EXPECT_EQ(w.left, 0.0);
  EXPECT_EQ(w.right, 0.0);
}

TEST(Ffnc, KindBoundsAndNoLearning) {
  const auto kind = make_ffnc_kind();
  ControllerParams p;
  const auto b = kind->bounds(p);
  ASSERT_EQ(b.size(), 163u);
  EXPECT_EQ(b[0].lo, -1.0);
  EXPECT_EQ(b[143].hi, 1.0);
  EXPECT_EQ(b[162].lo, 0.5);
  EXPECT_FALSE(kind->learns());
  const auto m = kind->mutable_genes(p, 1);
  EXPECT_EQ(std::count(m.begin(), m.end(), true), 163);
  EXPECT_THROW(Ffnc(std::vector<double>(10), p), std::invalid_argument);
}

TEST(Ffnc, ReusedHiddenBufferGivesTheOneExpressionsBits) {
  // act() computes the hidden layer into a buffer of the controller's (no allocation per step). Over many
  // calls of one controller, it must give the bits of the expression with its own temporary, written out here with
  // Eigen as act() had it: sigma(s V sigma(s U x)).
  std::uint64_t state = 9;
  const auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (int neurons : {1, 2, 9, 13}) {
    ControllerParams p;
    p.neurons = neurons;
    const Layout l{neurons};
    std::vector<double> g(l.count());
    for (double& v : g) v = 2 * next() - 1;
    g[l.slope()] = 0.5 + 4 * next();
    Eigen::Matrix<double, Eigen::Dynamic, kInputs, Eigen::RowMajor> u(neurons, kInputs);
    Eigen::Matrix<double, 2, Eigen::Dynamic> v(2, neurons);
    for (int j = 0; j < neurons; ++j) {
      for (int i = 0; i < kInputs; ++i) u(j, i) = g[l.first(j, i)];
      for (int k = 0; k < 2; ++k) v(k, j) = g[l.second(j, k)];
    }
    const double s = g[l.slope()];
    Ffnc f(g, p);
    for (int call = 0; call < 300; ++call) {
      Inputs x;
      for (double& xi : x) xi = next() < 0.3 ? 0.0 : next();
      const Eigen::Map<const Eigen::Matrix<double, kInputs, 1>> in(x.data());
      const Eigen::VectorXd h = (s * (u * in)).unaryExpr([](double z) { return sigmoid(z); });
      const Eigen::Vector2d o = (s * (v * h)).unaryExpr([](double z) { return sigmoid(z); });
      const auto w = f.act(x);
      ASSERT_EQ(w.left, o[0] - 0.5) << neurons << " neurons, call " << call;
      ASSERT_EQ(w.right, o[1] - 0.5) << neurons << " neurons, call " << call;
    }
  }
}
