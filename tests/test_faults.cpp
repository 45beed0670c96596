// Faults a careless or unlucky user meets, end to end through the CLI: a second process on the same
// folder, a lock left by a killed one, run files damaged after the run, a dangling link or a read-only folder as
// --out, a quote and $(...) in --out, and SIGTERM while the figures are drawn. Each gets exit 2 (or 143) and one
// message naming the file and what to do; none gives a wrong table.
#include "io/csv.hpp"
#include "io/files.hpp"
#include "io/lock.hpp"

#include "test_util.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

using evonav::testing::run_evonav;
using evonav::testing::slurp;
using evonav::testing::source;
namespace fs = std::filesystem;
namespace io = evonav::io;

namespace {

std::string fresh(const std::string& name) {
  const auto d = ::testing::TempDir() + "evonav_faults_" + name + "_" + std::to_string(::getpid());
  fs::remove_all(d);
  return d;
}

const std::string kTiny = "experiment --preset tiny --no-figures --quiet --out ";

std::string held_message(const std::string& folder) {
  return fmt::format("{}: in use by another evonav process (pid {})", folder, ::getpid());
}

int wait_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(Faults, AHeldFolderIsRefusedByEveryCommandThatWritesIntoIt) {
  const auto d = fresh("held");
  fs::create_directories(d);
  // A genome and a stopped run to work on.
  ASSERT_EQ(run_evonav(fmt::format("genome random --kind ffnc --seed 3 --out {}/g.json", d)).exit_code, 0);
  const auto run = d + "/run";
  ASSERT_EQ(run_evonav(fmt::format("evolve --generations 2+2 --quiet --out {}", run)).exit_code, 0);
  const auto plan = d + "/plan.json";
  std::ofstream(plan) << R"({"name": "p", "preset": "tiny", "variants": [{"label": "literal", "override": {}}]})";
  const std::vector<std::pair<std::string, std::string>> commands = {
      {d + "/exp", kTiny + d + "/exp"},
      {d + "/study", fmt::format("study --plan {} --quiet --out {}/study", plan, d)},
      {d + "/test",
       fmt::format("test --genomes {0}/g.json --maze {1} --quiet --out {0}/test", d, source("mazes/testing.json"))},
      {d + "/new-run", fmt::format("evolve --generations 1+1 --out {}/new-run", d)},
      {run, fmt::format("evolve --resume {}", run)},
  };
  for (const auto& [folder, args] : commands) {
    const io::FolderLock other(folder);  // held as by another evonav
    const auto before = slurp(folder + "/summary.csv");
    const auto r = run_evonav(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(held_message(folder)), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(slurp(folder + "/summary.csv"), before);
  }
  fs::remove_all(d);
}

TEST(Faults, TwoExperimentsRacingOnOneFolder) {
  const auto d = fresh("race");
  const auto err = d + "-first.txt";
  const std::string args =
      "experiment --preset tiny --generations 10+2000 --adaptation-runs 0 --no-figures --quiet --out " + d;
  const pid_t first = evonav::testing::spawn(args, err);
  for (int i = 0; i < 20000 && !fs::exists(d + "/runs.csv"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_TRUE(fs::exists(d + "/.lock"));
  const auto second = run_evonav(args);
  EXPECT_EQ(second.exit_code, 2) << second.err;
  EXPECT_NE(second.err.find(fmt::format("{}: in use by another evonav process (pid {})", d, first)), std::string::npos)
      << second.err;
  // The first is killed outright: its lock file stays, and the next run takes it over with a note.
  ::kill(first, SIGKILL);
  wait_exit(first);
  ASSERT_TRUE(fs::exists(d + "/.lock"));
  const pid_t third = evonav::testing::spawn(args, err);
  for (int i = 0; i < 20000; ++i) {
    if (slurp(err).find("took over") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ::kill(third, SIGTERM);
  EXPECT_EQ(wait_exit(third), 143);
  EXPECT_NE(
      slurp(err).find(fmt::format("evonav experiment: took over {}/.lock left by pid {}, which has ended", d, first)),
      std::string::npos)
      << slurp(err);
  EXPECT_FALSE(fs::exists(d + "/.lock"));  // released at the clean stop
  fs::remove_all(d);
  fs::remove(err);
}

TEST(Faults, ADamagedFinishedRunStopsTheExperimentInsteadOfAWrongTable) {
  const auto d = fresh("damaged");
  ASSERT_EQ(run_evonav(kTiny + d).exit_code, 0);
  const auto table = slurp(d + "/tables/table1.csv");
  const auto summary = d + "/runs/cpnc-soop-f1/run-01/summary.csv";
  const std::string good = slurp(summary);
  ASSERT_GT(good.size(), 60u);
  const auto refused = [&](const std::string& expect) {
    fs::remove(d + "/report.md");
    const auto r = run_evonav(kTiny + d);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err, "evonav: " + summary + ": " + expect + "; remove the run folder to recompute it\n");
    EXPECT_FALSE(fs::exists(d + "/report.md"));
  };
  io::write_file_atomic(summary, good.substr(0, good.size() - 60));
  refused(fmt::format("does not match the run's manifest (size {}, expected {})", good.size() - 60, good.size()));
  io::write_file_atomic(summary, good + good.substr(good.find('\n') + 1));  // rows appended
  refused(fmt::format("does not match the run's manifest (size {}, expected {})", 2 * good.size() - good.find('\n') - 1,
                      good.size()));
  std::string garbled = good;
  garbled[good.size() - 5] = garbled[good.size() - 5] == '3' ? '4' : '3';  // same length
  io::write_file_atomic(summary, garbled);
  refused(fmt::format("does not match the run's manifest (size {} as expected, but other content)", good.size()));
  // As the message says: without the run folder it is recomputed, to the same table.
  fs::remove_all(fs::path(summary).parent_path());
  ASSERT_EQ(run_evonav(kTiny + d).exit_code, 0);
  EXPECT_EQ(slurp(d + "/tables/table1.csv"), table);
  fs::remove_all(d);
}

TEST(Faults, ADanglingLinkAsOutIsNamed) {
  const auto d = fresh("dangling");
  fs::create_directories(d);
  fs::create_symlink(d + "/gone", d + "/out");
  for (const std::string& args : {kTiny + d + "/out", "evolve --generations 1+1 --out " + d + "/out"}) {
    const auto r = run_evonav(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err, fmt::format("evonav: {0}/out: is a symbolic link to a missing target ({0}/gone)\n", d));
    EXPECT_FALSE(fs::exists(d + "/gone"));
  }
  fs::remove_all(d);
}

TEST(Faults, AReadOnlyFolderIsNamedWithTheOsReason) {
  // Root ignores permissions, so the folder is made read-only by a read-only bind mount in a private mount
  // namespace (unshare); without one, a non-root user gets a folder without write permission.
  const auto d = fresh("readonly");
  fs::create_directories(d);
  std::string wrap;
  if (std::system(
          fmt::format("unshare -rm sh -c 'mount --bind {0} {0} && mount -o remount,bind,ro {0}' >/dev/null 2>&1", d)
              .c_str()) == 0) {
    wrap = fmt::format(
        "unshare -rm sh -c 'mount --bind {0} {0} && mount -o remount,bind,ro {0} && exec \"$0\" \"$@\"' ", d);
  } else if (::geteuid() != 0) {
    fs::permissions(d, fs::perms::owner_read | fs::perms::owner_exec);
  } else {
    GTEST_SKIP() << "running as root without a private mount namespace (unshare -rm, mount): no way to make a "
                    "read-only folder here";
  }
  const auto expect = [&](const std::string& args, const std::string& message) {
    // run_evonav puts the binary after `wrap`; unshare runs it as $0.
    const auto r = run_evonav(args, wrap.empty() ? "" : wrap.substr(0, wrap.size() - 1));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  };
  const std::string reason = wrap.empty() ? "Permission denied" : "Read-only file system";
  expect(kTiny + d + "/exp", fmt::format("evonav: {}/exp: cannot create the folder ({})", d, reason));
  expect(kTiny + d, fmt::format("evonav: {}/.lock: cannot create the lock file ({})", d, reason));
  expect("evolve --generations 1+1 --out " + d + "/run",
         fmt::format("evonav: {}/run: cannot create the folder ({})", d, reason));
  fs::permissions(d, fs::perms::owner_all);
  EXPECT_TRUE(fs::is_empty(d));
  fs::remove_all(d);
}

TEST(Faults, AFullDiskIsNamedAndLeavesNoTemporaryFile) {
  // A 100 KB file system of its own (tmpfs in a private mount namespace) fills up during the first runs.
  const auto d = fresh("full");
  fs::create_directories(d);
  if (std::system(fmt::format("unshare -rm sh -c 'mount -t tmpfs -o size=100k tmpfs {}' >/dev/null 2>&1", d).c_str()) !=
      0) {
    GTEST_SKIP() << "no private mount namespace here (unshare -rm, mount): cannot make a small file system";
  }
  // Inside the namespace, after evonav: exit 99 if any temporary file (.NAME.tmpPID) or lock was left in it.
  const auto r =
      run_evonav(kTiny + d + "/x", fmt::format("unshare -rm sh -c 'mount -t tmpfs -o size=100k tmpfs {0} || exit 98; "
                                               "\"$0\" \"$@\"; code=$?; "
                                               "find {0} -name \".*.tmp*\" -o -name .lock | grep -q . && exit 99; "
                                               "exit $code' ",
                                               d));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("write failed (No space left on device)"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  fs::remove_all(d);
}

TEST(Faults, AQuoteAndACommandSubstitutionInOutAreOnlyAFolderName) {
  const auto base = fresh("hostile");
  fs::create_directories(base);
  // No spaces (the test's spawn splits on them); ${IFS} is a space to a shell.
  const std::string out = base + "/x'$(touch${IFS}pwned2)';touch${IFS}pwned;'";
  const pid_t pid = evonav::testing::spawn("experiment --preset tiny --adaptation-runs 0 --quiet --out " + out);
  ASSERT_EQ(wait_exit(pid), 0);
  EXPECT_TRUE(fs::exists(out + "/report.md"));
  const std::string report = slurp(out + "/report.md");
  if (fs::exists("/usr/bin/gnuplot")) {
    EXPECT_TRUE(fs::exists(out + "/figures/fig13-moop-s-measure.png"));
    EXPECT_EQ(report.find("not drawn"), std::string::npos);
  }
  for (const auto& where : {fs::current_path(), fs::path(base), fs::path(out), fs::path(out) / "figures"}) {
    EXPECT_FALSE(fs::exists(where / "pwned")) << where;
    EXPECT_FALSE(fs::exists(where / "pwned2")) << where;
  }
  fs::remove_all(base);
}

TEST(Faults, SigtermWhileTheFiguresAreDrawnStopsWithoutAReport) {
  const auto d = fresh("sigterm");
  const auto err = d + "-err.txt";
  ASSERT_EQ(run_evonav(kTiny + d).exit_code, 0);  // the runs are done; what is left is analysis and figures
  fs::remove(d + "/report.md");
  const std::string args = "experiment --preset tiny --quiet --out " + d;
  const pid_t pid = evonav::testing::spawn(args, err);
  for (int i = 0; i < 20000 && !fs::exists(d + "/figures"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ::kill(pid, SIGTERM);
  const int code = wait_exit(pid);
  if (code == 0) GTEST_SKIP() << "the figures were done before the signal";
  EXPECT_EQ(code, 143);
  EXPECT_NE(slurp(err).find("evonav experiment: analysis interrupted by SIGTERM; every finished run is kept. Run the "
                            "same command (same --out) to finish."),
            std::string::npos)
      << slurp(err);
  EXPECT_FALSE(fs::exists(d + "/report.md"));
  EXPECT_FALSE(fs::exists(d + "/.lock"));
  ASSERT_EQ(run_evonav(args).exit_code, 0);
  EXPECT_TRUE(fs::exists(d + "/report.md"));
  fs::remove_all(d);
  fs::remove(err);
}

// ---- an error in one parallel run, run identity, validation before writing, links ----

namespace {

// A small experiment of one case whose runs are long enough to be computing when another run's error is found.
const std::string kOneCase =
    "experiment --preset tiny --runs 6 --generations 2+40 --adaptation-runs 0 --no-figures "
    "--no-suite --threads 2 --quiet --config ";

std::string one_case_config(const std::string& d) {
  const auto path = d + "-config.json";
  io::write_file_atomic(
      path, R"({"controllers": ["cpnc"], "modes": ["soop-f1"], "run": {"population": 16, "max_steps": 400}})");
  return path;
}

bool marked_complete(const std::string& run) {
  return fs::exists(run + "/checkpoint.json") &&
         slurp(run + "/checkpoint.json").find("\"complete\":true") != std::string::npos;
}

// The files of a run folder (its lock aside).
std::map<std::string, std::string> run_files(const std::string& run) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(run)) {
    if (e.path().filename() != ".lock") files[e.path().filename().string()] = slurp(e.path().string());
  }
  return files;
}

}  // namespace

TEST(Faults, AFailedRunBesideComputingOnesStopsThemUncompletedAndNeverCrashes) {
  // A damaged finished run is found while others compute. Before, TBB cancelled the other runs' evaluation batches
  // with the failed loop, and a run read its unrun evaluations as default results: SIGSEGV in the crossover, or a
  // wrong run marked complete. Now each time: exit 2 naming the damaged run, and every run marked complete is the
  // uninterrupted one; removing the damaged run as the message says gives the reference table.
  const auto ref = fresh("parallel_ref");
  const auto config = one_case_config(ref);
  ASSERT_EQ(run_evonav(kOneCase + config + " --out " + ref).exit_code, 0);
  std::map<int, std::map<std::string, std::string>> want;
  for (int k = 1; k <= 6; ++k) want[k] = run_files(fmt::format("{}/runs/cpnc-soop-f1/run-{:02}", ref, k));
  const auto table = slurp(ref + "/tables/table1.csv");
  const auto d = fresh("parallel");
  unsigned bits = 0x2545F491u;
  for (int attempt = 0; attempt < 50; ++attempt) {
    fs::remove_all(d);
    fs::copy(ref, d, fs::copy_options::recursive);
    const int damaged = attempt % 6 + 1;
    for (int k = 1; k <= 6; ++k) {
      bits = bits * 1103515245u + 12345u;
      if (k != damaged && (bits >> 16) % 3 != 0) fs::remove_all(fmt::format("{}/runs/cpnc-soop-f1/run-{:02}", d, k));
    }
    const auto summary = fmt::format("{}/runs/cpnc-soop-f1/run-{:02}/summary.csv", d, damaged);
    fs::resize_file(summary, fs::file_size(summary) - 30);
    const auto r = run_evonav(kOneCase + config + " --out " + d);
    ASSERT_EQ(r.exit_code, 2) << "attempt " << attempt << ": " << r.err;
    EXPECT_EQ(r.err.rfind("evonav: " + summary + ": does not match the run's manifest", 0), 0u) << r.err;
    for (int k = 1; k <= 6; ++k) {
      const auto run = fmt::format("{}/runs/cpnc-soop-f1/run-{:02}", d, k);
      if (k == damaged || !fs::exists(run) || !marked_complete(run)) continue;
      EXPECT_TRUE(run_files(run) == want[k]) << "attempt " << attempt << ": " << run << " is complete but differs";
    }
    if (attempt % 10 == 0) {
      fs::remove_all(fs::path(summary).parent_path());
      const auto again = run_evonav(kOneCase + config + " --out " + d);
      ASSERT_EQ(again.exit_code, 0) << again.err;
      EXPECT_EQ(slurp(d + "/tables/table1.csv"), table) << "attempt " << attempt;
    }
  }
  fs::remove_all(d);
  fs::remove_all(ref);
  fs::remove(config);
}

TEST(Faults, ARunFolderReplacedByAnotherRunOrALinkIsRefusedNamingBoth) {
  const auto d = fresh("identity");
  ASSERT_EQ(run_evonav(kTiny + d).exit_code, 0);
  const auto table = slurp(d + "/tables/table1.csv");
  const auto one = d + "/runs/cpnc-soop-f1/run-01", two = d + "/runs/cpnc-soop-f1/run-02";
  const auto runs = evonav::io::read_csv(d + "/runs.csv");  // training runs first: cpnc-soop-f1 #1, #2
  const std::string seed1 = runs.cell(0, runs.column("seed")), seed2 = runs.cell(1, runs.column("seed"));
  ASSERT_EQ(runs.cell(1, runs.column("dir")), "runs/cpnc-soop-f1/run-02");
  // A copy of run 2 where run 1 was.
  fs::rename(one, d + "/run-01.kept");
  fs::copy(two, one, fs::copy_options::recursive);
  auto r = run_evonav(kTiny + d);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(one + ": holds a run of seed " + seed2), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("but cpnc-soop-f1 #1 is the run of seed " + seed1), std::string::npos) << r.err;
  // A link to run 2 where run 1 was.
  fs::remove_all(one);
  fs::create_directory_symlink("run-02", one);
  r = run_evonav(kTiny + d);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, "evonav: " + one +
                       ": is a symbolic link (to run-02), which evonav does not make here; remove it to "
                       "compute the run in its own folder\n");
  // A link where evonav makes a case folder.
  fs::remove(one);
  fs::rename(d + "/run-01.kept", one);
  fs::rename(d + "/runs/ffnc-moop", d + "/ffnc-moop.kept");
  fs::create_directory_symlink(d + "/ffnc-moop.kept", d + "/runs/ffnc-moop");
  r = run_evonav(kTiny + d);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(d + "/runs/ffnc-moop: is a symbolic link"), std::string::npos) << r.err;
  fs::remove(d + "/runs/ffnc-moop");
  fs::rename(d + "/ffnc-moop.kept", d + "/runs/ffnc-moop");
  ASSERT_EQ(run_evonav(kTiny + d).exit_code, 0);
  EXPECT_EQ(slurp(d + "/tables/table1.csv"), table);
  fs::remove_all(d);
}

TEST(Faults, AStudyRunReplacedByAnotherIsRefused) {
  const auto d = fresh("study_identity");
  const auto plan = d + "-plan.json";
  io::write_file_atomic(plan, R"({"preset": "tiny", "runs": 1, "adaptation": false,
    "variants": [{"label": "a", "override": {"controllers": ["ffnc"], "modes": ["soop-f1", "soop-f2"]}}]})");
  ASSERT_EQ(run_evonav("study --quiet --plan " + plan + " --out " + d).exit_code, 0);
  std::vector<fs::path> runs;
  for (const auto& e : fs::directory_iterator(d + "/runs")) runs.push_back(e.path());
  ASSERT_EQ(runs.size(), 2u);
  fs::remove_all(runs[0]);
  fs::copy(runs[1], runs[0], fs::copy_options::recursive);
  const auto r = run_evonav("study --quiet --plan " + plan + " --out " + d);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(runs[0].string() + ": holds a run of seed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(config hash " + runs[1].filename().string() + ")"), std::string::npos) << r.err;
  fs::remove_all(d);
  fs::remove(plan);
}

TEST(Faults, BadExperimentsAndPlansAreRefusedBeforeAnythingIsWritten) {
  const auto d = fresh("validate");
  const auto config = d + "-config.json";
  const auto refused = [&](const std::string& json, const std::string& expect, const std::string& extra = "") {
    io::write_file_atomic(config, json);
    const auto r = run_evonav("experiment --preset tiny --no-figures --quiet --threads 2 " + extra + "--config " +
                              config + " --out " + d);
    EXPECT_EQ(r.exit_code, 2) << json << ": " << r.err;
    EXPECT_NE(r.err.find(expect), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d)) << json;
  };
  refused(R"({"controllers": ["ffnc", "ffnc"]})", "controllers: 'ffnc' is listed twice");
  refused(R"({"modes": ["moop", "moop"]})", "modes: 'moop' is listed twice");
  refused(R"({"controllers": ["ffnc"]})", "adaptation_controller: 'cpnc' is not among the trained controllers (ffnc)");
  refused(R"({"adaptation_controller": "bogus"})", "adaptation_controller: 'bogus' is not among the trained");
  refused(R"({"modes": ["soop-f1"]})", "adaptation_modes: 'soop-f2' is not among the trained modes");
  refused(R"({"controllers": []})", "controllers: expected at least one");
  // A plan's overrides of the wrong type, beside a training maze.
  const auto plan = d + "-plan.json";
  for (const std::string bad : {"5", "[1]", "\"x\"", "true"}) {
    io::write_file_atomic(plan, R"({"preset": "tiny", "runs": 1, "variants": [{"label": "v", "override": {"run": )" +
                                    bad + R"(}, "training_maze": ")" + source("mazes/training.json") + R"("}]})");
    const auto r = run_evonav("study --quiet --plan " + plan + " --out " + d);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("variants[0].override: run: expected an object"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d));
  }
  io::write_file_atomic(plan, R"({"preset": "tiny", "runs": 1, "variants": [{"label": "v", "training_maze": ""}]})");
  auto r = run_evonav("study --quiet --plan " + plan + " --out " + d);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("variants[0].training_maze: an empty path (expected a file path)"), std::string::npos) << r.err;
  // A variant changed under an existing study: refused before plan.json is written or a run is computed.
  io::write_file_atomic(plan, R"({"preset": "tiny", "runs": 1, "adaptation": false,
    "variants": [{"label": "v", "override": {"controllers": ["ffnc"], "modes": ["soop-f1"]}}]})");
  ASSERT_EQ(run_evonav("study --quiet --plan " + plan + " --out " + d).exit_code, 0);
  const auto plan_json = slurp(d + "/plan.json");
  io::write_file_atomic(plan, R"({"preset": "tiny", "runs": 1, "adaptation": false,
    "variants": [{"label": "v",
                  "override": {"controllers": ["ffnc"], "modes": ["soop-f1"], "run": {"population": 10}}}]})");
  r = run_evonav("study --quiet --plan " + plan + " --out " + d);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("the variant's settings changed"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(d + "/plan.json"), plan_json);
  EXPECT_EQ(std::distance(fs::directory_iterator(d + "/runs"), fs::directory_iterator{}), 1);
  fs::remove_all(d);
  fs::remove(plan);
  fs::remove(config);
}

TEST(Faults, ALockLinkOutsideOutIsRefusedAndItsTargetKept) {
  const auto d = fresh("lock_link");
  const auto outside = d + "-outside.txt";
  io::write_file_atomic(outside, "precious\n");
  fs::create_directories(d);
  fs::create_symlink(outside, d + "/.lock");
  const auto r = run_evonav(kTiny + d);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(d + "/.lock: is a symbolic link"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(outside), "precious\n");
  // A dangling link as a run's lock creates nothing where it points.
  fs::remove(d + "/.lock");
  fs::create_directories(d + "/runs/cpnc-soop-f1/run-01");
  fs::create_symlink(d + "-nowhere", d + "/runs/cpnc-soop-f1/run-01/.lock");
  const auto again = run_evonav(kTiny + d);
  EXPECT_EQ(again.exit_code, 2) << again.err;
  EXPECT_FALSE(fs::exists(fs::symlink_status(d + "-nowhere")));
  fs::remove_all(d);
  fs::remove(outside);
}

TEST(Faults, NamesWithCommasQuotesAndLineBreaksStayInTheirCsvCells) {
  const auto d = fresh("csv_names");
  fs::create_directories(d + "/genomes");
  const auto genome = d + "/genomes/with,comma.json";
  ASSERT_EQ(run_evonav("genome random --kind ffnc --seed 3 --out '" + genome + "'").exit_code, 0);
  auto j = evonav::io::read_json_file(genome);
  j["origin"] = {{"run", "r\"1\""}, {"case", "label, with comma\nand a line break"}, {"seed", 1}};
  io::write_file_atomic(genome, j.dump());
  const auto out = d + "/out";
  const auto r = run_evonav("test --genomes '" + genome + "' --maze " + source("mazes/training.json") +
                            " --steps 20 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto trials = evonav::io::read_csv(out + "/trials.csv");
  ASSERT_EQ(trials.rows(), 4u);  // the training maze's four starts
  for (std::size_t i = 0; i < trials.rows(); ++i) {
    EXPECT_EQ(trials.cell(i, trials.column("genome")), genome);
    EXPECT_EQ(trials.cell(i, trials.column("case")), "label, with comma\nand a line break");
    EXPECT_EQ(trials.cell(i, trials.column("run")), "r\"1\"");
    EXPECT_EQ(trials.cell(i, trials.column("start")), std::to_string(i));
  }
  const auto summary = evonav::io::read_csv(out + "/summary.csv");
  ASSERT_EQ(summary.rows(), 1u);
  EXPECT_EQ(summary.cell(0, summary.column("case")), "label, with comma\nand a line break");
  EXPECT_EQ(summary.number(0, summary.column("trials")), 4.0);
  fs::remove_all(d);
}

TEST(Faults, TheTemporariesOfAKilledWriteInOutAreRemovedByTheNextCommand) {
  // As a kill during `test`'s writes leaves them: one in OUT, one in OUT/figures. pid 999999999 does not run.
  const auto d = fresh("stale_temporaries");
  fs::create_directories(d + "/figures");
  std::ofstream(d + "/.summary.md.tmp999999999-3") << "# half";
  std::ofstream(d + "/figures/.reach-vs-path.png.tmp999999999-0") << "";
  const auto r = run_evonav("test --baseline bug --maze " + source("mazes/testing.json") + " --quiet --out " + d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(d + "/.summary.md.tmp999999999-3"));
  EXPECT_FALSE(fs::exists(d + "/figures/.reach-vs-path.png.tmp999999999-0"));
  EXPECT_TRUE(fs::exists(d + "/summary.md"));
}
