// Maze sets: splits, the overlap check by geometry, its cache, and bad set files.
#include "io/files.hpp"
#include "mazes/maze_set.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

using namespace evonav;
using evonav::testing::input_error;
namespace fs = std::filesystem;

namespace {

// Emptied when the process starts: a folder left by an earlier process of the same pid would hold a warm hash cache,
// and the counts of mazes made below would be 0.
const std::string kDir = [] {
  const auto d = ::testing::TempDir() + "evonav_sets_" + std::to_string(::getpid()) + "/";
  fs::remove_all(d);
  return d;
}();

std::string write_set(const std::string& name, const std::string& text) {
  fs::create_directories(kDir);
  io::write_file_atomic(kDir + name, text);
  return kDir + name;
}

// A plain loop that counts the mazes it was asked to make.
struct Counting {
  std::size_t made = 0;
  mazes::ForEach loop() {
    return [this](std::size_t n, const std::function<void(std::size_t)>& each) {
      made += n;
      for (std::size_t i = 0; i < n; ++i) each(i);
    };
  }
};

class MazeSet : public ::testing::Test {
 protected:
  void SetUp() override { ::setenv("EVONAV_CACHE_DIR", (kDir + "cache").c_str(), 1); }
};

}  // namespace

TEST_F(MazeSet, SplitsAreSeedRangesOrFilesInTrainValidationTestOrder) {
  const auto path = write_set("a.json", R"({"name": "a", "family": "grid", "params": {"cell": 12},
    "splits": {"test": [20, 24], "train": [0, 9], "validation": [10, 11]}})");
  const auto set = mazes::load_maze_set(path);
  EXPECT_EQ(set.split_names, (std::vector<std::string>{"train", "validation", "test"}));
  const auto test = set.entries("test");
  ASSERT_EQ(test.size(), 5u);
  EXPECT_EQ(test[0].label(), "grid-20");
  EXPECT_EQ(test[4].seed, 24u);
  EXPECT_EQ(test[0].params.at("cell"), 12);
  EXPECT_EQ(input_error([&] { set.entries("tset"); }),
            path + ": split 'tset' is unknown (allowed: train, validation, test)");
  Counting c;
  mazes::check_overlap(set, c.loop());
  EXPECT_EQ(c.made, 17u);
  // The second use reads every hash from the cache.
  Counting again;
  mazes::check_overlap(set, again.loop());
  EXPECT_EQ(again.made, 0u);

  // Parts: two families, and files relative to the set.
  io::write_file_atomic(kDir + "m1.json", mazes::maze_text(mazes::generate_maze("rooms", 3).maze));
  const auto parts = write_set("p.json", R"({"name": "p", "parts": [
    {"family": "grid", "splits": {"train": [0, 2], "test": [100, 101]}},
    {"splits": {"test": ["m1.json"]}}]})");
  const auto ps = mazes::load_maze_set(parts);
  const auto t = ps.entries("test");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[2].file, kDir + "m1.json");
  EXPECT_EQ(mazes::make_entry(t[2]).name, "rooms-3");
}

TEST_F(MazeSet, TheOverlapCheckCatchesOneLayoutUnderAnotherSeed) {
  // A 30 x 60 arena of 20 cm cells is one column of three: every seed gives the same walls.
  const auto same = write_set("same.json", R"({"name": "same", "family": "grid",
    "params": {"width": 30, "height": 60, "cell": 20}, "splits": {"train": [0, 0], "test": [7, 7]}})");
  EXPECT_EQ(input_error([&] { mazes::check_overlap(mazes::load_maze_set(same), Counting().loop()); }),
            same + ": maze grid-0 (train) and maze grid-7 (test) have the same walls; a maze may be in one split only");
  // A maze file copied under another name.
  io::write_file_atomic(kDir + "copy.json", mazes::maze_text(mazes::generate_maze("grid", 5).maze));
  const auto copied = write_set("copied.json", R"({"name": "c", "parts": [
    {"family": "grid", "splits": {"train": [0, 9]}}, {"splits": {"test": ["copy.json"]}}]})");
  EXPECT_NE(input_error([&] { mazes::check_overlap(mazes::load_maze_set(copied), Counting().loop()); })
                .find("maze grid-5 (train) and maze " + kDir + "copy.json (test) have the same walls"),
            std::string::npos);
  // The geometry hash ignores the order of walls and the direction of a segment, not a moved wall.
  auto m = mazes::generate_maze("grid", 5).maze;
  const auto h = mazes::geometry_hash(m);
  std::reverse(m.segments.begin(), m.segments.end());
  std::swap(m.segments[0].a, m.segments[0].b);
  EXPECT_EQ(mazes::geometry_hash(m), h);
  m.segments[0].a.x += 0.1;
  EXPECT_NE(mazes::geometry_hash(m), h);
}

TEST_F(MazeSet, BadSetFilesNameTheField) {
  EXPECT_NE(input_error([] {
              mazes::load_maze_set(write_set("b1.json", R"({"name": "b", "family": "hex", "splits": {"t": [0, 1]}})"));
            }).find("family: maze family 'hex' is unknown"),
            std::string::npos);
  EXPECT_NE(input_error([] {
              mazes::load_maze_set(write_set("b2.json", R"({"name": "b", "family": "grid", "splits": {"t": [5, 1]}})"));
            }).find("splits.t: [5,1]: expected [FIRST, LAST]"),
            std::string::npos);
  EXPECT_NE(input_error([] {
              mazes::load_maze_set(write_set("b3.json", R"({"name": "b", "splits": {"t": ["nope.json"]}})"));
            }).find("nope.json: no such maze file"),
            std::string::npos);
  EXPECT_NE(input_error([] {
              mazes::load_maze_set(
                  write_set("b4.json", R"({"name": "b", "family": "grid", "params": {"cell": 2}, "splits": {"t": [0, 1]}})"));
            }).find("grid: cell = 2: allowed 11 to 200"),
            std::string::npos);
  EXPECT_EQ(input_error([] { mazes::parse_set_spec("sets/a.json", "--maze-set"); }),
            "--maze-set sets/a.json: expected SETFILE:SPLIT (e.g. sets/grid.json:test)");
  EXPECT_EQ(mazes::parse_set_spec("c:/x/a.json:test", "--maze-set").second, "test");
}
