// cmaes: the covariance matrix adaptation evolution strategy, (mu/mu_w, lambda)-CMA-ES with cumulative step-size
// adaptation, rank-one and rank-mu updates, with the default parameters of Hansen's tutorial (arXiv:1604.00772,
// Table 1 and Fig. 7): lambda the population, mu = lambda / 2, weights ln((lambda + 1) / 2) - ln i. It searches in
// the coordinates of GeneSpace, from a mean drawn uniformly in the kind's initial bounds (stream "cmaes-initial")
// with step size `es_initial_sigma` (or from the run's warm start). A sample outside the bounds is evaluated as its
// clipped genes, and the update uses the sample itself (the genes' box is a repair, not a constraint of the
// distribution). The samples of generation g come from stream ("cmaes", g). The eigendecomposition of C is renewed when
// more than lambda / (c1 + c_mu) / n / 10 generations have passed since the last (the tutorial's lazy update), which
// keeps its cost below the episodes' for controller-sized genomes. The state (mean, sigma, C, its eigenbasis, both
// paths) is the checkpoint's, so that a resumed run makes the same samples.
#include "evolution/random.hpp"
#include "evolution/search/gene_space.hpp"
#include "evolution/search/linalg.hpp"
#include "evolution/search/restarts.hpp"
#include "evolution/search/search.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace evonav::evolution {

namespace {

class Cmaes final : public SearchAlgorithm {
 public:
  explicit Cmaes(const SearchSetup& s)
      : lambda_(static_cast<std::size_t>(s.population)), seed_(s.seed), space_(s.bounds) {
    const auto n = static_cast<double>(space_.size());
    const std::size_t mu = lambda_ / 2;
    for (std::size_t i = 1; i <= mu; ++i) w_.push_back(std::log((lambda_ + 1) / 2.0) - std::log(static_cast<double>(i)));
    const double sum = std::accumulate(w_.begin(), w_.end(), 0.0);
    double sq = 0.0;
    for (auto& w : w_) {
      w /= sum;
      sq += w * w;
    }
    mueff_ = 1.0 / sq;
    cs_ = (mueff_ + 2.0) / (n + mueff_ + 5.0);
    ds_ = 1.0 + 2.0 * std::max(0.0, std::sqrt((mueff_ - 1.0) / (n + 1.0)) - 1.0) + cs_;
    cc_ = (4.0 + mueff_ / n) / (n + 4.0 + 2.0 * mueff_ / n);
    c1_ = 2.0 / ((n + 1.3) * (n + 1.3) + mueff_);
    cmu_ = std::min(1.0 - c1_, 2.0 * (mueff_ - 2.0 + 1.0 / mueff_) / ((n + 2.0) * (n + 2.0) + mueff_));
    chin_ = std::sqrt(n) * (1.0 - 1.0 / (4.0 * n) + 1.0 / (21.0 * n * n));
    mean_ = space_.first(s.start, s.initial, seed_, "cmaes-initial");
    sigma_ = sigma0_ = s.settings.number("es_initial_sigma");
    cov_ = Matrix(space_.size(), 1.0);
    basis_ = Matrix(space_.size(), 1.0);
    scale_.assign(space_.size(), 1.0);
    pc_.assign(space_.size(), 0.0);
    ps_.assign(space_.size(), 0.0);
  }

  std::vector<std::vector<double>> ask(int generation) override {
    Rng rng = stream(seed_, "cmaes", static_cast<std::uint64_t>(generation));
    const std::size_t n = space_.size();
    y_.assign(lambda_, std::vector<double>(n));
    std::vector<std::vector<double>> out;
    for (auto& y : y_) {
      std::vector<double> s(n);
      for (std::size_t i = 0; i < n; ++i) s[i] = scale_[i] * rng.normal();
      y = basis_ * s;  // B D N(0, I)
      out.push_back(space_.genes(mean_, sigma_, y));
    }
    return out;
  }

  void tell(const std::vector<double>& fitness, const std::vector<std::vector<double>>&) override {
    const std::size_t n = space_.size();
    const auto order = best_first(fitness);
    std::vector<double> yw(n, 0.0);
    for (std::size_t r = 0; r < w_.size(); ++r) {
      for (std::size_t i = 0; i < n; ++i) yw[i] += w_[r] * y_[order[r]][i];
    }
    for (std::size_t i = 0; i < n; ++i) mean_[i] += sigma_ * yw[i];
    // C^{-1/2} yw = B D^{-1} B^T yw
    std::vector<double> t(n, 0.0);
    for (std::size_t j = 0; j < n; ++j) {
      for (std::size_t i = 0; i < n; ++i) t[j] += basis_(i, j) * yw[i];
      t[j] /= scale_[j];
    }
    const auto white = basis_ * t;
    const double cs_norm = std::sqrt(cs_ * (2.0 - cs_) * mueff_);
    double ps_len = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      ps_[i] = (1.0 - cs_) * ps_[i] + cs_norm * white[i];
      ps_len += ps_[i] * ps_[i];
    }
    ps_len = std::sqrt(ps_len);
    ++generations_;
    const double hs_bound = (1.4 + 2.0 / (n + 1.0)) * chin_;
    const bool hs = ps_len / std::sqrt(1.0 - std::pow(1.0 - cs_, 2.0 * generations_)) < hs_bound;
    const double cc_norm = std::sqrt(cc_ * (2.0 - cc_) * mueff_);
    for (std::size_t i = 0; i < n; ++i) pc_[i] = (1.0 - cc_) * pc_[i] + (hs ? cc_norm * yw[i] : 0.0);
    const double keep = 1.0 - c1_ - cmu_ + (hs ? 0.0 : c1_ * cc_ * (2.0 - cc_));
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j <= i; ++j) {
        double rank_mu = 0.0;
        for (std::size_t r = 0; r < w_.size(); ++r) rank_mu += w_[r] * y_[order[r]][i] * y_[order[r]][j];
        const double v = keep * cov_(i, j) + c1_ * pc_[i] * pc_[j] + cmu_ * rank_mu;
        cov_(i, j) = v;
        cov_(j, i) = v;
      }
    }
    sigma_ *= std::exp(cs_ / ds_ * (ps_len / chin_ - 1.0));
    if (generations_ - eigen_generation_ > static_cast<double>(lambda_) / (c1_ + cmu_) / n / 10.0) decompose();
  }

  nlohmann::json state() const override {
    return {{"algorithm", "cmaes"}, {"mean", mean_},   {"sigma", sigma_},       {"cov", cov_.a},
            {"basis", basis_.a},    {"scale", scale_}, {"pc", pc_},             {"ps", ps_},
            {"generations", generations_},             {"eigen_generation", eigen_generation_}};
  }

  std::string stalled(int generation) const override {
    StrategyShape shape{mean_, sigma_, sigma0_, pc_, {}, basis_, scale_};
    for (std::size_t i = 0; i < mean_.size(); ++i) shape.cov_diagonal.push_back(cov_(i, i));
    return shape_stall(shape, generation);
  }

  void restore(const nlohmann::json& j) override {
    const io::JsonFields f(j, "checkpoint", "search");
    if (f.string("algorithm") != "cmaes") f.fail("algorithm", "expected 'cmaes' (the run's algorithm)");
    const std::size_t n = space_.size();
    mean_ = state_numbers(f, "mean", n);
    sigma_ = f.number("sigma", std::numeric_limits<double>::min(), std::numeric_limits<double>::max());  // > 0
    cov_.a = state_numbers(f, "cov", n * n);
    basis_.a = state_numbers(f, "basis", n * n);
    scale_ = state_numbers(f, "scale", n);
    pc_ = state_numbers(f, "pc", n);
    ps_ = state_numbers(f, "ps", n);
    generations_ = static_cast<int>(f.integer("generations", 0, 1'000'000'000));
    eigen_generation_ = static_cast<int>(f.integer("eigen_generation", 0, 1'000'000'000));
  }

 private:
  // C = B D^2 B^T; the eigenvalues are floored at a tiny positive value against rounding.
  void decompose() {
    const auto e = symmetric_eigen(cov_);
    basis_ = e.vectors;
    for (std::size_t i = 0; i < scale_.size(); ++i) scale_[i] = std::sqrt(std::max(e.values[i], 1e-20));
    eigen_generation_ = generations_;
  }

  std::size_t lambda_;
  std::uint64_t seed_;
  GeneSpace space_;
  std::vector<double> w_;
  double mueff_, cs_, ds_, cc_, c1_, cmu_, chin_;
  std::vector<double> mean_, scale_, pc_, ps_;
  double sigma_, sigma0_;
  Matrix cov_, basis_;
  int generations_ = 0, eigen_generation_ = 0;
  std::vector<std::vector<double>> y_;  // the last ask's B D N(0, I) samples
};

}  // namespace

std::unique_ptr<SearchFactory> make_cmaes() {
  return std::make_unique<RestartingFactory<Cmaes>>("cmaes", 4, std::vector{initial_sigma_setting()});
}

}  // namespace evonav::evolution
