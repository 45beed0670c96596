// elman: a feed-forward controller whose hidden layer also sees its own previous activations (Elman 1990, "Finding
// structure in time"), the memory the paper leaves to future research (section 2). With n hidden neurons:
//   h_t = sigma(s (U x_t + W h_{t-1})),  o = sigma(s V h_t),  wheels = o - 0.5,  h_0 = 0 at every episode's start
// Genes: the FFNC's layout (U, V, s: controllers/layout.hpp) followed by the recurrent weights,
//   genes[18n + 1 + n j + i] = W[j][i], the weight from hidden neuron i's previous activation to neuron j,
// so 18n + 1 + n^2 genes (244 for n = 9), every weight in [-1, 1] and s in [0.5, 5]. An Elman genome whose W is 0 acts
// as the FFNC of its first 18n + 1 genes.
#pragma once

#include "controllers/kind.hpp"
#include "controllers/layout.hpp"

#include <Eigen/Core>

namespace evonav::controllers {

class Elman final : public Controller {
 public:
  Elman(std::span<const double> genes, const ControllerParams& params);
  void begin_episode(bool) override { state_.setZero(); }
  Wheels act(const Inputs& x) override;

 private:
  Eigen::Matrix<double, Eigen::Dynamic, kInputs, Eigen::RowMajor> u_;
  Eigen::MatrixXd w_;
  Eigen::Matrix<double, 2, Eigen::Dynamic> v_;
  Eigen::VectorXd state_, hidden_;  // the previous step's hidden activations; act()'s buffer
  double slope_;
};

// Genes of an Elman network of n hidden neurons.
inline int elman_gene_count(int n) { return Layout{n}.count() + n * n; }

std::unique_ptr<ControllerKind> make_elman_kind();

}  // namespace evonav::controllers
