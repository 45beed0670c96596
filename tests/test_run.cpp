// Run folders: the files of DESIGN.md, stop and resume to byte-identical files, refusing to overwrite.
#include "evolution/config_file.hpp"
#include "evolution/evaluate.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/run.hpp"
#include "io/csv.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/lock.hpp"
#include "io/sha256.hpp"

#include "test_util.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

using namespace evonav;
using namespace evonav::evolution;
namespace fs = std::filesystem;
using evonav::testing::input_error;
using evonav::testing::slurp;

namespace {

EvolutionConfig small() {
  EvolutionConfig c;
  c.controller = "cpnc";
  c.population = 8;
  c.groups = 2;
  c.generations_phase1 = 3;
  c.generations_phase2 = 5;
  c.episode.max_steps = 60;
  c.maze_file = evonav::testing::source("mazes/training.json");
  c.maze = mazes::load_maze(c.maze_file);
  return c;
}

std::string fresh_dir(const std::string& name) {
  const auto d = ::testing::TempDir() + "evonav_run_" + name;
  fs::remove_all(d);
  return d;
}

const std::vector<std::string> kFiles = {"config.json",     "generations.csv", "summary.csv",
                                         "population.json", "front.json",      "best_f1.json",
                                         "best_f2.json",    "checkpoint.json", "manifest.json"};

void expect_same_files(const std::string& a, const std::string& b) {
  for (const auto& f : kFiles) {
    ASSERT_TRUE(fs::exists(fs::path(a) / f)) << f;
    EXPECT_EQ(slurp(fs::path(a) / f), slurp(fs::path(b) / f)) << f << " differs";
  }
}

int lines(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

}  // namespace

TEST(Run, WritesTheRunFolder) {
  const auto d = fresh_dir("files");
  ASSERT_TRUE(start_run(d, small()));
  const auto summary = slurp(fs::path(d) / "summary.csv");
  EXPECT_EQ(lines(summary), 1 + 8);  // header + one row per generation
  EXPECT_EQ(summary.substr(0, summary.find('\n')),
            "generation,phase,best_f1,best_f2,s_measure,front_size,mean_f1,mean_f2,reached_fraction,evaluations,"
            "classes_used,classes_used_5pct,dead_prototypes,top_class_share,quantisation_error");
  EXPECT_EQ(lines(slurp(fs::path(d) / "generations.csv")), 1 + 8 + 8 * 8);  // header + initial + offspring
  const auto pop = nlohmann::json::parse(slurp(fs::path(d) / "population.json"));
  EXPECT_EQ(pop["individuals"].size(), 8u);
  EXPECT_EQ(pop["individuals"][0]["origin"]["case"], "cpnc-moop");
  EXPECT_EQ(pop["individuals"][0]["genes"].size(), 163u);
  EXPECT_TRUE(run_complete(d));
  // The stored config reads back as the same config (maze embedded).
  EXPECT_EQ(to_json(load_run_config(d)).dump(), to_json(small()).dump());
}

TEST(Run, SavedBestGenomesReplayTheirRecordedObjectives) {
  for (const bool lamarckian : {true, false}) {
    auto c = small();
    c.params.lamarckian = lamarckian;
    const auto d = fresh_dir(lamarckian ? "replay_lam" : "replay_bald");
    ASSERT_TRUE(start_run(d, c));
    for (const char* f : {"best_f1.json", "best_f2.json"}) {
      const auto g = load_genome((fs::path(d) / f).string());
      engine::EpisodeOptions o;
      o.max_steps = small().episode.max_steps;
      const auto r =
          run_genome(g, small().maze, {}, start_pose(small().maze, g.origin->start), o, scored_after_learning(g));
      EXPECT_EQ(r.f1, g.objectives->f1) << f;
      EXPECT_EQ(r.f2, g.objectives->f2) << f;
    }
  }
}

TEST(Run, StopAndResumeEndsByteIdentical) {
  const auto whole = fresh_dir("whole"), parts = fresh_dir("parts");
  ASSERT_TRUE(start_run(whole, small()));
  int seen = 0;
  RunHooks stop_at_3;
  stop_at_3.on_generation = [&](const Evolution&, const Summary&) { ++seen; };
  stop_at_3.should_stop = [&] { return seen == 3; };
  EXPECT_FALSE(start_run(parts, small(), stop_at_3));
  EXPECT_FALSE(run_complete(parts));
  EXPECT_TRUE(resume_run(parts));
  expect_same_files(whole, parts);
}

TEST(Run, ResumeDropsRowsWrittenAfterTheLastCheckpoint) {
  // A kill between appending a generation's rows and writing its checkpoint leaves extra rows behind.
  const auto whole = fresh_dir("whole2"), crashed = fresh_dir("crashed");
  ASSERT_TRUE(start_run(whole, small()));
  int seen = 0;
  RunHooks stop;
  stop.on_generation = [&](const Evolution&, const Summary&) { ++seen; };
  stop.should_stop = [&] { return seen == 5; };
  EXPECT_FALSE(start_run(crashed, small(), stop));
  std::ofstream(fs::path(crashed) / "generations.csv", std::ios::app) << "6,999,0,0.1,0.2,0,1\n6,1000,0";
  std::ofstream(fs::path(crashed) / "summary.csv", std::ios::app) << "6,2,0.5";
  EXPECT_TRUE(resume_run(crashed));
  expect_same_files(whole, crashed);
}

TEST(Run, OneAndTwoThreadsGiveTheSameBytes) {
  const auto one = fresh_dir("t1"), two = fresh_dir("t2");
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    ASSERT_TRUE(start_run(one, small()));
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    ASSERT_TRUE(start_run(two, small()));
  }
  expect_same_files(one, two);
}

TEST(Run, RefusesToOverwriteOrToResumeNothing) {
  const auto d = fresh_dir("refuse");
  ASSERT_TRUE(start_run(d, small()));
  try {
    start_run(d, small());
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("already holds a run"), std::string::npos) << e.what();
  }
  const auto file = ::testing::TempDir() + "evonav_run_is_a_file";
  std::ofstream(file) << "x";
  EXPECT_THROW(start_run(file, small()), io::InputError);
  EXPECT_THROW(resume_run(fresh_dir("empty")), io::InputError);
  EXPECT_TRUE(resume_run(d));  // a complete run: nothing to do
}

TEST(Run, DamagedCheckpointFieldsAreNamed) {
  const auto d = fresh_dir("damaged_checkpoint");
  RunHooks stop_at_2;
  stop_at_2.should_stop = [n = 0]() mutable { return ++n >= 2; };
  EXPECT_FALSE(start_run(d, small(), stop_at_2));
  const auto path = (fs::path(d) / "checkpoint.json").string();
  const auto good = io::read_json_file(path);
  const auto resume_error = [&](const nlohmann::json& cp) {
    evonav::testing::write_sealed_checkpoint(path, cp);
    try {
      resume_run(d);
    } catch (const io::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto cp = good;
  cp["population"][3]["f1"] = "fast";
  EXPECT_EQ(resume_error(cp), path + ": population[3].f1: expected a number, got string");
  cp = good;
  cp["population"][0].erase("genes");
  EXPECT_EQ(resume_error(cp), path + ": population[0].genes: missing field");
  cp = good;
  cp["population"][1]["clustering"] = {1, 2};
  EXPECT_EQ(resume_error(cp), path + ": population[1].clustering: expected 5 numbers, got 2");
  cp = good;
  cp.erase("evaluations");
  EXPECT_EQ(resume_error(cp), path + ": evaluations: missing field");
  // The intact checkpoint still resumes.
  evonav::testing::write_sealed_checkpoint(path, good);
  EXPECT_TRUE(resume_run(d));
}

TEST(Run, FolderOfAnEarlierVersionResumesInItsOwnFormat) {
  // A run folder written before the clustering columns: ten-column summary.csv, checkpoint members without
  // clustering figures. It resumes, and its new rows keep the ten columns of its header.
  const auto d = fresh_dir("v1_folder");
  RunHooks stop_at_2;
  stop_at_2.checkpoint_seconds = 0;
  stop_at_2.should_stop = [n = 0]() mutable { return ++n >= 2; };
  EXPECT_FALSE(start_run(d, small(), stop_at_2));
  const auto summary = (fs::path(d) / "summary.csv").string();
  std::istringstream in(slurp(summary));
  std::string v1;
  for (std::string line; std::getline(in, line);) {
    std::size_t cut = 0;
    for (int commas = 0; cut < line.size() && commas < 10; ++cut) commas += line[cut] == ',';
    v1 += (cut < line.size() ? line.substr(0, cut - 1) : line) + "\n";
  }
  io::write_file_atomic(summary, v1);
  const auto cp_path = (fs::path(d) / "checkpoint.json").string();
  auto cp = io::read_json_file(cp_path);
  cp["files"]["summary.csv"] = v1.size();
  for (auto& m : cp["population"]) m.erase("clustering");
  evonav::testing::write_sealed_checkpoint(cp_path, cp);
  ASSERT_TRUE(resume_run(d));
  std::istringstream out(slurp(summary));
  int rows = 0;
  for (std::string line; std::getline(out, line); ++rows) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 9) << line;
  }
  EXPECT_EQ(rows, 1 + small().generations());
}

namespace {

// A run stopped after its 3rd generation with a checkpoint of it.
std::string stopped_run(const std::string& name) {
  const auto d = fresh_dir(name);
  RunHooks stop_at_3;
  stop_at_3.checkpoint_seconds = 0;
  stop_at_3.should_stop = [n = 0]() mutable { return ++n >= 3; };
  EXPECT_FALSE(start_run(d, small(), stop_at_3));
  return d;
}

}  // namespace

TEST(Run, AFinishedRunHasAManifestOfEveryFile) {
  const auto d = fresh_dir("manifest");
  ASSERT_TRUE(start_run(d, small()));
  const auto m = io::read_json_file(d + "/manifest.json");
  ASSERT_EQ(m["files"].size(), 7u);
  for (const auto& [name, record] : m["files"].items()) {
    const std::string text = slurp(fs::path(d) / name);
    EXPECT_EQ(record["size"].get<std::size_t>(), text.size()) << name;
    EXPECT_EQ(record["sha256"].get<std::string>(), io::sha256_hex(text)) << name;
  }
  EXPECT_FALSE(fs::exists(d + "/.lock"));  // released with the run
}

TEST(Run, AnEditedCheckpointIsRefusedNamingItsField) {
  const auto d = stopped_run("edited_checkpoint");
  const auto path = d + "/checkpoint.json";
  const auto good = io::read_json_file(path);
  const auto resume_error = [&](const nlohmann::json& cp) {
    evonav::testing::write_sealed_checkpoint(path, cp);
    return input_error([&] { resume_run(d); });
  };
  auto cp = good;
  cp["generation"] = -5;
  EXPECT_EQ(resume_error(cp), path + ": generation: -5 is out of range, allowed [0, 2147483647]");
  cp["generation"] = 1000;
  EXPECT_EQ(resume_error(cp),
            path + ": generation: 1000 is outside 1..7 (the run has 8 generations and is not complete)");
  cp = good;
  cp.erase("files");
  EXPECT_EQ(resume_error(cp), path + ": files: missing field");
  cp = good;
  cp["files"]["summary.csv"]["sha256"] = "abc";
  EXPECT_EQ(resume_error(cp), path + ": files.summary.csv.sha256: expected 64 hex digits");
  cp = good;
  cp["population"].erase(0);
  EXPECT_EQ(resume_error(cp), "checkpoint: population has 7 members, the config says 8");
  cp = good;
  cp["complete"] = true;  // taken at its word, a run without population.json would feed a wrong table
  EXPECT_EQ(resume_error(cp), path + ": generation: 3, but the run is marked complete and has 8 generations");
  cp["generation"] = 8;
  EXPECT_EQ(resume_error(cp), d + "/population.json: missing, but the run is marked complete; remove the run folder to "
                                  "recompute it");
  evonav::testing::write_sealed_checkpoint(path, good);
  EXPECT_TRUE(resume_run(d));
}

TEST(Run, ChangedRowsBeforeTheCheckpointAreNoticed) {
  const auto d = stopped_run("garbled_prefix");
  const auto summary = d + "/summary.csv";
  std::string text = slurp(summary);
  const auto at = text.find('\n') + 3;     // inside the first data row
  text[at] = text[at] == '7' ? '8' : '7';  // same length, other digit
  io::write_file_atomic(summary, text);
  EXPECT_EQ(input_error([&] { resume_run(d); }),
            summary +
                ": does not match its checkpoint (the rows the checkpoint covers were changed); remove the run "
                "folder to recompute it");
  const auto d2 = stopped_run("short_csv");
  const auto gens = d2 + "/generations.csv";
  const auto size = fs::file_size(gens);
  fs::resize_file(gens, size - 10);
  EXPECT_EQ(
      input_error([&] { resume_run(d2); }),
      fmt::format("{}: shorter than its checkpoint says (size {}, expected at least {}); remove the run folder to "
                  "recompute it",
                  gens, size - 10, size));
}

TEST(Run, AFinishedRunIsCheckedAgainstItsManifest) {
  const auto d = fresh_dir("checked");
  ASSERT_TRUE(start_run(d, small()));
  const auto summary = d + "/summary.csv";
  const std::string good = slurp(summary);
  io::write_file_atomic(summary, good.substr(0, good.size() - 60));
  EXPECT_EQ(input_error([&] { resume_run(d); }),
            fmt::format("{}: does not match the run's manifest (size {}, expected {}); remove the run folder to "
                        "recompute it",
                        summary, good.size() - 60, good.size()));
  std::string garbled = good;
  garbled[garbled.size() / 2] = garbled[garbled.size() / 2] == '1' ? '2' : '1';
  io::write_file_atomic(summary, garbled);
  EXPECT_EQ(
      input_error([&] { resume_run(d); }),
      fmt::format("{}: does not match the run's manifest (size {} as expected, but other content); remove the run "
                  "folder to recompute it",
                  summary, good.size()));
  io::write_file_atomic(summary, good);
  fs::remove(d + "/front.json");
  EXPECT_EQ(input_error([&] { resume_run(d); }),
            d + "/front.json: missing (the run's manifest lists it); remove the run folder to recompute it");
}

TEST(Run, AFolderHeldByAnotherProcessIsRefused) {
  const auto d = stopped_run("held");
  const io::FolderLock other(d);  // as another evonav would hold it
  EXPECT_EQ(input_error([&] { resume_run(d); }),
            fmt::format("{}: in use by another evonav process (pid {}); wait for it to end or stop it, then run the "
                        "command again",
                        d, ::getpid()));
}

TEST(Run, ALockLeftByAKilledProcessIsTakenOverWithANote) {
  const auto d = stopped_run("stale_lock");
  std::ofstream(d + "/.lock") << "999999999\n";  // no such pid
  std::string note;
  RunHooks hooks;
  hooks.on_note = [&](const std::string& n) { note = n; };
  EXPECT_TRUE(resume_run(d, hooks));
  EXPECT_EQ(note, "took over " + d + "/.lock left by pid 999999999, which has ended");
  EXPECT_FALSE(fs::exists(d + "/.lock"));
}

TEST(Run, AFinishedRunOfAnEarlierVersionIsCheckedForItsFilesAndRows) {
  // Folders finished before manifests: no manifest.json, a checkpoint with file sizes only.
  const auto d = fresh_dir("legacy_finished");
  ASSERT_TRUE(start_run(d, small()));
  fs::remove(d + "/manifest.json");
  auto cp = io::read_json_file(d + "/checkpoint.json");
  for (auto& [name, record] : cp["files"].items()) record = record["size"];
  io::write_file_atomic(d + "/checkpoint.json", cp.dump() + "\n");
  EXPECT_TRUE(resume_run(d));
  const auto summary = d + "/summary.csv";
  const std::string good = slurp(summary);
  io::write_file_atomic(summary, good.substr(0, good.rfind('\n', good.size() - 2) + 1));  // the last row cut off
  EXPECT_EQ(input_error([&] { resume_run(d); }), summary + ": does not match the run's final checkpoint (size " +
                                                     std::to_string(good.rfind('\n', good.size() - 2) + 1) +
                                                     ", expected " + std::to_string(good.size()) +
                                                     "); remove the run folder to recompute it");
}

TEST(Run, ARemovedManifestDoesNotSwitchVerificationOff) {
  // A folder of this version without its manifest: the final checkpoint's SHA-256s of the CSV files still hold,
  // and the manifest itself is missed.
  const auto d = fresh_dir("manifest_removed");
  ASSERT_TRUE(start_run(d, small()));
  fs::remove(d + "/manifest.json");
  const auto summary = d + "/summary.csv";
  std::string text = slurp(summary);
  text[text.size() - 3] = text[text.size() - 3] == '1' ? '2' : '1';  // same size, other content
  io::write_file_atomic(summary, text);
  EXPECT_EQ(input_error([&] { resume_run(d); }),
            summary + ": does not match the run's final checkpoint (size " + std::to_string(text.size()) +
                ", expected " + std::to_string(text.size()) +
                ", and its recorded SHA-256); remove the run folder to recompute it");
}

TEST(Run, ARemovedManifestOfAnIntactRunIsNamed) {
  const auto d = fresh_dir("manifest_removed_intact");
  ASSERT_TRUE(start_run(d, small()));
  fs::remove(d + "/manifest.json");
  EXPECT_EQ(
      input_error([&] { resume_run(d); }),
      d + "/manifest.json: missing, but the run's checkpoint is of a version that writes one; remove the run folder "
          "to recompute it");
}

TEST(Run, ACompleteFlagOrCheckpointOfTheWrongTypeIsNamed) {
  const auto d = fresh_dir("complete_type");
  ASSERT_TRUE(start_run(d, small()));
  auto cp = io::read_json_file(d + "/checkpoint.json");
  cp["complete"] = 1;
  io::write_file_atomic(d + "/checkpoint.json", cp.dump() + "\n");
  EXPECT_EQ(input_error([&] { run_complete(d); }), d + "/checkpoint.json: complete: expected true or false, got 1");
  EXPECT_EQ(input_error([&] { resume_run(d); }), d + "/checkpoint.json: complete: expected true or false, got 1");
  io::write_file_atomic(d + "/checkpoint.json", "[]\n");
  EXPECT_EQ(input_error([&] { run_complete(d); }), d + "/checkpoint.json: (top level): expected an object, got array");
}

TEST(Run, ABudgetEndsTheRunBeforeTheGenerationThatWouldPassIt) {
  // Population 8: generation 1 asks 16 evaluations (the random population and its offspring), each later one 8. With
  // 45, generations 1..4 make 16, 24, 32, 40, and a fifth would make 48 > 45: four generations, 40 evaluations.
  auto c = small();
  c.budget_evaluations = 45;
  const auto whole = fresh_dir("budget");
  ASSERT_TRUE(start_run(whole, c));
  const auto summary = evonav::io::read_csv(whole + "/summary.csv");
  ASSERT_EQ(summary.rows(), 4u);
  EXPECT_EQ(summary.cell(3, summary.column("evaluations")), "40");
  // A CPNC learns: every evaluation is an Interact #a and #b, two episodes.
  EXPECT_EQ(episodes_per_evaluation(c), 2);
  EXPECT_EQ(summary.cell(3, summary.column("episodes")), "80");
  EXPECT_EQ(lines(slurp(whole + "/generations.csv")) - 1, 40);  // a row per evaluation
  EXPECT_TRUE(run_complete(whole));
  EXPECT_TRUE(resume_run(whole));  // verified as finished, with its four generations
  // The same end in episodes, and stopped and resumed on the way, to the same bytes.
  auto e = small();
  e.budget_episodes = 90;
  const auto parts = fresh_dir("budget-parts");
  int seen = 0;
  RunHooks stop_at_2;
  stop_at_2.on_generation = [&](const Evolution&, const Summary&) { ++seen; };
  stop_at_2.should_stop = [&] { return seen == 2; };
  EXPECT_FALSE(start_run(parts, e, stop_at_2));
  EXPECT_TRUE(resume_run(parts));
  const auto by_episodes = evonav::io::read_csv(parts + "/summary.csv");
  ASSERT_EQ(by_episodes.rows(), 4u);
  EXPECT_EQ(by_episodes.cell(3, by_episodes.column("episodes")), "80");
  const auto whole_e = fresh_dir("budget-episodes");
  ASSERT_TRUE(start_run(whole_e, e));
  expect_same_files(whole_e, parts);
  // Without a budget the columns stay as they were.
  const auto plain = fresh_dir("no-budget");
  ASSERT_TRUE(start_run(plain, small()));
  EXPECT_FALSE(evonav::io::read_csv(plain + "/summary.csv").has_column("episodes"));
}

TEST(Run, ABudgetOutOfRangeIsRefused) {
  const auto message = [](const nlohmann::json& j) {
    return input_error([&] { config_from_json(j, "c.json", small()); });
  };
  EXPECT_NE(message({{"budget_evaluations", 0}})
                .find("c.json: budget_evaluations: 0 is out of range, allowed [1, "
                      "1000000000000]"),
            std::string::npos);
  EXPECT_NE(message({{"budget_episodes", 1000000000000000000LL}}).find("budget_episodes: 1000000000000000000 is out"),
            std::string::npos);
  EXPECT_NE(message({{"budget_evaluations", 1e18}}).find("budget_evaluations: expected an integer"), std::string::npos);
  EXPECT_NE(message({{"budget_evaluations", 15}}).find("less than the first generation's 16 evaluations"),
            std::string::npos);
  EXPECT_NE(message({{"budget_episodes", 31}}).find("less than the first generation's 32 episodes"), std::string::npos);
  EXPECT_EQ(config_from_json({{"budget_evaluations", nullptr}}, "c.json", small()).budget_evaluations, 0);
}

TEST(Run, ASingleObjectiveRunSelectsOnItsObjectiveAndNamesItsChampion) {
  auto c = small();
  c.controller = "ffnc";
  c.mode = Mode::soop;
  c.episode.objectives = {"progress"};
  const auto dir = fresh_dir("soop");
  ASSERT_TRUE(start_run(dir, c));
  // best_progress.json is the member of the last population with the most progress.
  const auto pop = evonav::io::read_json_file(dir + "/population.json").at("individuals");
  double most = -1.0;
  for (const auto& m : pop) most = std::max(most, m.at("objectives").at("progress").get<double>());
  const auto best = load_genome(dir + "/best_progress.json");
  EXPECT_EQ(best.objectives->extra.at("progress"), most);
  EXPECT_EQ(lines(slurp(dir + "/summary.csv")), c.generations() + 1);
  // Without exactly one objective, soop is refused.
  c.episode.objectives = {"f1", "progress"};
  EXPECT_NE(input_error([&] { validate(c, "c.json"); }).find("mode: 'soop' selects on one objective"),
            std::string::npos);
}

TEST(Run, TheFractionOfARunIsItsGenerationsOrItsBudgetWhicheverIsNearerItsEnd) {
  auto c = small();  // 8 generations
  Summary s;
  s.generation = 2;
  s.evaluations = 30;
  EXPECT_DOUBLE_EQ(run_fraction(c, s), 2.0 / 8.0);
  c.budget_evaluations = 40;  // 30 of 40 evaluations: the budget ends the run first
  EXPECT_DOUBLE_EQ(run_fraction(c, s), 0.75);
  c.budget_evaluations = 0;
  c.budget_episodes = 1000;
  s.episodes = 960;  // 96% of the budget at generation 2 of 8
  EXPECT_DOUBLE_EQ(run_fraction(c, s), 0.96);
  s.episodes = 5000;
  EXPECT_DOUBLE_EQ(run_fraction(c, s), 1.0);
}
