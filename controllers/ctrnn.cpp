#include "controllers/ctrnn.hpp"

#include "controllers/ffnc.hpp"

#include <stdexcept>

namespace evonav::controllers {

namespace {

constexpr double kWeightBound = 5.0;  // W and theta
constexpr double kTauLo = 1.0, kTauHi = 20.0;

}  // namespace

Ctrnn::Ctrnn(std::span<const double> genes, const ControllerParams& params) {
  const Layout l{params.neurons};
  const int n = l.neurons;
  if (static_cast<int>(genes.size()) != ctrnn_gene_count(n)) {
    throw std::invalid_argument("ctrnn: " + std::to_string(genes.size()) + " genes, but " + std::to_string(n) +
                                " neurons need " + std::to_string(ctrnn_gene_count(n)));
  }
  u_.resize(n, kInputs);
  w_.resize(n, n);
  v_.resize(2, n);
  y_ = Eigen::VectorXd::Zero(n);
  theta_.resize(n);
  rate_.resize(n);
  fired_.resize(n);
  drive_.resize(n);
  const int w0 = l.count(), theta0 = w0 + n * n, tau0 = theta0 + n;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < kInputs; ++i) u_(j, i) = genes[l.first(j, i)];
    for (int k = 0; k < 2; ++k) v_(k, j) = genes[l.second(j, k)];
    for (int i = 0; i < n; ++i) w_(j, i) = genes[w0 + n * j + i];
    theta_[j] = genes[theta0 + j];
    const double tau = genes[tau0 + j];
    if (!(tau >= kTauLo)) throw std::invalid_argument("ctrnn: tau = " + std::to_string(tau) + " must be >= 1");
    rate_[j] = 1.0 / tau;
  }
  slope_ = genes[l.slope()];
}

Wheels Ctrnn::act(const Inputs& x) {
  const Eigen::Map<const Eigen::Matrix<double, kInputs, 1>> in(x.data());
  fired_ = (y_ + theta_).unaryExpr([](double z) { return sigmoid(z); });
  drive_.noalias() = u_ * in;
  drive_.noalias() += w_ * fired_;
  y_ += rate_.cwiseProduct(drive_ - y_);
  fired_ = (y_ + theta_).unaryExpr([](double z) { return sigmoid(z); });
  const Eigen::Vector2d o = (slope_ * (v_ * fired_)).unaryExpr([](double z) { return sigmoid(z); });
  return {o[0] - 0.5, o[1] - 0.5};
}

namespace {

class CtrnnKind final : public ControllerKind {
 public:
  std::string name() const override { return "ctrnn"; }
  int gene_count(const ControllerParams& p) const override { return ctrnn_gene_count(p.neurons); }
  std::vector<GeneBounds> bounds(const ControllerParams& p) const override {
    const int n = p.neurons, w0 = Layout{n}.count();
    auto b = ffnc_layout_bounds(p, n * n + 2 * n);
    for (int g = w0; g < w0 + n * n + n; ++g) b[static_cast<std::size_t>(g)] = {-kWeightBound, kWeightBound};
    for (int g = w0 + n * n + n; g < w0 + n * n + 2 * n; ++g) b[static_cast<std::size_t>(g)] = {kTauLo, kTauHi};
    return b;
  }
  std::unique_ptr<Controller> build(std::span<const double> genes, const ControllerParams& p) const override {
    return std::make_unique<Ctrnn>(genes, p);
  }
  ControllerParams used_params(const ControllerParams& p) const override { return hidden_layer_only(p); }
};

}  // namespace

std::unique_ptr<ControllerKind> make_ctrnn_kind() { return std::make_unique<CtrnnKind>(); }

}  // namespace evonav::controllers
