// A generation's summary line (summary.csv): best and mean objectives, the S-measure, the front, the share that
// reached a target, the evaluations, and the medians of the members' clustering figures.
#include "engine/objectives.hpp"
#include "evolution/procedure.hpp"
#include "evolution/search/nsga2.hpp"

#include <algorithm>

namespace evonav::evolution {

namespace {

// The median as R's type-7 quantile (study/statistics), which the evolution layer cannot include.
double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : v[n / 2 - 1] + 0.5 * (v[n / 2] - v[n / 2 - 1]);
}

}  // namespace

Clustering median_clustering(const std::vector<Individual>& members) {
  Clustering c;
  std::vector<double> used, used5, dead, top, qerr;
  for (const auto& m : members) {
    if (!m.clustering.valid) continue;
    used.push_back(m.clustering.used);
    used5.push_back(m.clustering.used_5pct);
    dead.push_back(m.clustering.dead);
    top.push_back(m.clustering.top_share);
    qerr.push_back(m.clustering.quantisation_error);
  }
  if (used.empty()) return c;
  c.valid = true;
  c.used = median_of(used);
  c.used_5pct = median_of(used5);
  c.dead = median_of(dead);
  c.top_share = median_of(top);
  c.quantisation_error = median_of(qerr);
  return c;
}

Summary Evolution::summarise(int generation) const {
  Summary s;
  s.generation = generation;
  s.phase = phase_of(generation);
  s.evaluations = state_.evaluations;
  if (config_.budgeted()) s.episodes = state_.evaluations * episodes_per_evaluation(config_);
  const auto& pop = state_.population;
  s.best_f1 = pop[best(false)].f1;
  s.best_f2 = pop[best(true)].f2;
  std::vector<std::pair<double, double>> front;
  for (int i : first_front()) front.push_back({pop[i].f1, pop[i].f2});
  s.front_size = static_cast<int>(front.size());
  s.s_measure = hypervolume_max2d(front);
  int reached = 0;
  for (const auto& p : pop) {
    s.mean_f1 += p.f1;
    s.mean_f2 += p.f2;
    reached += p.touches > 0;
  }
  s.mean_f1 /= static_cast<double>(pop.size());
  s.mean_f2 /= static_cast<double>(pop.size());
  s.reached_fraction = static_cast<double>(reached) / static_cast<double>(pop.size());
  s.clustering = median_clustering(pop);
  const auto extra = extra_objectives(config_);
  for (std::size_t k = 0; k < extra.size(); ++k) {
    const bool maximise = engine::ObjectiveRegistry::instance().get(extra[k]).maximise();
    double best = pop[0].extra[k], mean = 0.0;
    for (const auto& p : pop) {
      best = maximise ? std::max(best, p.extra[k]) : std::min(best, p.extra[k]);
      mean += p.extra[k];
    }
    s.best_extra.push_back(best);
    s.mean_extra.push_back(mean / static_cast<double>(pop.size()));
  }
  return s;
}

}  // namespace evonav::evolution
