// Objectives as plug-in points: a third objective added from outside, the way a controller kind is, with one class
// and one registration line, then a 3-objective NSGA-II run evolved, resumed and tested end to end.
#include "engine/episode.hpp"
#include "engine/objectives.hpp"
#include "engine/world.hpp"
#include "evolution/config_file.hpp"
#include "evolution/evaluate.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/procedure.hpp"
#include "evolution/run.hpp"
#include "io/csv.hpp"
#include "io/files.hpp"
#include "mazes/distance_field.hpp"
#include "trials/trials.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <numbers>

using namespace evonav;
namespace fs = std::filesystem;

namespace {

// Travel: the share of the step budget's full-speed distance that the robot covered (larger is better).
class Travel final : public engine::Objective {
 public:
  std::string name() const override { return "travel"; }
  double step(const engine::StepView& s) const override { return s.moved / s.robot->max_step_distance(); }
};

// The registration line.
const bool kTravelAdded = [] {
  engine::ObjectiveRegistry::instance().add(std::make_unique<Travel>());
  return true;
}();

evolution::EvolutionConfig three_objectives() {
  evolution::EvolutionConfig c;
  c.controller = "ffnc";
  c.population = 8;
  c.groups = 2;
  c.generations_phase1 = 2;
  c.generations_phase2 = 3;
  c.episode.max_steps = 60;
  c.episode.objectives = {"f1", "f2", "travel"};
  c.maze_file = evonav::testing::source("mazes/training.json");
  c.maze = mazes::load_maze(c.maze_file);
  return c;
}

std::string fresh(const std::string& name) {
  const auto d = ::testing::TempDir() + "evonav_objectives_" + name;
  fs::remove_all(d);
  return d;
}

}  // namespace

TEST(Objectives, BuiltInsAndAddedOnesAreRegisteredOnceByName) {
  ASSERT_TRUE(kTravelAdded);
  auto& registry = engine::ObjectiveRegistry::instance();
  EXPECT_EQ(registry.get("f1").name(), "f1");
  EXPECT_TRUE(registry.get("f2").maximise());
  EXPECT_EQ(registry.known(), "f1, f2, f2_geodesic, progress, reach, travel");
  EXPECT_THROW(registry.add(std::make_unique<Travel>()), std::invalid_argument);
  try {
    registry.get("energy");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown objective 'energy' (known: f1, f2, f2_geodesic, progress, reach, travel)");
  }
}

TEST(Objectives, AnAddedObjectiveIsScoredFromTheStepsByItsOwnRule) {
  // Full speed straight ahead from start 0 of the training maze: each free step covers 2.5 cm, so travel is the
  // path length over 2.5 cm times the budget; F1 and F2 are those of the episode without the extra objective.
  const auto maze = mazes::load_maze(evonav::testing::source("mazes/training.json"));
  engine::RobotSpec robot;
  engine::EpisodeReadings readings;
  readings.max_steps = 40;
  readings.objectives = {"f1", "f2", "travel"};
  const engine::EpisodeOptions with(readings);
  ASSERT_EQ(with.extra.size(), 1u);
  engine::EpisodeOptions without;
  without.max_steps = 40;
  struct Ahead final : controllers::Controller {
    controllers::Wheels act(const controllers::Inputs&) override { return {0.5, 0.5}; }
  };
  Ahead a, b;
  const auto start = evolution::start_pose(maze, 0);
  const auto r = engine::run_episode(maze, robot, start, a, with);
  const auto plain = engine::run_episode(maze, robot, start, b, without);
  ASSERT_EQ(r.extra.size(), 1u);
  EXPECT_EQ(r.extra[0].first, "travel");
  const double moving_steps = r.end == engine::EndReason::collision ? r.steps - 1 : r.steps;
  EXPECT_NEAR(r.extra[0].second, moving_steps * 2.5 / (2.5 * 40), 1e-12);
  EXPECT_GT(r.extra[0].second, 0.0);
  EXPECT_EQ(r.f1, plain.f1);
  EXPECT_EQ(r.f2, plain.f2);
  EXPECT_TRUE(plain.extra.empty());
}

TEST(Objectives, TheConfigNamesThemAndThePaperPairKeepsTheHash) {
  auto c = three_objectives();
  auto paper = c;
  paper.episode.objectives.clear();
  const auto j = evolution::to_json(c);
  EXPECT_EQ(j.at("objectives"), nlohmann::json({"f1", "f2", "travel"}));
  EXPECT_FALSE(evolution::to_json(paper).contains("objectives"));
  // Written out as the paper's pair, the default reads back as the default: the same config and hash.
  auto explicit_pair = evolution::to_json(paper);
  explicit_pair["objectives"] = {"f1", "f2"};
  const auto back = evolution::config_from_json(explicit_pair, "c.json");
  EXPECT_TRUE(back.episode.objectives.empty());
  EXPECT_EQ(evolution::config_hash(back), evolution::config_hash(paper));
  EXPECT_NE(evolution::config_hash(c), evolution::config_hash(paper));
  EXPECT_EQ(evolution::config_from_json(j, "c.json").episode.objectives, c.episode.objectives);
  const auto error = [&](const nlohmann::json& objectives) {
    auto bad = j;
    bad["objectives"] = objectives;
    try {
      evolution::config_from_json(bad, "c.json");
    } catch (const io::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error({"f1", "energy"}), "c.json: objectives: unknown objective 'energy' (known: f1, f2, f2_geodesic, progress, reach, travel)");
  EXPECT_EQ(error({"f1", "f1"}), "c.json: objectives: 'f1' is named twice");
  EXPECT_EQ(error(nlohmann::json::array()), "c.json: objectives: expected a non-empty array of objective names");
}

TEST(Objectives, AThreeObjectiveRunEvolvesResumesAndTests) {
  const auto c = three_objectives();
  // NSGA-II minimises three objectives for MOOP: -F1, -F2 and -travel.
  const evolution::Evolution evo(c);
  evolution::Individual ind;
  ind.f1 = 0.25;
  ind.f2 = 1.5;
  ind.extra = {0.75};
  EXPECT_EQ(evo.selection_objectives(ind), (std::vector<double>{-0.25, -1.5, -0.75}));
  auto soop = c;
  soop.mode = evolution::Mode::soop_f1;
  EXPECT_EQ(evolution::Evolution(soop).selection_objectives(ind), (std::vector<double>{-0.25, 0.0}));

  // Evolve, and the same run stopped after generation 2 and resumed: the same bytes.
  const auto whole = fresh("whole"), parts = fresh("parts");
  ASSERT_TRUE(evolution::start_run(whole, c));
  int seen = 0;
  evolution::RunHooks stop;
  stop.on_generation = [&](const evolution::Evolution&, const evolution::Summary&) { ++seen; };
  stop.should_stop = [&] { return seen == 2; };
  EXPECT_FALSE(evolution::start_run(parts, c, stop));
  EXPECT_TRUE(evolution::resume_run(parts));
  for (const auto* f : {"generations.csv", "summary.csv", "population.json", "best_f1.json", "checkpoint.json"}) {
    EXPECT_EQ(evonav::testing::slurp(whole + "/" + f), evonav::testing::slurp(parts + "/" + f)) << f;
  }
  // The CSVs name the third objective in their headers; every row has its value.
  const auto gens = io::read_csv(whole + "/generations.csv");
  EXPECT_EQ(gens.header(),
            (std::vector<std::string>{"generation", "individual", "group", "f1", "f2", "travel", "rank", "survived"}));
  const auto summary = io::read_csv(whole + "/summary.csv");
  ASSERT_GE(summary.header().size(), 2u);
  EXPECT_EQ(summary.header()[summary.header().size() - 2], "best_travel");
  EXPECT_EQ(summary.header().back(), "mean_travel");
  ASSERT_EQ(summary.rows(), 5u);
  EXPECT_GT(std::stod(summary.cell(4, summary.header().size() - 2)), 0.0);

  // The saved genome carries the objective and its environment names it; a test replays it.
  const auto g = evolution::load_genome(whole + "/best_f1.json");
  ASSERT_TRUE(g.objectives && g.environment);
  ASSERT_EQ(g.objectives->extra.count("travel"), 1u);
  EXPECT_EQ(g.environment->episode.objectives, c.episode.objectives);
  trials::TrialGenome tg{whole + "/best_f1.json", g};
  trials::TrialMaze tm{c.maze_file, c.maze};
  trials::TrialOptions o;
  o.steps = 60;
  const auto trials = trials::run_trials({tg}, {tm}, o);
  ASSERT_FALSE(trials.empty());
  ASSERT_EQ(trials[0].episode.extra.size(), 1u);
  EXPECT_EQ(trials[0].episode.extra[0].first, "travel");
  const auto csv = trials::trials_csv({tg}, {tm}, trials);
  EXPECT_NE(csv.find(",path_length,travel\n"), std::string::npos) << csv.substr(0, 200);
}

namespace {

// A scripted episode: both wheels at `wheel` from `start` until the episode ends, scored on f2_geodesic, progress
// and reach (as EpisodeResult::extra), with its result.
engine::EpisodeResult drive_straight(const mazes::Maze& m, engine::Pose start, double wheel, int max_steps) {
  engine::World w(m, engine::RobotSpec{});
  engine::EpisodeReadings readings;
  readings.max_steps = max_steps;
  readings.objectives = {"f1", "f2", "f2_geodesic", "progress", "reach"};
  engine::EpisodeOptions o(readings);
  o.stop_on_touch = true;
  class Constant final : public controllers::Controller {
   public:
    explicit Constant(double v) : v_(v) {}
    controllers::Wheels act(const controllers::Inputs&) override { return {v_, v_}; }

   private:
    double v_;
  } c(wheel);
  return engine::run_episode(w, start, c, o);
}

double extra(const engine::EpisodeResult& r, const std::string& name) {
  for (const auto& [n, v] : r.extra) {
    if (n == name) return v;
  }
  ADD_FAILURE() << name << " not scored";
  return -1.0;
}

}  // namespace

TEST(Objectives, ProgressAndF2GeodesicSeeTheWallThatF2DoesNot) {
  // The L of test_distance_field: S = (10, 10), T = (50, 10) behind a wall at x = 30 that ends at y = 40. Driving
  // straight at T hits the wall with the centre at x = 30 - r = 27.25. The geodesic from there is worked out as in
  // that test: 70.43 cm of the start's 74.98, so the best progress is 1 - 70.43 / 74.98 = 0.061.
  const auto m = evonav::testing::arena(60, 60, {{{30, 0}, {30, 40}}}, {{50, 10}});
  const auto r = drive_straight(m, {10, 10, 0.0}, 0.5, 200);
  EXPECT_EQ(r.end, engine::EndReason::collision);
  const double r2 = 2.75, sc = std::hypot(20.0, 30.0),
               start = 2 * std::sqrt(sc * sc - r2 * r2) +
                       r2 * (2 * std::numbers::pi - 2 * std::atan(20.0 / 30.0) - 2 * std::acos(r2 / sc)) - r2;
  const double pc = std::hypot(2.75, 30.0);
  const double at_wall = std::sqrt(pc * pc - r2 * r2) + std::sqrt(sc * sc - r2 * r2) - r2 +
                         r2 * (2 * std::numbers::pi - std::atan(2.75 / 30.0) - std::atan(20.0 / 30.0) -
                               std::acos(r2 / pc) - std::acos(r2 / sc));
  EXPECT_NEAR(1.0 - at_wall / start, 0.061, 0.001);
  // Within the field's bounds (2.75% plus two half-centimetre cells each way, one cell short).
  const double e = mazes::DistanceField::kDirectionError;
  const double hi = 1.0 - (at_wall - 0.5) / (start * (1 + e) + 1.0),
               lo = 1.0 - (at_wall * (1 + e) + 1.0) / (start - 0.5);
  EXPECT_GE(extra(r, "progress"), lo);
  EXPECT_LE(extra(r, "progress"), hi);
  EXPECT_EQ(extra(r, "reach"), 0.0);
  // F2 rewards the closeness through the wall; the geodesic term is smaller at every step.
  EXPECT_GT(r.f2, 2.0 * extra(r, "f2_geodesic"));
}

TEST(Objectives, ATouchIsFullProgressAndAReachWithItsSpeedTieBreak) {
  // Open ground, the target 30 cm ahead: the robot touches it when its centre is within r, after (30 - r) / step
  // cm per step.
  const auto m = evonav::testing::arena(100, 60, {}, {{50, 30}});
  const auto r = drive_straight(m, {20, 30, 0.0}, 0.5, 200);
  ASSERT_EQ(r.end, engine::EndReason::reached);
  const double step_cm = engine::RobotSpec{}.max_step_distance();
  EXPECT_EQ(r.first_touch_step, static_cast<int>(std::ceil((30.0 - 2.75) / step_cm - 1e-9)));
  EXPECT_EQ(extra(r, "progress"), 1.0);
  EXPECT_DOUBLE_EQ(extra(r, "reach"), 1.0 + 0.001 * (1.0 - r.first_touch_step / 200.0));
  // In open ground the geodesic is the straight line less r: f2_geodesic is F2 with d shorter by about r.
  EXPECT_GT(extra(r, "f2_geodesic"), r.f2);
  // A slower drive touches later and ranks lower on reach, never below 1.
  const auto slow = drive_straight(m, {20, 30, 0.0}, 0.3, 200);
  ASSERT_EQ(slow.end, engine::EndReason::reached);
  EXPECT_LT(extra(slow, "reach"), extra(r, "reach"));
  EXPECT_GT(extra(slow, "reach"), 1.0);
}
