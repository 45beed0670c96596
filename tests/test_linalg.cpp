// The symmetric eigendecomposition the covariance-adapting strategies use, against matrices whose eigenpairs are
// known by hand and against the defining identities on a random one.
#include "evolution/random.hpp"
#include "evolution/search/linalg.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace evonav::evolution;

TEST(Linalg, ATwoByTwoHasTheEigenpairsComputedByHand) {
  // [[2, 1], [1, 2]]: 1 along (1, -1) / sqrt 2, 3 along (1, 1) / sqrt 2.
  Matrix m(2);
  m.a = {2, 1, 1, 2};
  const auto e = symmetric_eigen(m);
  EXPECT_NEAR(e.values[0], 1.0, 1e-14);
  EXPECT_NEAR(e.values[1], 3.0, 1e-14);
  EXPECT_NEAR(std::fabs(e.vectors(0, 0)), 1.0 / std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(e.vectors(0, 0), -e.vectors(1, 0), 1e-14);
  EXPECT_NEAR(e.vectors(0, 1), e.vectors(1, 1), 1e-14);
}

TEST(Linalg, ADiagonalMatrixIsItsOwnDecompositionSortedAscending) {
  Matrix m(3);
  m.a = {5, 0, 0, 0, -2, 0, 0, 0, 1};
  const auto e = symmetric_eigen(m);
  EXPECT_EQ(e.values, (std::vector<double>{-2, 1, 5}));
  EXPECT_DOUBLE_EQ(std::fabs(e.vectors(1, 0)), 1.0);  // -2 is the second axis
  EXPECT_DOUBLE_EQ(std::fabs(e.vectors(0, 2)), 1.0);  // 5 the first
}

TEST(Linalg, ARandomSymmetricMatrixIsRebuiltFromItsEigenpairs) {
  const std::size_t n = 40;
  Rng rng = stream(7, "linalg");
  Matrix m(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j <= i; ++j) m(i, j) = m(j, i) = rng.normal();
  }
  const auto e = symmetric_eigen(m);
  for (std::size_t k = 1; k < n; ++k) EXPECT_LE(e.values[k - 1], e.values[k]);
  double worst_av = 0.0, worst_orth = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < n; ++i) {  // (A v_k)_i = lambda_k v_ik
      double av = 0.0;
      for (std::size_t j = 0; j < n; ++j) av += m(i, j) * e.vectors(j, k);
      worst_av = std::max(worst_av, std::fabs(av - e.values[k] * e.vectors(i, k)));
    }
    for (std::size_t q = 0; q < n; ++q) {  // V^T V = I
      double dot = 0.0;
      for (std::size_t i = 0; i < n; ++i) dot += e.vectors(i, k) * e.vectors(i, q);
      worst_orth = std::max(worst_orth, std::fabs(dot - (k == q ? 1.0 : 0.0)));
    }
  }
  EXPECT_LT(worst_av, 1e-12);
  EXPECT_LT(worst_orth, 1e-12);
  double trace = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    trace += m(i, i);
    sum += e.values[i];
  }
  EXPECT_NEAR(trace, sum, 1e-11);
}

TEST(Linalg, ProductsFollowTheRowByColumnRule) {
  Matrix x(2), y(2);
  x.a = {1, 2, 3, 4};
  y.a = {5, 6, 7, 8};
  EXPECT_EQ((x * y).a, (std::vector<double>{19, 22, 43, 50}));
  EXPECT_EQ(x * std::vector<double>({1, -1}), (std::vector<double>{-1, -1}));
}
