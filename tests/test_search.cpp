// Search algorithms behind the ask/tell interface: openai_es on a sphere whose optimum is known, its state carried
// across a resume, and whole runs that keep evonav's guarantees (threads, stop and resume, budgets, bad settings).
#include "evolution/config_file.hpp"
#include "evolution/run.hpp"
#include "evolution/search/search.hpp"
#include "io/csv.hpp"
#include "io/files.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <deque>
#include <filesystem>
#include <set>

using namespace evonav::evolution;
namespace fs = std::filesystem;
using evonav::testing::input_error;
using evonav::testing::slurp;

namespace {

EvolutionConfig es_config() {
  EvolutionConfig c;
  c.controller = "ffnc";
  c.mode = Mode::soop_f2;
  c.algorithm = "openai_es";
  c.population = 20;
  c.groups = 1;
  c.generations_phase1 = 0;
  c.generations_phase2 = 6;
  c.episode.max_steps = 60;
  c.maze_file = evonav::testing::source("mazes/training.json");
  c.maze = evonav::mazes::load_maze(c.maze_file);
  return c;
}

// f(x) = -|x - x*|^2 on [-1, 1]^5 with x* = (0.3, -0.5, 0.1, 0.7, -0.2).
const std::vector<double> kOptimum = {0.3, -0.5, 0.1, 0.7, -0.2};
double sphere(const std::vector<double>& x) {
  double s = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) s += (x[i] - kOptimum[i]) * (x[i] - kOptimum[i]);
  return -s;
}

}  // namespace

TEST(Search, OpenAiEsFindsTheOptimumOfASphere) {
  auto c = es_config();
  c.es_sigma = 0.05;
  c.es_learning_rate = 0.02;
  c.es_weight_decay = 0.0;
  const std::vector<evonav::controllers::GeneBounds> box(5, {-1.0, 1.0});
  const auto& factory = SearchRegistry::instance().get("openai_es");
  auto es = factory.make(c, box, box);
  double first = 0.0, last = 0.0;
  for (int g = 1; g <= 300; ++g) {
    const auto xs = es->ask(g);
    ASSERT_EQ(xs.size(), 20u);
    std::vector<double> f;
    for (const auto& x : xs) {
      for (double v : x) ASSERT_TRUE(v >= -1.0 && v <= 1.0);
      f.push_back(sphere(x));
    }
    double mean = 0.0;
    for (double v : f) mean += v / f.size();
    if (g == 1) first = mean;
    last = mean;
    es->tell(f, {});
  }
  // The samples' mean fitness: from a random start's to the floor of the noise itself, E|sigma eps|^2 = 5 sigma^2.
  EXPECT_LT(first, -0.3);
  EXPECT_GT(last, -5 * 0.05 * 0.05 - 0.005);
  // The search's mean (its state, in half-widths of [-1, 1] about 0: the genes themselves) is at the optimum, to
  // within Adam's step.
  const auto z = es->state().at("z");
  for (std::size_t i = 0; i < kOptimum.size(); ++i) EXPECT_NEAR(z[i].get<double>(), kOptimum[i], 0.05) << i;
  // The state carries the search across a resume: the same asks from a restored copy.
  auto copy = factory.make(c, box, box);
  copy->restore(es->state());
  EXPECT_EQ(copy->ask(301), es->ask(301));
  EXPECT_NE(input_error([&] {
              copy->restore({{"algorithm", "cmaes"}});
            }).find("expected 'openai_es'"),
            std::string::npos);
}

TEST(Search, AnOpenAiEsRunCountsItsEvaluationsAndKeepsItsBudget) {
  const auto base = ::testing::TempDir() + "evonav_search_";
  const auto one = base + "one";
  fs::remove_all(one);
  ASSERT_TRUE(start_run(one, es_config()));
  // One population a generation, a row per evaluation.
  const auto summary = evonav::io::read_csv(one + "/summary.csv");
  EXPECT_EQ(summary.cell(5, summary.column("evaluations")), "120");
  EXPECT_EQ(evonav::io::read_csv(one + "/generations.csv").rows(), 120u);
  // A budget counts its evaluations too: 50 pays for two generations of 20.
  auto budgeted = es_config();
  budgeted.budget_evaluations = 50;
  const auto b = base + "budget";
  fs::remove_all(b);
  ASSERT_TRUE(start_run(b, budgeted));
  EXPECT_EQ(evonav::io::read_csv(b + "/summary.csv").rows(), 2u);
}

TEST(Search, SettingsAnAlgorithmCannotTakeAreRefused) {
  auto c = es_config();
  c.algorithm = "cmaes-x";
  EXPECT_NE(input_error([&] {
              validate(c, "c.json");
            }).find("algorithm: 'cmaes-x' is unknown (allowed: nsga2, cmaes, map_elites, novelty, openai_es, xnes)"),
            std::string::npos);
  c = es_config();
  c.mode = Mode::moop;
  EXPECT_NE(input_error([&] { validate(c, "c.json"); }).find("searches on one objective"), std::string::npos);
  c = es_config();
  c.population = 21;
  EXPECT_NE(input_error([&] { validate(c, "c.json"); }).find("population: 21 is odd"), std::string::npos);
  // The config keeps the algorithm and its settings; an NSGA-II config keeps its bytes without them.
  const auto j = to_json(es_config());
  EXPECT_EQ(j.at("algorithm"), "openai_es");
  EXPECT_EQ(config_hash(config_from_json(j, "again.json")), config_hash(es_config()));
  EXPECT_FALSE(to_json(EvolutionConfig{}).contains("algorithm"));
}

TEST(Search, NoveltyIsTheMeanDistanceToTheNearestBehaviours) {
  // Members (0, 0), (1, 0), (0, 2) and an archived (3, 0), k = 2: (0, 0) has 1, 2, 3 about it, so (1 + 2) / 2; (1, 0)
  // has 1, sqrt 5, 2, so (1 + 2) / 2; (0, 2) has 2, sqrt 5, sqrt 13, so (2 + sqrt 5) / 2.
  const std::vector<std::vector<double>> members = {{0, 0}, {1, 0}, {0, 2}};
  const std::deque<std::vector<double>> archive = {{3, 0}};
  const auto n = novelty_of(members, archive, 2);
  EXPECT_DOUBLE_EQ(n[0], 1.5);
  EXPECT_DOUBLE_EQ(n[1], 1.5);
  EXPECT_DOUBLE_EQ(n[2], (2.0 + std::sqrt(5.0)) / 2.0);
  EXPECT_DOUBLE_EQ(novelty_of({{0, 0}}, {}, 3)[0], 0.0);  // alone: nothing to differ from
}

TEST(Search, NoveltySpreadsOverTheBehaviourSpaceItIsGiven) {
  // The behaviour is the two genes themselves, starting in the middle ninth of [0, 1]^2: within 40 generations of 20
  // the evaluated behaviours reach at least 20 of the 25 cells of a 5 x 5 grid, which a search that stays put (the
  // start covers 1 to 4 cells) cannot.
  auto c = es_config();
  c.algorithm = "novelty";
  c.novelty_k = 5;
  const std::vector<evonav::controllers::GeneBounds> box(2, {0.0, 1.0}), start(2, {0.4, 0.6});
  auto nv = SearchRegistry::instance().get("novelty").make(c, box, start);
  std::set<int> cells;
  for (int g = 1; g <= 40; ++g) {
    const auto xs = nv->ask(g);
    ASSERT_EQ(xs.size(), 20u);
    for (const auto& x : xs)
      cells.insert(std::min(4, static_cast<int>(x[0] * 5)) * 5 + std::min(4, static_cast<int>(x[1] * 5)));
    nv->tell(std::vector<double>(xs.size(), 0.0), xs);
    if (g == 1) EXPECT_LE(cells.size(), 4u);
  }
  EXPECT_GE(cells.size(), 20u);
  // Its state carries on: a restored copy asks the same.
  auto copy = SearchRegistry::instance().get("novelty").make(c, box, start);
  copy->restore(nv->state());
  EXPECT_EQ(copy->ask(41), nv->ask(41));
}

TEST(Search, NoveltyPlusFitnessFindsTheOptimumWhileItSpreads) {
  // Behaviour: the two genes; fitness: -|x - (0.8, 0.2)|^2, from the middle ninth of [0, 1]^2. NSGA-II on (novelty,
  // fitness) keeps the fittest found (its last population holds a point within 0.02 of the optimum) and still
  // spreads over at least 10 of 25 cells, well beyond the 1 to 4 of its start; novelty alone, which never sees the
  // fitness, keeps no such point.
  const std::vector<evonav::controllers::GeneBounds> box(2, {0.0, 1.0}), start(2, {0.4, 0.6});
  const auto fit = [](const std::vector<double>& x) {
    return -((x[0] - 0.8) * (x[0] - 0.8) + (x[1] - 0.2) * (x[1] - 0.2));
  };
  const auto search = [&](bool with_fitness, std::set<int>& cells) {
    auto c = es_config();
    c.algorithm = "novelty";
    c.novelty_k = 5;
    c.novelty_fitness = with_fitness;
    auto nv = SearchRegistry::instance().get("novelty").make(c, box, start);
    for (int g = 1; g <= 40; ++g) {
      const auto xs = nv->ask(g);
      std::vector<double> f;
      for (const auto& x : xs) {
        f.push_back(fit(x));
        cells.insert(std::min(4, static_cast<int>(x[0] * 5)) * 5 + std::min(4, static_cast<int>(x[1] * 5)));
      }
      nv->tell(f, xs);
    }
    double best = -1.0;  // the fittest of the population the search keeps
    const auto state = nv->state();  // kept: a range over a temporary's member would dangle
    for (const auto& g : state.at("genes")) best = std::max(best, fit(g.get<std::vector<double>>()));
    auto copy = SearchRegistry::instance().get("novelty").make(c, box, start);
    copy->restore(nv->state());
    EXPECT_EQ(copy->ask(41), nv->ask(41));
    return best;
  };
  std::set<int> with, without;
  EXPECT_GT(search(true, with), -0.02 * 0.02);
  EXPECT_GE(with.size(), 10u);
  EXPECT_LT(search(false, without), -0.02 * 0.02);
  auto c = es_config();
  c.algorithm = "novelty";
  c.novelty_fitness = true;
  c.mode = Mode::moop;
  EXPECT_NE(input_error([&] { validate(c, "c.json"); }).find("'novelty with novelty_fitness' searches on one objective"),
            std::string::npos);
}

namespace {
class EveryAlgorithm : public ::testing::TestWithParam<const char*> {};
}  // namespace

// Every algorithm's run: the same bytes at 1 and 2 threads, and after a stop and a resume.
TEST_P(EveryAlgorithm, ARunKeepsItsBytesAcrossThreadsAndAResume) {
  auto c = es_config();
  c.algorithm = GetParam();
  if (c.algorithm == "novelty_fitness") {  // novelty plus fitness
    c.algorithm = "novelty";
    c.novelty_fitness = true;
  }
  const auto base = ::testing::TempDir() + "evonav_every_" + GetParam() + "_";
  const auto one = base + "one", two = base + "two", parts = base + "parts";
  for (const auto& d : {one, two, parts}) fs::remove_all(d);
  {
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 1);
    ASSERT_TRUE(start_run(one, c));
  }
  {
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
    ASSERT_TRUE(start_run(two, c));
  }
  int seen = 0;
  RunHooks stop_at_2;
  stop_at_2.on_generation = [&](const Evolution&, const Summary&) { ++seen; };
  stop_at_2.should_stop = [&] { return seen == 2; };
  EXPECT_FALSE(start_run(parts, c, stop_at_2));
  EXPECT_TRUE(resume_run(parts));
  for (const char* f : {"generations.csv", "summary.csv", "population.json", "best_f2.json", "checkpoint.json"}) {
    EXPECT_EQ(slurp(one + "/" + f), slurp(two + "/" + f)) << f;
    EXPECT_EQ(slurp(one + "/" + f), slurp(parts + "/" + f)) << f;
  }
  EXPECT_EQ(evonav::io::read_csv(one + "/generations.csv").rows(), 120u);  // a row per evaluation
}

INSTANTIATE_TEST_SUITE_P(Search, EveryAlgorithm, ::testing::Values("openai_es", "cmaes", "xnes", "novelty", "novelty_fitness",
                                                                    "map_elites"));
