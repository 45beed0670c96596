// `evonav evolve` end to end: SIGKILL at several moments then --resume gives the files of an uninterrupted run;
// SIGINT/SIGTERM stop cleanly; configs and flags; bad input.
#include "io/csv.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <sys/wait.h>

using evonav::testing::run_evonav;
using evonav::testing::slurp;
using evonav::testing::spawn;
namespace fs = std::filesystem;

namespace {

// Checkpoints after every generation, so that the tests can time their kills by the checkpoint's generation.
const std::string kRunArgs =
    "evolve --controller ffnc --mode moop --seed 3 --generations 10+40 --quiet --checkpoint-every 0";

std::string fresh(const std::string& name) {
  const auto d = ::testing::TempDir() + "evonav_cli_" + name;
  fs::remove_all(d);
  return d;
}

int checkpoint_generation(const std::string& dir) {
  try {
    return evonav::io::read_json_file(dir + "/checkpoint.json").at("generation").get<int>();
  } catch (...) {
    return 0;
  }
}

// Waits until the run in `dir` has checkpointed generation >= g (or the process ended); returns false if it ended.
bool wait_for_generation(pid_t pid, const std::string& dir, int g) {
  for (int i = 0; i < 20000; ++i) {
    if (checkpoint_generation(dir) >= g) return true;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  return false;
}

const std::vector<std::string> kFiles = {"config.json", "generations.csv", "summary.csv",  "population.json",
                                         "front.json",  "best_f1.json",    "best_f2.json", "checkpoint.json"};

}  // namespace

TEST(EvolveCli, SigkillAtSeveralMomentsThenResumeMatchesAnUninterruptedRun) {
  const auto ref = fresh("ref");
  ASSERT_EQ(run_evonav(kRunArgs + " --out " + ref).exit_code, 0);
  int killed = 0;
  for (int at : {2, 11, 23, 37, 48}) {
    const auto d = fresh("kill" + std::to_string(at));
    const pid_t pid = spawn(kRunArgs + " --out " + d);
    if (wait_for_generation(pid, d, at)) {
      // Kill at a moment unrelated to generation boundaries: a short, varying delay after the checkpoint.
      std::this_thread::sleep_for(std::chrono::microseconds(300 * at));
      kill(pid, SIGKILL);
      int status = 0;
      waitpid(pid, &status, 0);
      killed += WIFSIGNALED(status) ? 1 : 0;
    }
    const auto r = run_evonav("evolve --resume " + d + " --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const auto& f : kFiles)
      EXPECT_EQ(slurp(fs::path(d) / f), slurp(fs::path(ref) / f)) << f << " after kill at " << at;
  }
  EXPECT_GE(killed, 3) << "the runs finished before they could be killed";
}

TEST(EvolveCli, SigkillWithSparseCheckpointsReplaysToTheSameBytes) {
  // Checkpoints every 20 ms: a kill lands some generations after the last checkpoint, and the resume cuts the CSVs
  // back to it and replays the generations in between.
  const std::string sparse =
      "evolve --controller cpnc --mode moop --seed 3 --generations 10+40 --quiet --checkpoint-every 0.02";
  const auto ref2 = fresh("ref_sparse2");
  ASSERT_EQ(run_evonav(sparse + " --out " + ref2).exit_code, 0);
  const auto d = fresh("sparse");
  const pid_t pid = spawn(sparse + " --out " + d);
  if (wait_for_generation(pid, d, 5)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(15));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
  }
  const int checkpointed = checkpoint_generation(d);
  const auto r = run_evonav("evolve --resume " + d + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& f : kFiles)
    EXPECT_EQ(slurp(fs::path(d) / f), slurp(fs::path(ref2) / f)) << f << " (killed after " << checkpointed << ")";
}

TEST(EvolveCli, SigintAndSigtermStopCleanlyAndSayHowToResume) {
  const auto ref = fresh("ref_sig");
  ASSERT_EQ(run_evonav(kRunArgs + " --out " + ref).exit_code, 0);
  for (int sig : {SIGINT, SIGTERM}) {
    const auto d = fresh("sig" + std::to_string(sig));
    const std::string err = ::testing::TempDir() + "sig_err.txt";
    const std::string cmd = std::string(EVONAV_BINARY) + " " + kRunArgs + " --out " + d + " 2>" + err + " & echo $!";
    FILE* p = popen(cmd.c_str(), "r");
    int pid = 0;
    ASSERT_EQ(fscanf(p, "%d", &pid), 1);
    pclose(p);
    // popen's shell is gone; the evolve process is not our child: poll for its end with kill(pid, 0).
    for (int i = 0; i < 20000 && checkpoint_generation(d) < 5; ++i)
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    kill(pid, sig);
    for (int i = 0; i < 20000 && kill(pid, 0) == 0; ++i) std::this_thread::sleep_for(std::chrono::microseconds(500));
    const auto msg = slurp(err);
    if (checkpoint_generation(d) < 50) {
      EXPECT_NE(msg.find("Resume with: evonav evolve --resume " + d), std::string::npos) << msg;
    }
    ASSERT_EQ(run_evonav("evolve --resume " + d + " --quiet").exit_code, 0);
    for (const auto& f : kFiles) EXPECT_EQ(slurp(fs::path(d) / f), slurp(fs::path(ref) / f)) << f;
  }
}

TEST(EvolveCli, ExitCodeOfAStoppedRunIs128PlusTheSignal) {
  const auto d = fresh("code");
  const pid_t pid = spawn(kRunArgs + " --out " + d);
  ASSERT_TRUE(wait_for_generation(pid, d, 3));
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 143);
}

// Into a log (stderr not a terminal), evolve writes a plain progress line: the first generation at once, then at
// most one every 30 seconds (so a short run writes one), and its summary.
TEST(EvolveCli, WritesAProgressLineIntoALog) {
  const auto d = fresh("progress");
  const auto r = run_evonav("evolve --controller ffnc --mode soop-f1 --generations 2+3 --out " + d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;  // no terminal rewriting in a log
  EXPECT_EQ(r.err.rfind("ffnc-soop-f1 gen 1/5 phase 1 | best F1 ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(" eval/s | ETA "), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(" gen 2/5 "), std::string::npos) << r.err;  // within 30 s of the first
  EXPECT_NE(r.err.find("evonav evolve: ffnc-soop-f1 complete (5 generations in this session"), std::string::npos)
      << r.err;
  // A soop run on another objective shows that objective's best first; the first generation's ETA is not a guess.
  const auto soop = run_evonav(
      "evolve --controller ffnc --mode soop --set 'objectives=[\"progress\"]' --generations 0+2 --population 8 --set "
      "max_steps=30 --out " +
      fresh("progress_soop"));
  ASSERT_EQ(soop.exit_code, 0) << soop.err;
  EXPECT_EQ(soop.err.rfind("ffnc-soop gen 1/2 phase 2 | best progress ", 0), 0u) << soop.err;
  EXPECT_NE(soop.err.find(" | ETA ?\n"), std::string::npos) << soop.err;
  const auto quiet = run_evonav("evolve --controller ffnc --generations 1+1 --quiet --out " + fresh("progress_q"));
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
}

TEST(EvolveCli, ConfigDefaultsAndOverrides) {
  const auto r = run_evonav("config defaults");
  ASSERT_EQ(r.exit_code, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["population"], 56);
  EXPECT_EQ(j["groups"], 4);
  EXPECT_EQ(j["generations_phase1"], 50);
  EXPECT_EQ(j["generations_phase2"], 250);
  EXPECT_EQ(j["crossover_phase1"], 1.0);
  EXPECT_EQ(j["crossover_phase2"], 0.5);
  EXPECT_EQ(j["eta_c"], 20.0);
  EXPECT_EQ(j["max_steps"], 200);
  EXPECT_EQ(j["params"]["kohonen_crossover"], "sbx");
  const std::string cfg = ::testing::TempDir() + "evolve_cfg.json";
  std::ofstream(cfg) << R"({"population": 10, "groups": 2, "generations_phase1": 1, "generations_phase2": 2,
                            "seed": 4, "params": {"tau": 25}})";
  const auto d = fresh("cfg");
  const auto ok = run_evonav("evolve --config " + cfg + " --seed 9 --quiet --out " + d);
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const auto stored = evonav::io::read_json_file(d + "/config.json");
  EXPECT_EQ(stored["population"], 10);
  EXPECT_EQ(stored["seed"], 9);  // the flag wins over the file
  EXPECT_EQ(stored["params"]["tau"], 25.0);
  EXPECT_EQ(stored["params"]["alpha0"], 0.5);  // untouched defaults stay
  EXPECT_TRUE(stored.contains("maze"));
}

struct BadEvolve {
  const char* name;
  std::string args;
  std::string expect;
};
void PrintTo(const BadEvolve& b, std::ostream* os) { *os << b.name; }

class EvolveRejects : public ::testing::TestWithParam<BadEvolve> {};

TEST_P(EvolveRejects, WithExitCode2) {
  const auto r = run_evonav(GetParam().args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(GetParam().expect), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, EvolveRejects,
    ::testing::Values(
        BadEvolve{"no_out", "evolve --seed 1", "--out RUN"},
        BadEvolve{"bad_mode", "evolve --mode best --out /tmp/evonav_x",
                  "mode: 'best' is unknown (allowed: moop, soop-f1, soop-f2, soop)"},
        BadEvolve{"bad_kind", "evolve --controller som --out /tmp/evonav_x", "unknown controller kind 'som'"},
        BadEvolve{"bad_generations", "evolve --generations 30x --out /tmp/evonav_x",
                  "'30x' is not a non-negative integer"},
        BadEvolve{"bad_set", "evolve --set population --out /tmp/evonav_x", "--set 'population': expected KEY=VALUE"},
        BadEvolve{"set_typo", "evolve --set populaton=4 --out /tmp/evonav_x",
                  "populaton: unknown field (did you mean 'population'?)"},
        BadEvolve{"set_nested_typo", "evolve --set params.neuron=4 --out /tmp/evonav_x",
                  "params.neuron: unknown field (did you mean 'neurons'?)"},
        BadEvolve{"set_range", "evolve --population 1 --out /tmp/evonav_x", "population: 1 is out of range"},
        BadEvolve{"resume_and_set", "evolve --resume /tmp/evonav_x --set seed=3", "--resume takes"},
        BadEvolve{"zero_generations", "evolve --generations 0+0 --out /tmp/evonav_x", "at least one"},
        BadEvolve{"threads", "evolve --threads -1 --out /tmp/evonav_x", "--threads -1"},
        BadEvolve{"resume_and_seed", "evolve --resume /tmp/evonav_x --seed 3", "--resume takes"},
        BadEvolve{"resume_nothing", "evolve --resume /nonexistent/run", "holds no run"},
        BadEvolve{"missing_config", "evolve --config /nonexistent.json --out /tmp/evonav_x", "cannot open"},
        BadEvolve{"missing_maze", "evolve --maze /nonexistent.json --out /tmp/evonav_x", "cannot open"},
        BadEvolve{"unknown_preset", "evolve --preset paper --out /tmp/evonav_x",
                  "--preset paper: allowed generalist (the generalist experiment's run)"},
        BadEvolve{"resume_and_preset", "evolve --resume /tmp/evonav_x --preset generalist", "--resume takes"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(EvolveCli, ThePresetGeneralistIsTheExperimentsRunAndTheFlagsOverrideIt) {
  // Two generations of 56 x 8 episodes; the preset's search, objective, fresh mazes and validation, the flags' kind.
  const auto d = fresh("preset_generalist");
  const auto r = run_evonav("evolve --preset generalist --controller ffnc --set budget_episodes=896 --quiet --out " + d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto stored = nlohmann::json::parse(slurp(d + "/config.json"));
  EXPECT_EQ(stored["controller"], "ffnc");
  EXPECT_EQ(stored["algorithm"], "cmaes");
  EXPECT_EQ(stored["mode"], "soop");
  EXPECT_EQ(stored["objectives"], nlohmann::json({"progress"}));
  EXPECT_EQ(stored["budget_episodes"], 896);
  EXPECT_EQ(stored["maze_schedule"], "fresh");
  EXPECT_EQ(stored["fresh_mazes"].size(), 2u);
  // Warm-started from the kind's bundled student, as the experiment's runs.
  const std::string from = stored["initial_genome"]["from"];
  EXPECT_TRUE(from.ends_with("mazes/students/study-3-ffnc.json")) << from;
  EXPECT_TRUE(fs::exists(d + "/best_progress.json"));
  EXPECT_EQ(evonav::io::read_csv(d + "/summary.csv").rows(), 2u);
  // --set initial_genome=null starts it cold.
  const auto cold = fresh("preset_generalist_cold");
  const auto rc = run_evonav("evolve --preset generalist --controller ffnc --set budget_episodes=448 "
                             "--set initial_genome=null --quiet --out " + cold);
  ASSERT_EQ(rc.exit_code, 0) << rc.err;
  EXPECT_FALSE(nlohmann::json::parse(slurp(cold + "/config.json")).contains("initial_genome"));
}

TEST(EvolveCli, SettingsFromFlagsAndSetByDottedPath) {
  const auto d = fresh("set");
  const auto r = run_evonav(
      "evolve --controller ffnc --generations 3 --population 16 --neurons 5 --set "
      "robot.ir_range=4 --set mode=soop-f1 --set params.alpha0=0.25 --quiet --out " +
      d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto c = evonav::io::read_json_file(d + "/config.json");
  EXPECT_EQ(c["generations_phase1"], 50);  // a single number: phase 2 only, phase 1 as configured
  EXPECT_EQ(c["generations_phase2"], 3);
  EXPECT_EQ(c["population"], 16);
  EXPECT_EQ(c["params"]["neurons"], 5);
  EXPECT_EQ(c["params"]["alpha0"], 0.25);
  EXPECT_EQ(c["robot"]["ir_range"], 4.0);
  EXPECT_EQ(c["mode"], "soop-f1");  // a value that is not JSON is a string
  // --set comes after --config: it wins over the file.
  const std::string cfg = ::testing::TempDir() + "evolve_set_cfg.json";
  std::ofstream(cfg) << R"({"population": 10, "groups": 2, "generations_phase1": 1, "generations_phase2": 1})";
  const auto e = fresh("set-cfg");
  ASSERT_EQ(run_evonav("evolve --config " + cfg + " --set population=12 --quiet --out " + e).exit_code, 0);
  EXPECT_EQ(evonav::io::read_json_file(e + "/config.json")["population"], 12);
  // A refused --set leaves no run folder.
  const auto bad = fresh("set-bad");
  EXPECT_EQ(run_evonav("evolve --set robot.ir_rangee=4 --out " + bad).exit_code, 2);
  EXPECT_FALSE(fs::exists(bad));
}

TEST(EvolveCli, BadConfigFieldsAreNamed) {
  const std::string cfg = ::testing::TempDir() + "evolve_bad_cfg.json";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"populaton": 10})", "populaton: unknown field"},
      {R"({"population": 1})", "population: 1 is out of range"},
      {R"({"population": 10, "groups": 6})", "groups: 6 groups of a population of 10"},
      {R"({"eta_c": -1})", "eta_c: -1 is out of range"},
      {R"({"starts": "some"})", "starts: 'some' is unknown"},
      {R"({"params": {"kohonen_crossover": "mix"}})", "params.kohonen_crossover"},
      {R"({"max_steps": 2.5})", "max_steps: expected an integer"},
      {R"([1, 2])", "expected a JSON object"},
  };
  for (const auto& [text, expect] : cases) {
    std::ofstream(cfg) << text;
    const auto d = fresh("badcfg");
    const auto r = run_evonav("evolve --config " + cfg + " --out " + d);
    EXPECT_EQ(r.exit_code, 2) << text;
    EXPECT_NE(r.err.find(expect), std::string::npos) << text << " -> " << r.err;
    EXPECT_FALSE(fs::exists(d)) << "a refused config left a run folder behind";
  }
}

TEST(EvolveCli, SeveralMazesFillTrainingMazesAndValidationDrawsTheGap) {
  const std::string training = evonav::testing::source("mazes/training.json");
  const std::string cross = evonav::testing::source("mazes/suite/cross.json");
  const auto two = fresh("two_mazes");
  const std::string base = "evolve --controller ffnc --generations 1+2 --quiet --threads 2";
  ASSERT_EQ(run_evonav(base + " --maze " + training + " --maze " + cross + " --out " + two).exit_code, 0);
  const auto config = nlohmann::json::parse(slurp(two + "/config.json"));
  ASSERT_EQ(config["training_mazes"]["mazes"].size(), 2u);
  EXPECT_EQ(config["training_mazes"]["mazes"][1]["path"], cross);
  EXPECT_EQ(config["mazes_per_evaluation"], 0);
  EXPECT_EQ(config["maze_schedule"], "fixed");
  EXPECT_EQ(config["aggregate"], "mean");
  // One --maze keeps maze_file and none of the new fields.
  const auto one = fresh("one_maze");
  ASSERT_EQ(run_evonav(base + " --maze " + training + " --out " + one).exit_code, 0);
  EXPECT_FALSE(nlohmann::json::parse(slurp(one + "/config.json")).contains("training_mazes"));
  // Validation on the other maze: validation.csv and figures/gap.csv.
  const auto validated = fresh("validated");
  const auto cfg_dir = fresh("validated_config");
  fs::create_directories(cfg_dir);
  const auto cfg = cfg_dir + "/c.json";
  evonav::io::write_file_atomic(
      cfg, nlohmann::json{{"maze_file", training}, {"validation_mazes", {cross}}, {"validation_every", 1}}.dump());
  ASSERT_EQ(run_evonav(base + " --config " + cfg + " --out " + validated).exit_code, 0);
  EXPECT_TRUE(fs::exists(validated + "/validation.csv"));
  const auto gap = slurp(validated + "/figures/gap.csv");
  EXPECT_EQ(std::count(gap.begin(), gap.end(), '\n'), 1 + 3);  // header + generations 1, 2, 3
}
