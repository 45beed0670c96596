// The `evonav maze` commands end to end: check, generate and set.
#include "io/files.hpp"
#include "mazes/maze.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>

using namespace evonav;
using evonav::testing::run_evonav;
using evonav::testing::source;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const std::string kDir = ::testing::TempDir() + "evonav_maze_cli_" + std::to_string(::getpid()) + "/";

// A maze file whose start sits in a closed square of walls.
std::string sealed_maze() {
  fs::create_directories(kDir);
  const auto path = kDir + "sealed.json";
  io::write_file_atomic(path, R"({"name": "sealed", "size": [100, 60],
    "segments": [[5, 5, 25, 5], [25, 5, 25, 25], [25, 25, 5, 25], [5, 25, 5, 5]],
    "targets": [[50, 50]], "starts": [{"x": 15, "y": 15, "heading_deg": 0}]})");
  return path;
}

}  // namespace

TEST(MazeCli, CheckPrintsTheFieldsAsJson) {
  const auto r = run_evonav("maze check --json " + source("mazes/testing.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::ordered_json::parse(r.out);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"file", "reachable", "shortest_path_cm", "min_clearance_cm", "turns",
                                            "line_of_sight", "wall_count", "free_area_fraction", "pairs"}));
  EXPECT_TRUE(j["reachable"].get<bool>());
  EXPECT_EQ(j["wall_count"], 3);
  ASSERT_EQ(j["pairs"].size(), 1u);
  EXPECT_EQ(j["pairs"][0]["shortest_path_cm"], j["shortest_path_cm"]);
  // Above the wall y = 50 and down the box's right side: longer than the straight line, shorter than the L by hand.
  const double path = j["shortest_path_cm"].get<double>();
  EXPECT_GT(path, std::hypot(75, 45) - 2.75);
  EXPECT_LT(path, 80 + 45 - 2.75);

  const auto two = run_evonav("maze check --json " + source("mazes/testing.json") + " " + source("mazes/training.json"));
  ASSERT_EQ(two.exit_code, 0);
  const auto a = json::parse(two.out);
  ASSERT_TRUE(a.is_array());
  EXPECT_EQ(a[1]["pairs"].size(), 4u * 13u);  // every start and target of the training maze
}

TEST(MazeCli, ATargetTouchedThroughAPocketsMouthIsReachable) {
  // tests/mazes/touch-pocket.json: the target (44, 30) in a pocket whose 5.2 cm mouth the robot cannot enter; from
  // (70, 30) it drives along y = 30 and touches the target with its centre at x = 44 + 2.75.
  const auto r = run_evonav("maze check --json " + source("tests/mazes/touch-pocket.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = json::parse(r.out);
  EXPECT_TRUE(j["reachable"].get<bool>());
  EXPECT_NEAR(j["shortest_path_cm"].get<double>(), 70 - (44 + 2.75), 1e-9);
  EXPECT_EQ(j["turns"], 0);
}

TEST(MazeCli, ADoorCrossedAtAnAngleGivesItsWidth) {
  // tests/mazes/diagonal-door.json: a 10 cm door (y in [25, 35] of the wall x = 50), reached diagonally from three
  // starts; each start and the target keep more than 5 cm from every wall, so the door is the narrowest point.
  const auto r = run_evonav("maze check --json " + source("tests/mazes/diagonal-door.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = json::parse(r.out);
  EXPECT_NEAR(j["min_clearance_cm"].get<double>(), 35.0 - 25.0, 1e-6);
  ASSERT_EQ(j["pairs"].size(), 3u);
  for (const auto& p : j["pairs"]) EXPECT_NEAR(p["min_clearance_cm"].get<double>(), 10.0, 1e-6) << p.dump();
}

TEST(MazeCli, TheRobotSpecsTouchRadiusShortensThePath) {
  fs::create_directories(kDir);
  const auto robot = kDir + "touch5.json";
  io::write_file_atomic(robot, R"({"touch_radius": 5})");
  const auto base = nlohmann::json::parse(run_evonav("maze check --json " + source("mazes/testing.json")).out);
  const auto r = run_evonav("maze check --json --robot " + robot + " " + source("mazes/testing.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The last straight piece into the target is longer than 5 cm: touching 2.25 cm earlier shortens the path by that.
  EXPECT_NEAR(json::parse(r.out)["shortest_path_cm"].get<double>(), base["shortest_path_cm"].get<double>() - 2.25,
              1e-9);
}

TEST(MazeCli, ASealedStartIsExit2AndAWarningElsewhere) {
  const auto maze = sealed_maze();
  const auto r = run_evonav("maze check " + maze);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("sealed.json: start 0 reaches no target"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("NOT REACHABLE"), std::string::npos) << r.out;

  const auto genome = kDir + "g.json";
  ASSERT_EQ(run_evonav("genome random --kind ffnc --seed 1 --out " + genome).exit_code, 0);
  const auto t = run_evonav("test --genomes " + genome + " --maze " + maze + " --steps 5 --quiet --out " + kDir + "t");
  EXPECT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.err.find("evonav test: warning: " + maze + ": start 0 reaches no target"), std::string::npos) << t.err;
  const auto ok = run_evonav("test --genomes " + genome + " --maze " + source("mazes/testing.json") +
                             " --steps 5 --quiet --out " + kDir + "t2");
  EXPECT_EQ(ok.err.find("warning"), std::string::npos) << ok.err;
}
