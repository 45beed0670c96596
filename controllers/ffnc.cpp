#include "controllers/ffnc.hpp"

#include <stdexcept>

namespace evonav::controllers {

Ffnc::Ffnc(std::span<const double> genes, const ControllerParams& params) {
  const Layout l{params.neurons};
  if (static_cast<int>(genes.size()) != l.count()) {
    throw std::invalid_argument("ffnc: " + std::to_string(genes.size()) + " genes, but " + std::to_string(l.neurons) +
                                " neurons need " + std::to_string(l.count()));
  }
  u_.resize(l.neurons, kInputs);
  v_.resize(2, l.neurons);
  hidden_.resize(l.neurons);
  for (int j = 0; j < l.neurons; ++j) {
    for (int i = 0; i < kInputs; ++i) u_(j, i) = genes[l.first(j, i)];
    for (int k = 0; k < 2; ++k) v_(k, j) = genes[l.second(j, k)];
  }
  slope_ = genes[l.slope()];
}

Wheels Ffnc::act(const Inputs& x) {
  const Eigen::Map<const Eigen::Matrix<double, kInputs, 1>> in(x.data());
  // Into a buffer of the controller's (an episode's steps allocated none): Eigen computes s U x as (s U) x either
  // way, one matrix-vector product with the factor s, so the values are those of a temporary to the bit.
  hidden_.noalias() = slope_ * (u_ * in);
  hidden_ = hidden_.unaryExpr([](double z) { return sigmoid(z); });
  const Eigen::Vector2d o = (slope_ * (v_ * hidden_)).unaryExpr([](double z) { return sigmoid(z); });
  return {o[0] - 0.5, o[1] - 0.5};
}

namespace {

class FfncKind final : public ControllerKind {
 public:
  std::string name() const override { return "ffnc"; }
  int gene_count(const ControllerParams& p) const override { return Layout{p.neurons}.count(); }
  std::vector<GeneBounds> bounds(const ControllerParams& p) const override { return ffnc_layout_bounds(p); }
  std::unique_ptr<Controller> build(std::span<const double> genes, const ControllerParams& p) const override {
    return std::make_unique<Ffnc>(genes, p);
  }
  ControllerParams used_params(const ControllerParams& p) const override { return hidden_layer_only(p); }
};

}  // namespace

std::unique_ptr<ControllerKind> make_ffnc_kind() { return std::make_unique<FfncKind>(); }

std::vector<GeneBounds> ffnc_layout_bounds(const ControllerParams& p, int extra) {
  const Layout l{p.neurons};
  std::vector<GeneBounds> b(static_cast<std::size_t>(l.count() + extra), {-1.0, 1.0});  // A9: both layers in [-1, 1]
  b[static_cast<std::size_t>(l.slope())] = {kSlopeLo, kSlopeHi};
  return b;
}

ControllerParams hidden_layer_only(const ControllerParams& p) {
  ControllerParams used;  // the hidden layer's size; the Kohonen ones and the outside kinds' extras are unused
  used.neurons = p.neurons;
  return used;
}

}  // namespace evonav::controllers
