// Feed-Forward Neuro-Controller (SPEC 5): 16 - n - 2 sigmoid network, one shared slope gene, no biases.
//   h = sigma(s U x),  o = sigma(s V h),  wheels = o - 0.5
// U is the first gene block (n x 16, neuron-major), V the second (V[k][j] = genes[16n + 2j + k]).
#pragma once

#include "controllers/kind.hpp"
#include "controllers/layout.hpp"

#include <Eigen/Core>

namespace evonav::controllers {

class Ffnc final : public Controller {
 public:
  Ffnc(std::span<const double> genes, const ControllerParams& params);
  Wheels act(const Inputs& x) override;

 private:
  Eigen::Matrix<double, Eigen::Dynamic, kInputs, Eigen::RowMajor> u_;
  Eigen::Matrix<double, 2, Eigen::Dynamic> v_;
  Eigen::VectorXd hidden_;  // act()'s hidden layer
  double slope_;
};

std::unique_ptr<ControllerKind> make_ffnc_kind();

// For the kinds that extend the FFNC's layout (elman, ctrnn): its bounds (A9: weights in [-1, 1], the slope in
// [kSlopeLo, kSlopeHi]) followed by `extra` genes in [-1, 1], and the parameters it reads (the hidden layer's size).
std::vector<GeneBounds> ffnc_layout_bounds(const ControllerParams& p, int extra = 0);
ControllerParams hidden_layer_only(const ControllerParams& p);

}  // namespace evonav::controllers
