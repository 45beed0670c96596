// Genome files: random genomes, JSON round trip, and every load error.
#include "evolution/genome_file.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>

using namespace evonav;
using nlohmann::json;

namespace {

evolution::Genome sample(const std::string& kind = "cpnc") {
  auto rng = evolution::stream(42, "test");
  auto g = evolution::random_genome(kind, {}, rng);
  g.objectives = evolution::Objectives{0.123456789012345678, 2.5};
  g.origin = evolution::Origin{"run-1", "cpnc-moop", 300, 18446744073709551615ULL, 2};
  return g;
}

std::string load_error(const json& j) {
  try {
    evolution::genome_from_json(j, "g.json");
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(Genome, RandomGenomesRespectBounds) {
  for (const char* kind : {"cpnc", "ffnc"}) {
    const auto g = sample(kind);
    const auto b = g.kind_ref().bounds(g.params);
    ASSERT_EQ(g.genes.size(), 163u);
    for (std::size_t i = 0; i < b.size(); ++i) {
      EXPECT_GE(g.genes[i], b[i].lo);
      EXPECT_LT(g.genes[i], b[i].hi);
    }
  }
  // A CPNC's first layer is in [0, 1], an FFNC's reaches into [-1, 0).
  const auto f = sample("ffnc");
  EXPECT_LT(*std::min_element(f.genes.begin(), f.genes.begin() + 144), 0.0);
}

TEST(Genome, JsonRoundTripIsBitExact) {
  const auto g = sample();
  const std::string path = ::testing::TempDir() + "genome_roundtrip.json";
  evolution::save_genome(path, g);
  const auto back = evolution::load_genome(path);
  EXPECT_EQ(back.kind, g.kind);
  ASSERT_EQ(back.genes.size(), g.genes.size());
  EXPECT_EQ(std::memcmp(back.genes.data(), g.genes.data(), g.genes.size() * sizeof(double)), 0);
  ASSERT_TRUE(back.objectives.has_value());
  EXPECT_EQ(back.objectives->f1, g.objectives->f1);
  EXPECT_EQ(back.origin->seed, g.origin->seed);
  EXPECT_EQ(back.origin->case_name, "cpnc-moop");
  EXPECT_EQ(back.origin->start, 2);
  EXPECT_EQ(evolution::genome_text(back), evolution::genome_text(g));
}

TEST(Genome, ParamsRoundTrip) {
  auto g = sample();
  g.params.winner = controllers::WinnerRule::dot;
  g.params.alpha0 = 0.25;
  g.params.tau = 80;
  g.params.lamarckian = false;
  const auto back = evolution::genome_from_json(evolution::to_json(g), "x");
  EXPECT_EQ(back.params.winner, controllers::WinnerRule::dot);
  EXPECT_EQ(back.params.alpha0, 0.25);
  EXPECT_EQ(back.params.tau, 80);
  EXPECT_FALSE(back.params.lamarckian);
}

TEST(Genome, LoadErrorsNameTheField) {
  const json good = evolution::to_json(sample());
  struct Case {
    std::function<void(json&)> edit;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {[](json& j) {
         j["genes"].erase(j["genes"].begin());
         j.erase("slope");
       },
       "g.json: genes: 162 genes, but kind 'cpnc' with 9 neurons needs 163"},
      {[](json& j) { j["genes"][3] = nullptr; }, "g.json: genes[3]: expected a number, got null"},
      {[](json& j) { j["genes"][3] = 1.5; }, "g.json: genes[3]: 1.5 is outside the bounds [0, 1]"},
      {[](json& j) { j["genes"][150] = -2; }, "g.json: genes[150]: -2 is outside the bounds [-1, 1]"},
      {[](json& j) {
         j["genes"][162] = 9;
         j["slope"] = 9;
       },
       "g.json: genes[162]: 9 is outside the bounds [0.5, 5]"},
      {[](json& j) { j["kind"] = "som"; }, "g.json: kind: unknown controller kind 'som'"},
      {[](json& j) { j.erase("kind"); }, "g.json: kind: missing field"},
      {[](json& j) { j["genes"] = "many"; }, "g.json: genes: expected an array"},
      {[](json& j) { j["params"]["neurons"] = 0; }, "g.json: params.neurons: 0 is out of range"},
      {[](json& j) { j["params"]["winner"] = "manhattan"; },
       "g.json: params.winner: 'manhattan' is unknown (allowed: euclidean, dot, conscience)"},
      {[](json& j) { j["params"]["alpha0"] = 2; }, "g.json: params.alpha0: 2 is out of range"},
      {[](json& j) { j["slope"] = 1.0; }, "g.json: slope: 1 differs from the last gene"},
      {[](json& j) { j["objectives"]["f1"] = "high"; }, "g.json: objectives.f1: expected a number"},
      {[](json& j) { j["origin"]["seed"] = -4; }, "g.json: origin.seed: expected a non-negative integer"},
      {[](json& j) { j["colour"] = "red"; }, "g.json: colour: unknown field"},
  };
  for (const auto& c : cases) {
    json j = good;
    c.edit(j);
    const auto msg = load_error(j);
    EXPECT_NE(msg.find(c.expect), std::string::npos) << "expected '" << c.expect << "' in: " << msg;
  }
}

TEST(Genome, NeuronCountChangesTheGeneCount) {
  controllers::ControllerParams p;
  p.neurons = 4;
  auto rng = evolution::stream(1, "t");
  const auto g = evolution::random_genome("ffnc", p, rng);
  EXPECT_EQ(g.genes.size(), 16u * 4 + 2 * 4 + 1);
  EXPECT_NO_THROW(evolution::genome_from_json(evolution::to_json(g), "x"));
}

TEST(Genome, MissingFileIsNamed) { EXPECT_THROW(evolution::load_genome("/nonexistent/g.json"), io::InputError); }

TEST(Genome, ClusteringSwitchesAndLearningStepsRoundTrip) {
  auto rng = evolution::stream(2, "t");
  auto g = evolution::random_genome("cpnc", {}, rng);
  g.params.kohonen_init = controllers::KohonenInit::small;
  g.params.kohonen_init_eps = 0.05;
  g.params.normalise = controllers::Normalise::unit;
  g.params.winner = controllers::WinnerRule::conscience;
  g.params.conscience_c = 3;
  g.params.conscience_beta = 0.2;
  g.params.alpha_schedule = controllers::AlphaSchedule::lifetime;
  g.params.kohonen_mutation = true;
  g.params.neighbourhood = controllers::Neighbourhood::grid;
  g.params.neighbourhood_sigma0 = 1.5;
  g.learning_steps = 412;
  const auto back = evolution::genome_from_json(nlohmann::json::parse(evolution::genome_text(g)), "g.json");
  EXPECT_EQ(evolution::genome_text(back), evolution::genome_text(g));
  EXPECT_EQ(back.params.neighbourhood, controllers::Neighbourhood::grid);
  EXPECT_EQ(back.learning_steps, 412);
  auto j = evolution::to_json(g);
  j["params"]["kohonen_mutation"] = "yes";
  try {
    evolution::genome_from_json(j, "g.json");
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_STREQ(e.what(), "g.json: params.kohonen_mutation: 'yes' is unknown (allowed: off, on)");
  }
  j["params"]["kohonen_mutation"] = "on";
  j["params"]["winner"] = "fair";
  try {
    evolution::genome_from_json(j, "g.json");
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_STREQ(e.what(), "g.json: params.winner: 'fair' is unknown (allowed: euclidean, dot, conscience)");
  }
}

TEST(Genome, EnvironmentRoundTripsAndIsChecked) {
  auto g = sample();
  evolution::Environment e;
  e.robot.target_occlusion = true;
  e.robot.motor = engine::MotorModel::ramp;
  e.episode.on_contact = engine::OnContact::stop;
  e.episode.f1_speed = engine::F1Speed::forward;
  e.episode.max_steps = 150;
  e.training_maze = "mazes/training.json";
  e.config_hash = "0123456789abcdef";
  g.environment = e;
  const auto back = evolution::genome_from_json(json::parse(evolution::genome_text(g)), "g.json");
  ASSERT_TRUE(back.environment.has_value());
  EXPECT_TRUE(back.environment->robot.target_occlusion);
  EXPECT_EQ(back.environment->robot.motor, engine::MotorModel::ramp);
  EXPECT_EQ(back.environment->episode.on_contact, engine::OnContact::stop);
  EXPECT_EQ(back.environment->episode.f1_speed, engine::F1Speed::forward);
  EXPECT_EQ(back.environment->episode.max_steps, 150);
  EXPECT_EQ(back.environment->config_hash, "0123456789abcdef");
  EXPECT_EQ(evolution::genome_text(back), evolution::genome_text(g));
  auto j = json::parse(evolution::genome_text(g));
  j["environment"]["on_contact"] = "bounce";
  EXPECT_NE(load_error(j).find("g.json: environment.on_contact"), std::string::npos) << load_error(j);
  j["environment"].erase("on_contact");
  j["environment"]["robot"]["radius"] = -1;
  EXPECT_NE(load_error(j).find("environment.robot: radius"), std::string::npos) << load_error(j);
}

TEST(Genome, FilesOfEarlierVersionsStillLoad) {
  // A committed genome of docs/experiment, written before the clustering switches: the defaults fill in.
  const auto g =
      evolution::load_genome(evonav::testing::source("docs/experiment/genomes/cpnc-moop/combined-front-000.json"));
  EXPECT_EQ(g.kind, "cpnc");
  EXPECT_EQ(g.params.kohonen_init, controllers::KohonenInit::uniform);
  EXPECT_EQ(g.params.normalise, controllers::Normalise::none);
  EXPECT_EQ(g.params.neighbourhood, controllers::Neighbourhood::none);
  EXPECT_FALSE(g.params.kohonen_mutation);
  EXPECT_EQ(g.learning_steps, 0);
}

TEST(Genome, ABaselineLoadsByNameAtItsBuiltInGenes) {
  for (const char* name : {"wall_follow", "bug"}) {
    const auto g = evolution::load_genome(std::string("baseline:") + name);
    EXPECT_EQ(g.kind, name);
    EXPECT_EQ(g.genes, g.kind_ref().default_genes({}));
    EXPECT_FALSE(g.genes.empty());
  }
  const auto message = evonav::testing::input_error([] { evolution::load_genome("baseline:cpnc"); });
  EXPECT_EQ(message, "baseline:cpnc: not a baseline (baselines: bug, wall_follow)");
}
