// A curriculum over fresh mazes: its levels are the quantiles of a calibration sample, each generation's mazes lie
// in its level's band, the level moves up by the rule (population reach at least advance_at), and the run keeps
// evonav's guarantees: the same bytes at 1 and 2 threads and after a resume, replays that make a generation's mazes
// again from the recorded levels, and clear errors for bad settings.
#include "evolution/config_file.hpp"
#include "evolution/epochs.hpp"
#include "evolution/run.hpp"
#include "io/csv.hpp"
#include "io/random.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <filesystem>

using namespace evonav;
using namespace evonav::evolution;
namespace fs = std::filesystem;
using json = nlohmann::json;
using evonav::testing::input_error;
using evonav::testing::slurp;

namespace {

json curriculum_json(const json& extra = json::object()) {
  json j = {{"controller", "ffnc"},
            {"population", 8},
            {"groups", 2},
            {"generations_phase1", 0},
            {"generations_phase2", 8},
            {"max_steps", 80},
            {"maze_schedule", "fresh"},
            {"mazes_per_evaluation", 2},
            {"start_poses", "random"},  // some random starts lie near a target, so a random population reaches
            {"fresh_mazes", {{"family", "rooms"}, {"seeds", {500, 899}}}},
            {"curriculum", {{"measure", "shortest_path_cm"}, {"levels", 3}, {"advance_at", 0.2}, {"calibration", 30}}}};
  j.update(extra);
  return j;
}

std::string dir_for(const std::string& name) {
  const auto d = ::testing::TempDir() + "evonav_curriculum_" + name;
  fs::remove_all(d);
  return d;
}

}  // namespace

TEST(Curriculum, LevelsAreTheQuantilesOfTheCalibrationSample) {
  const auto c = config_from_json(curriculum_json(), "c.json");
  const auto bands = curriculum_bands(c.curriculum, c.fresh_mazes, c.seed, {}, c.robot.radius);
  ASSERT_EQ(bands.size(), 3u);
  // The calibration sample by hand: 30 fresh mazes of stream "curriculum-calibration", sorted by their path.
  const auto sample =
      fresh_sample(c.fresh_mazes, 30, io::stream_seed(c.seed, "curriculum-calibration"), 0, {}, c.robot.radius);
  std::vector<double> d;
  for (const auto& m : sample) d.push_back(m.measures->shortest_path_cm);
  std::sort(d.begin(), d.end());
  EXPECT_TRUE(std::isinf(bands[0].lo) && bands[0].lo < 0);
  EXPECT_EQ(bands[0].hi, d[10]);  // round(1/3 * 29) = 10
  EXPECT_EQ(bands[1].lo, d[10]);
  EXPECT_EQ(bands[1].hi, d[19]);  // round(2/3 * 29) = 19
  EXPECT_EQ(bands[2].lo, d[19]);
  EXPECT_TRUE(std::isinf(bands[2].hi) && bands[2].hi > 0);
  // Each level holds about a third of the sample (the boundary mazes count in both levels they close).
  for (const auto& b : bands) {
    const auto n = std::count_if(d.begin(), d.end(), [&](double v) { return b.holds(v); });
    EXPECT_GE(n, 10);
    EXPECT_LE(n, 12);
  }
  // Clearance: more is easier, so its difficulty is minus the clearance.
  EXPECT_EQ(difficulty(sample[0], "min_clearance_cm"), -sample[0].measures->min_clearance_cm);
  EXPECT_EQ(difficulty(sample[0], "turns"), sample[0].measures->turns);
}

TEST(Curriculum, ARunDrawsEachGenerationFromItsLevelAndMovesUpByTheRule) {
  const auto c = config_from_json(curriculum_json(), "c.json");
  const auto one = dir_for("one"), two = dir_for("two"), parts = dir_for("parts");
  {
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 1);
    ASSERT_TRUE(start_run(one, c));
  }
  ASSERT_TRUE(start_run(two, c));
  int seen = 0;
  RunHooks stop_at_3;
  stop_at_3.on_generation = [&](const Evolution&, const Summary&) { ++seen; };
  stop_at_3.should_stop = [&] { return seen == 3; };
  EXPECT_FALSE(start_run(parts, c, stop_at_3));
  EXPECT_TRUE(resume_run(parts));
  for (const char* f : {"generations.csv", "summary.csv", "population.json", "best_f2.json", "checkpoint.json",
                        "curriculum.csv"}) {
    EXPECT_EQ(slurp(one + "/" + f), slurp(two + "/" + f)) << f;
    EXPECT_EQ(slurp(one + "/" + f), slurp(parts + "/" + f)) << f;
  }
  // The rule, row by row: the next level is one up when this generation's reached share is at least 0.2 (and a
  // level is left above), else the same. The share is a mean over 8 members of shares of 2 episodes: a multiple of
  // 1/16.
  const auto cur = io::read_csv(one + "/curriculum.csv");
  ASSERT_EQ(cur.rows(), 8u);
  EXPECT_EQ(cur.cell(0, cur.column("level")), "0");
  int moves = 0;
  for (std::size_t r = 0; r < cur.rows(); ++r) {
    const double share = std::stod(cur.cell(r, cur.column("reached_share")));
    EXPECT_NEAR(share * 16, std::round(share * 16), 1e-9) << r;
    if (r + 1 == cur.rows()) break;
    const int level = std::stoi(cur.cell(r, cur.column("level")));
    const bool up = share >= 0.2 && level < 2;
    EXPECT_EQ(std::stoi(cur.cell(r + 1, cur.column("level"))), level + (up ? 1 : 0)) << r;
    moves += up;
  }
  EXPECT_GE(moves, 1);  // the rule is exercised: this run learns the easiest level
  // A replay reads the levels with the run's config and makes each generation's mazes again, in their level.
  const auto replay = config_from_file(one + "/config.json");
  ASSERT_EQ(replay.curriculum_levels.size(), 8u);
  const auto bands = curriculum_bands(replay.curriculum, replay.fresh_mazes, replay.seed, {}, replay.robot.radius);
  const auto schedule = prepare_fresh(training_schedule(replay));
  for (int g = 1; g <= 8; ++g) {
    const auto& band = bands[static_cast<std::size_t>(replay.curriculum_levels[static_cast<std::size_t>(g - 1)])];
    const auto mazes = episode_mazes(schedule, g);
    ASSERT_EQ(mazes.size(), 2u);
    for (const auto& m : mazes) EXPECT_TRUE(band.holds(m.measures->shortest_path_cm)) << g << " " << m.name;
  }
  // Without the record a replay says what it lacks.
  const auto unrecorded = prepare_fresh(training_schedule(c));
  EXPECT_NE(input_error([&] { episode_mazes(unrecorded, 3); }).find("no recorded level for generation 3"),
            std::string::npos);
}

TEST(Curriculum, ALevelPastTheLevelsInACheckpointIsRefusedNamingIt) {
  const auto c = config_from_json(curriculum_json(), "c.json");  // 3 levels
  const auto d = dir_for("level_past");
  RunHooks stop_at_2;
  stop_at_2.checkpoint_seconds = 0;
  stop_at_2.should_stop = [n = 0]() mutable { return ++n >= 2; };
  ASSERT_FALSE(start_run(d, c, stop_at_2));
  const auto path = d + "/checkpoint.json";
  const auto good = io::read_json_file(path);
  auto cp = good;
  cp["curriculum"]["level"] = 9;
  evonav::testing::write_sealed_checkpoint(path, cp);  // past the digest, to the field check behind it
  EXPECT_EQ(input_error([&] { resume_run(d); }),
            "checkpoint: curriculum.level: 9 is outside 0..2 (the run's curriculum has 3 levels)");
  cp = good;
  cp["curriculum"]["rows"][0][1] = 5;
  evonav::testing::write_sealed_checkpoint(path, cp);
  EXPECT_EQ(input_error([&] { resume_run(d); }),
            "checkpoint: curriculum.rows: level 5 of generation 1 is outside 0..2");
  cp = good;
  cp["curriculum"]["rows"][0][1] = "one";
  evonav::testing::write_sealed_checkpoint(path, cp);
  EXPECT_NE(input_error([&] { resume_run(d); }).find(path + ": curriculum.rows: expected [generation, level"),
            std::string::npos);
  evonav::testing::write_sealed_checkpoint(path, good);
  EXPECT_TRUE(resume_run(d));
}

TEST(Curriculum, BadSettingsAreRefusedNamingTheField) {
  const auto refuse = [](const json& extra) { return input_error([&] { config_from_json(curriculum_json(extra), "c.json"); }); };
  EXPECT_NE(refuse({{"curriculum", {{"measure", "width"}}}}).find("curriculum.measure: 'width' is unknown (allowed: "
                                                                    "shortest_path_cm, turns, min_clearance_cm)"),
            std::string::npos);
  EXPECT_NE(refuse({{"curriculum", {{"measure", "turns"}, {"levels", 1}}}}).find("curriculum.levels"), std::string::npos);
  EXPECT_NE(refuse({{"curriculum", {{"measure", "turns"}, {"advance_at", 0}}}}).find("curriculum.advance_at"),
            std::string::npos);
  EXPECT_NE(refuse({{"curriculum", {{"measure", "turns"}, {"levels", 12}, {"calibration", 10}, {"advance_at", 0.5}}}})
                .find("10 mazes cannot calibrate 12 levels"),
            std::string::npos);
  EXPECT_NE(refuse({{"curriculum", {{"measure", "turns"}, {"bands", 2}}}}).find("bands"), std::string::npos);
  json fixed = curriculum_json();
  fixed.erase("fresh_mazes");
  fixed["maze_schedule"] = "fixed";
  fixed["maze_file"] = evonav::testing::source("mazes/training.json");
  EXPECT_NE(input_error([&] { config_from_json(fixed, "c.json"); }).find("curriculum: goes with maze_schedule 'fresh'"),
            std::string::npos);
  // null is none (what `config defaults` prints), and a config keeps its hash through a round trip.
  EXPECT_FALSE(config_from_json(curriculum_json({{"curriculum", nullptr}}), "c.json").curriculum.enabled());
  const auto c = config_from_json(curriculum_json(), "c.json");
  EXPECT_EQ(config_hash(config_from_json(to_json(c), "again.json")), config_hash(c));
  EXPECT_FALSE(to_json(EvolutionConfig{}).contains("curriculum"));
}
