// The little dense linear algebra the covariance-adapting strategies need: square row-major matrices, their product,
// and the eigendecomposition of a symmetric one (Householder tridiagonalisation and the implicit QL method, after
// EISPACK's tred2 and tql2 as JAMA gives them). Serial and deterministic, so that a search's bytes do not depend on
// the threads.
#pragma once

#include <cstddef>
#include <vector>

namespace evonav::evolution {

struct Matrix {
  std::size_t n = 0;
  std::vector<double> a;  // row-major, n x n

  Matrix() = default;
  explicit Matrix(std::size_t size, double diagonal = 0.0);
  double& operator()(std::size_t i, std::size_t j) { return a[i * n + j]; }
  double operator()(std::size_t i, std::size_t j) const { return a[i * n + j]; }
};

Matrix operator*(const Matrix& x, const Matrix& y);
// x v
std::vector<double> operator*(const Matrix& x, const std::vector<double>& v);

// A symmetric matrix's eigenvalues, ascending, and its orthonormal eigenvectors as the columns of `vectors`.
struct Eigen {
  std::vector<double> values;
  Matrix vectors;
};
Eigen symmetric_eigen(const Matrix& symmetric);

}  // namespace evonav::evolution
