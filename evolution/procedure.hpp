// The paper's evolutionary procedure (SPEC 6, paper 3.5 and Figure 4) for any controller kind.
//
// Generation g = 1 .. P1 + P2. At g = 1 the random population is evaluated. Every generation then runs NSGA-II's
// next_generation (nsga2.hpp, the loop the ZDT tests exercise too): one offspring per member by binary tournament,
// crossover (the kind's hook or plain gene-wise SBX) and polynomial mutation of the kind's mutable genes, the
// offspring evaluated, and the best of members + offspring kept (survival on the selection objectives). In phase 1 (g
// <= P1) each group does this on its own, from its own start point; in phase 2 the groups are one population and an
// offspring inherits the start point of its parent (child k from parent k, A15). Selection objectives: moop (F1, F2);
// soop-f1 (F1, 0); soop-f2 (0, F2).
//
// Random streams (SPEC 8), all from the run seed: "initial" (per group; A20 `sampled` draws its random wheels and
// picks from it too), "tournament", "crossover", "mutation" (per generation and group). Nothing else draws random
// numbers, so a run is a pure function of its config.
#pragma once

#include "evolution/config.hpp"
#include "evolution/epochs.hpp"
#include "evolution/evaluate.hpp"
#include "evolution/genome.hpp"
#include "evolution/prefetch.hpp"
#include "evolution/search/search.hpp"

#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace evonav::evolution {

struct Individual {
  std::uint64_t id = 0;
  std::vector<double> genes;
  double f1 = 0.0;
  double f2 = 0.0;
  std::vector<double> extra;  // the config's objectives besides F1 and F2 (extra_objectives), in order
  int start = 0;              // start point it is evaluated from (phase-1 group g uses start g mod the maze's starts)
  int touches = 0;            // targets touched in its last Interact #b
  // The share of its last evaluation's scored episodes that touched a target. Not in the checkpoint: a curriculum
  // reads it right after the generation that evaluated every member.
  double reached = 0.0;
  Clustering clustering;      // of its last Interact #b
  long long learning_steps = 0;  // A23 lifetime: learning steps lived through
};

// One evaluation of a generation, for RUN/generations.csv.
struct EvalRow {
  std::uint64_t id = 0;
  int start = 0;
  double f1 = 0.0, f2 = 0.0;
  std::vector<double> extra;
  int rank = 0;  // NSGA-II rank in the merged members + offspring of its group
  bool survived = false;
};

struct Summary {
  int generation = 0;
  int phase = 1;
  double best_f1 = 0.0, best_f2 = 0.0;
  double s_measure = 0.0;  // area dominated by the (F1, F2) first front of the population, reference (0, 0)
  int front_size = 0;
  double mean_f1 = 0.0, mean_f2 = 0.0;
  double reached_fraction = 0.0;  // share of the population that touched a target in Interact #b
  long long evaluations = 0;      // cumulative
  long long episodes = -1;        // cumulative training episodes (episodes_per_evaluation), for a budgeted run only
  // Medians over the population of its members' clustering figures (kinds with classes only).
  Clustering clustering;
  std::vector<double> best_extra, mean_extra;  // per objective besides F1 and F2 (best by its direction)
};

struct GenerationRecord {
  Summary summary;
  std::vector<EvalRow> rows;
};

// One validation of one member (RUN/validation.csv): its training objectives and those on the validation mazes.
struct ValidationRow {
  int generation = 0;
  std::uint64_t id = 0;
  double train_f1 = 0.0, train_f2 = 0.0;
  double f1 = 0.0, f2 = 0.0;
  double reached = 0.0;  // share of the validation episodes that touched a target
  // The run's other objectives (extra_objectives), in training and on the validation mazes; empty without them.
  std::vector<double> train_extra = {}, extra = {};
};

// A validated member: the champion (SOOP) or the non-dominated archive (MOOP) on the validation objectives.
struct Validated {
  Individual member;
  int generation = 0;
  double f1 = 0.0, f2 = 0.0, reached = 0.0;
  std::vector<double> extra = {};  // the objectives besides F1 and F2 on the validation mazes
};

// Everything needed to continue a run bit-identically (with its config).
struct EvolutionState {
  int generation = 0;  // completed generations
  std::uint64_t next_id = 0;
  long long evaluations = 0;
  std::vector<Individual> population;
  // With validation_mazes: every validation so far, the champions, and validations since the champions improved.
  std::vector<ValidationRow> validation;
  std::vector<Validated> champions;
  int validations_since_better = 0;
  // An algorithm other than NSGA-II: its state after the last generation (SearchAlgorithm::state) as JSON text,
  // empty before.
  std::string search;
  // A curriculum: the level of the next generation, and every generation's level and reach so far.
  int curriculum_level = 0;
  std::vector<CurriculumRow> curriculum;
};

class Evolution {
 public:
  explicit Evolution(EvolutionConfig config);
  Evolution(EvolutionConfig config, EvolutionState state);

  // The last generation is run, or early_stop_patience validations in a row did not improve the champions.
  // The run is over: its generations made, its early stop reached, or its budget unable to pay for one more
  // generation (which is never started, so that a run never makes more evaluations or episodes than its budget).
  bool done() const;
  // The evaluations the next generation will request: its offspring, and its members at generation 1, with A19 or
  // when a new sample epoch begins.
  long long next_generation_evaluations() const;
  int generation() const { return state_.generation; }
  // Whether generation `generation` evaluates the members again before its offspring.
  bool members_rescored(int generation) const;
  int phase_of(int generation) const { return generation <= config_.generations_phase1 ? 1 : 2; }
  // Runs the next generation.
  GenerationRecord step();

  const EvolutionConfig& config() const { return config_; }
  // The run's state; an algorithm's (state().search) is written out from it here, when first read after a generation.
  const EvolutionState& state() const;
  // A curriculum's bands of difficulty, one per level (empty without a curriculum).
  const std::vector<Band>& curriculum_bands() const;
  // The algorithm other than nsga2 (null for nsga2).
  const SearchAlgorithm* search() const { return search_.get(); }
  const std::vector<Individual>& population() const { return state_.population; }
  // Evaluations this object ran (the rest of state().evaluations reused a stored result of the same request).
  long long computed_evaluations() const { return computed_; }
  // Indices of the (F1, F2) non-dominated members, in population order.
  std::vector<int> first_front() const;
  // The member with the largest F1 (or F2); ties to the lowest index.
  int best(bool f2) const;
  // mode soop: the index of the member best on its one objective (the first of ties).
  int best_by_objective() const;
  // The one objective of mode soop from an individual's scores, larger better (negated for a minimised one).
  double single_objective(double f1, double f2, const std::vector<double>& extra) const;
  // A member as a genome file with objectives and origin (of generation `generation`, the current one by default).
  Genome genome_of(const Individual& ind, int generation = -1) const;
  // The validated champion with the best validation F1 (or F2) and the validation front (champion: validation).
  const Validated& validated_best(bool f2) const;
  std::vector<const Validated*> validated_front() const;

  // [begin, end) of each group in `phase`.
  std::vector<std::pair<int, int>> groups(int phase) const;
  // A phase-1 group's first members under a warm start: the genome and its mutants (draws of `rng`); empty without
  // one, or when another algorithm makes the population.
  std::vector<std::vector<double>> warm_group(int members, Rng& rng) const;
  // The population before generation 1 (first_population.cpp).
  void first_population();
  // The probability that mutation changes a gene that `mask` marks: mutation_probability, else 1 / marked genes.
  double mutation_rate(const std::vector<bool>& mask) const;

  // What NSGA-II minimises for a member: moop every objective of the config (negated when larger is better),
  // soop-f1 (-F1, 0), soop-f2 (0, -F2).
  std::vector<double> selection_objectives(const Individual& ind) const;

 private:
  EvalRequest request_for(const Individual& ind) const;
  // Evaluations in flight: a request met before takes its stored result, the others start on a worker thread as
  // they are added, while the caller goes on (start); finish waits and returns every result, in order.
  struct Pending;
  void start(Pending& pending, const EvalRequest& request) const;
  std::vector<Evaluation> finish(Pending& pending);
  // The evaluations of `requests`, in order (start each, then finish).
  std::vector<Evaluation> evaluate(const std::vector<EvalRequest>& requests);
  static std::string memo_key(const EvalRequest& r);
  // Keeps the stored results of the population's own requests only (the parents of the next children).
  void forget_all_but_members();
  void apply(Individual& ind, Evaluation&& e) const;
  // Crossover (the kind's hook or plain gene-wise SBX) and mutation of the kind's mutable genes.
  void vary(const Individual& p1, const Individual& p2, Individual& c1, Individual& c2, int phase, Rng& cx,
            Rng& mut) const;
  Summary summarise(int generation) const;
  // The sample epoch's mazes and start poses (training.hpp) for `generation`.
  void enter(int generation);
  bool plain() const;        // one maze, its fixed starts: the requests of a one-maze run
  bool over_budget() const;  // the next generation would pass a budget
  // Evaluates the front (MOOP) or the best member (SOOP) on the validation mazes, and updates the champions.
  void run_validation(int generation);
  // run_validation when generation `generation` is one to validate.
  void validate_if_due(int generation);

  EvolutionConfig config_;
  TrainingSchedule schedule_ = training_schedule(config_);  // built once (prepare_fresh in prepare); views config_
  const controllers::ControllerKind* kind_;
  Evaluator evaluator_;
  std::unique_ptr<Evaluator> validator_;  // with validation_mazes
  int epoch_ = -1;
  int eval_generation_ = 1;  // the generation whose evaluations are being requested (noise streams)
  EpochSample sample_;       // the epoch's mazes (indices into the training list) and slot poses; its `made` moved out
  // After a generation's summary: a curriculum records the generation and moves up a level when it is learnt.
  void advance_curriculum(int generation);
  std::unique_ptr<SearchAlgorithm> search_;  // algorithm other than nsga2
  GenerationRecord search_step(int generation);
  // What both constructors do: validate, the validator, a fresh run's exclusions, the search algorithm (restored).
  void prepare();
  // Mutable for its `search` only: the algorithm's state as JSON text, which takes longer to print than to keep (a
  // covariance matrix of 163 x 163 each generation), so it is printed when state() is read (a checkpoint, the end).
  mutable EvolutionState state_;
  mutable bool search_printed_ = true;
  std::map<std::string, Evaluation> memo_;  // request (memo_key) -> its evaluation
  long long computed_ = 0;
  // A fresh run's next epoch, made while this one's episodes run; last, so that it is waited for before the members
  // it reads (config_ and schedule_'s levels) go.
  SamplePrefetch prefetch_;
};

// Medians of the members' clustering figures (invalid if no member has classes).
Clustering median_clustering(const std::vector<Individual>& members);

}  // namespace evonav::evolution
