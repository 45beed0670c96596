#include "evolution/procedure.hpp"

#include "engine/objectives.hpp"
#include "evolution/epochs.hpp"
#include "evolution/search/nsga2.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>
#include <set>

namespace evonav::evolution {

namespace {

class Ops final : public controllers::CrossoverOps {
 public:
  Ops(Rng& rng, double eta) : rng_(rng), eta_(eta) {}
  double uniform() override { return rng_.uniform(); }
  void sbx(double& a, double& b, double lo, double hi) override { sbx_pair(a, b, lo, hi, eta_, rng_); }

 private:
  Rng& rng_;
  double eta_;
};

// The evaluator of the validation mazes, without the robot's noise: validation estimates the noiseless test.
std::unique_ptr<Evaluator> make_validator(const EvolutionConfig& c) {
  if (c.validation_mazes.empty()) return nullptr;
  auto quiet = c.robot;
  engine::set_noise(quiet, {});
  return std::make_unique<Evaluator>(c.validation_mazes.mazes, quiet, c.episode_options(), Aggregate::mean);
}

}  // namespace

void Evolution::prepare() {
  validate(config_, "config");
  validator_ = make_validator(config_);
  schedule_ = prepare_fresh(schedule_);  // a fresh run's exclusions and curriculum levels
  if (config_.algorithm != "nsga2") {
    search_ = SearchRegistry::instance()
                  .get(config_.algorithm)
                  .make(search_setup(config_, kind_->bounds(config_.params), kind_->initial_bounds(config_.params)));
    if (!state_.search.empty()) search_->restore(nlohmann::json::parse(state_.search));
  }
}

Evolution::Evolution(EvolutionConfig config)
    : config_(std::move(config)),
      kind_(&controllers::KindRegistry::instance().get(config_.controller)),
      evaluator_(config_.training_set(), config_.robot, config_.episode_options(), config_.aggregate,
                 config_.maze_learning) {
  prepare();
  first_population();
}

Evolution::Evolution(EvolutionConfig config, EvolutionState state)
    : config_(std::move(config)),
      kind_(&controllers::KindRegistry::instance().get(config_.controller)),
      evaluator_(config_.training_set(), config_.robot, config_.episode_options(), config_.aggregate,
                 config_.maze_learning),
      state_(std::move(state)) {
  prepare();
  const std::size_t genes = kind_->bounds(config_.params).size();
  const int restarted = search_ ? search_->population() : 0;  // the population of the algorithm's restart
  const int population = restarted > 0 ? restarted : config_.population;
  if (state_.population.size() != static_cast<std::size_t>(population)) {
    throw io::InputError(fmt::format("checkpoint: population has {} members, {} {}", state_.population.size(),
                                     restarted > 0 ? "the search's restart has" : "the config says", population));
  }
  for (const auto& ind : state_.population) {
    if (ind.genes.size() != genes) {
      throw io::InputError(fmt::format("checkpoint: member {} has {} genes, the config's kind needs {}", ind.id,
                                       ind.genes.size(), genes));
    }
  }
  const int levels = curriculum_bands().empty() ? 1 : static_cast<int>(curriculum_bands().size());
  if (state_.curriculum_level < 0 || state_.curriculum_level >= levels) {
    throw io::InputError(fmt::format("checkpoint: curriculum.level: {} is outside 0..{} (the run's curriculum has {} "
                                     "level{})",
                                     state_.curriculum_level, levels - 1, levels, levels == 1 ? "" : "s"));
  }
  for (const auto& row : state_.curriculum) {
    if (row.level < 0 || row.level >= levels) {
      throw io::InputError(fmt::format("checkpoint: curriculum.rows: level {} of generation {} is outside 0..{}",
                                       row.level, row.generation, levels - 1));
    }
  }
}

std::vector<std::pair<int, int>> Evolution::groups(int phase) const {
  const int n = config_.population;
  if (phase == 2 || config_.groups == 1) return {{0, n}};
  std::vector<std::pair<int, int>> out;
  const int base = n / config_.groups, extra = n % config_.groups;
  int begin = 0;
  for (int g = 0; g < config_.groups; ++g) {
    const int size = base + (g < extra ? 1 : 0);
    out.push_back({begin, begin + size});
    begin += size;
  }
  return out;
}

double Evolution::single_objective(double f1, double f2, const std::vector<double>& extra) const {
  const auto& name = config_.episode.objectives.front();
  const double v = name == "f1" ? f1 : name == "f2" ? f2 : extra.front();
  return engine::ObjectiveRegistry::instance().get(name).maximise() ? v : -v;
}

Objs Evolution::selection_objectives(const Individual& ind) const {
  if (config_.mode == Mode::soop) return {-single_objective(ind.f1, ind.f2, ind.extra), 0.0};
  const auto& names = config_.episode.objectives;
  if (config_.mode != Mode::moop || names.empty()) return evolution::selection_objectives(config_.mode, ind.f1, ind.f2);
  // MOOP over the config's objectives, each negated when larger is better (NSGA-II minimises).
  Objs out;
  std::size_t k = 0;
  for (const auto& name : names) {
    const auto& objective = engine::ObjectiveRegistry::instance().get(name);
    const double v = name == "f1" ? ind.f1 : name == "f2" ? ind.f2 : ind.extra[k++];
    out.push_back(objective.maximise() ? -v : v);
  }
  return out;
}

std::string Evolution::memo_key(const EvalRequest& r) {
  // The request's bytes: genes, own start, learning steps, learn flag, starts (each of fixed size, so no two
  // requests share a key).
  const auto bytes = [](std::string& k, const auto& v) { k.append(reinterpret_cast<const char*>(&v), sizeof v); };
  std::string key;
  key.reserve(r.genes.size_bytes() + 16 + 4 * r.starts.size());
  key.append(reinterpret_cast<const char*>(r.genes.data()), r.genes.size_bytes());
  bytes(key, r.own_start);
  bytes(key, r.learning_steps);
  bytes(key, static_cast<char>(r.learn));
  for (int s : r.starts) bytes(key, s);
  bytes(key, r.noise_seed);
  for (const auto& e : r.episodes) {
    bytes(key, e.maze);
    bytes(key, e.slot);
    bytes(key, e.pose);
  }
  return key;
}

// An evaluation is a pure function of its request (the same bytes on any thread, in any order), so a request met
// before - a child that neither crossover nor mutation changed, a clone of a member - takes the stored result
// instead of running its episodes again (about a sixth of an FFNC run's evaluations).
struct Evolution::Pending {
  explicit Pending(const Evolution& e) : batch(e.evaluator_, *e.kind_, e.config_.params) {}
  EvaluationBatch batch;
  std::vector<std::string> keys;     // of every request, in order
  std::vector<std::string> started;  // of the requests evaluated, in order
  std::set<std::string> asked;
};

void Evolution::start(Pending& p, const EvalRequest& request) const {
  auto key = memo_key(request);
  if (memo_.count(key) == 0 && p.asked.insert(key).second) {
    p.batch.add(request);
    p.started.push_back(key);
  }
  p.keys.push_back(std::move(key));
}

std::vector<Evaluation> Evolution::finish(Pending& p) {
  auto done = p.batch.finish();
  computed_ += static_cast<long long>(done.size());
  for (std::size_t t = 0; t < done.size(); ++t) memo_.emplace(std::move(p.started[t]), std::move(done[t]));
  std::vector<Evaluation> out;
  out.reserve(p.keys.size());
  for (const auto& key : p.keys) out.push_back(memo_.at(key));
  return out;
}

std::vector<Evaluation> Evolution::evaluate(const std::vector<EvalRequest>& requests) {
  Pending p(*this);
  for (const auto& r : requests) start(p, r);
  return finish(p);
}

void Evolution::forget_all_but_members() {
  std::map<std::string, Evaluation> kept;  // the entries move over whole, key and result
  for (const auto& ind : state_.population) {
    if (auto node = memo_.extract(memo_key(request_for(ind)))) kept.insert(std::move(node));
  }
  memo_ = std::move(kept);
}

const EvolutionState& Evolution::state() const {
  if (!search_printed_ && search_) {
    state_.search = search_->state().dump();  // doubles print to round-trip
    search_printed_ = true;
  }
  return state_;
}

const std::vector<Band>& Evolution::curriculum_bands() const {
  static const std::vector<Band> none;
  return schedule_.bands ? *schedule_.bands : none;
}

bool Evolution::plain() const { return schedule_.plain(); }

EvalRequest Evolution::request_for(const Individual& ind) const {
  EvalRequest r;
  r.genes = ind.genes;
  r.own_start = ind.start;
  r.learning_steps = ind.learning_steps;
  if (config_.robot.noisy()) {
    r.noise_seed = stream_seed(config_.seed, "noise", static_cast<std::uint64_t>(eval_generation_), ind.id);
  }
  const int slots = config_.start_slots();
  if (plain()) {
    if (config_.starts == StartAssignment::all) {
      for (int s = 0; s < slots; ++s) r.starts.push_back(s);
    } else {
      r.starts = {ind.start};
    }
    return r;
  }
  r.episodes = sample_episodes(schedule_, sample_, eval_generation_, ind.start);
  r.own_start = ind.start % slots;
  return r;
}

void Evolution::apply(Individual& ind, Evaluation&& e) const {
  ind.f1 = e.f1;
  ind.f2 = e.f2;
  ind.extra = std::move(e.extra);
  ind.touches = e.touches;
  ind.reached = e.reached;
  ind.genes = std::move(e.genes);
  ind.clustering = e.clustering;
  ind.learning_steps = e.learning_steps;
}

double Evolution::mutation_rate(const std::vector<bool>& mask) const {
  const auto mutable_count = std::count(mask.begin(), mask.end(), true);
  return config_.mutation_probability > 0.0 ? config_.mutation_probability
                                            : 1.0 / static_cast<double>(std::max<long>(1, mutable_count));
}

void Evolution::vary(const Individual& p1, const Individual& p2, Individual& c1, Individual& c2, int phase, Rng& cx,
                     Rng& mut) const {
  const auto bounds = kind_->bounds(config_.params);
  const auto mask = kind_->mutable_genes(config_.params, phase);
  const double pm = mutation_rate(mask);
  const double pc = phase == 1 ? config_.crossover_phase1 : config_.crossover_phase2;
  Ops ops(cx, config_.eta_c);
  controllers::CrossoverCall call{p1.genes, p2.genes, c1.genes, c2.genes, phase, pc};
  if (!kind_->crossover(config_.params, call, ops)) crossover_pair(c1.genes, c2.genes, bounds, pc, config_.eta_c, cx);
  for (Individual* c : {&c1, &c2}) {
    mutate(c->genes, bounds, pm, config_.eta_m, mut, &mask);
    c->f1 = c->f2 = 0.0;
    std::fill(c->extra.begin(), c->extra.end(), 0.0);
    c->touches = 0;
  }
}

void Evolution::enter(int generation) {
  const int epoch = schedule_.epoch_of(generation);
  if (epoch == epoch_) return;
  epoch_ = epoch;
  const auto& bands = curriculum_bands();
  const Band* band = bands.empty() ? nullptr : &bands[static_cast<std::size_t>(state_.curriculum_level)];
  auto ahead = prefetch_.take(epoch, state_.curriculum_level);
  sample_ = ahead ? std::move(*ahead) : epoch_sample(schedule_, epoch, band);
  if (!config_.fresh_mazes.empty()) {
    const int next = schedule_.epoch_of(generation + 1);
    if (next != epoch) prefetch_.start(schedule_, next, band, state_.curriculum_level);
  }
  if (!sample_.made.empty()) {
    // Fresh mazes: the evaluator's list is this epoch's, and the stored results (keyed by maze index) are of others.
    evaluator_.replace_mazes(std::move(sample_.made), std::move(sample_.fields));
    sample_.made.clear();
    sample_.fields.clear();
    memo_.clear();
  }
}

GenerationRecord Evolution::step() {
  const int generation = state_.generation + 1;
  if (search_) return search_step(generation);
  const int phase = phase_of(generation);
  auto& pop = state_.population;
  GenerationRecord rec;
  enter(generation);
  eval_generation_ = generation;

  // Members evaluated this generation: the random population at g = 1, every member with A19 or when its episodes
  // differ from those it was scored in (members_rescored).
  std::vector<char> member_evaluated(pop.size(), 0);
  if (members_rescored(generation)) {
    std::vector<EvalRequest> reqs;
    for (const auto& ind : pop) reqs.push_back(request_for(ind));
    auto res = evaluate(reqs);
    for (std::size_t i = 0; i < pop.size(); ++i) apply(pop[i], std::move(res[i]));
    std::fill(member_evaluated.begin(), member_evaluated.end(), 1);
    state_.evaluations += static_cast<long long>(pop.size());
  }

  // The shared NSGA-II generation (nsga2.hpp): streams per generation and group (SPEC 8).
  const auto gs = groups(phase);
  const auto gen = static_cast<std::uint64_t>(generation);
  std::vector<Rng> sel, cx, mut;
  for (std::size_t g = 0; g < gs.size(); ++g) {
    sel.push_back(stream(config_.seed, "tournament", gen, g));
    cx.push_back(stream(config_.seed, "crossover", gen, g));
    mut.push_back(stream(config_.seed, "mutation", gen, g));
  }
  GenerationHooks<Individual> hooks;
  hooks.objectives = [this](const Individual& ind) { return selection_objectives(ind); };
  hooks.vary = [&](const Individual& p1, const Individual& p2, Individual& c1, Individual& c2, int g) {
    vary(p1, p2, c1, c2, phase, cx[g], mut[g]);  // child k inherits the start point of parent k (A15)
  };
  // Each child's evaluation starts as soon as it is varied, so the variation of the next children overlaps it.
  Pending offspring(*this);
  hooks.offspring = [&](Individual& k, int) {
    k.id = state_.next_id++;
    start(offspring, request_for(k));
  };
  hooks.evaluate = [&](std::vector<std::vector<Individual>>& kids) {
    auto res = finish(offspring);
    state_.evaluations += static_cast<long long>(res.size());
    std::size_t r = 0;
    for (auto& ks : kids) {
      for (auto& k : ks) apply(k, std::move(res[r++]));
    }
  };
  hooks.outcome = [&](const Individual& m, int g, int i, int rank, bool survived) {
    const auto [begin, end] = gs[static_cast<std::size_t>(g)];
    const bool evaluated = i >= end - begin || member_evaluated[static_cast<std::size_t>(begin + i)];
    if (evaluated) rec.rows.push_back({m.id, m.start, m.f1, m.f2, m.extra, rank, survived});
  };
  next_generation(pop, gs, sel, hooks);
  state_.generation = generation;
  forget_all_but_members();
  rec.summary = summarise(generation);
  advance_curriculum(generation);
  validate_if_due(generation);
  return rec;
}

void Evolution::advance_curriculum(int generation) {
  if (curriculum_bands().empty()) return;
  // Fresh mazes are a new epoch each generation, so every member was evaluated in this generation's mazes.
  double reached_share = 0.0;
  for (const auto& ind : state_.population) reached_share += ind.reached;
  reached_share /= static_cast<double>(state_.population.size());
  const int level = state_.curriculum_level;
  const auto& b = curriculum_bands()[static_cast<std::size_t>(level)];
  state_.curriculum.push_back({generation, level, b.lo, b.hi, reached_share});
  if (reached_share >= config_.curriculum.advance_at && level + 1 < config_.curriculum.levels)
    state_.curriculum_level = level + 1;
}

void Evolution::validate_if_due(int generation) {
  // Every validation_every generations and at the last, the one a budget ends the run at included.
  const bool last = generation == config_.generations() || (config_.budgeted() && over_budget());
  if (validator_ && (generation % config_.validation_every == 0 || last)) run_validation(generation);
}

long long Evolution::next_generation_evaluations() const {
  if (search_) {  // one population a generation, which a restart may change
    const int next = search_->next_population();
    return next > 0 ? next : config_.population;
  }
  const auto n = static_cast<long long>(state_.population.size());
  return n + (members_rescored(state_.generation + 1) ? n : 0);  // the offspring, and the members again
}

bool Evolution::members_rescored(int generation) const {
  if (generation == 1 || config_.reevaluate_survivors) return true;
  // A new sample epoch (other mazes or start poses), or phase 2's episodes after phase 1's one maze (groups_by maze).
  const bool new_phase = schedule_.groups_by == GroupsBy::maze && generation == schedule_.phase1_generations + 1;
  return schedule_.epoch_of(generation) != schedule_.epoch_of(generation - 1) || new_phase;
}

bool Evolution::over_budget() const {
  const long long next = state_.evaluations + next_generation_evaluations();
  if (config_.budget_evaluations > 0 && next > config_.budget_evaluations) return true;
  return config_.budget_episodes > 0 && next * episodes_per_evaluation(config_) > config_.budget_episodes;
}

bool Evolution::done() const {
  if (state_.generation >= config_.generations()) return true;
  if (config_.budgeted() && over_budget()) return true;
  return config_.early_stop_patience > 0 && state_.validations_since_better >= config_.early_stop_patience;
}

std::vector<int> Evolution::first_front() const {
  std::vector<Objs> objs;
  for (const auto& ind : state_.population) objs.push_back({-ind.f1, -ind.f2});
  auto fronts = non_dominated_sort(objs);
  return fronts.empty() ? std::vector<int>{} : fronts[0];
}

int Evolution::best_by_objective() const {
  int b = 0;
  for (int i = 1; i < static_cast<int>(state_.population.size()); ++i) {
    const auto& p = state_.population[i];
    const auto& q = state_.population[b];
    if (single_objective(p.f1, p.f2, p.extra) > single_objective(q.f1, q.f2, q.extra)) b = i;
  }
  return b;
}

int Evolution::best(bool f2) const {
  int b = 0;
  for (int i = 1; i < static_cast<int>(state_.population.size()); ++i) {
    const auto& p = state_.population[i];
    const auto& q = state_.population[b];
    if ((f2 ? p.f2 : p.f1) > (f2 ? q.f2 : q.f1)) b = i;
  }
  return b;
}

Genome Evolution::genome_of(const Individual& ind, int generation) const {
  Genome g;
  g.kind = config_.controller;
  g.params = config_.params;
  g.genes = ind.genes;
  g.objectives = Objectives{ind.f1, ind.f2, {}};
  const auto extra = extra_objectives(config_);
  for (std::size_t k = 0; k < extra.size(); ++k) g.objectives->extra[extra[k]] = ind.extra[k];
  g.origin = Origin{config_.name, config_.case_name(), generation < 0 ? state_.generation : generation, config_.seed,
                    ind.start};
  g.learning_steps = ind.learning_steps;
  return g;
}

}  // namespace evonav::evolution
