// Restarts of the evolution strategies (restarts.hpp): each trigger on a state or a function built to trip it, at the
// generation worked out from its rule; IPOP's doubling and BIPOP's regimes; the better optimum IPOP finds on a
// multimodal function; the budget across restarts; and a resume inside a restart.
#include "evolution/procedure.hpp"
#include "evolution/run.hpp"
#include "evolution/search/restarts.hpp"
#include "io/csv.hpp"
#include "mazes/maze_list.hpp"

#include "search_config.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

namespace evonav::evolution {
namespace {

StrategyShape round_shape(std::size_t n) {
  StrategyShape s;
  s.mean.assign(n, 0.5);
  s.sigma = s.sigma0 = 0.3;
  s.path.assign(n, 0.1);
  s.cov_diagonal.assign(n, 1.0);
  s.basis = Matrix(n, 1.0);
  s.scale.assign(n, 1.0);
  return s;
}

TEST(Restarts, ARoundDistributionTripsNoTrigger) { EXPECT_EQ(shape_stall(round_shape(3), 0), ""); }

TEST(Restarts, TolXWhenEveryDeviationAndThePathAreBelowTolXTimesTheFirstSigma) {
  auto s = round_shape(3);
  s.sigma = 0.3 * 1e-12 / 1.01;  // sigma sqrt(C_ii) = 0.99e-12 sigma0 and sigma |p_c| smaller still
  EXPECT_EQ(shape_stall(s, 0), "tolx");
  s.path[2] = 2.0;  // sigma |p_c| = 1.98e-12 sigma0: the path keeps it going
  EXPECT_NE(shape_stall(s, 0), "tolx");
}

TEST(Restarts, NoEffectAxisWhenATenthOfTheAxisLeavesTheMeanAsItIs) {
  auto s = round_shape(2);
  s.mean = {1e20, 1e20};  // 0.1 sigma D_ii = 0.03 is below the spacing of doubles at 1e20 (16384)
  EXPECT_EQ(shape_stall(s, 1), "noeffectaxis");
}

TEST(Restarts, NoEffectCoordWhenOneCoordinateCannotMove) {
  auto s = round_shape(2);
  s.mean = {1e20, 0.0};
  s.basis = Matrix(2);  // the axes of C at 45 degrees: moving along either axis moves coordinate 1
  s.basis(0, 0) = s.basis(1, 0) = s.basis(1, 1) = std::sqrt(0.5);
  s.basis(0, 1) = -std::sqrt(0.5);
  EXPECT_EQ(shape_stall(s, 0), "noeffectcoord");
  EXPECT_EQ(shape_stall(s, 1), "noeffectcoord");
}

TEST(Restarts, ConditionCovAboveTenToTheFourteen) {
  auto s = round_shape(2);
  s.scale = {1.0, 1e7};  // condition (1e7)^2 = 1e14: not above
  EXPECT_EQ(shape_stall(s, 0), "");
  s.scale = {1.0, 1.01e7};
  EXPECT_EQ(shape_stall(s, 0), "conditioncov");
}

TEST(Restarts, TolFunAfterTenPlusThirtyNOverLambdaFlatGenerations) {
  FitnessHistory h;
  const std::size_t n = 5, lambda = 10;  // 10 + ceil(150 / 10) = 25 generations
  for (int g = 1; g <= 24; ++g) {
    h.add(std::vector<double>(lambda, 2.0));
    EXPECT_FALSE(h.tolfun(n, lambda)) << g;
  }
  h.add(std::vector<double>(lambda, 2.0));
  EXPECT_TRUE(h.tolfun(n, lambda));
  h.add({2.0, 2.0 + 1e-11, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0});  // this generation's values spread
  EXPECT_FALSE(h.tolfun(n, lambda));
}

TEST(Restarts, StagnationWhenTheNewestThirtyPercentAreNoBetterThanTheOldest) {
  const std::size_t n = 5, lambda = 10;  // at least 120 + ceil(150 / 10) = 135 generations
  FitnessHistory flat, rising;
  for (int g = 1; g <= 135; ++g) {
    EXPECT_FALSE(flat.stagnation(n, lambda)) << g;
    flat.add({1.0, 0.0, 1.0, 0.0});  // best 1, median 0.5 every generation; the values' spread keeps tolfun off
    rising.add({static_cast<double>(g), 0.0});
  }
  EXPECT_TRUE(flat.stagnation(n, lambda));
  EXPECT_FALSE(flat.tolfun(n, lambda));
  EXPECT_FALSE(rising.stagnation(n, lambda));
}

SearchSetup box_setup(const std::string& restarts, std::size_t n, double half_width, int population,
                      std::uint64_t seed) {
  SearchSetup s;
  s.settings = default_search_settings();
  s.settings.set("restarts", restarts);
  s.settings.set("es_initial_sigma", 0.3);
  s.bounds = s.initial = std::vector<controllers::GeneBounds>(n, {-half_width, half_width});
  s.seed = seed;
  s.population = population;
  s.episodes_per_evaluation = 3;
  return s;
}

// restarts.csv's rows as name -> cell, one map per restart.
std::vector<std::map<std::string, std::string>> restart_rows(const SearchAlgorithm& a) {
  for (const auto& [name, text] : a.files()) {
    if (name != "restarts.csv") continue;
    const io::CsvTable t(text, name);
    std::vector<std::map<std::string, std::string>> out;
    for (std::size_t r = 0; r < t.rows(); ++r) {
      std::map<std::string, std::string> row;
      for (std::size_t c = 0; c < t.header().size(); ++c) row[t.header()[c]] = t.cell(r, c);
      out.push_back(std::move(row));
    }
    return out;
  }
  ADD_FAILURE() << "no restarts.csv";
  return {};
}

// Runs `generations` of ask/tell with the fitness `f` of each sample and its index in the generation.
template <class F>
void drive(SearchAlgorithm& a, int from, int to, F f) {
  for (int g = from; g <= to; ++g) {
    const auto xs = a.ask(g);
    std::vector<double> fit;
    for (std::size_t k = 0; k < xs.size(); ++k) fit.push_back(f(xs[k], k));
    a.tell(fit, {});
  }
}

// Drives `a` and `b` side by side as drive() does, expecting the same samples of each generation.
template <class F>
void in_step(SearchAlgorithm& a, SearchAlgorithm& b, int from, int to, F f) {
  for (int g = from; g <= to; ++g) {
    const auto xs = a.ask(g);
    ASSERT_EQ(xs, b.ask(g)) << g;
    std::vector<double> fit;
    for (std::size_t k = 0; k < xs.size(); ++k) fit.push_back(f(xs[k], k));
    a.tell(fit, {});
    b.tell(fit, {});
  }
}

TEST(Restarts, IpopRestartsAFlatRunAfterTolFunWithTheDoubledPopulation) {
  auto a = SearchRegistry::instance().get("cmaes").make(box_setup("ipop", 5, 1.0, 10, 3));
  // f = 0: tolfun after 10 + ceil(30 * 5 / 10) = 25 generations; then 10 + ceil(150 / 20) = 18 more at lambda 20.
  drive(*a, 1, 25, [](const auto&, std::size_t) { return 0.0; });
  EXPECT_EQ(a->population(), 10);
  EXPECT_EQ(a->next_population(), 20);
  drive(*a, 26, 26 + 17, [](const auto&, std::size_t) { return 0.0; });
  const auto rows = restart_rows(*a);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("ended_by"), "tolfun");
  EXPECT_EQ(rows[0].at("evaluations"), "250");
  EXPECT_EQ(rows[0].at("episodes"), "750");
  EXPECT_EQ(rows[1].at("first_generation"), "26");
  EXPECT_EQ(rows[1].at("population"), "20");
  EXPECT_EQ(rows[1].at("ended_by"), "tolfun");  // pending: it restarts at the next ask
  EXPECT_EQ(a->next_population(), 40);
  EXPECT_EQ(a->ask(44).size(), 40u);
}

TEST(Restarts, BipopRunsALargeRestartThenASmallOneThatEndsAtHalfTheLargeBudget) {
  const std::uint64_t seed = 11;
  auto a = SearchRegistry::instance().get("cmaes").make(box_setup("bipop", 5, 1.0, 10, seed));
  // Fitness by sample index (1, 0, 1, 0, ...): nothing to learn, so stagnation ends the first run after
  // 120 + ceil(150 / 10) = 135 generations and the large one (lambda 20) after 120 + ceil(150 / 20) = 128.
  const auto parity = [](const auto&, std::size_t k) { return static_cast<double>(k % 2 == 0); };
  drive(*a, 1, 135 + 128, parity);
  auto rows = restart_rows(*a);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("ended_by"), "stagnation");
  EXPECT_EQ(rows[1].at("first_generation"), "136");
  EXPECT_EQ(rows[1].at("regime"), "large");
  EXPECT_EQ(rows[1].at("evaluations"), "2560");
  EXPECT_EQ(rows[1].at("ended_by"), "stagnation");
  // The small regime: U from ("bipop", 2), lambda_s = floor(10 (40 / 20)^(U^2)), sigma 0.3 10^(-2U), and at most
  // 0.5 * 2560 / lambda_s generations.
  const double u = io::stream(seed, "bipop", 2).uniform();
  const int lambda_s = static_cast<int>(std::floor(10.0 * std::pow(2.0, u * u)));
  const int most = static_cast<int>(std::ceil(1280.0 / lambda_s));
  ASSERT_LT(most, 120 + 150 / lambda_s);  // maxiter comes before stagnation could
  EXPECT_EQ(a->next_population(), lambda_s);
  drive(*a, 264, 263 + most, parity);
  rows = restart_rows(*a);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[2].at("regime"), "small");
  EXPECT_EQ(rows[2].at("population"), std::to_string(lambda_s));
  EXPECT_NEAR(std::stod(rows[2].at("sigma")), 0.3 * std::pow(10.0, -2.0 * u), 1e-12);
  EXPECT_EQ(rows[2].at("ended_by"), "maxiter");
  EXPECT_EQ(std::stoll(rows[2].at("evaluations")), static_cast<long long>(most) * lambda_s);
  // The small regime has spent about 1280 of the large one's 2560 evaluations: the next restart is small again.
  const double u3 = io::stream(seed, "bipop", 3).uniform();
  EXPECT_EQ(a->next_population(), static_cast<int>(std::floor(10.0 * std::pow(2.0, u3 * u3))));
}

TEST(Restarts, PatienceRestartsAfterThatManyValidationsWithoutABetterObjective) {
  auto s = box_setup("ipop", 3, 1.0, 8, 5);
  s.settings.set("restart_patience", 2.0);
  auto a = SearchRegistry::instance().get("xnes").make(s);
  const auto sphere = [](const std::vector<double>& x, std::size_t) { return -x[0] * x[0] - x[1] * x[1]; };
  drive(*a, 1, 3, sphere);
  a->validated(0.5, 0.1);
  a->validated(0.4, 0.1);
  EXPECT_EQ(a->next_population(), 8);
  a->validated(0.5, 0.1);  // not better than 0.5: the second in a row
  EXPECT_EQ(a->next_population(), 16);
  drive(*a, 4, 4, sphere);
  const auto rows = restart_rows(*a);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("ended_by"), "patience");
  EXPECT_EQ(rows[0].at("best_validation"), "0.5");
  EXPECT_EQ(rows[1].at("first_generation"), "4");
  EXPECT_EQ(rows[1].at("best_validation"), "");
}

TEST(Restarts, TheFloorSparesARestartWhoseReachCameToIt) {
  auto s = box_setup("ipop", 3, 1.0, 8, 5);
  s.settings.set("restart_patience", 2.0);
  s.settings.set("restart_floor", 0.3);
  auto a = SearchRegistry::instance().get("cmaes").make(s);
  a->ask(1);
  a->tell(std::vector<double>(8, 0.0), {});
  a->validated(0.5, 0.1);
  a->validated(0.4, 0.2);
  a->validated(0.4, 0.2);  // two without a better objective, its best reach 0.2 below the floor: a restart
  EXPECT_EQ(a->next_population(), 16);
  auto b = SearchRegistry::instance().get("cmaes").make(s);
  b->ask(1);
  b->tell(std::vector<double>(8, 0.0), {});
  b->validated(0.5, 0.35);  // the gait found: 35% of the validation episodes reached
  for (int k = 0; k < 5; ++k) b->validated(0.4, 0.1);
  EXPECT_EQ(b->next_population(), 8);  // spared
  // The best reach is in the state, so a resume spares it too.
  auto c = SearchRegistry::instance().get("cmaes").make(s);
  c->restore(b->state());
  c->validated(0.4, 0.1);
  EXPECT_EQ(c->next_population(), 8);
}

TEST(Restarts, NoneIsThePlainStrategyAndRestartZeroIsItToo) {
  auto plain = SearchRegistry::instance().get("cmaes").make(box_setup("none", 4, 1.0, 8, 9));
  auto ipop = SearchRegistry::instance().get("cmaes").make(box_setup("ipop", 4, 1.0, 8, 9));
  EXPECT_TRUE(plain->files().empty());
  const auto f = [](const std::vector<double>& x, std::size_t) { return -x[0] * x[0] - std::abs(x[3]); };
  in_step(*plain, *ipop, 1, 30, f);
  EXPECT_EQ(plain->state().dump(), ipop->state().at("strategy").dump());
}

double rastrigin(const std::vector<double>& x) {
  double s = 10.0 * static_cast<double>(x.size());
  for (const double v : x) s += v * v - 10.0 * std::cos(2.0 * std::numbers::pi * v);
  return s;
}

// The best Rastrigin value seen within `budget` evaluations (a generation that the budget cannot pay for is not run).
double best_rastrigin(const std::string& restarts, std::uint64_t seed, long long budget) {
  auto a = SearchRegistry::instance().get("cmaes").make(box_setup(restarts, 10, 5.12, 10, seed));
  long long spent = 0;
  double best = std::numeric_limits<double>::infinity();
  for (int g = 1;; ++g) {
    const int next = a->next_population() > 0 ? a->next_population() : 10;
    if (spent + next > budget) break;
    const auto xs = a->ask(g);
    spent += static_cast<long long>(xs.size());
    std::vector<double> fit;
    for (const auto& x : xs) {
      fit.push_back(-rastrigin(x));
      best = std::min(best, -fit.back());
    }
    a->tell(fit, {});
  }
  EXPECT_LE(spent, budget);
  return best;
}

TEST(Restarts, IpopFindsABetterOptimumOfRastriginThanPlainCmaEs) {
  // Rastrigin in 10 dimensions on [-5.12, 5.12]^10: plain CMA-ES with lambda 10 settles in a local optimum; IPOP's
  // larger populations smooth the landscape. The median over 5 seeds of the best value in 10^5 evaluations.
  std::vector<double> plain, ipop;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    plain.push_back(best_rastrigin("none", seed, 100000));
    ipop.push_back(best_rastrigin("ipop", seed, 100000));
  }
  std::sort(plain.begin(), plain.end());
  std::sort(ipop.begin(), ipop.end());
  // Measured: a median of 33.9 without restarts, 4e-14 (the global optimum, 0) with IPOP.
  EXPECT_LT(ipop[2], 0.5 * plain[2]);
  EXPECT_LT(ipop[2], 1.0);
}

TEST(Restarts, ACheckpointInsideARestartResumesToTheSameSamples) {
  auto a = SearchRegistry::instance().get("cmaes").make(box_setup("bipop", 5, 1.0, 10, 21));
  const auto parity = [](const auto&, std::size_t k) { return static_cast<double>(k % 2 == 0); };
  drive(*a, 1, 140, parity);  // into the first large restart (from generation 136)
  const auto saved = a->state().dump();
  auto b = SearchRegistry::instance().get("cmaes").make(box_setup("bipop", 5, 1.0, 10, 21));
  b->restore(nlohmann::json::parse(saved));
  EXPECT_EQ(b->state().dump(), saved);
  in_step(*a, *b, 141, 300, parity);
  EXPECT_EQ(restart_rows(*a), restart_rows(*b));
  EXPECT_GE(restart_rows(*a).size(), 3u);
}

TEST(Restarts, ACheckpointOfAnotherRestartModeIsRefused) {
  auto a = SearchRegistry::instance().get("cmaes").make(box_setup("bipop", 3, 1.0, 6, 2));
  auto b = SearchRegistry::instance().get("cmaes").make(box_setup("ipop", 3, 1.0, 6, 2));
  const auto message = evonav::testing::input_error([&] { b->restore(a->state()); });
  EXPECT_NE(message.find("restarts"), std::string::npos) << message;
}

EvolutionConfig restarting_run() {
  auto c = evonav::testing::es_config();
  c.algorithm = "cmaes";
  c.search.set("restarts", std::string("ipop"));
  c.search.set("restart_patience", 1.0);
  c.generations_phase2 = 9;
  c.validation_mazes = mazes::maze_list_of_files({evonav::testing::source("mazes/testing.json")}, c.robot.radius);
  c.validation_every = 1;
  c.population = 6;
  return c;
}

TEST(Restarts, ARunsBudgetSpansItsRestartsAndAResumeKeepsTheBytes) {
  auto c = restarting_run();
  c.budget_evaluations = 6 * 2 + 12 * 3 + 24;  // room for a restart or two, and no more
  Evolution whole(c);
  std::vector<std::size_t> sizes;
  while (!whole.done()) sizes.push_back(whole.step().rows.size());
  EXPECT_LE(whole.state().evaluations, c.budget_evaluations);
  EXPECT_GT(whole.state().evaluations + whole.next_generation_evaluations(), c.budget_evaluations);
  ASSERT_FALSE(sizes.empty());
  EXPECT_GT(sizes.back(), sizes.front());  // a restart doubled the population
  // Stopped after each generation and resumed from its state: the same final state.
  for (int stop = 1; stop < static_cast<int>(sizes.size()); ++stop) {
    Evolution first(c);
    for (int g = 0; g < stop; ++g) first.step();
    Evolution resumed(c, first.state());
    while (!resumed.done()) resumed.step();
    EXPECT_EQ(resumed.state().search, whole.state().search) << stop;
    EXPECT_EQ(resumed.state().evaluations, whole.state().evaluations) << stop;
  }
}

TEST(Restarts, ARestartingRunWritesTheSameFilesAtOneAndTwoThreads) {
  const auto c = restarting_run();
  const auto base = ::testing::TempDir() + "evonav_restarts_";
  for (const int t : {1, 2}) {
    std::filesystem::remove_all(base + std::to_string(t));
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(t));
    ASSERT_TRUE(start_run(base + std::to_string(t), c));
  }
  const auto rows = io::read_csv(base + "1/restarts.csv");
  EXPECT_GE(rows.rows(), 2u);  // a restart happened
  for (const char* f : {"restarts.csv", "generations.csv", "summary.csv", "validation.csv", "population.json",
                        "best_f2.json", "checkpoint.json"})
    EXPECT_EQ(evonav::testing::slurp(base + "1/" + f), evonav::testing::slurp(base + "2/" + f)) << f;
}

TEST(Restarts, RestartsNeedAStrategyThatAdaptsItsStep) {
  auto c = evonav::testing::es_config();  // openai_es
  c.search.set("restarts", std::string("ipop"));
  auto message = evonav::testing::input_error([&] { validate(c, "run.json"); });
  EXPECT_NE(message.find("run.json: restarts: 'ipop' needs algorithm cmaes or xnes"), std::string::npos) << message;
  c.algorithm = "cmaes";
  c.search.set("restart_patience", 3.0);
  message = evonav::testing::input_error([&] { validate(c, "run.json"); });
  EXPECT_NE(message.find("restart_patience: needs validation_mazes"), std::string::npos) << message;
  c.search.set("restarts", std::string("none"));
  message = evonav::testing::input_error([&] { validate(c, "run.json"); });
  EXPECT_NE(message.find("restart_patience: 3 needs restarts ipop or bipop"), std::string::npos) << message;
  c.search.set("restarts", std::string("ipop"));
  c.search.set("restart_patience", 0.0);
  c.search.set("restart_floor", 0.25);
  message = evonav::testing::input_error([&] { validate(c, "run.json"); });
  EXPECT_NE(message.find("restart_floor: 0.25 needs restart_patience"), std::string::npos) << message;
}

TEST(Restarts, TheCommandRefusesRestartsOfAFixedStepWithExitTwoAndNothingWritten) {
  const auto out = ::testing::TempDir() + "evonav_restarts_refused";
  std::filesystem::remove_all(out);
  const auto r = evonav::testing::run_evonav(
      "evolve --controller ffnc --mode soop-f2 --set algorithm=openai_es --set restarts=ipop --generations 0+2 --out " +
      out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("restarts: 'ipop' needs algorithm cmaes or xnes"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace evonav::evolution
