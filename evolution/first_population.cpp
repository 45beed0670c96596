// The first population of the paper's procedure (SPEC 6, A20): per phase-1 group, from the group's stream "initial",
// members uniform in the kind's initial bounds (A20 `sampled` replaces prototypes by readings of a random-wheel
// episode), the config's `initial` population, or the warm start and its mutants.
#include "evolution/initialise.hpp"
#include "evolution/procedure.hpp"

namespace evonav::evolution {

void Evolution::first_population() {
  const auto bounds = kind_->initial_bounds(config_.params);
  const int sampled = kind_->sampled_prototypes(config_.params);
  const auto gs = groups(1);
  for (int g = 0; g < static_cast<int>(gs.size()); ++g) {
    Rng rng = stream(config_.seed, "initial", static_cast<std::uint64_t>(g));
    const auto warm = warm_group(gs[g].second - gs[g].first, rng);  // empty without a warm start
    for (int i = gs[g].first; i < gs[g].second; ++i) {
      Individual ind;
      ind.id = state_.next_id++;
      ind.start = g % config_.start_slots();
      if (!warm.empty()) {
        ind.genes = warm[static_cast<std::size_t>(i - gs[g].first)];
      } else if (config_.initial.empty()) {
        for (const auto& b : bounds) ind.genes.push_back(rng.uniform(b.lo, b.hi));
        if (sampled > 0) {  // A20: prototypes from a random-wheel episode at the individual's start
          const auto inputs = random_wheel_inputs(config_.maze, config_.robot, config_.episode_options(),
                                                  start_pose(config_.maze, ind.start), rng);
          sample_prototypes(ind.genes, sampled, inputs, rng);
        }
      } else {
        ind.genes = config_.initial[static_cast<std::size_t>(i)];
      }
      state_.population.push_back(std::move(ind));
    }
  }
}

std::vector<std::vector<double>> Evolution::warm_group(int members, Rng& rng) const {
  if (config_.initial_genome.from.empty() || search_) return {};
  const auto mask = kind_->mutable_genes(config_.params, 1);
  return warm_population(config_.initial_genome.genes, static_cast<std::size_t>(members), kind_->bounds(config_.params),
                         mutation_rate(mask), config_.eta_m, rng, &mask);
}

}  // namespace evonav::evolution
