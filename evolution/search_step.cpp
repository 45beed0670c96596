// A generation of an algorithm other than NSGA-II: ask it for the population, evaluate it as NSGA-II's offspring are
// evaluated, tell it the fitnesses, and keep what a generation keeps (rows, summary, validation, the state).
#include "evolution/procedure.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace evonav::evolution {

GenerationRecord Evolution::search_step(int generation) {
  GenerationRecord rec;
  enter(generation);
  eval_generation_ = generation;
  const auto genes = search_->ask(generation);
  std::vector<Individual> members(genes.size());
  std::vector<EvalRequest> reqs;
  for (std::size_t i = 0; i < genes.size(); ++i) {
    members[i].id = state_.next_id++;
    members[i].genes = genes[i];
    members[i].start = static_cast<int>(i) % config_.start_slots();
  }
  for (const auto& m : members) reqs.push_back(request_for(m));
  auto res = evaluate(reqs);
  std::vector<double> fitness;
  std::vector<std::vector<double>> behaviour;
  for (std::size_t i = 0; i < members.size(); ++i) {
    behaviour.push_back(descriptor(res[i], config_.search.choice("behaviour")));
    apply(members[i], std::move(res[i]));
    const auto objs = selection_objectives(members[i]);  // minimised; the one objective, the other 0
    fitness.push_back(-(objs[0] + objs[1]));
  }
  search_->tell(fitness, behaviour);
  // generations.csv: every evaluation, ranked by fitness (0 the best); every member is the next population.
  const auto order = best_first(fitness);
  std::vector<int> rank(members.size());
  for (std::size_t r = 0; r < order.size(); ++r) rank[order[r]] = static_cast<int>(r);
  for (std::size_t i = 0; i < members.size(); ++i) {
    const auto& m = members[i];
    rec.rows.push_back({m.id, m.start, m.f1, m.f2, m.extra, rank[i], true});
  }
  state_.population = std::move(members);
  state_.evaluations += static_cast<long long>(reqs.size());
  state_.generation = generation;
  memo_.clear();  // no later generation asks for the same genes
  rec.summary = summarise(generation);
  advance_curriculum(generation);
  validate_if_due(generation);              // a restart rule reads the validation
  search_printed_ = false;                  // state() prints the algorithm's state when it is read
  return rec;
}

}  // namespace evonav::evolution
