// Evaluation (paper 3.5): clustering figures of the scored episode, the A23 lifetime learning counter, and the
// A26 test learning.
#include "evolution/evaluate.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/procedure.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

using namespace evonav;
using namespace evonav::evolution;

namespace {

const mazes::Maze& maze(const char* name) {
  static std::map<std::string, mazes::Maze> cache;
  auto& m = cache[name];
  if (m.name.empty()) m = mazes::load_maze(evonav::testing::source(std::string("mazes/") + name + ".json"));
  return m;
}

}  // namespace

TEST(Evaluate, ClusteringIsThatOfTheScoredEpisode) {
  engine::EpisodeOptions o;
  o.max_steps = 80;
  const Evaluator ev(maze("training"), {}, o);
  auto rng = stream(4, "t");
  const auto g = random_genome("cpnc", {}, rng);
  const auto e = ev.evaluate(g.kind_ref(), g.params, {g.genes, {1}, 1});
  // Replay: Interact #a, then the frozen #b whose classes are counted.
  auto c = g.kind_ref().build(g.genes, g.params);
  engine::EpisodeOptions learn = o;
  learn.learn = true;
  engine::run_episode(maze("training"), {}, start_pose(maze("training"), 1), *c, learn);
  const auto b =
      engine::cluster_stats(engine::run_episode(maze("training"), {}, start_pose(maze("training"), 1), *c, o));
  ASSERT_TRUE(e.clustering.valid);
  EXPECT_EQ(e.clustering.used, b.used);
  EXPECT_EQ(e.clustering.used_5pct, b.used_5pct);
  EXPECT_EQ(e.clustering.dead, b.dead);
  EXPECT_EQ(e.clustering.top_share, b.top_share);
  EXPECT_EQ(e.clustering.quantisation_error, b.quantisation_error);
  EXPECT_EQ(e.clustering.used + e.clustering.dead, 9.0);
  // FFNC has no classes.
  const auto f = random_genome("ffnc", {}, rng);
  EXPECT_FALSE(ev.evaluate(f.kind_ref(), f.params, {f.genes, {1}, 1}).clustering.valid);
}

TEST(Evaluate, LifetimeScheduleCountsTheLifesLearningSteps) {
  engine::EpisodeOptions o;
  o.max_steps = 50;
  const Evaluator ev(maze("training"), {}, o);
  auto rng = stream(6, "t");
  auto g = random_genome("cpnc", {}, rng);
  g.params.alpha_schedule = controllers::AlphaSchedule::lifetime;
  const auto first = ev.evaluate(g.kind_ref(), g.params, {g.genes, {0}, 0, 0});
  // Steps made by Interact #a from start 0 (the episode ends at a collision or the budget).
  auto c = g.kind_ref().build(g.genes, g.params);
  engine::EpisodeOptions learn = o;
  learn.learn = true;
  const auto a = engine::run_episode(maze("training"), {}, start_pose(maze("training"), 0), *c, learn);
  EXPECT_EQ(first.learning_steps, a.steps);
  // A second evaluation continues the decay: its learning starts at step `first.learning_steps`, so the genes
  // learnt differ from a restart at step 0.
  const auto again = ev.evaluate(g.kind_ref(), g.params, {first.genes, {0}, 0, first.learning_steps});
  auto restart = g.params;
  restart.alpha_schedule = controllers::AlphaSchedule::episode;
  const auto fresh = ev.evaluate(g.kind_ref(), restart, {first.genes, {0}, 0, first.learning_steps});
  EXPECT_NE(again.genes, fresh.genes);
  EXPECT_EQ(fresh.learning_steps, first.learning_steps);  // the episode schedule does not count
  // Baldwinian: nothing is written back, so the counter restarts (stays where it was).
  g.params.lamarckian = false;
  EXPECT_EQ(ev.evaluate(g.kind_ref(), g.params, {g.genes, {0}, 0, 0}).learning_steps, 0);
}

TEST(Evaluate, TestLearnNoneEqualsTheFrozenTestAndTheOthersLearnFirst) {
  auto rng = stream(12, "t");
  auto g = random_genome("cpnc", {}, rng);
  g.origin = Origin{"r", "cpnc-moop", 1, 1, 2};
  engine::EpisodeOptions test;
  test.max_steps = 120;
  test.stop_on_touch = true;
  engine::EpisodeOptions learn;
  learn.max_steps = 200;
  const auto start = start_pose(maze("testing"), 0);
  const auto none = test_genome(g, maze("testing"), start, test, maze("training"), learn, {}, TestLearn::none);
  const auto frozen = run_genome(g, maze("testing"), {}, start, test, false);
  EXPECT_EQ(none.f1, frozen.f1);
  EXPECT_EQ(none.steps, frozen.steps);
  // training: Interact #a from the genome's own start (2) in the training maze, then the frozen test.
  auto c = g.kind_ref().build(g.genes, g.params);
  engine::EpisodeOptions a = learn;
  a.learn = true;
  engine::run_episode(maze("training"), {}, start_pose(maze("training"), 2), *c, a);
  Genome learnt = g;
  c->learnt_genes(learnt.genes);
  const auto by_hand = run_genome(learnt, maze("testing"), {}, start, test, false);
  const auto training = test_genome(g, maze("testing"), start, test, maze("training"), learn, {}, TestLearn::training);
  EXPECT_EQ(training.f1, by_hand.f1);
  EXPECT_EQ(training.f2, by_hand.f2);
  EXPECT_EQ(training.steps, by_hand.steps);
  // testing: Interact #a in the testing maze from the test start.
  auto d = g.kind_ref().build(g.genes, g.params);
  engine::run_episode(maze("testing"), {}, start, *d, a);
  engine::EpisodeOptions frozen_test = test;
  const auto by_hand2 = engine::run_episode(maze("testing"), {}, start, *d, frozen_test);
  const auto testing = test_genome(g, maze("testing"), start, test, maze("training"), learn, {}, TestLearn::testing);
  EXPECT_EQ(testing.f1, by_hand2.f1);
  EXPECT_EQ(testing.steps, by_hand2.steps);
  EXPECT_EQ(test_learn_from_string("training"), TestLearn::training);
  EXPECT_THROW(test_learn_from_string("always"), std::invalid_argument);
}

TEST(Evaluate, OffspringInheritTheLearningCounterOfTheirParent) {
  EvolutionConfig c;
  c.population = 8;
  c.groups = 2;
  c.generations_phase1 = 2;
  c.generations_phase2 = 2;
  c.episode.max_steps = 30;
  c.maze = maze("training");
  c.params.alpha_schedule = controllers::AlphaSchedule::lifetime;
  Evolution e(c);
  while (!e.done()) e.step();
  // Everyone has lived through at least its own Interact #a; lineages that survived longer lived more.
  long long most = 0;
  for (const auto& ind : e.population()) {
    EXPECT_GT(ind.learning_steps, 0);
    most = std::max(most, ind.learning_steps);
  }
  EXPECT_GT(most, 30);  // more than one episode's worth: a counter inherited and carried on
  EXPECT_EQ(e.genome_of(e.population()[0]).learning_steps, e.population()[0].learning_steps);
}

TEST(Evaluate, BatchGivesTheResultsOfSingleEvaluationsInOrderAtAnyThreadCount) {
  engine::EpisodeOptions o;
  o.max_steps = 60;
  const Evaluator ev(maze("training"), {}, o);
  auto rng = stream(8, "batch");
  std::vector<Genome> genomes;
  for (int i = 0; i < 12; ++i) genomes.push_back(random_genome("cpnc", {}, rng));
  genomes.push_back(genomes[3]);  // the same request twice
  const auto& kind = genomes[0].kind_ref();
  const auto params = genomes[0].params;
  std::vector<Evaluation> expected;
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    expected.push_back(
        ev.evaluate(kind, params, {genomes[i].genes, {static_cast<int>(i % 4)}, static_cast<int>(i % 4)}));
  }
  for (const std::size_t threads : {1u, 2u}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    EvaluationBatch batch(ev, kind, params);
    for (int round = 0; round < 2; ++round) {  // a batch serves again after finish
      for (std::size_t i = 0; i < genomes.size(); ++i) {
        std::vector<double> genes = genomes[i].genes;
        batch.add({genes, {static_cast<int>(i % 4)}, static_cast<int>(i % 4)});
        std::fill(genes.begin(), genes.end(), 0.5);  // the batch evaluates its own copy
      }
      const auto got = batch.finish();
      ASSERT_EQ(got.size(), expected.size());
      for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(got[i].f1, expected[i].f1) << threads << " threads, request " << i;
        EXPECT_EQ(got[i].f2, expected[i].f2) << threads << " threads, request " << i;
        EXPECT_EQ(got[i].genes, expected[i].genes) << threads << " threads, request " << i;
        EXPECT_EQ(got[i].touches, expected[i].touches);
        EXPECT_EQ(got[i].learning_steps, expected[i].learning_steps);
      }
    }
  }
}

TEST(Evaluate, BatchRethrowsAnEvaluationsError) {
  const Evaluator ev(maze("training"), {}, {});
  auto rng = stream(9, "batch");
  const auto g = random_genome("cpnc", {}, rng);
  const std::vector<double> short_genes(g.genes.begin(), g.genes.begin() + 3);
  EvaluationBatch batch(ev, g.kind_ref(), g.params);
  batch.add({g.genes, {0}, 0});
  batch.add({short_genes, {0}, 0});
  EXPECT_THROW(batch.finish(), std::invalid_argument);
}

namespace {

// One evaluation in two mazes by hand: Interact #a and #b for each maze in the order `order` gives, "a0" being the
// learning episode in maze 0 and "b1" the scored one in maze 1, with a fresh controller from the genome wherever
// the order says "new". Returns the mean F2 of b0 and b1 and the learnt genes of every controller, in order.
struct ByHand {
  double f2 = 0.0;
  std::vector<std::vector<double>> learnt;
  long long learning_steps = 0;
};

ByHand by_hand(const Genome& g, const std::vector<std::string>& order, const engine::EpisodeOptions& o) {
  const mazes::Maze* mazes[2] = {&maze("training"), &maze("testing")};
  const engine::Pose poses[2] = {start_pose(maze("training"), 1), start_pose(maze("testing"), 0)};
  ByHand out;
  std::unique_ptr<controllers::Controller> c;
  const auto keep = [&] {
    if (!c) return;
    out.learnt.push_back(g.genes);
    c->learnt_genes(out.learnt.back());
  };
  for (const auto& step : order) {
    if (step == "new") {
      keep();
      c = g.kind_ref().build(g.genes, g.params);
      continue;
    }
    const int m = step[1] - '0';
    engine::EpisodeOptions e = o;
    e.learn = step[0] == 'a';
    e.learn_step_offset = learning_offset(g.params, out.learning_steps);  // 0 unless the schedule is lifetime
    const auto r = engine::run_episode(*mazes[m], {}, poses[m], *c, e);
    if (e.learn) out.learning_steps += r.steps;
    if (!e.learn) out.f2 += r.f2 / 2.0;
  }
  keep();
  return out;
}

}  // namespace

TEST(Evaluate, MazeLearningRulesByHandOverTwoMazes) {
  engine::EpisodeOptions o;
  o.max_steps = 120;
  auto rng = stream(21, "t");
  const auto g = random_genome("cpnc", {}, rng);
  // Both episodes are the individual's own slot (1), so that reset_mean averages over the two mazes.
  EvalRequest r{g.genes, {}, 1};
  r.episodes = {{0, 1, start_pose(maze("training"), 1)}, {1, 1, start_pose(maze("testing"), 0)}};
  const auto evaluate = [&](MazeLearning how, const controllers::ControllerParams& p) {
    const Evaluator ev({maze("training"), maze("testing")}, {}, o, Aggregate::mean, how);
    return ev.evaluate(g.kind_ref(), p, r);
  };
  const auto reset = evaluate(MazeLearning::reset, g.params);
  const auto apart = by_hand(g, {"new", "a0", "b0", "new", "a1", "b1"}, o);
  EXPECT_EQ(reset.f2, apart.f2);
  EXPECT_EQ(reset.genes, apart.learnt[0]);  // the first maze's weights
  // reset_mean: the same episodes; the write-back is the genome plus the mean of what each maze taught.
  const auto mean = evaluate(MazeLearning::reset_mean, g.params);
  EXPECT_EQ(mean.f2, apart.f2);
  ASSERT_EQ(mean.genes.size(), g.genes.size());
  int moved = 0;
  for (std::size_t k = 0; k < g.genes.size(); ++k) {
    const double d = ((apart.learnt[0][k] - g.genes[k]) + (apart.learnt[1][k] - g.genes[k])) / 2.0;
    EXPECT_EQ(mean.genes[k], g.genes[k] + d) << k;
    moved += mean.genes[k] != g.genes[k];
  }
  EXPECT_GT(moved, 0);
  EXPECT_NE(mean.genes, reset.genes);
  // carry: one controller, #a and #b in each maze in turn; the write-back is the weights at the end.
  const auto carry = evaluate(MazeLearning::carry, g.params);
  const auto carried = by_hand(g, {"new", "a0", "b0", "a1", "b1"}, o);
  EXPECT_EQ(carry.f2, carried.f2);
  EXPECT_EQ(carry.genes, carried.learnt[0]);
  EXPECT_NE(carry.genes, reset.genes);
  // learn_first: #a in every maze, then every #b with the weights learnt over both.
  const auto first = evaluate(MazeLearning::learn_first, g.params);
  const auto learnt = by_hand(g, {"new", "a0", "a1", "b0", "b1"}, o);
  EXPECT_EQ(first.f2, learnt.f2);
  EXPECT_EQ(first.genes, learnt.learnt[0]);
  EXPECT_EQ(first.genes, carry.genes);  // the same two learning episodes, in the same order
  // Under the lifetime schedule a carried controller's learning steps count on from maze to maze.
  auto lifetime = g.params;
  lifetime.alpha_schedule = controllers::AlphaSchedule::lifetime;
  Genome lg = g;
  lg.params = lifetime;
  const auto carry_life = evaluate(MazeLearning::carry, lifetime);
  const auto carried_life = by_hand(lg, {"new", "a0", "b0", "a1", "b1"}, o);
  EXPECT_EQ(carry_life.learning_steps, carried_life.learning_steps);
  EXPECT_EQ(carry_life.genes, carried_life.learnt[0]);
  EXPECT_EQ(carry_life.f2, carried_life.f2);
  // A kind without learning meets every rule alike.
  const auto f = random_genome("ffnc", {}, rng);
  EvalRequest fr = r;
  fr.genes = f.genes;
  for (const auto how : {MazeLearning::reset_mean, MazeLearning::carry, MazeLearning::learn_first}) {
    const Evaluator a({maze("training"), maze("testing")}, {}, o, Aggregate::mean, how);
    const Evaluator b({maze("training"), maze("testing")}, {}, o, Aggregate::mean, MazeLearning::reset);
    EXPECT_EQ(a.evaluate(f.kind_ref(), f.params, fr).f2, b.evaluate(f.kind_ref(), f.params, fr).f2);
  }
}
