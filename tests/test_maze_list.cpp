// Lists of mazes (mazes/maze_list.hpp): a list of files keeps each maze's source and the SHA-256 of its canonical
// text, reads back from its JSON to the same list, and refuses a maze whose recorded hash it no longer has; a maze
// path recorded in a run folder is found from elsewhere.
#include "mazes/maze_list.hpp"

#include "io/json_fields.hpp"
#include "io/sha256.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using namespace evonav::mazes;
namespace fs = std::filesystem;
using evonav::testing::input_error;

TEST(MazeList, FilesKeepTheirSourceAndHashAndReadBackFromTheirJson) {
  const auto a = evonav::testing::source("mazes/training.json"), b = evonav::testing::source("mazes/testing.json");
  const auto list = maze_list_of_files({a, b}, 2.75);
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list.sources, (std::vector<std::string>{a, b}));
  EXPECT_EQ(list.sha256[0], evonav::io::sha256_hex(maze_text(load_maze(a))));
  EXPECT_EQ(list.sha256[1], evonav::io::sha256_hex(maze_text(load_maze(b))));
  EXPECT_EQ(maze_ref(list, 1), b);
  nlohmann::json j = {{"training_mazes", to_json(list)}};
  EXPECT_FALSE(j["training_mazes"].contains("set"));
  const auto again = maze_list_from(evonav::io::JsonFields(j, "c.json"), "training_mazes", 2.75);
  EXPECT_EQ(again.sources, list.sources);
  EXPECT_EQ(again.sha256, list.sha256);
  // A recorded hash the maze no longer has is refused, naming the maze.
  j["training_mazes"]["mazes"][1]["sha256"] = std::string(64, '0');
  const auto e = input_error([&] { maze_list_from(evonav::io::JsonFields(j, "c.json"), "training_mazes", 2.75); });
  EXPECT_NE(e.find("testing.json"), std::string::npos) << e;
}

TEST(MazeList, ARecordedMazePathResolvesNearTheGenomeFile) {
  const auto root = fs::path(::testing::TempDir()) / "evonav_resolve";
  fs::remove_all(root);
  fs::create_directories(root / "mazes");
  fs::create_directories(root / "runs" / "r1");
  std::ofstream(root / "mazes" / "m.json") << "{}";
  const std::string genome = (root / "runs" / "r1" / "best_f1.json").string();
  // Relative to where the run started (an ancestor of the genome file), not to here.
  EXPECT_EQ(resolve_maze_ref("mazes/m.json", genome), (root / "mazes" / "m.json").string());
  EXPECT_EQ(resolve_maze_ref("mazes/m.json:test#maze-0003", genome),
            (root / "mazes" / "m.json").string() + ":test#maze-0003");
  EXPECT_EQ(resolve_maze_ref("/abs/none.json", genome), "/abs/none.json");    // absolute: as is
  EXPECT_EQ(resolve_maze_ref("mazes/none.json", genome), "mazes/none.json");  // nowhere: as is
  std::ofstream(root / "runs" / "r1" / "near.json") << "{}";
  EXPECT_EQ(resolve_maze_ref("near.json", genome), (root / "runs" / "r1" / "near.json").string());
}
