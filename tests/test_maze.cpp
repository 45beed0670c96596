#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "mazes/maze.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace evonav;
using evonav::testing::source;
using nlohmann::json;

namespace {

json minimal() {
  return json::parse(R"({"name": "m", "size": [100, 60], "segments": [[50, 0, 50, 30]],
    "boxes": [[70, 10, 80, 20]], "circles": [[20, 40, 5]], "targets": [[90, 50]],
    "starts": [{"x": 10, "y": 10, "heading_deg": 90}]})");
}

std::string message_of(const json& j) {
  try {
    mazes::parse_maze(j, "m.json");
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(Maze, TrainingMazeIsSpec9) {
  const auto m = mazes::load_maze(source("mazes/training.json"));
  EXPECT_EQ(m.width, 100);
  EXPECT_EQ(m.height, 60);
  ASSERT_EQ(m.segments.size(), 9u);
  EXPECT_DOUBLE_EQ(m.segments[3].a.x, 45);
  EXPECT_DOUBLE_EQ(m.segments[3].a.y, 11);
  EXPECT_DOUBLE_EQ(m.segments[3].b.y, 33);
  ASSERT_EQ(m.targets.size(), 13u);
  EXPECT_DOUBLE_EQ(m.targets[0].x, 90);  // paper's order
  EXPECT_DOUBLE_EQ(m.targets[1].x, 67.5);
  EXPECT_DOUBLE_EQ(m.targets[12].x, 3);
  EXPECT_DOUBLE_EQ(m.targets[12].y, 45);
  ASSERT_EQ(m.starts.size(), 4u);
  EXPECT_DOUBLE_EQ(m.starts[0].position.x, 95);
  EXPECT_DOUBLE_EQ(m.starts[0].heading, std::numbers::pi);  // facing left
  EXPECT_DOUBLE_EQ(m.starts[3].position.y, 45);
  EXPECT_DOUBLE_EQ(m.starts[3].heading, 0.0);  // facing right
  EXPECT_EQ(m.all_segments().size(), 13u);     // 4 border walls + 9
}

TEST(Maze, TestingMazeIsSpec9) {
  const auto m = mazes::load_maze(source("mazes/testing.json"));
  ASSERT_EQ(m.segments.size(), 1u);
  ASSERT_EQ(m.boxes.size(), 1u);
  EXPECT_DOUBLE_EQ(m.boxes[0].lo.x, 55);
  EXPECT_DOUBLE_EQ(m.boxes[0].hi.y, 50);
  ASSERT_EQ(m.circles.size(), 1u);
  EXPECT_DOUBLE_EQ(m.circles[0].radius, 7);
  ASSERT_EQ(m.targets.size(), 1u);
  EXPECT_DOUBLE_EQ(m.targets[0].x, 80);
  EXPECT_DOUBLE_EQ(m.targets[0].y, 10);
  EXPECT_DOUBLE_EQ(m.starts[0].position.x, 5);
  EXPECT_DOUBLE_EQ(m.starts[0].position.y, 55);
}

TEST(Maze, ClearanceIsSignedDistanceToNearestSolid) {
  const auto m = mazes::parse_maze(minimal(), "m.json");
  EXPECT_DOUBLE_EQ(mazes::clearance(m, {10, 10}), 10.0);  // border
  EXPECT_DOUBLE_EQ(mazes::clearance(m, {47, 20}), 3.0);   // segment
  EXPECT_DOUBLE_EQ(mazes::clearance(m, {75, 15}), -5.0);  // inside the box
  EXPECT_DOUBLE_EQ(mazes::clearance(m, {20, 38}), -3.0);  // inside the disc
}

TEST(Maze, RoundTripsThroughJson) {
  const auto m = mazes::load_maze(source("mazes/training.json"));
  const auto again = mazes::parse_maze(mazes::to_json(m), "again");
  EXPECT_EQ(mazes::to_json(again).dump(), mazes::to_json(m).dump());
}

struct BadMaze {
  const char* name;
  std::function<void(json&)> edit;
  std::vector<std::string> expect;  // substrings of the message
};

void PrintTo(const BadMaze& c, std::ostream* os) { *os << c.name; }

class MazeRejects : public ::testing::TestWithParam<BadMaze> {};

TEST_P(MazeRejects, WithFileFieldAndReason) {
  json j = minimal();
  GetParam().edit(j);
  const auto msg = message_of(j);
  EXPECT_NE(msg, "(accepted)");
  EXPECT_NE(msg.find("m.json"), std::string::npos) << msg;
  for (const auto& s : GetParam().expect)
    EXPECT_NE(msg.find(s), std::string::npos) << "missing '" << s << "' in: " << msg;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MazeRejects,
    ::testing::Values(
        BadMaze{"missing_name", [](json& j) { j.erase("name"); }, {"name", "missing field"}},
        BadMaze{"missing_targets", [](json& j) { j.erase("targets"); }, {"targets", "missing"}},
        BadMaze{"size_string", [](json& j) { j["size"] = "big"; }, {"size", "array of 2 numbers"}},
        BadMaze{"size_negative",
                [](json& j) {
                  j["size"] = {-1, 60};
                },
                {"size", "must be in"}},
        BadMaze{"segment_short",
                [](json& j) {
                  j["segments"][0] = {1, 2, 3};
                },
                {"segments[0]", "4 numbers"}},
        BadMaze{"segment_string", [](json& j) { j["segments"][0][2] = "x"; }, {"segments[0][2]", "expected a number"}},
        BadMaze{"segment_outside",
                [](json& j) {
                  j["segments"][0] = {50, 0, 150, 30};
                },
                {"segments[0]", "outside the arena"}},
        BadMaze{"segment_zero",
                [](json& j) {
                  j["segments"][0] = {50, 5, 50, 5};
                },
                {"segments[0]", "zero-length"}},
        BadMaze{"segment_huge", [](json& j) { j["segments"][0][0] = 1e300; }, {"segments[0]", "outside"}},
        BadMaze{"box_inverted",
                [](json& j) {
                  j["boxes"][0] = {80, 10, 70, 20};
                },
                {"boxes[0]", "xmax > xmin"}},
        BadMaze{"box_outside",
                [](json& j) {
                  j["boxes"][0] = {70, 10, 80, 70};
                },
                {"boxes[0]", "outside"}},
        BadMaze{"circle_radius", [](json& j) { j["circles"][0][2] = 0; }, {"circles[0]", "radius"}},
        BadMaze{"circle_outside",
                [](json& j) {
                  j["circles"][0] = {2, 40, 5};
                },
                {"circles[0]", "outside"}},
        BadMaze{"no_targets", [](json& j) { j["targets"] = json::array(); }, {"targets", "at least one"}},
        BadMaze{"no_starts", [](json& j) { j["starts"] = json::array(); }, {"starts", "at least one"}},
        BadMaze{"target_in_box",
                [](json& j) {
                  j["targets"][0] = {75, 15};
                },
                {"targets[0]", "inside"}},
        BadMaze{"target_in_circle",
                [](json& j) {
                  j["targets"][0] = {21, 41};
                },
                {"targets[0]", "inside"}},
        BadMaze{"target_near_wall",
                [](json& j) {
                  j["targets"][0] = {52, 20};
                },
                {"targets[0]", "too close"}},
        BadMaze{"target_outside",
                [](json& j) {
                  j["targets"][0] = {120, 20};
                },
                {"targets[0]", "outside"}},
        BadMaze{"start_near_border", [](json& j) { j["starts"][0]["x"] = 2.75; }, {"starts[0]", "too close"}},
        BadMaze{"start_in_box",
                [](json& j) {
                  j["starts"][0]["x"] = 75;
                  j["starts"][0]["y"] = 15;
                },
                {"starts[0]", "inside"}},
        BadMaze{"start_missing_heading",
                [](json& j) { j["starts"][0].erase("heading_deg"); },
                {"starts[0].heading_deg", "missing"}},
        BadMaze{"start_heading_type",
                [](json& j) { j["starts"][0]["heading_deg"] = "left"; },
                {"heading_deg", "expected a number"}},
        BadMaze{"start_heading_range",
                [](json& j) { j["starts"][0]["heading_deg"] = 1000; },
                {"heading_deg", "out of range"}},
        BadMaze{"unknown_field", [](json& j) { j["segmnts"] = json::array(); }, {"segmnts", "unknown field"}},
        BadMaze{"root_array", [](json& j) { j = json::array(); }, {"expected an object"}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Maze, MalformedJsonNamesFileAndPosition) {
  const std::string path = ::testing::TempDir() + "broken_maze.json";
  std::ofstream(path) << "{\"name\": \"x\", \"size\": [100, 60],, }";
  try {
    mazes::load_maze(path);
    FAIL() << "accepted malformed JSON";
  } catch (const io::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find("malformed JSON"), std::string::npos) << msg;
    EXPECT_NE(msg.find("line 1"), std::string::npos) << msg;
  }
}

TEST(Maze, OverflowingNumberIsRejected) {
  const std::string path = ::testing::TempDir() + "overflow_maze.json";
  std::ofstream(path) << R"({"name": "x", "size": [1e999, 60], "segments": [], "targets": [[5,5]], "starts": []})";
  EXPECT_THROW(mazes::load_maze(path), io::InputError);
}

TEST(Maze, MissingFileNamesIt) {
  try {
    mazes::load_maze("/nonexistent/maze.json");
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/maze.json: cannot open"), std::string::npos) << e.what();
  }
}

TEST(Maze, ClearanceFollowsTheRobotRadius) {
  json j = minimal();
  j["starts"][0]["x"] = 4.0;  // 4 cm from the left border
  EXPECT_NO_THROW(mazes::parse_maze(j, "m.json", 2.75));
  EXPECT_THROW(mazes::parse_maze(j, "m.json", 4.5), io::InputError);
}
