#include "controllers/elman.hpp"

#include "controllers/ffnc.hpp"

#include <stdexcept>

namespace evonav::controllers {

Elman::Elman(std::span<const double> genes, const ControllerParams& params) {
  const Layout l{params.neurons};
  const int n = l.neurons;
  if (static_cast<int>(genes.size()) != elman_gene_count(n)) {
    throw std::invalid_argument("elman: " + std::to_string(genes.size()) + " genes, but " + std::to_string(n) +
                                " hidden neurons need " + std::to_string(elman_gene_count(n)));
  }
  u_.resize(n, kInputs);
  w_.resize(n, n);
  v_.resize(2, n);
  state_ = Eigen::VectorXd::Zero(n);
  hidden_.resize(n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < kInputs; ++i) u_(j, i) = genes[l.first(j, i)];
    for (int k = 0; k < 2; ++k) v_(k, j) = genes[l.second(j, k)];
    for (int i = 0; i < n; ++i) w_(j, i) = genes[l.count() + n * j + i];
  }
  slope_ = genes[l.slope()];
}

Wheels Elman::act(const Inputs& x) {
  const Eigen::Map<const Eigen::Matrix<double, kInputs, 1>> in(x.data());
  hidden_.noalias() = u_ * in;
  hidden_.noalias() += w_ * state_;
  hidden_ = (slope_ * hidden_).unaryExpr([](double z) { return sigmoid(z); });
  state_ = hidden_;
  const Eigen::Vector2d o = (slope_ * (v_ * hidden_)).unaryExpr([](double z) { return sigmoid(z); });
  return {o[0] - 0.5, o[1] - 0.5};
}

namespace {

class ElmanKind final : public ControllerKind {
 public:
  std::string name() const override { return "elman"; }
  int gene_count(const ControllerParams& p) const override { return elman_gene_count(p.neurons); }
  std::vector<GeneBounds> bounds(const ControllerParams& p) const override {
    return ffnc_layout_bounds(p, p.neurons * p.neurons);  // W in [-1, 1]
  }
  std::unique_ptr<Controller> build(std::span<const double> genes, const ControllerParams& p) const override {
    return std::make_unique<Elman>(genes, p);
  }
  ControllerParams used_params(const ControllerParams& p) const override { return hidden_layer_only(p); }
};

}  // namespace

std::unique_ptr<ControllerKind> make_elman_kind() { return std::make_unique<ElmanKind>(); }

}  // namespace evonav::controllers
