// xnes: the exponential natural evolution strategy of Glasmachers, Schaul, Yi, Wierstra & Schmidhuber (GECCO 2010),
// with its default parameters: utilities max(0, ln(lambda / 2 + 1) - ln k) normalised to sum 1, less 1 / lambda, by
// rank k (1 the best); eta_mu = 1 and eta_sigma = eta_B = 3 (3 + ln d) / (5 d sqrt d). The distribution is
// N(mu, sigma^2 B B^T) with det B = 1, in the coordinates of GeneSpace, from a mean drawn uniformly in the kind's
// initial bounds (stream "xnes-initial") or at the run's warm start, with sigma `es_initial_sigma` and B = I.
// Generation g draws s_k ~ N(0, I) from stream ("xnes", g) and evaluates mu + sigma B s_k, clipped to the bounds; then
// mu += eta_mu sigma B G_delta, sigma *= exp(eta_sigma / 2 G_sigma) and B *= expm(eta_B / 2 G_B), the exponential of
// the symmetric G_B taken through its eigendecomposition.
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

class Xnes final : public SearchAlgorithm {
 public:
  explicit Xnes(const SearchSetup& s)
      : lambda_(static_cast<std::size_t>(s.population)), seed_(s.seed), space_(s.bounds) {
    const auto d = static_cast<double>(space_.size());
    eta_ = 3.0 * (3.0 + std::log(d)) / (5.0 * d * std::sqrt(d));
    double sum = 0.0;
    for (std::size_t k = 1; k <= lambda_; ++k) {
      utility_.push_back(std::max(0.0, std::log(lambda_ / 2.0 + 1.0) - std::log(static_cast<double>(k))));
      sum += utility_.back();
    }
    for (auto& u : utility_) u = u / sum - 1.0 / static_cast<double>(lambda_);
    mean_ = space_.first(s.start, s.initial, seed_, "xnes-initial");
    sigma_ = sigma0_ = s.settings.number("es_initial_sigma");
    shape_ = Matrix(space_.size(), 1.0);
  }

  std::vector<std::vector<double>> ask(int generation) override {
    Rng rng = stream(seed_, "xnes", static_cast<std::uint64_t>(generation));
    const std::size_t n = space_.size();
    s_.assign(lambda_, std::vector<double>(n));
    std::vector<std::vector<double>> out;
    for (auto& s : s_) {
      for (auto& x : s) x = rng.normal();
      out.push_back(space_.genes(mean_, sigma_, shape_ * s));
    }
    return out;
  }

  void tell(const std::vector<double>& fitness, const std::vector<std::vector<double>>&) override {
    const std::size_t n = space_.size();
    const auto order = best_first(fitness);
    std::vector<double> g_delta(n, 0.0);
    Matrix g_m(n);
    for (std::size_t r = 0; r < order.size(); ++r) {
      const auto& s = s_[order[r]];
      const double u = utility_[r];
      for (std::size_t i = 0; i < n; ++i) {
        g_delta[i] += u * s[i];
        for (std::size_t j = 0; j < n; ++j) g_m(i, j) += u * (s[i] * s[j] - (i == j ? 1.0 : 0.0));
      }
    }
    double trace = 0.0;
    for (std::size_t i = 0; i < n; ++i) trace += g_m(i, i);
    const double g_sigma = trace / static_cast<double>(n);
    for (std::size_t i = 0; i < n; ++i) g_m(i, i) -= g_sigma;  // G_B
    const auto step = shape_ * g_delta;
    for (std::size_t i = 0; i < n; ++i) mean_[i] += sigma_ * step[i];  // eta_mu = 1
    sigma_ *= std::exp(eta_ / 2.0 * g_sigma);
    shape_ = shape_ * exponential(g_m, eta_ / 2.0);
  }

  nlohmann::json state() const override {
    return {{"algorithm", "xnes"}, {"mean", mean_}, {"sigma", sigma_}, {"shape", shape_.a}};
  }

  // The triggers read C = B B^T, its eigenbasis made for the check.
  std::string stalled(int generation) const override {
    const std::size_t n = mean_.size();
    Matrix cov(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        for (std::size_t k = 0; k < n; ++k) cov(i, j) += shape_(i, k) * shape_(j, k);
      }
    }
    const auto e = symmetric_eigen(cov);
    StrategyShape shape{mean_, sigma_, sigma0_, {}, {}, e.vectors, {}};
    for (std::size_t i = 0; i < n; ++i) {
      shape.cov_diagonal.push_back(cov(i, i));
      shape.scale.push_back(std::sqrt(std::max(e.values[i], 1e-300)));
    }
    return shape_stall(shape, generation);
  }

  void restore(const nlohmann::json& j) override {
    const io::JsonFields f(j, "checkpoint", "search");
    if (f.string("algorithm") != "xnes") f.fail("algorithm", "expected 'xnes' (the run's algorithm)");
    const std::size_t n = space_.size();
    mean_ = state_numbers(f, "mean", n);
    sigma_ = f.number("sigma", std::numeric_limits<double>::min(), std::numeric_limits<double>::max());  // > 0
    shape_.a = state_numbers(f, "shape", n * n);
  }

 private:
  // expm(t X) of a symmetric X: V exp(t Lambda) V^T.
  static Matrix exponential(const Matrix& x, double t) {
    const auto e = symmetric_eigen(x);
    const std::size_t n = x.n;
    Matrix scaled = e.vectors;  // V exp(t Lambda)
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) scaled(i, j) *= std::exp(t * e.values[j]);
    }
    Matrix out(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < n; ++k) {
        const double v = scaled(i, k);
        for (std::size_t j = 0; j < n; ++j) out.a[i * n + j] += v * e.vectors(j, k);
      }
    }
    return out;
  }

  std::size_t lambda_;
  std::uint64_t seed_;
  GeneSpace space_;
  double eta_;
  std::vector<double> utility_, mean_;
  double sigma_, sigma0_;
  Matrix shape_;
  std::vector<std::vector<double>> s_;  // the last ask's N(0, I) draws
};

}  // namespace

std::unique_ptr<SearchFactory> make_xnes() {
  return std::make_unique<RestartingFactory<Xnes>>("xnes", 4, std::vector{initial_sigma_setting()});
}

}  // namespace evonav::evolution
