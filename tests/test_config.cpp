// The evolution config (SPEC 6, 10): defaults, JSON round trip, case names, selection objectives, work estimate,
// validation messages that name the field and the value.
#include "evolution/config_file.hpp"
#include "io/json_fields.hpp"
#include "mazes/maze.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace evonav;
using namespace evonav::evolution;

namespace {

EvolutionConfig with_maze() {
  EvolutionConfig c;
  c.maze = mazes::load_maze(evonav::testing::source("mazes/training.json"));
  return c;
}

std::string error_of(const nlohmann::json& j) {
  try {
    config_from_json(j, "c.json", with_maze());
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Config, DefaultsAreThePapers) {
  const EvolutionConfig c;
  EXPECT_EQ(c.population, 56);
  EXPECT_EQ(c.groups, 4);
  EXPECT_EQ(c.generations(), 300);
  EXPECT_EQ(c.crossover_phase1, 1.0);
  EXPECT_EQ(c.crossover_phase2, 0.5);
  EXPECT_EQ(c.episode.max_steps, 200);
  EXPECT_EQ(c.episode.target_score, 50.0);
  EXPECT_EQ(c.episode.on_contact, engine::OnContact::end);
  const auto o = c.episode_options();
  EXPECT_EQ(o.max_steps, 200);
  EXPECT_EQ(o.target_score, 50.0);
  EXPECT_FALSE(o.learn);
}

TEST(Config, JsonRoundTripKeepsEverySwitch) {
  auto c = with_maze();
  c.mode = Mode::soop_f2;
  c.episode.on_contact = engine::OnContact::stop;
  c.params.neighbourhood = controllers::Neighbourhood::ring;
  c.robot.target_sensing = engine::TargetSensing::global_nearest;
  c.seed = 12345678901234567890ull;
  const auto back = config_from_json(to_json(c), "c.json");
  EXPECT_EQ(to_json(back).dump(), to_json(c).dump());
  EXPECT_EQ(back.episode.on_contact, engine::OnContact::stop);
  EXPECT_EQ(back.seed, 12345678901234567890ull);
  // A partial "params" overrides only what it names.
  const auto partial = config_from_json(nlohmann::json::parse(R"({"params": {"tau": 80}})"), "c.json", back);
  EXPECT_EQ(partial.params.tau, 80.0);
  EXPECT_EQ(partial.params.neighbourhood, controllers::Neighbourhood::ring);
}

TEST(Config, F1SpeedIsWrittenOnlyOffThePapersF1) {
  auto c = with_maze();
  EXPECT_FALSE(to_json(c).contains("f1_speed"));
  c.episode.f1_speed = engine::F1Speed::forward;
  const auto back = config_from_json(to_json(c), "c.json");
  EXPECT_EQ(back.episode.f1_speed, engine::F1Speed::forward);
  EXPECT_EQ(back.episode_options().f1_speed, engine::F1Speed::forward);
}

TEST(Config, HashIsEqualForEqualConfigsOnly) {
  const auto a = with_maze();
  auto b = config_from_json(to_json(a), "c.json");
  EXPECT_EQ(config_hash(a), config_hash(b));
  EXPECT_EQ(config_hash(a).size(), 16u);
  b.seed += 1;
  EXPECT_NE(config_hash(a), config_hash(b));
  // The environment of a run names its hash and carries its robot and episode readings.
  auto c = with_maze();
  c.robot.target_occlusion = true;
  c.episode.on_contact = engine::OnContact::stop;
  const auto e = environment_of(c);
  EXPECT_TRUE(e.robot.target_occlusion);
  EXPECT_EQ(e.episode.on_contact, engine::OnContact::stop);
  EXPECT_EQ(e.config_hash, config_hash(c));
  EXPECT_EQ(engine::EpisodeOptions(e.episode).on_contact, engine::OnContact::stop);
  EXPECT_EQ(engine::EpisodeOptions(e.episode).max_steps, c.episode.max_steps);
}

TEST(Config, CaseNamesAndSelectionObjectives) {
  EXPECT_EQ(case_name("cpnc", Mode::soop_f1), "cpnc-soop-f1");
  auto c = with_maze();
  c.controller = "ffnc";
  EXPECT_EQ(c.case_name(), "ffnc-moop");
  EXPECT_EQ(selection_objectives(Mode::moop, 0.3, 1.2), (std::vector<double>{-0.3, -1.2}));
  EXPECT_EQ(selection_objectives(Mode::soop_f1, 0.3, 1.2), (std::vector<double>{-0.3, 0.0}));
  EXPECT_EQ(selection_objectives(Mode::soop_f2, 0.3, 1.2), (std::vector<double>{0.0, -1.2}));
}

TEST(Config, EstimatedStepsByHand) {
  auto c = with_maze();
  // CPNC: 56 members x (300 + 1) evaluations x 2 episodes (#a, #b) x 200 steps.
  EXPECT_EQ(estimated_steps(c), 56.0 * 301 * 2 * 200);
  c.controller = "ffnc";
  EXPECT_EQ(estimated_steps(c), 56.0 * 301 * 1 * 200);
  c.starts = StartAssignment::all;  // four starts
  EXPECT_EQ(estimated_steps(c), 56.0 * 301 * 4 * 200);
}

TEST(Config, ErrorsNameTheFieldAndTheValue) {
  EXPECT_EQ(error_of(nlohmann::json::parse(R"({"population": 1})")),
            "c.json: population: 1 is out of range, allowed [2, 100000]");
  EXPECT_EQ(error_of(nlohmann::json::parse(R"({"mode": "both"})")),
            "c.json: mode: 'both' is unknown (allowed: moop, soop-f1, soop-f2, soop)");
  EXPECT_EQ(error_of(nlohmann::json::parse(R"({"starts": "some"})")),
            "c.json: starts: 'some' is unknown (allowed: inherit, all)");
  EXPECT_EQ(error_of(nlohmann::json::parse(R"({"groups": 30})")),
            "c.json: groups: 30 groups of a population of 56 leave fewer than 2 per group");
  EXPECT_EQ(error_of(nlohmann::json::parse(R"({"params": {"alpha0": 2}})")),
            "c.json: params.alpha0: 2 is out of range, allowed [0, 1]");
  EXPECT_EQ(error_of(nlohmann::json::parse(R"({"on_contact": "slide"})")),
            "c.json: on_contact: 'slide' is unknown (allowed: end, stop)");
}
