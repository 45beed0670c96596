// A run folder is checked before it is trusted: an unfinished checkpoint's digest and its record of config.json,
// every algorithm's state read through checked readers (a missing key, a wrong type, a wrong length, an index out of
// range), a start refused before its first checkpoint leaving nothing behind, and the temporary files of a killed
// write removed by the next command on the folder.
#include "evolution/config_file.hpp"
#include "evolution/run.hpp"
#include "evolution/search/search.hpp"
#include "io/files.hpp"
#include "io/sha256.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using namespace evonav;
using namespace evonav::evolution;
namespace fs = std::filesystem;
using evonav::testing::input_error;
using evonav::testing::slurp;

namespace {

EvolutionConfig small(const std::string& algorithm) {
  EvolutionConfig c;
  c.controller = "ffnc";
  c.algorithm = algorithm;
  c.mode = algorithm == "nsga2" ? Mode::moop : Mode::soop_f2;
  c.population = 8;
  c.groups = 1;
  c.generations_phase1 = 0;
  c.generations_phase2 = 6;
  c.episode.max_steps = 40;
  c.maze_file = evonav::testing::source("mazes/training.json");
  c.maze = mazes::load_maze(c.maze_file);
  return c;
}

std::string fresh_dir(const std::string& name) {
  const auto d = ::testing::TempDir() + "evonav_checkpoint_" + name;
  fs::remove_all(d);
  return d;
}

// A run of `algorithm` stopped after its 2nd generation, with a checkpoint of it, in a folder named for the test.
std::string stopped_run(const std::string& algorithm) {
  const auto d = fresh_dir(std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
                           algorithm);
  RunHooks stop_at_2;
  stop_at_2.checkpoint_seconds = 0;
  stop_at_2.should_stop = [n = 0]() mutable { return ++n >= 2; };
  EXPECT_FALSE(start_run(d, small(algorithm), stop_at_2));
  return d;
}

// The text with the first digit after `key` changed to another digit.
std::string one_digit_changed(std::string text, const std::string& key) {
  auto at = text.find(key);
  EXPECT_NE(at, std::string::npos) << key;
  at = text.find_first_of("0123456789", at + key.size());
  text[at] = text[at] == '7' ? '8' : '7';
  return text;
}

const char* const kAlgorithms[] = {"nsga2", "cmaes", "xnes", "openai_es", "novelty", "map_elites"};

}  // namespace

TEST(Checkpoint, OneChangedDigitOfAnyAlgorithmsStateIsRefusedNamingTheFile) {
  for (const std::string algorithm : kAlgorithms) {
    SCOPED_TRACE(algorithm);
    const auto d = stopped_run(algorithm);
    const auto path = d + "/checkpoint.json";
    const std::string good = slurp(path);
    io::write_file_atomic(path, one_digit_changed(good, algorithm == "nsga2" ? "\"genes\":" : "\"search\":"));
    EXPECT_EQ(input_error([&] { resume_run(d); }),
              path + ": does not match its digest (the file was changed after the run wrote it); remove the run "
                     "folder to recompute it");
    io::write_file_atomic(path, good);  // the intact checkpoint resumes
    EXPECT_TRUE(resume_run(d));
  }
}

TEST(Checkpoint, AnUnfinishedCheckpointWithoutItsDigestIsRefused) {
  const auto d = stopped_run("cmaes");
  const auto path = d + "/checkpoint.json";
  auto cp = io::read_json_file(path);
  cp.erase("digest");
  io::write_file_atomic(path, cp.dump() + "\n");
  EXPECT_EQ(input_error([&] { resume_run(d); }),
            path + ": digest: missing (an unfinished run's checkpoint carries the SHA-256 of its own text); remove "
                   "the run folder to recompute it");
}

TEST(Checkpoint, TheFinalCheckpointKeepsItsFormerBytesWithoutADigest) {
  const auto d = fresh_dir("final");
  ASSERT_TRUE(start_run(d, small("cmaes")));
  const std::string text = slurp(d + "/checkpoint.json");
  EXPECT_EQ(text.find("\"digest\""), std::string::npos);
  EXPECT_EQ(text.find("\"config_sha256\""), std::string::npos);
  EXPECT_EQ(io::check_digest(text, "digest"), io::Seal::absent);
}

TEST(Checkpoint, AnEditedConfigOfAnInterruptedRunIsRefusedNamingIt) {
  const auto d = stopped_run("nsga2");
  const auto config = d + "/config.json";
  const std::string good = slurp(config);
  std::string edited = good;
  const auto at = edited.find("\"max_steps\": 40");
  ASSERT_NE(at, std::string::npos);
  edited.replace(at, 15, "\"max_steps\": 41");
  io::write_file_atomic(config, edited);
  EXPECT_EQ(input_error([&] { resume_run(d); }),
            config + ": changed since the run's last checkpoint (its SHA-256 is not the one " + d +
                "/checkpoint.json records), so a resume would continue under other settings; restore the file, or "
                "remove the run folder to start over");
  io::write_file_atomic(config, good);
  EXPECT_TRUE(resume_run(d));
}

namespace {

// An algorithm after two generations on a 6-gene box (descriptors told for novelty and map_elites).
std::unique_ptr<SearchAlgorithm> told(const std::string& algorithm, bool with_fitness = false) {
  auto c = small(algorithm);
  c.search.set_flag("novelty_fitness", with_fitness);
  const std::vector<controllers::GeneBounds> box(6, {-1.0, 1.0});
  auto s = SearchRegistry::instance().get(algorithm).make(search_setup(c, box, box));
  for (int g = 1; g <= 2; ++g) {
    const auto x = s->ask(g);
    std::vector<double> f;
    std::vector<std::vector<double>> b;
    for (const auto& v : x) {
      f.push_back(-v[0] * v[0]);
      b.push_back({0.5 + 0.4 * v[1], 0.5 + 0.4 * v[2]});
    }
    s->tell(f, b);
  }
  return s;
}

std::string restore_error(const std::string& algorithm, const nlohmann::json& state, bool with_fitness = false) {
  auto s = told(algorithm, with_fitness);
  return input_error([&] { s->restore(state); });
}

}  // namespace

TEST(Checkpoint, EveryKeyOfEveryAlgorithmsStateIsRequired) {
  for (const std::string algorithm : {"cmaes", "xnes", "openai_es", "novelty", "map_elites"}) {
    const auto good = told(algorithm)->state();
    for (const auto& [key, value] : good.items()) {
      SCOPED_TRACE(algorithm + "." + key);
      auto state = good;
      state.erase(key);
      EXPECT_EQ(restore_error(algorithm, state), "checkpoint: search." + key + ": missing field");
    }
  }
}

TEST(Checkpoint, AWrongLengthOrTypeOfAnyArrayIsRefusedNamingTheField) {
  for (const std::string algorithm : {"cmaes", "xnes", "openai_es", "novelty", "map_elites"}) {
    const auto good = told(algorithm)->state();
    for (const auto& [key, value] : good.items()) {
      if (!value.is_array() || value.empty()) continue;
      SCOPED_TRACE(algorithm + "." + key);
      auto longer = good;
      if (value[0].is_array()) {
        longer[key][0].push_back(0.5);  // one number too many in the first row
      } else if (value[0].is_object()) {
        longer[key][0]["genes"].push_back(0.5);  // map_elites' elites
      } else {
        longer[key].push_back(0.5);
      }
      EXPECT_NE(restore_error(algorithm, longer).find("checkpoint: search." + key), std::string::npos)
          << restore_error(algorithm, longer);
      auto typed = good;
      typed[key] = "many";
      EXPECT_NE(restore_error(algorithm, typed).find("checkpoint: search." + key), std::string::npos)
          << restore_error(algorithm, typed);
    }
  }
}

TEST(Checkpoint, TheLengthsOfTheNoveltyAndMapElitesStatesFollowTheSearch) {
  auto novelty = told("novelty")->state();
  novelty["genes"][0].erase(0);  // a row of 5 genes on a 6-gene search
  EXPECT_EQ(restore_error("novelty", novelty), "checkpoint: search.genes[0]: expected 6 numbers, got 5");
  novelty = told("novelty")->state();
  novelty["genes"].erase(0);  // 7 members of a population of 8
  EXPECT_EQ(restore_error("novelty", novelty), "checkpoint: search.genes: expected 8 rows, got 7");
  auto with_fitness = told("novelty", true)->state();
  with_fitness["behaviour"][2] = {0.5};
  EXPECT_EQ(restore_error("novelty", with_fitness, true), "checkpoint: search.behaviour[2]: expected 2 numbers, got 1");
  auto elites = told("map_elites")->state();
  elites["history"][1].erase(3);  // a history row one number short
  EXPECT_EQ(restore_error("map_elites", elites), "checkpoint: search.history[1]: expected 4 numbers, got 3");
  elites = told("map_elites")->state();
  elites["archive"][0]["cell"] = 400;  // past the 20 x 20 grid
  EXPECT_EQ(restore_error("map_elites", elites),
            "checkpoint: search.archive[].cell: 400 is out of range, allowed [0, 399]");
  auto es = told("cmaes")->state();
  es["sigma"] = -0.1;
  EXPECT_NE(restore_error("cmaes", es).find("checkpoint: search.sigma: -0.1 is out of range"), std::string::npos);
}

TEST(Checkpoint, DescriptorsOfTheWrongWidthAreRefusedAndFarOnesLandInTheEdgeCell) {
  for (const std::string algorithm : {"novelty", "map_elites"}) {
    auto s = told(algorithm);
    const auto x = s->ask(3);
    const std::vector<double> f(x.size(), 0.0);
    EXPECT_EQ(input_error([&] { s->tell(f, std::vector<std::vector<double>>(x.size(), {0.5})); }),
              "behaviour[0]: " + algorithm + " needs descriptors of 2 numbers, got 1");
    EXPECT_EQ(input_error([&] { s->tell(f, std::vector<std::vector<double>>(x.size(), {0.5, 0.5, 0.5})); }),
              "behaviour[0]: " + algorithm + " needs descriptors of 2 numbers, got 3");
  }
  // A descriptor of 1e9 is in the last cell of its row, not (after an overflow) in cell 0.
  auto c = small("map_elites");
  const std::vector<controllers::GeneBounds> box(6, {-1.0, 1.0});
  auto s = SearchRegistry::instance().get("map_elites").make(search_setup(c, box, box));
  const auto x = s->ask(1);
  std::vector<double> f(x.size(), 0.0);
  f[0] = 1.0;
  std::vector<std::vector<double>> b(x.size(), {0.0, 0.0});
  b[0] = {1e9, -1e9};
  s->tell(f, b);
  const auto state = s->state();
  bool edge = false;
  for (const auto& e : state["archive"]) edge = edge || (e["cell"] == 19 && e["fitness"] == 1.0);
  EXPECT_TRUE(edge) << state["archive"].dump();
}

TEST(Checkpoint, AStartRefusedBeforeItsFirstCheckpointLeavesNoFolder) {
  // No pose of the training maze is 5 m of path from its target.
  auto c = small("nsga2");
  c.start_poses = StartPoses::random;
  c.start_min_path_cm = 500.0;
  const auto d = fresh_dir("refused");
  const auto error = input_error([&] { start_run(d, c); });
  EXPECT_NE(error.find("no free start that reaches every target from 500 cm of path or more"), std::string::npos)
      << error;
  EXPECT_NE(error.find("start_min_path_cm"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(d));
  // The same command with a setting that suits the maze then runs in that folder.
  EXPECT_TRUE(start_run(d, small("nsga2")));
  // In a folder that was there before, only what the refused start wrote goes.
  const auto kept = fresh_dir("refused_kept");
  fs::create_directories(kept);
  std::ofstream(kept + "/notes.txt") << "mine\n";
  EXPECT_THROW(start_run(kept, c), io::InputError);
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(kept)) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"notes.txt"});
}

TEST(Checkpoint, TheTemporariesOfAKilledWriteAreRemovedByTheNextCommand) {
  const auto d = stopped_run("openai_es");
  // pid 999999999 does not run; this process does.
  std::ofstream(d + "/.front.json.tmp999999999-4") << "{";
  std::ofstream(d + "/.summary.csv.tmp" + std::to_string(::getpid()) + "-0") << "x";
  fs::create_directories(d + "/figures");
  std::ofstream(d + "/figures/.gap.png.tmp999999999-0") << "x";
  std::ofstream(d + "/.tmp999999999-4");  // not a temporary of an atomic write: no name before .tmp
  EXPECT_TRUE(resume_run(d));
  EXPECT_FALSE(fs::exists(d + "/.front.json.tmp999999999-4"));
  EXPECT_FALSE(fs::exists(d + "/figures/.gap.png.tmp999999999-0"));
  EXPECT_TRUE(fs::exists(d + "/.summary.csv.tmp" + std::to_string(::getpid()) + "-0"));
  EXPECT_TRUE(fs::exists(d + "/.tmp999999999-4"));
}
