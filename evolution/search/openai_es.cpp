// openai_es: the evolution strategy of Salimans et al. 2017 (arXiv:1703.03864). A search distribution N(theta,
// sigma^2) over the genes, in the coordinates of GeneSpace. Each generation: n / 2 noise vectors, each evaluated
// antithetic (theta + sigma eps and theta - sigma eps, clipped to the bounds); the fitnesses become centred ranks in
// [-0.5, 0.5]; the gradient estimate is sum_k (u+ - u-) eps_k / (n sigma), less weight decay (a pull towards the
// bounds' centre); Adam (beta1 0.9, beta2 0.999, epsilon 1e-8) moves theta up it. The noise of generation g comes
// from stream ("es-noise", g) and the first theta from ("es-initial"), uniform in the kind's initial bounds (or the
// run's warm start).
#include "evolution/random.hpp"
#include "evolution/search/gene_space.hpp"
#include "evolution/search/search.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace evonav::evolution {

namespace {

class OpenAiEs final : public SearchAlgorithm {
 public:
  explicit OpenAiEs(const SearchSetup& s)
      : n_(s.population),
        seed_(s.seed),
        sigma_(s.settings.number("es_sigma")),
        rate_(s.settings.number("es_learning_rate")),
        decay_(s.settings.number("es_weight_decay")),
        space_(s.bounds) {
    z_ = space_.first(s.start, s.initial, seed_, "es-initial");
    m_.assign(z_.size(), 0.0);
    v_.assign(z_.size(), 0.0);
  }

  std::vector<std::vector<double>> ask(int generation) override {
    Rng rng = stream(seed_, "es-noise", static_cast<std::uint64_t>(generation));
    eps_.assign(static_cast<std::size_t>(n_ / 2), std::vector<double>(z_.size()));
    std::vector<std::vector<double>> out;
    for (auto& e : eps_) {
      for (auto& x : e) x = rng.normal();
      for (const double sign : {1.0, -1.0}) {
        std::vector<double> genes(z_.size());
        for (std::size_t i = 0; i < z_.size(); ++i) genes[i] = space_.gene(i, z_[i] + sign * sigma_ * e[i]);
        out.push_back(std::move(genes));
      }
    }
    return out;
  }

  void tell(const std::vector<double>& fitness, const std::vector<std::vector<double>>&) override {
    const std::size_t n = fitness.size();
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return fitness[a] < fitness[b]; });
    std::vector<double> u(n);
    for (std::size_t r = 0; r < n; ++r) u[order[r]] = n > 1 ? static_cast<double>(r) / (n - 1) - 0.5 : 0.0;
    ++t_;
    const double b1 = 0.9, b2 = 0.999, tiny = 1e-8;
    for (std::size_t i = 0; i < z_.size(); ++i) {
      double g = 0.0;
      for (std::size_t k = 0; k < eps_.size(); ++k) g += (u[2 * k] - u[2 * k + 1]) * eps_[k][i];
      g = g / (static_cast<double>(n) * sigma_) - decay_ * z_[i];
      m_[i] = b1 * m_[i] + (1.0 - b1) * g;
      v_[i] = b2 * v_[i] + (1.0 - b2) * g * g;
      const double mh = m_[i] / (1.0 - std::pow(b1, t_)), vh = v_[i] / (1.0 - std::pow(b2, t_));
      z_[i] = std::clamp(z_[i] + rate_ * mh / (std::sqrt(vh) + tiny), -1.0, 1.0);  // theta stays within the bounds
    }
  }

  nlohmann::json state() const override {
    return {{"algorithm", "openai_es"}, {"z", z_}, {"m", m_}, {"v", v_}, {"t", t_}};
  }

  void restore(const nlohmann::json& j) override {
    const io::JsonFields f(j, "checkpoint", "search");
    if (f.string("algorithm") != "openai_es") f.fail("algorithm", "expected 'openai_es' (the run's algorithm)");
    z_ = state_numbers(f, "z", z_.size());
    m_ = state_numbers(f, "m", z_.size());
    v_ = state_numbers(f, "v", z_.size());
    t_ = static_cast<int>(f.integer("t", 0, 1'000'000'000));
  }

 private:
  int n_;
  std::uint64_t seed_;
  double sigma_, rate_, decay_;
  GeneSpace space_;
  std::vector<double> z_, m_, v_;
  std::vector<std::vector<double>> eps_;
  int t_ = 0;
};

class OpenAiEsFactory final : public SearchFactory {
 public:
  std::string name() const override { return "openai_es"; }
  std::vector<SearchSetting> settings() const override {
    return {SearchSetting::number("es_sigma", 0.05, 1e-6, 10.0, "the noise, in half-widths of each gene's bounds"),
            SearchSetting::number("es_learning_rate", 0.01, 1e-6, 10.0, "Adam's step, in the same units"),
            SearchSetting::number("es_weight_decay", 0.005, 0.0, 1.0, "the L2 pull towards the bounds' centre")};
  }
  void check(const SearchSettings&, int population, bool multi_objective, const std::string& where) const override {
    require_one_objective(multi_objective, where, name());
    if (population % 2 != 0) {
      throw io::InputError(
          fmt::format("{}: population: {} is odd; openai_es evaluates antithetic pairs", where, population));
    }
  }
  std::unique_ptr<SearchAlgorithm> make(const SearchSetup& setup) const override {
    return std::make_unique<OpenAiEs>(setup);
  }
};

}  // namespace

std::unique_ptr<SearchFactory> make_openai_es() { return std::make_unique<OpenAiEsFactory>(); }

}  // namespace evonav::evolution
