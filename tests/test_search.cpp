// Every search algorithm behind the ask/tell interface keeps evonav's guarantees in a whole run (threads, stop and
// resume), and a setting no algorithm takes is refused. Each algorithm's own tests are in its own file.
#include "evolution/config_file.hpp"
#include "evolution/run.hpp"
#include "evolution/search/search.hpp"
#include "io/csv.hpp"
#include "io/files.hpp"

#include "search_config.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <filesystem>

using namespace evonav::evolution;
namespace fs = std::filesystem;
using evonav::testing::es_config;
using evonav::testing::input_error;
using evonav::testing::slurp;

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

namespace {
class EveryAlgorithm : public ::testing::TestWithParam<const char*> {};
}  // namespace

// Every algorithm's run: the same bytes at 1 and 2 threads, and after a stop and a resume.
TEST_P(EveryAlgorithm, ARunKeepsItsBytesAcrossThreadsAndAResume) {
  auto c = es_config();
  c.algorithm = GetParam();
  if (c.algorithm == "novelty_fitness") {  // novelty plus fitness
    c.algorithm = "novelty";
    c.search.set_flag("novelty_fitness", true);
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
