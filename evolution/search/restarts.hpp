// Restarts of an evolution strategy (cmaes, xnes) when its search has stalled:
// - ipop (Auger & Hansen, CEC 2005): each restart doubles the population, from a new mean, with the first step size;
// - bipop (Hansen, GECCO 2009 BBOB workshop): after the first run, each restart is either a large one (IPOP's next
//   doubled population, the first step size) or, while the small ones have spent fewer evaluations than the large
//   ones, a small one: lambda_s = floor(lambda0 (lambda_L / (2 lambda0))^(U^2)) and sigma_s = sigma0 10^(-2U), U
//   uniform in [0, 1) from stream ("bipop", restart), lambda_L the next large population; a small run ends after
//   half the evaluations of the last large run (maxiter).
// The triggers are those of Hansen's tutorial (arXiv:1604.00772, Appendix B.3), with its defaults, checked after
// each generation in this order: tolfun, tolx, noeffectaxis, noeffectcoord, conditioncov, stagnation, maxiter (100 +
// 50 (n + 3)^2 / sqrt(lambda) generations, the BBOB setting); then `restart_patience` validations in a row that did
// not improve the restart's best validation objective, unless the restart's best validation reach has come to
// `restart_floor` (a run that has found the gait is left to refine it). Restart r > 0 draws from seed stream
// ("restart", r), so restart 0 is the plain strategy, byte for byte; every restart starts from the warm start where the
// run has one. The run's budget spans all restarts (Evolution stops before a generation it cannot pay for), and its
// champion is chosen across them on validation, as in any run.
#pragma once

#include "evolution/search/linalg.hpp"
#include "evolution/search/search.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace evonav::evolution {

// `restarts` (none, ipop, bipop), `restart_patience` (0: off) and `restart_floor` (0: off), written to a config only
// when changed.
std::vector<SearchSetting> restart_settings();
// Throws io::InputError when the settings ask for restarts that the algorithm does not take, a patience without
// restarts or without validation, or a floor without a patience.
void check_restarts(const SearchSettings& s, const std::string& algorithm, bool declared, bool validated,
                    const std::string& where);

// Hansen's thresholds: TolFun 1e-12, TolX 1e-12 sigma0, ConditionCov 1e14, a stagnation history of at most 20000.
inline constexpr double kTolFun = 1e-12;
inline constexpr double kTolX = 1e-12;
inline constexpr double kConditionCov = 1e14;
inline constexpr std::size_t kStagnationMost = 20000;

// A strategy's distribution N(mean, sigma^2 C), C = B D^2 B^T, in GeneSpace's coordinates, as the triggers read it.
struct StrategyShape {
  std::vector<double> mean;
  double sigma = 1.0, sigma0 = 1.0;  // now and at the restart's start
  std::vector<double> path;          // cmaes' evolution path p_c (empty when the strategy has none)
  std::vector<double> cov_diagonal;  // C_ii
  Matrix basis;                      // B, the eigenvectors of C as columns
  std::vector<double> scale;         // D, the square roots of C's eigenvalues (in the order of B's columns)
};
// "tolx", "noeffectaxis" (the axis generation mod n), "noeffectcoord", "conditioncov", or empty.
std::string shape_stall(const StrategyShape& s, int generation);

// The best and median fitness of each generation of a restart (larger better), for tolfun and stagnation.
class FitnessHistory {
 public:
  void add(const std::vector<double>& fitness);
  // The range of the best values of the last 10 + ceil(30 n / lambda) generations and of the last generation's
  // values is below kTolFun.
  bool tolfun(std::size_t n, std::size_t lambda) const;
  // Over the last 20% of the generations, at least 120 + ceil(30 n / lambda) and at most 20000, the median of the
  // newest 30% of the best values is no better than that of the oldest 30%, and the same of the medians.
  bool stagnation(std::size_t n, std::size_t lambda) const;
  std::size_t generations() const { return generations_; }
  nlohmann::json state() const;
  void restore(const io::JsonFields& f);

 private:
  std::vector<double> best_, median_, last_;  // last_: the last generation's values
  std::size_t generations_ = 0;               // of the restart (the histories keep the last kStagnationMost)
};

// The algorithm that `make` builds from `setup`, restarted as `setup.settings` say (`make(setup)` itself for none).
using StrategyMaker = std::function<std::unique_ptr<SearchAlgorithm>(const SearchSetup&)>;
std::unique_ptr<SearchAlgorithm> with_restarts(const SearchSetup& setup, const std::string& name,
                                               const StrategyMaker& make);

// The factory of a one-objective strategy A(setup) that restarts: its settings are `settings` and restart_settings().
template <class A>
class RestartingFactory final : public SearchFactory {
 public:
  RestartingFactory(std::string name, int least, std::vector<SearchSetting> settings)
      : name_(std::move(name)), least_(least), settings_(std::move(settings)) {
    for (auto& s : restart_settings()) settings_.push_back(std::move(s));
  }
  std::string name() const override { return name_; }
  std::vector<SearchSetting> settings() const override { return settings_; }
  void check(const SearchSettings&, int population, bool multi_objective, const std::string& where) const override {
    require_one_objective(multi_objective, where, name_);
    require_population(population, where, name_, least_);
  }
  std::unique_ptr<SearchAlgorithm> make(const SearchSetup& setup) const override {
    return with_restarts(setup, name_, [](const SearchSetup& s) { return std::make_unique<A>(s); });
  }

 private:
  std::string name_;
  int least_;
  std::vector<SearchSetting> settings_;
};

}  // namespace evonav::evolution
