// The cache of made mazes: a kept maze is the made one to the byte, from memory and from disk; a damaged or foreign
// file is made again and never used; a maze kept for its walls is made again for its measures; the bounds hold.
#include "io/files.hpp"
#include "mazes/maze_cache.hpp"

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

using namespace evonav;
namespace fs = std::filesystem;

namespace {

std::string fresh_folder(const std::string& name) {
  const auto d = ::testing::TempDir() + "evonav_maze_cache_" + std::to_string(::getpid()) + "_" + name;
  fs::remove_all(d);
  return d;
}

std::uintmax_t folder_bytes(const std::string& dir) {
  std::uintmax_t total = 0;
  if (!fs::exists(dir)) return 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) total += e.is_regular_file() ? e.file_size() : 0;
  return total;
}

std::size_t folder_files(const std::string& dir) {
  std::size_t n = 0;
  if (!fs::exists(dir)) return 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) n += e.is_regular_file() ? 1 : 0;
  return n;
}

const mazes::MazeParams kRooms = {{"rooms_x", 4}, {"jitter", 0.1}, {"loops", 0.5}};

}  // namespace

TEST(MazeCache, AKeptMazeIsTheMadeOneFromMemoryAndFromDisk) {
  const auto dir = fresh_folder("kept");
  mazes::set_maze_cache(dir, {});
  const auto made = mazes::generate_maze("rooms", 31, kRooms);
  const auto first = mazes::cached_maze("rooms", 31, kRooms);
  EXPECT_EQ(mazes::maze_text(first.maze), mazes::maze_text(made.maze));
  EXPECT_EQ(first.attempt, made.attempt);
  EXPECT_EQ(mazes::maze_cache_counts().made, 1);
  EXPECT_TRUE(fs::exists(mazes::maze_cache_file(dir, mazes::maze_recipe("rooms", 31, kRooms, 2.75))));
  const auto again = mazes::cached_maze("rooms", 31, kRooms);
  EXPECT_EQ(mazes::maze_cache_counts().memory_hits, 1);
  EXPECT_EQ(mazes::maze_text(again.maze), mazes::maze_text(made.maze));
  // A new process sees the file only: the same maze, its sub-seed and its measures, to the byte.
  mazes::set_maze_cache(dir, {});
  const auto read = mazes::cached_maze("rooms", 31, kRooms);
  EXPECT_EQ(mazes::maze_cache_counts().disk_hits, 1);
  EXPECT_EQ(mazes::maze_cache_counts().made, 0);
  EXPECT_EQ(mazes::maze_text(read.maze), mazes::maze_text(made.maze));
  EXPECT_EQ(read.attempt, made.attempt);
  ASSERT_TRUE(read.maze.measures);
  EXPECT_EQ(read.maze.measures->min_clearance_cm, made.maze.measures->min_clearance_cm);
  EXPECT_EQ(read.maze.starts[0].heading, made.maze.starts[0].heading);
  // The recipe is every parameter, defaults included: naming a default is the same maze, another radius another.
  auto named = kRooms;
  named["door"] = 12;
  EXPECT_EQ(mazes::maze_recipe("rooms", 31, named, 2.75), mazes::maze_recipe("rooms", 31, kRooms, 2.75));
  EXPECT_NE(mazes::maze_recipe("rooms", 31, kRooms, 3.0), mazes::maze_recipe("rooms", 31, kRooms, 2.75));
  EXPECT_NE(mazes::maze_recipe("rooms", 32, kRooms, 2.75), mazes::maze_recipe("rooms", 31, kRooms, 2.75));
}

TEST(MazeCache, ADamagedOrForeignFileIsMadeAgainAndRewritten) {
  const auto dir = fresh_folder("damaged");
  mazes::set_maze_cache(dir, {});
  const auto made = mazes::cached_maze("grid", 8).maze;
  const auto other = mazes::cached_maze("grid", 9).maze;
  const auto file = mazes::maze_cache_file(dir, mazes::maze_recipe("grid", 8, {}, 2.75));
  const auto other_file = mazes::maze_cache_file(dir, mazes::maze_recipe("grid", 9, {}, 2.75));
  const std::string whole = io::read_text_file(file, io::kAnySize);
  // One changed digit of a wall, the file cut short, no header, another recipe's file in its place, and a file whose
  // digest was remade over a maze of another seed.
  std::string digit = whole;
  digit[digit.rfind("12")] = '3';
  const std::string foreign = io::read_text_file(other_file, io::kAnySize);
  std::string forged = foreign;
  forged.replace(forged.find("seed=9 "), 7, "seed=8 ");  // our recipe over seed 9's maze, its digest right
  const std::vector<std::string> damaged = {
      digit, whole.substr(0, whole.size() / 2), whole.substr(whole.find('\n') + 1), foreign, forged, "{}"};
  for (std::size_t i = 0; i < damaged.size(); ++i) {
    io::write_file_atomic(file, damaged[i], io::Durability::no_fsync);
    mazes::set_maze_cache(dir, {});
    const auto got = mazes::cached_maze("grid", 8).maze;
    EXPECT_EQ(mazes::maze_text(got), mazes::maze_text(made)) << i;
    EXPECT_EQ(mazes::maze_cache_counts().damaged, 1) << i;
    EXPECT_EQ(mazes::maze_cache_counts().made, 1) << i;
    EXPECT_EQ(io::read_text_file(file, io::kAnySize), whole) << i;  // written anew
  }
  EXPECT_NE(mazes::maze_text(other), mazes::maze_text(made));
}

TEST(MazeCache, AMazeKeptForItsWallsIsMadeAgainForItsMeasures) {
  const auto dir = fresh_folder("walls");
  mazes::set_maze_cache(dir, {});
  const auto walls = mazes::cached_maze("grid", 5, {}, 2.75, mazes::Measured::walls).maze;
  EXPECT_FALSE(walls.measures);
  const auto all = mazes::cached_maze("grid", 5).maze;
  ASSERT_TRUE(all.measures);
  EXPECT_EQ(mazes::maze_cache_counts().made, 2);
  EXPECT_EQ(mazes::maze_text(all), mazes::maze_text(mazes::generate_maze("grid", 5).maze));
  // The measured maze now serves both, from memory and from its file; a caller of the walls still gets no measures.
  EXPECT_EQ(mazes::maze_text(mazes::cached_maze("grid", 5, {}, 2.75, mazes::Measured::walls).maze),
            mazes::maze_text(walls));
  EXPECT_EQ(mazes::maze_cache_counts().memory_hits, 1);
  mazes::set_maze_cache(dir, {});
  EXPECT_EQ(mazes::maze_text(mazes::cached_maze("grid", 5, {}, 2.75, mazes::Measured::walls).maze),
            mazes::maze_text(walls));
  EXPECT_EQ(mazes::maze_cache_counts().disk_hits, 1);
  EXPECT_TRUE(mazes::cached_maze("grid", 5).maze.measures);
  EXPECT_EQ(mazes::maze_cache_counts().memory_hits, 1);
}

TEST(MazeCache, TheBoundsHoldAndZeroKeepsNothingOnDisk) {
  const auto dir = fresh_folder("bound");
  mazes::set_maze_cache(dir, {});
  mazes::cached_maze("grid", 100, {}, 2.75, mazes::Measured::walls);
  const auto one = folder_bytes(dir);
  ASSERT_GT(one, 0u);
  // Room for about ten files on disk and four mazes in memory; sixty mazes made, on two threads.
  const mazes::MazeCacheLimits small{4, one * 10};
  mazes::set_maze_cache(dir, small);
  for (int round = 0; round < 6; ++round) {
    tbb::parallel_for(0, 10, [&](int i) {
      mazes::cached_maze("grid", static_cast<std::uint64_t>(200 + 10 * round + i), {}, 2.75, mazes::Measured::walls);
    });
    EXPECT_LE(folder_bytes(dir), small.disk_bytes * 11 / 10) << round;  // one file's slack for a batch in flight
  }
  EXPECT_GT(mazes::maze_cache_counts().evicted, 0);
  EXPECT_LE(folder_bytes(dir), small.disk_bytes);
  // The memory keeps the last four: the first of the sixty is not among them.
  const auto before = mazes::maze_cache_counts();
  mazes::cached_maze("grid", 200, {}, 2.75, mazes::Measured::walls);
  EXPECT_EQ(mazes::maze_cache_counts().memory_hits, before.memory_hits);
  // No disk at all.
  const auto none = fresh_folder("none");
  mazes::set_maze_cache(none, {16, 0});
  for (std::uint64_t s = 0; s < 5; ++s) mazes::cached_maze("grid", s, {}, 2.75, mazes::Measured::walls);
  EXPECT_EQ(folder_files(none), 0u);
  EXPECT_EQ(mazes::maze_cache_counts().made, 5);
}
