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

std::vector<int> match_classes(std::span<const double> p1, std::span<const double> p2, const Layout& l,
                               const std::vector<int>& order) {
  std::vector<int> match(l.neurons, -1);
  std::vector<bool> taken(l.neurons, false);
  for (int i : order) {
    int best = -1;
    double best_d = 0.0;
    for (int m = 0; m < l.neurons; ++m) {
      if (taken[m]) continue;
      double d = 0.0;
      for (int k = 0; k < kInputs; ++k) {
        const double e = p1[l.first(i, k)] - p2[l.first(m, k)];
        d += e * e;
      }
      if (best < 0 || d < best_d) {
        best = m;
        best_d = d;
      }
    }
    match[i] = best;
    taken[best] = true;
  }
  return match;
}

void cpnc_crossover(const ControllerParams& params, CrossoverCall& call, CrossoverOps& ops) {
  const Layout l{params.neurons};
  auto& c1 = call.child1;
  auto& c2 = call.child2;
  if (call.phase == 1) {
    if (ops.uniform() >= call.probability) return;
    for (int j = 0; j < l.neurons; ++j) {
      for (int k = 0; k < 2; ++k) ops.sbx(c1[l.second(j, k)], c2[l.second(j, k)], kSecondLo, kSecondHi);
    }
    ops.sbx(c1[l.slope()], c2[l.slope()], kSlopeLo, kSlopeHi);  // A14
    return;
  }
  // A random order of parent 1's neurons (Fisher-Yates on the evolution layer's stream).
  std::vector<int> order(l.neurons);
  for (int i = 0; i < l.neurons; ++i) order[i] = i;
  for (int i = l.neurons - 1; i > 0; --i) {
    const int r = std::min(i, static_cast<int>(ops.uniform() * (i + 1)));
    std::swap(order[i], order[r]);
  }
  const auto match = match_classes(call.parent1, call.parent2, l, order);
  for (int i : order) {
    if (ops.uniform() >= call.probability) continue;
    const int m = match[i];
    for (int k = 0; k < 2; ++k) ops.sbx(c1[l.second(i, k)], c2[l.second(m, k)], kSecondLo, kSecondHi);
    for (int d = 0; d < kInputs; ++d) {
      double& a = c1[l.first(i, d)];
      double& b = c2[l.first(m, d)];
      if (params.kohonen_crossover == KohonenCrossover::sbx) ops.sbx(a, b, 0.0, 1.0);
      else if (params.kohonen_crossover == KohonenCrossover::swap) std::swap(a, b);
    }
  }
  ops.sbx(c1[l.slope()], c2[l.slope()], kSlopeLo, kSlopeHi);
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
  bool crossover(const ControllerParams& p, CrossoverCall& call, CrossoverOps& ops) const override {
    cpnc_crossover(p, call, ops);
    return true;
  }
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
