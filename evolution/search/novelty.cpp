// novelty: novelty search (Lehman & Stanley 2011, Evolutionary Computation 19(2)), which rewards behaving unlike
// what was seen rather than scoring well, and so escapes the deceptive fitness of a maze. The behaviour is the
// descriptor final_position (Evaluation::behaviour). A member's novelty is the mean Euclidean distance from its
// behaviour to its k nearest others among the generation's members and the archive. Each generation the
// `novelty_archive_add` most novel members join the archive (at most `novelty_archive_max`, the oldest leaving
// first). The next generation is bred from the last: binary tournaments on novelty (the larger wins, then a fair
// coin), SBX (eta_c, crossover_phase2) and polynomial mutation (eta_m, mutation_probability, else 1/genes), within the
// bounds; its streams are ("novelty", g). Generation 1 is uniform in the initial bounds, from ("novelty-initial"), or
// the run's warm start and its mutants (warm_population) from the same stream. The fitness is recorded, and the run's
// best genome files come from it, but selection never sees it.
//
// With `novelty_fitness`, the "novelty plus fitness" of Shorten & Nitschke (2015): NSGA-II on two objectives, the
// novelty and the run's one objective. The parents and the generation's offspring are merged, each one's novelty
// taken among them all and the archive, and the best `population` survive by non-dominated rank and crowding; the
// offspring are bred by NSGA-II's tournaments (rank, then crowding) among the survivors. A parent keeps the fitness
// it was evaluated with (with fresh mazes, in an earlier generation's mazes).
#include "evolution/random.hpp"
#include "evolution/search/nsga2.hpp"
#include "evolution/search/search.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <deque>

namespace evonav::evolution {

namespace {

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

}  // namespace

std::vector<double> novelty_of(const std::vector<std::vector<double>>& members,
                               const std::deque<std::vector<double>>& archive, int k) {
  std::vector<double> out;
  for (std::size_t i = 0; i < members.size(); ++i) {
    std::vector<double> d;
    for (std::size_t j = 0; j < members.size(); ++j) {
      if (j != i) d.push_back(distance(members[i], members[j]));
    }
    for (const auto& a : archive) d.push_back(distance(members[i], a));
    const auto n = std::min<std::size_t>(static_cast<std::size_t>(k), d.size());
    std::partial_sort(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(n), d.end());
    double s = 0.0;
    for (std::size_t q = 0; q < n; ++q) s += d[q];
    out.push_back(n > 0 ? s / static_cast<double>(n) : 0.0);
  }
  return out;
}

namespace {

constexpr std::size_t kDescriptorWidth = 2;  // final_position and wall_and_heading are two numbers

class Novelty final : public SearchAlgorithm {
 public:
  explicit Novelty(const SearchSetup& s)
      : s_{s.population,
           s.seed,
           s.settings.integer("novelty_k"),
           s.settings.integer("novelty_archive_add"),
           s.settings.integer("novelty_archive_max"),
           s.breeding.crossover,
           s.breeding.mutation,
           s.breeding.eta_c,
           s.breeding.eta_m,
           s.settings.flag("novelty_fitness")},
        bounds_(s.bounds),
        initial_(s.initial),
        start_(s.start) {}

  std::vector<std::vector<double>> ask(int generation) override {
    const auto n = static_cast<std::size_t>(s_.population);
    std::vector<std::vector<double>> out;
    if (genes_.empty()) {
      Rng rng = stream(s_.seed, "novelty-initial");
      if (!start_.empty()) {
        const double pm = s_.mutation > 0.0 ? s_.mutation : 1.0 / static_cast<double>(bounds_.size());
        out = warm_population(start_, n, bounds_, pm, s_.eta_m, rng);
      }
      for (std::size_t i = out.size(); i < n; ++i) {
        std::vector<double> g;
        for (const auto& b : initial_) g.push_back(rng.uniform(b.lo, b.hi));
        out.push_back(std::move(g));
      }
      pending_ = out;
      return out;
    }
    Rng rng = stream(s_.seed, "novelty", static_cast<std::uint64_t>(generation));
    std::vector<int> rank;
    std::vector<double> crowding;
    if (s_.with_fitness) rank_and_crowding(objectives(novelty_, fitness_), rank, crowding);
    const auto pick = [&]() -> std::size_t {
      if (s_.with_fitness) return static_cast<std::size_t>(tournament(rank, crowding, rng));
      const auto a = static_cast<std::size_t>(rng.below(n)), b = static_cast<std::size_t>(rng.below(n));
      if (novelty_[a] != novelty_[b]) return novelty_[a] > novelty_[b] ? a : b;
      return rng.uniform() < 0.5 ? a : b;
    };
    const Breeding breeding{s_.crossover, s_.eta_c, s_.eta_m, s_.mutation > 0.0 ? s_.mutation : 1.0 / bounds_.size()};
    while (out.size() < n) {
      auto x = genes_[pick()], y = genes_[pick()];
      breed_pair(x, y, bounds_, breeding, rng, rng);
      out.push_back(std::move(x));
      if (out.size() < n) out.push_back(std::move(y));
    }
    pending_ = out;
    return out;
  }

  // The generation's genes are the last ask's, which the evaluation may have changed (a Lamarckian kind): the search
  // breeds from the genes it asked for.
  void tell(const std::vector<double>& fitness, const std::vector<std::vector<double>>& behaviour) override {
    require_descriptors(behaviour, pending_.size(), kDescriptorWidth, "novelty");
    if (s_.with_fitness) return tell_with_fitness(fitness, behaviour);
    genes_ = pending_;
    novelty_ = novelty_of(behaviour, archive_, s_.k);
    archive_most_novel(behaviour, novelty_);
  }

  // The parents and offspring merged, their novelty among them all and the archive, NSGA-II survival on (novelty,
  // fitness); then the offspring's most novel join the archive.
  void tell_with_fitness(const std::vector<double>& fitness, const std::vector<std::vector<double>>& behaviour) {
    auto genes = genes_, beh = behaviour_;
    auto fit = fitness_;
    genes.insert(genes.end(), pending_.begin(), pending_.end());
    beh.insert(beh.end(), behaviour.begin(), behaviour.end());
    fit.insert(fit.end(), fitness.begin(), fitness.end());
    const auto nov = novelty_of(beh, archive_, s_.k);
    const auto kept = survive(objectives(nov, fit), std::min<int>(s_.population, static_cast<int>(genes.size())));
    genes_.clear();
    behaviour_.clear();
    fitness_.clear();
    novelty_.clear();
    for (const int i : kept.index) {
      genes_.push_back(genes[static_cast<std::size_t>(i)]);
      behaviour_.push_back(beh[static_cast<std::size_t>(i)]);
      fitness_.push_back(fit[static_cast<std::size_t>(i)]);
      novelty_.push_back(nov[static_cast<std::size_t>(i)]);
    }
    const std::vector<double> offspring_novelty(nov.end() - static_cast<std::ptrdiff_t>(behaviour.size()), nov.end());
    archive_most_novel(behaviour, offspring_novelty);
  }

  void archive_most_novel(const std::vector<std::vector<double>>& behaviour, const std::vector<double>& novelty) {
    std::vector<std::size_t> order(behaviour.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return novelty[a] > novelty[b]; });
    for (int q = 0; q < s_.archive_add && q < static_cast<int>(order.size()); ++q) {
      archive_.push_back(behaviour[order[static_cast<std::size_t>(q)]]);
      if (static_cast<int>(archive_.size()) > s_.archive_max) archive_.pop_front();
    }
  }

  // NSGA-II minimises: (-novelty, -fitness).
  static std::vector<Objs> objectives(const std::vector<double>& novelty, const std::vector<double>& fitness) {
    std::vector<Objs> out;
    for (std::size_t i = 0; i < novelty.size(); ++i) out.push_back({-novelty[i], -fitness[i]});
    return out;
  }

  nlohmann::json state() const override {
    nlohmann::json j = {{"algorithm", "novelty"}, {"genes", genes_}, {"novelty", novelty_}, {"archive", archive_}};
    if (s_.with_fitness) {
      j["fitness"] = fitness_;
      j["behaviour"] = behaviour_;
    }
    return j;
  }

  void restore(const nlohmann::json& j) override {
    const io::JsonFields f(j, "checkpoint", "search");
    if (f.string("algorithm") != "novelty") f.fail("algorithm", "expected 'novelty' (the run's algorithm)");
    // The members are none (before the first tell) or the population.
    const auto members = f.require("genes").is_array() && f.require("genes").empty()
                             ? std::size_t{0}
                             : static_cast<std::size_t>(s_.population);
    genes_ = state_rows(f, "genes", members, bounds_.size());
    novelty_ = state_numbers(f, "novelty", members);
    const auto archive = state_rows(f, "archive", kAnyRows, kDescriptorWidth, static_cast<std::size_t>(s_.archive_max));
    archive_.assign(archive.begin(), archive.end());
    if (s_.with_fitness) {
      fitness_ = state_numbers(f, "fitness", members);
      behaviour_ = state_rows(f, "behaviour", members, kDescriptorWidth);
    }
  }

 private:
  struct Settings {
    int population;
    std::uint64_t seed;
    int k, archive_add, archive_max;
    double crossover, mutation, eta_c, eta_m;
    bool with_fitness;
  } s_;
  std::vector<std::vector<double>> genes_, pending_;  // the generation just told, as asked; the last ask
  std::vector<controllers::GeneBounds> bounds_, initial_;
  std::vector<double> start_;                         // a warm start's genes (empty: none)
  std::vector<double> novelty_, fitness_;             // with_fitness: the parents' fitness and behaviour too
  std::vector<std::vector<double>> behaviour_;
  std::deque<std::vector<double>> archive_;
};

class NoveltyFactory final : public SearchFactory {
 public:
  std::string name() const override { return "novelty"; }
  std::vector<SearchSetting> settings() const override {
    return {
        SearchSetting::integer("novelty_k", 15, 1, 10000,
                               "the neighbours of the mean distance (Lehman & Stanley 2011)"),
        SearchSetting::integer("novelty_archive_add", 2, 0, 10000,
                               "the most novel members that join the archive each generation"),
        SearchSetting::integer("novelty_archive_max", 1000, 0, 1000000, "the archive's bound (the oldest leave first)"),
        SearchSetting::boolean("novelty_fitness", false,
                               "NSGA-II on (novelty, the one objective) (Shorten & Nitschke 2015)"),
        behaviour_setting()};
  }
  void check(const SearchSettings& s, int population, bool multi_objective, const std::string& where) const override {
    if (s.flag("novelty_fitness")) require_one_objective(multi_objective, where, "novelty with novelty_fitness");
    if (s.integer("novelty_k") >= population + s.integer("novelty_archive_max")) {
      throw io::InputError(fmt::format("{}: novelty_k: {} neighbours need more than the population and archive hold",
                                       where, s.integer("novelty_k")));
    }
  }
  std::unique_ptr<SearchAlgorithm> make(const SearchSetup& setup) const override {
    return std::make_unique<Novelty>(setup);
  }
};

}  // namespace

std::unique_ptr<SearchFactory> make_novelty() { return std::make_unique<NoveltyFactory>(); }

}  // namespace evonav::evolution
