// The paper's procedure: group separation, start inheritance, elitism, evaluation (Interact #a/#b),
// reproducibility across thread counts.
#include "controllers/layout.hpp"
#include "evolution/checkpoint.hpp"
#include "evolution/config_file.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/procedure.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <nlohmann/json.hpp>

#include <map>
#include <set>

#include <fmt/format.h>

using namespace evonav;
using namespace evonav::evolution;

namespace {

EvolutionConfig small(const std::string& controller, Mode mode, int p1, int p2) {
  EvolutionConfig c;
  c.controller = controller;
  c.mode = mode;
  c.population = 12;
  c.groups = 4;
  c.generations_phase1 = p1;
  c.generations_phase2 = p2;
  c.episode.max_steps = 40;
  c.maze = mazes::load_maze(evonav::testing::source("mazes/training.json"));
  return c;
}

std::vector<double> kohonen(const Individual& ind) {
  const controllers::Layout l{9};
  return {ind.genes.begin(), ind.genes.begin() + l.second_begin()};
}

void run_all(Evolution& e) {
  while (!e.done()) e.step();
}

}  // namespace

TEST(Procedure, InitialGroupsStartFromTheirOwnStartPoint) {
  Evolution e(small("cpnc", Mode::moop, 2, 2));
  const auto gs = e.groups(1);
  ASSERT_EQ(gs.size(), 4u);
  for (int g = 0; g < 4; ++g) {
    EXPECT_EQ(gs[g].second - gs[g].first, 3);
    for (int i = gs[g].first; i < gs[g].second; ++i) EXPECT_EQ(e.population()[i].start, g);
  }
  EXPECT_EQ(e.groups(2).size(), 1u);
}

TEST(Procedure, UnevenGroupsShareTheRemainder) {
  auto c = small("ffnc", Mode::moop, 1, 0);
  c.population = 14;
  Evolution e(c);
  const auto gs = e.groups(1);
  EXPECT_EQ(gs[0].second - gs[0].first, 4);
  EXPECT_EQ(gs[1].second - gs[1].first, 4);
  EXPECT_EQ(gs[3].second - gs[3].first, 3);
}

TEST(Procedure, Phase1NeverMixesGroups) {
  // Without Lamarckian write-back, phase 1 only copies Kohonen layers (EA#1 keeps them, mutation skips them),
  // so every member's Kohonen layer must be one of its own group's initial layers.
  auto c = small("cpnc", Mode::moop, 8, 0);
  c.params.lamarckian = false;
  Evolution e(c);
  std::map<std::vector<double>, int> group_of;
  for (const auto& ind : e.population()) group_of[kohonen(ind)] = ind.start;
  run_all(e);
  for (const auto& ind : e.population()) {
    const auto it = group_of.find(kohonen(ind));
    ASSERT_NE(it, group_of.end()) << "a Kohonen layer that no initial member had";
    EXPECT_EQ(it->second, ind.start) << "an offspring of group " << it->second << " sits at start " << ind.start;
  }
}

TEST(Procedure, Phase2OffspringInheritTheirParentsStart) {
  // With kohonen_crossover = keep and no write-back, a child carries its parent's Kohonen layer, so the layer
  // names the lineage and its start point must have come along (A15).
  auto c = small("cpnc", Mode::moop, 2, 10);
  c.params.lamarckian = false;
  c.params.kohonen_crossover = controllers::KohonenCrossover::keep;
  Evolution e(c);
  std::map<std::vector<double>, int> start_of;
  for (const auto& ind : e.population()) start_of[kohonen(ind)] = ind.start;
  run_all(e);
  std::set<int> starts;
  for (const auto& ind : e.population()) {
    ASSERT_TRUE(start_of.count(kohonen(ind)));
    EXPECT_EQ(start_of[kohonen(ind)], ind.start);
    starts.insert(ind.start);
  }
  EXPECT_GT(starts.size(), 1u);  // the merged population still holds several lineages
}

TEST(Procedure, LamarckianWritesBackBaldwinianDoesNot) {
  // A12: both use the learnt weights in Interact #b (same objectives); only Lamarckian changes the genome.
  const auto maze = mazes::load_maze(evonav::testing::source("mazes/training.json"));
  Evaluator ev(maze, {}, {});
  auto rng = stream(8, "t");
  auto g = random_genome("cpnc", {}, rng);
  const auto lam = ev.evaluate(g.kind_ref(), g.params, {g.genes, {1}, 1});
  g.params.lamarckian = false;
  const auto bald = ev.evaluate(g.kind_ref(), g.params, {g.genes, {1}, 1});
  EXPECT_EQ(lam.f1, bald.f1);
  EXPECT_EQ(lam.f2, bald.f2);
  EXPECT_NE(lam.genes, g.genes);
  EXPECT_EQ(bald.genes, g.genes);
  EXPECT_EQ(std::vector<double>(lam.genes.begin() + 144, lam.genes.end()),
            std::vector<double>(g.genes.begin() + 144, g.genes.end()));
}

TEST(Procedure, EvaluationIsInteractAThenB) {
  // F1 and F2 of a CPNC come from the frozen episode after a learning one, from the same start.
  const auto maze = mazes::load_maze(evonav::testing::source("mazes/training.json"));
  engine::EpisodeOptions o;
  o.max_steps = 60;
  Evaluator ev(maze, {}, o);
  auto rng = stream(5, "t");
  const auto g = random_genome("cpnc", {}, rng);
  const auto& kind = g.kind_ref();
  const auto e = ev.evaluate(kind, g.params, {g.genes, {2}, 2});
  auto c = kind.build(g.genes, g.params);
  engine::EpisodeOptions learn = o;
  learn.learn = true;
  const auto start = start_pose(maze, 2);
  engine::run_episode(maze, {}, start, *c, learn);
  const auto b = engine::run_episode(maze, {}, start, *c, o);
  EXPECT_EQ(e.f1, b.f1);
  EXPECT_EQ(e.f2, b.f2);
  std::vector<double> learnt = g.genes;
  c->learnt_genes(learnt);
  EXPECT_EQ(e.genes, learnt);
  // All four starts (A15 `all`): the mean of the four evaluations.
  const auto all = ev.evaluate(kind, g.params, {g.genes, {0, 1, 2, 3}, 2});
  double f1 = 0;
  for (int s = 0; s < 4; ++s) f1 += ev.evaluate(kind, g.params, {g.genes, {s}, s}).f1;
  EXPECT_NEAR(all.f1, f1 / 4, 1e-15);
  EXPECT_EQ(all.genes, e.genes);  // written back from its own start
}

TEST(Procedure, FfncIsEvaluatedOnceAndKeepsItsGenes) {
  const auto maze = mazes::load_maze(evonav::testing::source("mazes/training.json"));
  Evaluator ev(maze, {}, {});
  auto rng = stream(6, "t");
  const auto g = random_genome("ffnc", {}, rng);
  const auto e = ev.evaluate(g.kind_ref(), g.params, {g.genes, {0}, 0});
  auto c = g.kind_ref().build(g.genes, g.params);
  const auto r = engine::run_episode(maze, {}, start_pose(maze, 0), *c, {});
  EXPECT_EQ(e.f1, r.f1);
  EXPECT_EQ(e.genes, g.genes);
}

class Elitism : public ::testing::TestWithParam<Mode> {};

TEST_P(Elitism, BestObjectivesNeverDecrease) {
  auto c = small("ffnc", GetParam(), 3, 12);
  Evolution e(c);
  double f1 = -1, f2 = -1;
  while (!e.done()) {
    const auto s = e.step().summary;
    if (GetParam() != Mode::soop_f2) {
      EXPECT_GE(s.best_f1, f1) << s.generation;
    }
    if (GetParam() != Mode::soop_f1) {
      EXPECT_GE(s.best_f2, f2) << s.generation;
    }
    f1 = s.best_f1;
    f2 = s.best_f2;
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, Elitism, ::testing::Values(Mode::moop, Mode::soop_f1, Mode::soop_f2));

TEST(Procedure, SoopF1SelectsOnF1Only) {
  // In soop-f1 the surviving population is the F1-best of members + offspring within each group.
  auto c = small("ffnc", Mode::soop_f1, 0, 3);
  c.groups = 1;
  Evolution e(c);
  while (!e.done()) {
    const auto rec = e.step();
    double worst_survivor = 1e9, best_dropped = -1e9;
    for (const auto& r : rec.rows) {
      if (r.survived) {
        worst_survivor = std::min(worst_survivor, r.f1);
      } else {
        best_dropped = std::max(best_dropped, r.f1);
      }
    }
    EXPECT_GE(worst_survivor, best_dropped);
  }
}

TEST(Procedure, CountsEvaluationsAndGenerations) {
  auto c = small("ffnc", Mode::moop, 2, 3);
  Evolution e(c);
  run_all(e);
  EXPECT_EQ(e.generation(), 5);
  EXPECT_EQ(e.state().evaluations, 12 + 5 * 12);  // the random population, then one offspring per member
}

TEST(Procedure, RepeatedRequestsTakeTheResultOfAFreshEvaluation) {
  // Children that neither crossover nor mutation changed repeat their parent's request: the run reuses the stored
  // result. After every generation each member's objectives must equal a fresh evaluation's to the bit.
  for (const std::string kind : {"ffnc", "cpnc"}) {
    auto c = small(kind, Mode::moop, 5, 25);
    Evolution e(c);
    Evaluator fresh(c.maze, c.robot, c.episode_options());
    while (!e.done()) {
      e.step();
      for (const auto& m : e.population()) {
        if (kind == "cpnc") continue;  // Lamarckian: a member's genes are the learnt ones, not its request's
        const auto r = fresh.evaluate(controllers::KindRegistry::instance().get(kind), c.params,
                                      {m.genes, {m.start}, m.start, m.learning_steps});
        ASSERT_EQ(r.f1, m.f1) << kind << " generation " << e.generation() << " member " << m.id;
        ASSERT_EQ(r.f2, m.f2) << kind << " generation " << e.generation() << " member " << m.id;
      }
    }
    EXPECT_EQ(e.state().evaluations, 12 + 30 * 12);
    if (kind == "ffnc") {
      EXPECT_LT(e.computed_evaluations(), e.state().evaluations) << "no child repeated its parent's request";
    }
    EXPECT_GT(e.computed_evaluations(), 12) << kind;
  }
}

namespace {

std::string run_bytes(const EvolutionConfig& c, int threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  Evolution e(c);
  std::string log;
  while (!e.done()) {
    const auto rec = e.step();
    for (const auto& r : rec.rows)
      log += fmt::format("{} {} {} {:a} {:a} {}\n", rec.summary.generation, r.id, r.start, r.f1, r.f2, r.rank);
  }
  return log + to_json(e.state()).dump();
}

}  // namespace

TEST(Procedure, SameSeedSameBytesAtOneAndTwoThreads) {
  auto c = small("cpnc", Mode::moop, 3, 4);
  c.population = 16;
  const auto one = run_bytes(c, 1), two = run_bytes(c, 2);
  EXPECT_EQ(one, two);
  c.seed = 2;
  EXPECT_NE(run_bytes(c, 2), two);
}

TEST(Procedure, RejectsBadConfigs) {
  auto c = small("ffnc", Mode::moop, 1, 1);
  c.groups = 7;  // 12 / 7 < 2 per group
  EXPECT_THROW(Evolution{c}, io::InputError);
  c = small("som", Mode::moop, 1, 1);
  EXPECT_THROW(Evolution{c}, std::invalid_argument);
}
