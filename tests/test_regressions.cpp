// Inputs kept from fuzzing and from bugs (tests/regressions/TARGET/*) and the fuzz corpus (tools/fuzz/corpus):
// each loader must accept them or reject them with InputError; nothing else may escape.
#include "evolution/checkpoint.hpp"
#include "evolution/config_file.hpp"
#include "evolution/genome_file.hpp"
#include "io/csv.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "mazes/maze.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <filesystem>

using namespace evonav;
namespace fs = std::filesystem;

namespace {

template <typename F>
int check_folder(const std::string& dir, F&& load) {
  int n = 0;
  if (!fs::exists(dir)) return 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++n;
    try {
      load(e.path().string());
    } catch (const io::InputError&) {
    } catch (const std::exception& ex) {
      ADD_FAILURE() << e.path() << ": " << ex.what();
    }
  }
  return n;
}

void load_maze(const std::string& p) { mazes::load_maze(p); }
void load_genome(const std::string& p) { evolution::load_genome(p); }
void load_config(const std::string& p) {
  auto j = io::read_json_file(p);
  if (j.is_object() && !j.contains("maze") && !j.contains("maze_file"))
    j["maze_file"] = evonav::testing::source("mazes/training.json");
  evolution::config_from_json(j, p);
}

void load_checkpoint(const std::string& p) { evolution::state_from_json(io::read_json_file(p), p); }
void load_csv(const std::string& p) {
  const auto t = io::read_csv(p);
  for (std::size_t r = 0; r < t.rows(); ++r) {
    for (std::size_t c = 0; c < t.header().size(); ++c) (void)t.number(r, c);
  }
}

}  // namespace

TEST(Regressions, KeptInputsAreAcceptedOrCleanlyRejected) {
  int n = 0;
  n += check_folder(evonav::testing::source("tests/regressions/maze"), load_maze);
  n += check_folder(evonav::testing::source("tests/regressions/genome"), load_genome);
  n += check_folder(evonav::testing::source("tests/regressions/config"), load_config);
  n += check_folder(evonav::testing::source("tests/regressions/checkpoint"), load_checkpoint);
  n += check_folder(evonav::testing::source("tests/regressions/csv"), load_csv);
  EXPECT_GE(n, 3);
}

TEST(Regressions, FuzzCorpusIsValid) {
  // The seeds of the fuzzers are valid files: they load without error.
  for (const auto& e : fs::directory_iterator(evonav::testing::source("tools/fuzz/corpus/maze")))
    EXPECT_NO_THROW(load_maze(e.path().string()));
  for (const auto& e : fs::directory_iterator(evonav::testing::source("tools/fuzz/corpus/genome")))
    EXPECT_NO_THROW(load_genome(e.path().string()));
  for (const auto& e : fs::directory_iterator(evonav::testing::source("tools/fuzz/corpus/checkpoint")))
    EXPECT_NO_THROW(load_checkpoint(e.path().string()));
  for (const auto& e : fs::directory_iterator(evonav::testing::source("tools/fuzz/corpus/csv")))
    EXPECT_NO_THROW(load_csv(e.path().string()));
  const auto cwd = fs::current_path();
  fs::current_path(EVONAV_SOURCE_DIR);  // config corpus names mazes relative to the repo root
  for (const auto& e : fs::directory_iterator(evonav::testing::source("tools/fuzz/corpus/config")))
    EXPECT_NO_THROW(load_config(e.path().string())) << e.path();
  fs::current_path(cwd);
}
