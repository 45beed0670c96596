// map_elites: MAP-Elites (Mouret & Clune 2015, arXiv:1504.04909), the quality-diversity search that Kheperax and QDax
// run on maze robots. The archive is a grid of `map_elites_cells` x `map_elites_cells` cells over the behaviour
// descriptor (Evaluation::behaviour, two numbers in [0, 1]; a value outside is put in the edge cell), each holding
// the fittest genes seen with a behaviour in that cell (a tie keeps the older). Generation 1 is uniform in the kind's
// initial bounds (stream "map_elites-initial"), or the run's warm start and its mutants from that stream; each later
// generation breeds the population from elites drawn uniformly from the filled cells (stream ("map_elites", g)), by SBX
// (eta_c, crossover_phase2) and polynomial mutation (eta_m, mutation_probability, else 1/genes) within the bounds, as
// novelty breeds. Each generation records the archive's coverage (filled cells / cells) and QD-score (the sum of its
// elites' fitness, which is the run's one objective and is never negative for f1, f2 and the objectives that follow the
// maze) in archive.csv, and the run writes the final archive as archive-map.csv (cell centres and their elite's
// fitness) for the heatmap figure.
#include "evolution/random.hpp"
#include "evolution/search/breeding.hpp"
#include "evolution/search/search.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace evonav::evolution {

namespace {

struct Elite {
  std::vector<double> genes, behaviour;
  double fitness = 0.0;
};

class MapElites final : public SearchAlgorithm {
 public:
  explicit MapElites(const SearchSetup& s)
      : population_(static_cast<std::size_t>(s.population)),
        seed_(s.seed),
        cells_(s.settings.integer("map_elites_cells")),
        crossover_(s.breeding.crossover),
        mutation_(s.breeding.mutation),
        eta_c_(s.breeding.eta_c),
        eta_m_(s.breeding.eta_m),
        bounds_(s.bounds),
        initial_(s.initial),
        start_(s.start) {}

  std::vector<std::vector<double>> ask(int generation) override {
    std::vector<std::vector<double>> out;
    if (archive_.empty()) {
      Rng rng = stream(seed_, "map_elites-initial", static_cast<std::uint64_t>(generation));
      if (!start_.empty()) {
        const double pm = mutation_ > 0.0 ? mutation_ : 1.0 / static_cast<double>(bounds_.size());
        out = warm_population(start_, population_, bounds_, pm, eta_m_, rng);
      }
      for (std::size_t i = out.size(); i < population_; ++i) {
        std::vector<double> g;
        for (const auto& b : initial_) g.push_back(rng.uniform(b.lo, b.hi));
        out.push_back(std::move(g));
      }
    } else {
      Rng rng = stream(seed_, "map_elites", static_cast<std::uint64_t>(generation));
      std::vector<const Elite*> filled;
      for (const auto& [cell, e] : archive_) filled.push_back(&e);
      const auto pick = [&]() -> const std::vector<double>& { return filled[rng.below(filled.size())]->genes; };
      const Breeding breeding{crossover_, eta_c_, eta_m_,
                              mutation_ > 0.0 ? mutation_ : 1.0 / static_cast<double>(bounds_.size())};
      while (out.size() < population_) {
        auto x = pick(), y = pick();
        breed_pair(x, y, bounds_, breeding, rng, rng);
        out.push_back(std::move(x));
        if (out.size() < population_) out.push_back(std::move(y));
      }
    }
    pending_ = out;
    return out;
  }

  // The elites keep the genes asked for (a Lamarckian kind's learnt genes are not the search's).
  void tell(const std::vector<double>& fitness, const std::vector<std::vector<double>>& behaviour) override {
    require_descriptors(behaviour, pending_.size(), 2, "map_elites");
    ++generation_;
    for (std::size_t i = 0; i < fitness.size(); ++i) {
      const int cell = cell_of(behaviour[i]);
      const auto it = archive_.find(cell);
      if (it == archive_.end() || fitness[i] > it->second.fitness) archive_[cell] = {pending_[i], behaviour[i], fitness[i]};
    }
    double qd = 0.0, best = -1e300;
    for (const auto& [cell, e] : archive_) {
      qd += e.fitness;
      best = std::max(best, e.fitness);
    }
    history_.push_back({static_cast<double>(generation_), static_cast<double>(archive_.size()), qd, best});
  }

  nlohmann::json state() const override {
    nlohmann::json elites = nlohmann::json::array();
    for (const auto& [cell, e] : archive_)
      elites.push_back({{"cell", cell}, {"genes", e.genes}, {"behaviour", e.behaviour}, {"fitness", e.fitness}});
    return {{"algorithm", "map_elites"}, {"generation", generation_}, {"archive", elites}, {"history", history_}};
  }

  void restore(const nlohmann::json& j) override {
    const io::JsonFields f(j, "checkpoint", "search");
    if (f.string("algorithm") != "map_elites") f.fail("algorithm", "expected 'map_elites' (the run's algorithm)");
    generation_ = static_cast<int>(f.integer("generation", 0, 1'000'000'000));
    archive_.clear();
    const auto& elites = f.require("archive");
    if (!elites.is_array()) f.fail("archive", fmt::format("expected an array of elites, got {}", io::type_name(elites)));
    for (const auto& e : elites) {
      const io::JsonFields ef(e, "checkpoint", "search.archive[]");
      const int cell = static_cast<int>(ef.integer("cell", 0, static_cast<long long>(cells_) * cells_ - 1));
      archive_[cell] = {state_numbers(ef, "genes", bounds_.size()), state_numbers(ef, "behaviour", 2),
                        io::finite_number(ef.require("fitness"), ef.field("fitness"))};
    }
    history_ = state_rows(f, "history", static_cast<std::size_t>(generation_), 4);
  }

  std::vector<std::pair<std::string, std::string>> files() const override {
    std::string history = "generation,filled,cells,coverage,qd_score,best\n";
    const double total = static_cast<double>(cells_) * cells_;
    for (const auto& h : history_)
      history += fmt::format("{},{},{},{},{},{}\n", h[0], h[1], total, h[1] / total, h[2], h[3]);
    std::string map = "x,y,fitness\n";  // every cell's centre, NaN where empty (blank in the heatmap)
    for (int cy = 0; cy < cells_; ++cy) {
      for (int cx = 0; cx < cells_; ++cx) {
        const auto it = archive_.find(cy * cells_ + cx);
        map += fmt::format("{},{},{}\n", (cx + 0.5) / cells_, (cy + 0.5) / cells_,
                           it == archive_.end() ? std::string("NaN") : fmt::format("{}", it->second.fitness));
      }
    }
    return {{"archive.csv", history}, {"archive-map.csv", map}};
  }

 private:
  int cell_of(const std::vector<double>& b) const {
    // Clamped as a double first: a descriptor far outside [0, 1] must not overflow the int it becomes.
    const auto index = [&](double v) {
      return static_cast<int>(std::clamp(std::floor(v * cells_), 0.0, static_cast<double>(cells_ - 1)));
    };
    const double x = b.size() > 0 && std::isfinite(b[0]) ? b[0] : 0.0, y = b.size() > 1 && std::isfinite(b[1]) ? b[1] : 0.0;
    return index(y) * cells_ + index(x);
  }

  std::size_t population_;
  std::uint64_t seed_;
  int cells_;
  double crossover_, mutation_, eta_c_, eta_m_;
  std::vector<controllers::GeneBounds> bounds_, initial_;
  std::vector<double> start_;     // a warm start's genes (empty: none)
  std::map<int, Elite> archive_;  // by cell, y-major
  std::vector<std::vector<double>> pending_;
  std::vector<std::vector<double>> history_;  // generation, filled, QD-score, best
  int generation_ = 0;
};

}  // namespace

std::unique_ptr<SearchFactory> make_map_elites() {
  return std::make_unique<OneObjectiveFactory<MapElites>>(
      "map_elites", 1,
      std::vector{
          SearchSetting::integer("map_elites_cells", 20, 1, 1000, "cells per descriptor dimension (a 20 x 20 grid)"),
          behaviour_setting()});
}

}  // namespace evonav::evolution
