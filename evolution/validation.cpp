// The validation of a run (EvolutionConfig::validation_mazes): the front or best member evaluated on the validation
// mazes, and the champions it keeps.
#include "evolution/procedure.hpp"

#include <algorithm>
#include <stdexcept>

namespace evonav::evolution {

void Evolution::run_validation(int generation) {
  const auto& pop = state_.population;
  std::vector<int> who;
  if (config_.mode == Mode::moop) {
    who = first_front();
  } else {
    who = {config_.mode == Mode::soop ? best_by_objective() : best(config_.mode == Mode::soop_f2)};
  }
  std::vector<EvalEpisode> episodes;  // every start of every validation maze, as the maze has it
  const auto& mazes = validator_->mazes();
  for (int v = 0; v < static_cast<int>(mazes.size()); ++v) {
    for (int s = 0; s < static_cast<int>(mazes[v].starts.size()); ++s)
      episodes.push_back({v, s, start_pose(mazes[v], s)});
  }
  EvaluationBatch batch(*validator_, *kind_, config_.params);
  for (const int i : who) {
    EvalRequest r;
    r.genes = pop[static_cast<std::size_t>(i)].genes;
    r.learning_steps = pop[static_cast<std::size_t>(i)].learning_steps;
    r.episodes = episodes;
    batch.add(r);
  }
  const auto results = batch.finish();
  bool better = false;
  auto& champions = state_.champions;
  for (std::size_t k = 0; k < who.size(); ++k) {
    const Individual& m = pop[static_cast<std::size_t>(who[k])];
    const Evaluation& e = results[k];
    state_.validation.push_back({generation, m.id, m.f1, m.f2, e.f1, e.f2, e.reached, m.extra, e.extra});
    const Validated v{m, generation, e.f1, e.f2, e.reached, e.extra};
    if (config_.mode != Mode::moop) {  // the one champion, by the mode's objective
      const auto score = [this](const Validated& c) {
        return config_.mode == Mode::soop      ? single_objective(c.f1, c.f2, c.extra)
               : config_.mode == Mode::soop_f1 ? c.f1
                                               : c.f2;
      };
      if (search_) search_->validated(score(v), v.reached);
      if (champions.empty() || score(v) > score(champions.front())) {
        champions = {v};
        better = true;
      }
      continue;
    }
    // MOOP: the non-dominated archive of (F1, F2) on validation; a point equal to an archived one stays out.
    bool dominated = false;
    for (const auto& c : champions) dominated = dominated || (c.f1 >= v.f1 && c.f2 >= v.f2);
    if (dominated) continue;
    std::erase_if(champions, [&](const Validated& c) { return v.f1 >= c.f1 && v.f2 >= c.f2; });
    champions.push_back(v);
    better = true;
  }
  state_.validations_since_better = better ? 0 : state_.validations_since_better + 1;
}

const Validated& Evolution::validated_best(bool f2) const {
  const auto& c = state_.champions;
  if (c.empty()) throw std::logic_error("no validated champion yet");
  std::size_t b = 0;
  for (std::size_t i = 1; i < c.size(); ++i) {
    if ((f2 ? c[i].f2 : c[i].f1) > (f2 ? c[b].f2 : c[b].f1)) b = i;
  }
  return c[b];
}

std::vector<const Validated*> Evolution::validated_front() const {
  std::vector<const Validated*> out;
  for (const auto& c : state_.champions) out.push_back(&c);
  return out;
}

}  // namespace evonav::evolution
