// Faults a careless or unlucky user meets, end to end through the CLI (issue 13): a second process on the same
// folder, a lock left by a killed one, run files damaged after the run, a dangling link or a read-only folder as
// --out, a quote and $(...) in --out, and SIGTERM while the figures are drawn. Each gets exit 2 (or 143) and one
// message naming the file and what to do; none gives a wrong table.
#include "io/lock.hpp"
#include "io/files.hpp"

#include "test_util.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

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
      {d + "/test", fmt::format("test --genomes {0}/g.json --maze {1} --quiet --out {0}/test", d, source("mazes/testing.json"))},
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
  const std::string args = "experiment --preset tiny --generations 10+2000 --adaptation-runs 0 --no-figures --quiet --out " + d;
  const pid_t first = evonav::testing::spawn(args, err);
  for (int i = 0; i < 20000 && !fs::exists(d + "/runs.csv"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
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
  EXPECT_NE(slurp(err).find(fmt::format("evonav experiment: took over {}/.lock left by pid {}, which has ended", d, first)),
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
  if (std::system(fmt::format("unshare -rm sh -c 'mount --bind {0} {0} && mount -o remount,bind,ro {0}' >/dev/null 2>&1", d)
                      .c_str()) == 0) {
    wrap = fmt::format("unshare -rm sh -c 'mount --bind {0} {0} && mount -o remount,bind,ro {0} && exec \"$0\" \"$@\"' ", d);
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
  expect("evolve --generations 1+1 --out " + d + "/run", fmt::format("evonav: {}/run: cannot create the folder ({})", d, reason));
  fs::permissions(d, fs::perms::owner_all);
  EXPECT_TRUE(fs::is_empty(d));
  fs::remove_all(d);
}

TEST(Faults, AFullDiskIsNamedAndLeavesNoTemporaryFile) {
  // A 100 KB file system of its own (tmpfs in a private mount namespace) fills up during the first runs.
  const auto d = fresh("full");
  fs::create_directories(d);
  if (std::system(fmt::format("unshare -rm sh -c 'mount -t tmpfs -o size=100k tmpfs {}' >/dev/null 2>&1", d).c_str()) != 0) {
    GTEST_SKIP() << "no private mount namespace here (unshare -rm, mount): cannot make a small file system";
  }
  // Inside the namespace, after evonav: exit 99 if any temporary file (.NAME.tmpPID) or lock was left in it.
  const auto r = run_evonav(kTiny + d + "/x", fmt::format("unshare -rm sh -c 'mount -t tmpfs -o size=100k tmpfs {0} || exit 98; "
                                                           "\"$0\" \"$@\"; code=$?; "
                                                           "find {0} -name \".*.tmp*\" -o -name .lock | grep -q . && exit 99; "
                                                           "exit $code' ", d));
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
  for (int i = 0; i < 20000 && !fs::exists(d + "/figures"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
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
