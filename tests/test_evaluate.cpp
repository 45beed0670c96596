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
