// ctrnn: a continuous-time recurrent neural network (Beer 1995, "On the dynamics of small continuous-time recurrent
// neural networks"), the recurrent controller common in evolutionary robotics, integrated by Euler's method with one
// control step as the time step. With n neurons of state y, bias theta and time constant tau (in control steps):
//   y_{t+1} = y_t + (-y_t + W sigma(y_t + theta) + U x_t) / tau,   o = sigma(s V sigma(y_{t+1} + theta)),
//   wheels = o - 0.5,   y_0 = 0 at every episode's start.
// Genes: the FFNC's layout (U, V, s: controllers/layout.hpp), then W (genes[18n + 1 + n j + i] = W[j][i], from neuron
// i to neuron j), then theta (n) and tau (n): 18n + 1 + n^2 + 2n genes (262 for n = 9). U and V in [-1, 1], s in
// [0.5, 5], W and theta in [-5, 5], tau in [1, 20] (tau >= 1 keeps the Euler step stable).
#pragma once

#include "controllers/kind.hpp"
#include "controllers/layout.hpp"

#include <Eigen/Core>

namespace evonav::controllers {

class Ctrnn final : public Controller {
 public:
  Ctrnn(std::span<const double> genes, const ControllerParams& params);
  void begin_episode(bool) override { y_.setZero(); }
  Wheels act(const Inputs& x) override;

 private:
  Eigen::Matrix<double, Eigen::Dynamic, kInputs, Eigen::RowMajor> u_;
  Eigen::MatrixXd w_;
  Eigen::Matrix<double, 2, Eigen::Dynamic> v_;
  Eigen::VectorXd y_, theta_, rate_;  // state, biases, 1 / tau
  Eigen::VectorXd fired_, drive_;     // act()'s buffers: sigma(y + theta), W sigma(y + theta) + U x
  double slope_;
};

// Genes of a CTRNN of n neurons.
inline int ctrnn_gene_count(int n) { return Layout{n}.count() + n * n + 2 * n; }

std::unique_ptr<ControllerKind> make_ctrnn_kind();

}  // namespace evonav::controllers
