// Search algorithms other than the paper's NSGA-II, behind one ask/tell interface: each generation the algorithm
// asks for the gene vectors to evaluate, and is told their fitness (the run's one selection objective, larger
// better). Evolution evaluates them as it evaluates NSGA-II's offspring (the same requests, threads, noise streams,
// rows of generations.csv and summaries), and keeps the algorithm's state in the checkpoint, so that a resumed run
// ends with the same bytes. A new algorithm is one file (a SearchAlgorithm, its settings and its factory) and one line
// in SearchRegistry's constructor.
#pragma once

#include "controllers/kind.hpp"
#include "evolution/search/breeding.hpp"
#include "evolution/search/settings.hpp"
#include "io/json_fields.hpp"
#include "io/registry.hpp"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

namespace evonav::evolution {

// What an algorithm is built from: its settings, the gene space (each gene's bounds, and the bounds its first
// points are drawn in), the seed of its streams, the population it asks for each generation, and the breeding
// operator of the genetic searches (the run's crossover_phase2, eta_c, eta_m and mutation_probability, the last as
// given: 0 or less means 1 / genes).
struct SearchSetup {
  SearchSettings settings;
  std::vector<controllers::GeneBounds> bounds, initial;
  std::uint64_t seed = 1;
  int population = 0;
  Breeding breeding;
  // A warm start's genes (the run's initial_genome): the first mean of an evolution strategy, the first member of a
  // genetic search's population. Empty: drawn in `initial`.
  std::vector<double> start = {};
  // The episodes of one evaluation, for the episodes a restart spent (restarts.csv).
  long long episodes_per_evaluation = 1;
};

class SearchAlgorithm {
 public:
  virtual ~SearchAlgorithm() = default;
  // The gene vectors of generation `generation` (1-based), as many as the population, each within the bounds.
  virtual std::vector<std::vector<double>> ask(int generation) = 0;
  // The fitness of each vector of the last ask, in its order (larger is better), and its behaviour descriptor
  // (Evaluation::behaviour).
  virtual void tell(const std::vector<double>& fitness, const std::vector<std::vector<double>>& behaviour) = 0;
  // The state a resume needs, and its reading back (a state of another algorithm or version is an io::InputError).
  virtual nlohmann::json state() const = 0;
  virtual void restore(const nlohmann::json& state) = 0;
  // Files the algorithm adds to a finished run's folder, by name and text (map_elites' archive); none by default.
  virtual std::vector<std::pair<std::string, std::string>> files() const { return {}; }
  // The size of the last ask's population and of the next one, which an algorithm that restarts changes; 0 for the
  // setup's population.
  virtual int population() const { return 0; }
  virtual int next_population() const { return 0; }
  // The validation objective (larger better) of the member validated after the last tell, and the share of its
  // validation episodes that reached a target; a restart rule reads them.
  virtual void validated(double /*objective*/, double /*reached*/) {}
  // The trigger that says the search has stalled, by the algorithm's own state after its last tell (restarts.hpp),
  // or empty; only an evolution strategy that can restart has any.
  virtual std::string stalled(int /*generation*/) const { return {}; }
};

class SearchFactory {
 public:
  virtual ~SearchFactory() = default;
  virtual std::string name() const = 0;
  // The settings it reads, in the order a config lists them.
  virtual std::vector<SearchSetting> settings() const { return {}; }
  // Throws io::InputError naming the field when the settings, the population or a multi-objective run does not suit
  // the algorithm.
  virtual void check(const SearchSettings& s, int population, bool multi_objective, const std::string& where) const = 0;
  virtual std::unique_ptr<SearchAlgorithm> make(const SearchSetup& setup) const = 0;
};

// The algorithms by name; `nsga2` is Evolution's own and is not listed here.
class SearchRegistry : public io::Registry<SearchFactory> {
 public:
  static SearchRegistry& instance();

 private:
  SearchRegistry();
};

std::unique_ptr<SearchFactory> make_openai_es();
std::unique_ptr<SearchFactory> make_cmaes();
std::unique_ptr<SearchFactory> make_xnes();
std::unique_ptr<SearchFactory> make_novelty();
std::unique_ptr<SearchFactory> make_map_elites();

// Every registered algorithm's settings, each name once (its first declaration), in the order the algorithms were
// added to the registry.
std::vector<SearchSetting> every_search_setting();
// Their defaults.
SearchSettings default_search_settings();
// A line per setting that differs from its default but that `algorithm` does not read ("es_initial_sigma has no
// effect: it counts only with algorithm cmaes or xnes (this run: nsga2)"); settings that the same algorithms read
// share a line.
std::vector<std::string> unread_search_settings(const SearchSettings& s, const std::string& algorithm);
// The setting `behaviour` that novelty and map_elites read: the descriptor (evaluate.hpp's descriptor()).
SearchSetting behaviour_setting();
// The setting `es_initial_sigma` that cmaes and xnes read: their first step size.
SearchSetting initial_sigma_setting();

// The indices of `fitness` from the largest, ties in index order.
std::vector<std::size_t> best_first(const std::vector<double>& fitness);

// Throws io::InputError when the run is multi-objective: `algorithm` searches on one objective.
void require_one_objective(bool multi_objective, const std::string& where, const std::string& algorithm);
// A state's array `key` of exactly `count` finite numbers (else io::InputError naming the field).
std::vector<double> state_numbers(const io::JsonFields& f, const char* key, std::size_t count);
// A state's array `key` of `rows` arrays (any number of them when `rows` is kAnyRows, at most `most`) of `width`
// finite numbers each (else io::InputError naming the field and the row).
inline constexpr std::size_t kAnyRows = ~std::size_t{0};
std::vector<std::vector<double>> state_rows(const io::JsonFields& f, const char* key, std::size_t rows,
                                            std::size_t width, std::size_t most = kAnyRows);
// Throws io::InputError when the behaviour descriptors told are not one row of `width` finite numbers per member.
void require_descriptors(const std::vector<std::vector<double>>& behaviour, std::size_t members, std::size_t width,
                         const std::string& algorithm);
// Throws io::InputError when the population is below `least`.
void require_population(int population, const std::string& where, const std::string& algorithm, int least);

// The factory of an algorithm A(setup) that searches on one objective with a population of at least `least` and
// reads `settings`.
template <class A>
class OneObjectiveFactory final : public SearchFactory {
 public:
  OneObjectiveFactory(std::string name, int least, std::vector<SearchSetting> settings = {})
      : name_(std::move(name)), least_(least), settings_(std::move(settings)) {}
  std::string name() const override { return name_; }
  std::vector<SearchSetting> settings() const override { return settings_; }
  void check(const SearchSettings&, int population, bool multi_objective, const std::string& where) const override {
    require_one_objective(multi_objective, where, name_);
    require_population(population, where, name_, least_);
  }
  std::unique_ptr<SearchAlgorithm> make(const SearchSetup& setup) const override { return std::make_unique<A>(setup); }

 private:
  std::string name_;
  int least_;
  std::vector<SearchSetting> settings_;
};

// novelty's measure: for each member, the mean distance from its behaviour to its k nearest among the other members
// and the archive (fewer when fewer are there; 0 with none).
std::vector<double> novelty_of(const std::vector<std::vector<double>>& members,
                               const std::deque<std::vector<double>>& archive, int k);

}  // namespace evonav::evolution
