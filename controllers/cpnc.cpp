#include "controllers/cpnc.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace evonav::controllers {

Cpnc::Cpnc(std::span<const double> genes, const ControllerParams& params)
    : layout_{params.neurons}, params_(params), genes_(genes.begin(), genes.end()) {
  if (static_cast<int>(genes_.size()) != layout_.count()) throw std::invalid_argument("cpnc: wrong gene count");
}

int Cpnc::winner(const Inputs& x) const {
  int best = 0;
  double best_score = 0.0;
  for (int j = 0; j < layout_.neurons; ++j) {
    const double* w = genes_.data() + layout_.first(j, 0);
    double score = 0.0;
    if (params_.winner == WinnerRule::euclidean) {
      for (int i = 0; i < kInputs; ++i) score += (x[i] - w[i]) * (x[i] - w[i]);
    } else {
      for (int i = 0; i < kInputs; ++i) score -= x[i] * w[i];  // A10 switch: largest dot product wins
    }
    if (j == 0 || score < best_score) {  // strict: ties go to the lowest index
      best = j;
      best_score = score;
    }
  }
  return best;
}

Wheels Cpnc::act(const Inputs& x) {
  winner_ = winner(x);
  const double s = genes_[layout_.slope()];
  return {sigmoid(s * genes_[layout_.second(winner_, 0)]) - 0.5, sigmoid(s * genes_[layout_.second(winner_, 1)]) - 0.5};
}

double Cpnc::rate(int step) const { return params_.alpha0 * std::exp(-step / params_.tau); }

void Cpnc::learn(const Inputs& x, int step) {
  const int j = winner_ >= 0 ? winner_ : winner(x);
  const double a = rate(step);
  double* w = genes_.data() + layout_.first(j, 0);
  for (int i = 0; i < kInputs; ++i) w[i] = std::clamp(w[i] + a * (x[i] - w[i]), 0.0, 1.0);
}

void Cpnc::learnt_genes(std::span<double> genes) const {
  std::copy(genes_.begin(), genes_.begin() + layout_.second_begin(), genes.begin());
}

namespace {

class CpncKind final : public ControllerKind {
 public:
  std::string name() const override { return "cpnc"; }
  int gene_count(const ControllerParams& p) const override { return Layout{p.neurons}.count(); }
  std::vector<GeneBounds> bounds(const ControllerParams& p) const override {
    const Layout l{p.neurons};
    std::vector<GeneBounds> b(l.count(), {kSecondLo, kSecondHi});
    for (int i = 0; i < l.second_begin(); ++i) b[i] = {0.0, 1.0};  // A9: prototypes of inputs in [0, 1]
    b[l.slope()] = {kSlopeLo, kSlopeHi};
    return b;
  }
  std::unique_ptr<Controller> build(std::span<const double> genes, const ControllerParams& p) const override {
    return std::make_unique<Cpnc>(genes, p);
  }
  bool learns() const override { return true; }
  // The Kohonen layer changes only by learning and crossover: mutation touches Grossberg and slope genes.
  std::vector<bool> mutable_genes(const ControllerParams& p, int) const override {
    const Layout l{p.neurons};
    std::vector<bool> m(l.count(), true);
    std::fill(m.begin(), m.begin() + l.second_begin(), false);
    return m;
  }
  void check(const ControllerParams& p) const override {
    ControllerKind::check(p);
    if (!(p.alpha0 >= 0.0 && p.alpha0 <= 1.0)) throw std::invalid_argument("alpha0 must be in [0, 1]");
    if (!(p.tau > 0.0 && std::isfinite(p.tau))) throw std::invalid_argument("tau must be a finite number > 0");
  }
};

}  // namespace

std::unique_ptr<ControllerKind> make_cpnc_kind() { return std::make_unique<CpncKind>(); }

}  // namespace evonav::controllers
