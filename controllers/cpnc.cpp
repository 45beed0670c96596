#include "controllers/cpnc.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace evonav::controllers {

Cpnc::Cpnc(std::span<const double> genes, const ControllerParams& params)
    : layout_{params.neurons}, params_(params), genes_(genes.begin(), genes.end()) {
  if (static_cast<int>(genes_.size()) != layout_.count()) {
    throw std::invalid_argument("cpnc: " + std::to_string(genes_.size()) + " genes, but " +
                                std::to_string(layout_.neurons) + " neurons need " + std::to_string(layout_.count()));
  }
  double smallest = 0.0;
  for (int j = 0; j < layout_.neurons; ++j) {
    double* w = genes_.data() + layout_.first(j, 0);
    double n2 = 0.0;
    for (int i = 0; i < kInputs; ++i) n2 += w[i] * w[i];
    if (j == 0 || n2 < smallest) {
      smallest = n2;
      zero_winner_ = j;
    }
    if (params_.normalise == Normalise::unit && n2 > 0.0) {
      const double n = std::sqrt(n2);
      for (int i = 0; i < kInputs; ++i) w[i] /= n;
    }
  }
  padded_ = (layout_.neurons + kBlock - 1) / kBlock * kBlock;
  prototypes_.assign(static_cast<std::size_t>(kInputs) * padded_, 0.0);
  for (int j = 0; j < layout_.neurons; ++j) {
    copy_prototype(j);
    wheels_.push_back(wheels_of(j));
  }
}

void Cpnc::begin_episode(bool learning) {
  learning_ = learning;
  if (params_.winner == WinnerRule::conscience) frequency_.assign(layout_.neurons, 1.0 / layout_.neurons);
}

Inputs Cpnc::seen(const Inputs& x, bool& zero) const {
  zero = false;
  if (params_.normalise == Normalise::none) return x;
  double n2 = 0.0;
  for (double v : x) n2 += v * v;
  zero = n2 == 0.0;
  if (zero) return x;
  const double n = std::sqrt(n2);
  Inputs v;
  for (int i = 0; i < kInputs; ++i) v[i] = x[i] / n;
  return v;
}

double Cpnc::distance2(const Inputs& v, int j) const {
  const double* w = genes_.data() + layout_.first(j, 0);
  double d = 0.0;
  for (int i = 0; i < kInputs; ++i) d += (v[i] - w[i]) * (v[i] - w[i]);
  return d;
}

namespace {

// The winner search over the input-major copy of the first layer, kBlock neurons at a time in vectors of kWidth
// (three vectors per block measured fastest at both widths: BM_CpncAct).
// Each lane sums its neuron's terms in the input order of Cpnc::distance2(), without fused multiply-add
// (-ffp-contract=off), so every score is the scalar sum to the bit at any width; the scan keeps the lowest index on
// ties. A block's sums are independent chains, interleaved so that the adds' latency overlaps (one chain of 16 adds
// per vector, one after the other, was the bound). Returns the winner and its score in `best_score`.
template <int kWidth, int kBlock>
[[gnu::always_inline]] inline int scan_prototypes(const double* prototypes, int padded, int neurons, const Inputs& x,
                                                  bool dot, double& best_score) {
  using Lanes = typename io::Vectors<kWidth>::Lanes;
  static_assert(Cpnc::kBlock % kBlock == 0);
  constexpr int kGroups = kBlock / kWidth;
  int best = 0;
  best_score = 0.0;
  for (int c = 0; c < neurons; c += kBlock) {
    Lanes score[kGroups] = {};
    for (int i = 0; i < kInputs; ++i) {
      const double* row = prototypes + i * padded + c;
      for (int g = 0; g < kGroups; ++g) {
        Lanes w;
        std::memcpy(&w, row + g * kWidth, sizeof w);
        if (!dot) {
          const Lanes d = x[i] - w;
          score[g] += d * d;
        } else {
          score[g] -= x[i] * w;  // A10 switch: largest dot product wins
        }
      }
    }
    for (int l = 0; l < kBlock && c + l < neurons; ++l) {
      const double s = score[l / kWidth][l % kWidth];
      if (c + l == 0 || s < best_score) {  // strict: ties go to the lowest index
        best = c + l;
        best_score = s;
      }
    }
  }
  return best;
}

int scan_prototypes_sse2(const double* p, int padded, int neurons, const Inputs& x, bool dot, double& best_score) {
  return scan_prototypes<2, 6>(p, padded, neurons, x, dot, best_score);
}
#if defined(__x86_64__)
[[gnu::target("avx2")]] int scan_prototypes_avx2(const double* p, int padded, int neurons, const Inputs& x, bool dot,
                                                 double& best_score) {
  return scan_prototypes<4, 12>(p, padded, neurons, x, dot, best_score);
}
#endif

}  // namespace

int Cpnc::plain_winner(const Inputs& x, double* distance2_out) const {
  // Four neurons per vector where the processor has AVX2, else two (io/lanes.hpp); the same bits either way.
#if defined(__x86_64__)
  const auto scan = io::vector_width() == 4 ? scan_prototypes_avx2 : scan_prototypes_sse2;
#else
  const auto scan = scan_prototypes_sse2;
#endif
  const bool dot = params_.winner == WinnerRule::dot;
  double best_score = 0.0;
  const int best = scan(prototypes_.data(), padded_, layout_.neurons, x, dot, best_score);
  // The Euclidean score is the winner's squared distance already; the dot rule's is not.
  if (distance2_out) *distance2_out = !dot ? best_score : distance2(x, best);
  return best;
}

void Cpnc::copy_prototype(int j) {
  // For the Euclidean rule a subnormal weight is copied as 0. Learning drives unused weights to subnormals, and
  // arithmetic on them is slow on x86 (a microcode assist per operation). Every term (x - w)^2 stays the same to the
  // bit: if |x| >= 2^-968, x - w is x, because |w| < 2^-1022 is less than half of x's ulp; otherwise both x - w and
  // x - 0 are below 2^-967 and both squares round to +0. (The dot rule's x w would not: it keeps the weights.)
  const bool flush = params_.winner != WinnerRule::dot;
  const double* w = genes_.data() + layout_.first(j, 0);
  for (int i = 0; i < kInputs; ++i) {
    prototypes_[i * padded_ + j] = flush && std::abs(w[i]) < std::numeric_limits<double>::min() ? 0.0 : w[i];
  }
}

int Cpnc::winner(const Inputs& x) const {
  bool zero = false;
  const Inputs v = seen(x, zero);
  return zero ? zero_winner_ : plain_winner(v);
}

Wheels Cpnc::act(const Inputs& x) {
  bool zero = false;
  const Inputs v = seen(x, zero);
  double d2 = 0.0;  // the winner's squared distance from the input (its quantisation error, squared)
  if (zero) {
    winner_ = zero_winner_;
    d2 = distance2(v, winner_);
  } else if (params_.winner == WinnerRule::conscience && learning_) {
    // A22: DeSieno's conscience. The frequencies follow the plain winner; the biased winner learns and acts.
    const int n = layout_.neurons;
    int plain = 0, biased = 0;
    double plain_d = 0.0, biased_d = 0.0;
    for (int j = 0; j < n; ++j) {
      const double d = distance2(v, j);
      const double b = params_.conscience_c * (1.0 / n - frequency_[j]);
      if (j == 0 || d < plain_d) {
        plain = j;
        plain_d = d;
      }
      if (j == 0 || d - b < biased_d) {
        biased = j;
        biased_d = d - b;
      }
    }
    for (int j = 0; j < n; ++j) frequency_[j] += params_.conscience_beta * ((j == plain ? 1.0 : 0.0) - frequency_[j]);
    winner_ = biased;
    d2 = distance2(v, winner_);
  } else {
    winner_ = plain_winner(v, &d2);
  }
  distance_ = std::sqrt(d2);
  return wheels_[winner_];
}

Wheels Cpnc::wheels_of(int j) const {
  const double s = genes_[layout_.slope()];
  return {sigmoid(s * genes_[layout_.second(j, 0)]) - 0.5, sigmoid(s * genes_[layout_.second(j, 1)]) - 0.5};
}

double Cpnc::rate(int step) const { return params_.alpha0 * std::exp(-step / params_.tau); }

double Cpnc::neighbourhood_factor(int j, int winner, int step) const {
  if (j == winner) return 1.0;
  double d2 = 0.0;
  switch (params_.neighbourhood) {
    case Neighbourhood::none: return 0.0;
    case Neighbourhood::ring: {
      const int d = std::abs(j - winner);
      const int ring = std::min(d, layout_.neurons - d);
      d2 = static_cast<double>(ring) * ring;
      break;
    }
    case Neighbourhood::grid: {
      const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(layout_.neurons))));
      const double dx = j % side - winner % side, dy = j / side - winner / side;
      d2 = dx * dx + dy * dy;
      break;
    }
  }
  const double sigma = params_.neighbourhood_sigma0 * std::exp(-step / params_.tau);
  return std::exp(-d2 / (2.0 * sigma * sigma));
}

void Cpnc::learn(const Inputs& x, int step) {
  bool zero = false;
  const Inputs v = seen(x, zero);
  if (zero) return;  // A21: a zero input has no direction to learn
  if (winner_ < 0) winner_ = plain_winner(v);
  const double a = rate(step);
  for (int j = 0; j < layout_.neurons; ++j) {
    const double h = neighbourhood_factor(j, winner_, step);
    if (h == 0.0) continue;
    const double ah = a * h;
    double* w = genes_.data() + layout_.first(j, 0);
    double n2 = 0.0;
    for (int i = 0; i < kInputs; ++i) {
      w[i] = std::clamp(w[i] + ah * (v[i] - w[i]), 0.0, 1.0);
      n2 += w[i] * w[i];
    }
    if (params_.normalise == Normalise::unit && n2 > 0.0) {
      const double n = std::sqrt(n2);
      for (int i = 0; i < kInputs; ++i) w[i] /= n;
    }
    copy_prototype(j);
  }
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
      if (params.kohonen_crossover == KohonenCrossover::sbx)
        ops.sbx(a, b, 0.0, 1.0);
      else if (params.kohonen_crossover == KohonenCrossover::swap)
        std::swap(a, b);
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
  std::vector<GeneBounds> initial_bounds(const ControllerParams& p) const override {
    auto b = bounds(p);
    if (p.kohonen_init == KohonenInit::small) {
      for (int i = 0; i < Layout{p.neurons}.second_begin(); ++i) b[i] = {0.0, p.kohonen_init_eps};  // A20
    }
    return b;
  }
  int sampled_prototypes(const ControllerParams& p) const override {
    return p.kohonen_init == KohonenInit::sampled ? p.neurons : 0;  // A20
  }
  bool learns() const override { return true; }
  bool crossover(const ControllerParams& p, CrossoverCall& call, CrossoverOps& ops) const override {
    cpnc_crossover(p, call, ops);
    return true;
  }
  // The Kohonen layer changes only by learning and crossover: mutation touches Grossberg and slope genes
  // (A24 kohonen_mutation: the first layer too).
  std::vector<bool> mutable_genes(const ControllerParams& p, int) const override {
    const Layout l{p.neurons};
    std::vector<bool> m(l.count(), true);
    if (!p.kohonen_mutation) std::fill(m.begin(), m.begin() + l.second_begin(), false);
    return m;
  }
  ControllerParams used_params(const ControllerParams& p) const override {
    ControllerParams used = p;  // every named parameter; none of the outside kinds' extras
    used.extra.clear();
    used.choices.clear();
    return used;
  }
  void check(const ControllerParams& p) const override {
    ControllerKind::check(p);
    if (!(p.alpha0 >= 0.0 && p.alpha0 <= 1.0)) {
      throw std::invalid_argument("alpha0 = " + std::to_string(p.alpha0) + " must be in [0, 1]");
    }
    if (!(p.tau > 0.0 && std::isfinite(p.tau))) {
      throw std::invalid_argument("tau = " + std::to_string(p.tau) + " must be a finite number > 0");
    }
    const auto in = [](double v, double lo, double hi) { return v >= lo && v <= hi; };
    if (!in(p.kohonen_init_eps, 1e-9, 1.0)) {
      throw std::invalid_argument("kohonen_init_eps = " + std::to_string(p.kohonen_init_eps) + " must be in (0, 1]");
    }
    if (!in(p.conscience_c, 0.0, 1e6)) {
      throw std::invalid_argument("conscience_c = " + std::to_string(p.conscience_c) + " must be in [0, 1e6]");
    }
    if (!in(p.conscience_beta, 0.0, 1.0)) {
      throw std::invalid_argument("conscience_beta = " + std::to_string(p.conscience_beta) + " must be in [0, 1]");
    }
    if (!in(p.neighbourhood_sigma0, 1e-9, 1e6)) {
      throw std::invalid_argument("neighbourhood_sigma0 = " + std::to_string(p.neighbourhood_sigma0) +
                                  " must be in (0, 1e6]");
    }
  }
};

}  // namespace

std::unique_ptr<ControllerKind> make_cpnc_kind() { return std::make_unique<CpncKind>(); }

}  // namespace evonav::controllers
