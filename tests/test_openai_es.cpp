// OpenAI-ES (Salimans et al. 2017) behind the ask/tell interface: a sphere whose optimum is known, its state
// carried across a resume, and a whole run that counts its evaluations and keeps its budget.
#include "evolution/config_file.hpp"
#include "evolution/run.hpp"
#include "evolution/search/search.hpp"
#include "io/csv.hpp"
#include "io/files.hpp"

#include "search_config.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace evonav::evolution;
namespace fs = std::filesystem;
using evonav::testing::es_config;
using evonav::testing::input_error;

namespace {

// f(x) = -|x - x*|^2 on [-1, 1]^5 with x* = (0.3, -0.5, 0.1, 0.7, -0.2).
const std::vector<double> kOptimum = {0.3, -0.5, 0.1, 0.7, -0.2};
double sphere(const std::vector<double>& x) {
  double s = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) s += (x[i] - kOptimum[i]) * (x[i] - kOptimum[i]);
  return -s;
}

}  // namespace

TEST(OpenAiEs, FindsTheOptimumOfASphere) {
  auto c = es_config();
  c.search.set("es_sigma", 0.05);
  c.search.set("es_learning_rate", 0.02);
  c.search.set("es_weight_decay", 0.0);
  const std::vector<evonav::controllers::GeneBounds> box(5, {-1.0, 1.0});
  const auto& factory = SearchRegistry::instance().get("openai_es");
  auto es = factory.make(search_setup(c, box, box));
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
  auto copy = factory.make(search_setup(c, box, box));
  copy->restore(es->state());
  EXPECT_EQ(copy->ask(301), es->ask(301));
  EXPECT_NE(input_error([&] {
              copy->restore({{"algorithm", "cmaes"}});
            }).find("expected 'openai_es'"),
            std::string::npos);
}

TEST(OpenAiEs, ARunCountsItsEvaluationsAndKeepsItsBudget) {
  const auto base = ::testing::TempDir() + "evonav_openai_es_";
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
