// The scheduler across processes. In process: the packing of run folders, and a job of threads that
// talk through an in-memory transport, whose run folders equal those of the local scheduler. Through mpirun (when
// OpenMPI and libevonav_mpi.so are there, as the set-up script makes sure): a job of 3 processes writes the same
// experiment folder as one process, also after SIGTERM or a killed worker and a relaunch with another N; a rank of
// another build is refused.
#include "evolution/config_file.hpp"
#include "evolution/random.hpp"
#include "evolution/run.hpp"
#include "evolution/search/search.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "mazes/maze.hpp"
#include "study/experiment.hpp"
#include "study/mpi/mpi_scheduler.hpp"
#include "study/mpi/wire.hpp"

#include "test_util.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>
#include <chrono>
#include <csignal>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <regex>
#include <thread>

using namespace evonav;
using evonav::testing::run_evonav;
using evonav::testing::slurp;
namespace fs = std::filesystem;

namespace {

// Ranks as threads: one queue of messages per rank.
class Mailboxes {
 public:
  explicit Mailboxes(int n) : boxes_(n) {}
  void post(int to, study::Message m) {
    std::lock_guard lock(mu_);
    boxes_[to].push_back(std::move(m));
  }
  std::optional<study::Message> take(int rank) {
    std::lock_guard lock(mu_);
    if (boxes_[rank].empty()) return std::nullopt;
    auto m = std::move(boxes_[rank].front());
    boxes_[rank].pop_front();
    return m;
  }
  int size() const { return static_cast<int>(boxes_.size()); }

 private:
  std::mutex mu_;
  std::vector<std::deque<study::Message>> boxes_;
};

class ThreadTransport final : public study::Transport {
 public:
  ThreadTransport(Mailboxes& m, int rank) : m_(m), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override { return m_.size(); }
  int ranks_on_node() const override { return m_.size(); }
  void send(int to, int tag, const std::string& bytes) override { m_.post(to, {rank_, tag, bytes}); }
  std::optional<study::Message> receive() override { return m_.take(rank_); }

 private:
  Mailboxes& m_;
  int rank_;
};

std::string fresh(const std::string& name) {
  const auto d = ::testing::TempDir() + "evonav_cluster_" + name + "_" + std::to_string(::getpid());
  fs::remove_all(d);
  return d;
}

// Every file under `dir` (relative path -> bytes); report.md without its wall-time and command lines.
std::map<std::string, std::string> tree(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const auto rel = fs::relative(e.path(), dir).string();
    std::string text = slurp(e.path().string());
    if (rel == "report.md" || rel == "report.html") {
      text = std::regex_replace(text, std::regex("wall time [0-9.]+ s"), "wall time");
      text = std::regex_replace(text, std::regex("Command: `[^`]*`"), "Command");
      text = std::regex_replace(text, std::regex("Command: <code>[^<]*</code>"), "Command");
    }
    files[rel] = text;
  }
  return files;
}

void expect_same_tree(const std::string& a, const std::string& b) {
  const auto ta = tree(a), tb = tree(b);
  EXPECT_EQ(ta.size(), tb.size());
  for (const auto& [rel, text] : ta) {
    const auto it = tb.find(rel);
    if (it == tb.end()) {
      ADD_FAILURE() << rel << " is missing in " << b;
    } else {
      EXPECT_TRUE(it->second == text) << rel << " differs";
    }
  }
}

bool mpi_available() {
  return std::system("command -v mpirun >/dev/null 2>&1") == 0 &&
         fs::exists(fs::path(EVONAV_BINARY).parent_path().parent_path() / "study" / "libevonav_mpi.so");
}

const std::string kMpirun = "mpirun --allow-run-as-root --oversubscribe --mca btl self,vader";

std::string mpirun(int n) { return fmt::format("{} -np {}", kMpirun, n); }

// The reference: the tiny experiment in one plain process.
const std::string& reference() {
  static const std::string d = [] {
    const auto dir = fresh("reference");
    const auto r = run_evonav("experiment --preset tiny --generations 10+600 --no-figures --quiet --out " + dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return dir;
  }();
  return d;
}

const std::string kJob = "experiment --preset tiny --generations 10+600 --no-figures --quiet --out ";

int wait_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Runs `mpirun -np n evonav args` in the background (stderr to err); returns mpirun's pid.
pid_t spawn_mpirun(int n, const std::string& args, const std::string& err) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string cmd = fmt::format("exec {} {} {} 2>{}", mpirun(n), EVONAV_BINARY, args, err);
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

// The pid of rank `rank` of a running job whose command line holds `marker`, or 0.
pid_t rank_pid(const std::string& marker, int rank) {
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string env = slurp((e.path() / "environ").string());
    const std::string cmd = slurp((e.path() / "cmdline").string());
    if (cmd.find(marker) == std::string::npos || cmd.rfind("mpirun", 0) == 0) continue;
    if (env.find(fmt::format("OMPI_COMM_WORLD_RANK={}", rank) + '\0') != std::string::npos) {
      return static_cast<pid_t>(std::stoi(e.path().filename().string()));
    }
  }
  return 0;
}

}  // namespace

TEST(Cluster, FoldersPackAndUnpack) {
  const std::map<std::string, std::string> files = {
      {"a.csv", "x,y\n1,2\n"}, {"empty", ""}, {"bytes", std::string("\0\n7\n", 4)}};
  EXPECT_EQ(study::unpack_files(study::pack_files(files)), files);
  EXPECT_THROW(study::unpack_files("a.csv\n99\nshort"), io::InputError);
  EXPECT_THROW(study::unpack_files("a.csv\nx\n"), io::InputError);
}

TEST(Cluster, AJobOfThreadsWritesTheRunFoldersOfTheLocalScheduler) {
  auto c = study::experiment_preset("tiny");
  c.run.maze_file = evonav::testing::source("mazes/training.json");
  c.run.maze = mazes::load_maze(c.run.maze_file, c.run.robot.radius);
  const auto local = fresh("local"), job = fresh("job");
  ASSERT_TRUE(study::run_runs(study::training_runs(c, local), "training", {}));
  Mailboxes boxes(3);
  std::vector<std::thread> workers;
  for (int r = 1; r < 3; ++r) {
    workers.emplace_back([&boxes, r] {
      ThreadTransport t(boxes, r);
      EXPECT_EQ(study::serve_units(t, "build A", [] { return false; }), 0);
    });
  }
  ThreadTransport t0(boxes, 0);
  study::greet_workers(t0, "build A");
  int progress = 0;
  study::ExperimentHooks hooks;
  hooks.on_progress = [&](const study::ExperimentProgress& p) {
    progress = std::max(progress, p.done);
    EXPECT_EQ(p.total, 12);
  };
  bool complete = false;
  try {
    complete = study::run_runs_on_cluster(t0, study::training_runs(c, job), "training", hooks, 1);
    // A second pass finds every run finished (and verifies it) without sending anything.
    complete = complete && study::run_runs_on_cluster(t0, study::training_runs(c, job), "training", {}, 1);
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what();
  }
  EXPECT_TRUE(complete);
  study::dismiss_workers(t0);
  for (auto& w : workers) w.join();
  EXPECT_EQ(progress, 12);
  expect_same_tree(local, job);
}

TEST(Cluster, AFailedUnitStopsTheOthersUncompletedAndIsNamed) {
  // One finished run damaged, the others to compute: the error is rethrown once the local run has stopped at a
  // generation boundary, and every run marked complete is the reference's.
  auto c = study::experiment_preset("tiny");
  c.run.maze_file = evonav::testing::source("mazes/training.json");
  c.run.maze = mazes::load_maze(c.run.maze_file, c.run.robot.radius);
  c.run.generations_phase2 = 300;
  const auto local = fresh("fail_local"), job = fresh("fail_job");
  ASSERT_TRUE(study::run_runs(study::training_runs(c, local), "training", {}));
  fs::copy(local, job, fs::copy_options::recursive);
  const auto refs = study::training_runs(c, job);
  for (std::size_t i = 0; i + 1 < refs.size(); ++i) fs::remove_all(refs[i].dir);
  const auto summary = refs.back().dir + "/summary.csv";
  fs::resize_file(summary, fs::file_size(summary) - 30);
  Mailboxes boxes(2);
  std::thread worker([&boxes] {
    ThreadTransport t(boxes, 1);
    EXPECT_EQ(study::serve_units(t, "build A", [] { return false; }), 0);
  });
  ThreadTransport t0(boxes, 0);
  study::greet_workers(t0, "build A");
  // The damaged run comes second in the queue: whichever of rank 0's thread and the worker takes the first run
  // computes it, the other takes the damaged one and fails, and the first is stopped while it computes. (First in
  // the queue, the damaged run could fail before any run had started, leaving none to stop.)
  std::vector<study::RunRef> order{refs.front(), refs.back()};
  order.insert(order.end(), refs.begin() + 1, refs.end() - 1);
  try {
    study::run_runs_on_cluster(t0, order, "training", {}, 1);
    ADD_FAILURE() << "the damaged run was accepted";
  } catch (const io::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(summary + ": does not match the run's manifest", 0), 0u) << e.what();
  }
  study::dismiss_workers(t0);
  worker.join();
  int stopped = 0;
  for (std::size_t i = 0; i + 1 < refs.size(); ++i) {
    if (!fs::exists(refs[i].dir + "/checkpoint.json")) continue;
    if (!evolution::run_complete(refs[i].dir)) {
      ++stopped;  // stopped at a generation with its checkpoint, not complete
      continue;
    }
    expect_same_tree(study::training_runs(c, local)[i].dir, refs[i].dir);
  }
  EXPECT_GE(stopped, 1);  // the unit the worker was computing came back stopped
  // The stopped runs resume to the reference's bytes once the damaged run is removed.
  fs::remove_all(refs.back().dir);
  ASSERT_TRUE(study::run_runs(refs, "training", {}));
  expect_same_tree(local, job);
}

TEST(Cluster, ATrialBlockBeforeItsJobIsAnErrorNotACrash) {
  Mailboxes boxes(2);
  std::thread worker([&boxes] {
    ThreadTransport t(boxes, 1);
    study::serve_units(t, "build A", [] { return false; });
  });
  ThreadTransport t0(boxes, 0);
  t0.send(1, 9, R"({"first": 0, "count": 1})");  // a trial block, with no trial job before it
  std::optional<study::Message> m;
  while (!(m = t0.receive())) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(m->tag, 10);
  EXPECT_NE(m->bytes.find("rank 1: a trial block arrived before its trial job"), std::string::npos) << m->bytes;
  study::dismiss_workers(t0);
  worker.join();
}

TEST(Cluster, ARankOfAnotherBuildIsRefused) {
  Mailboxes boxes(2);
  std::thread worker([&boxes] {
    ThreadTransport t(boxes, 1);
    EXPECT_EQ(study::serve_units(t, "build B", [] { return false; }), 2);
  });
  ThreadTransport t0(boxes, 0);
  try {
    study::greet_workers(t0, "build A");
    ADD_FAILURE() << "the other build was accepted";
  } catch (const io::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "rank 1 runs another evonav build (build B) than rank 0 (build A); byte-identical "
              "results need the same binary and maths library on every node");
  }
  worker.join();
}

TEST(Cluster, ThreadsOfARankShareItsMachine) {
  EXPECT_EQ(study::threads_of_rank(3, 2), 3);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  cpu_set_t all, one;
  ASSERT_EQ(::sched_getaffinity(0, sizeof all, &all), 0);
  if (CPU_COUNT(&all) == cores) {
    EXPECT_EQ(study::threads_of_rank(0, 1), cores);
    EXPECT_EQ(study::threads_of_rank(0, 1000), 1);
  }
  // Bound to one core (as mpirun binds a rank), a rank takes that core only.
  CPU_ZERO(&one);
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (CPU_ISSET(c, &all)) {
      CPU_SET(c, &one);
      break;
    }
  }
  ASSERT_EQ(::sched_setaffinity(0, sizeof one, &one), 0);
  const int bound = study::threads_of_rank(0, 1);
  ASSERT_EQ(::sched_setaffinity(0, sizeof all, &all), 0);
  EXPECT_EQ(bound, cores > 1 ? 1 : cores);
}

TEST(ClusterMpi, ThreeProcessesWriteTheFolderOfOne) {
  if (!mpi_available()) GTEST_SKIP() << "no mpirun or no libevonav_mpi.so (apt-get install libopenmpi-dev openmpi-bin)";
  for (const int n : {1, 3}) {
    const auto d = fresh(fmt::format("np{}", n));
    const auto r = run_evonav(kJob + d, mpirun(n));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    expect_same_tree(reference(), d);
    fs::remove_all(d);
  }
}

TEST(ClusterMpi, TestTrialsInBlocksEqualThoseOfOneProcess) {
  if (!mpi_available()) GTEST_SKIP() << "no mpirun or no libevonav_mpi.so";
  const std::string args = fmt::format("test --genomes {} --maze {} {} --quiet --out ", reference(),
                                       evonav::testing::source("mazes/testing.json"),
                                       evonav::testing::source("mazes/suite/l-corridor.json"));
  const auto one = fresh("test1"), three = fresh("test3");
  ASSERT_EQ(run_evonav(args + one).exit_code, 0);
  const auto r = run_evonav(args + three, mpirun(3));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_tree(one, three);
  EXPECT_GT(tree(one).at("trials.csv").size(), 1000u);
  fs::remove_all(one);
  fs::remove_all(three);
}

TEST(ClusterMpi, EverySearchAlgorithmWritesTheFolderOfOneProcess) {
  if (!mpi_available()) GTEST_SKIP() << "no mpirun or no libevonav_mpi.so";
  // A study with a variant per algorithm of the registry: its runs spread over 3 ranks equal those of one process.
  nlohmann::json plan = {{"name", "algorithms"}, {"preset", "tiny"},   {"runs", 1},
                         {"seed", 3},            {"adaptation", false}, {"figures", false}};
  plan["base"] = {{"modes", {"soop-f2"}},
                  {"controllers", {"ffnc", "cpnc"}},
                  {"run", {{"generations_phase1", 0}, {"generations_phase2", 4}, {"population", 12}, {"groups", 1}}}};
  for (const auto& name : evonav::evolution::SearchRegistry::instance().names())
    plan["variants"].push_back({{"label", name}, {"override", {{"run", {{"algorithm", name}}}}}});
  const auto file = fresh("algorithms") + ".json";
  evonav::io::write_file_atomic(file, plan.dump());
  const auto one = fresh("algorithms1"), three = fresh("algorithms3");
  const auto r1 = run_evonav(fmt::format("study --plan {} --quiet --out {}", file, one));
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const auto r3 = run_evonav(fmt::format("study --plan {} --quiet --out {}", file, three), mpirun(3));
  ASSERT_EQ(r3.exit_code, 0) << r3.err;
  expect_same_tree(one, three);
  for (const auto& name : evonav::evolution::SearchRegistry::instance().names())
    EXPECT_TRUE(fs::exists(fs::path(one) / "variants" / name)) << name;
  fs::remove_all(one);
  fs::remove_all(three);
}

TEST(ClusterMpi, AFreshMazeStudyWritesTheFolderOfOneProcessWithAColdOrAWarmMazeCache) {
  if (!mpi_available()) GTEST_SKIP() << "no mpirun or no libevonav_mpi.so";
  // Runs on fresh training mazes, spread over 3 ranks that share one maze cache (cold, then warm, then another cold
  // one), equal those of one process with a cache of its own.
  nlohmann::json plan = {{"name", "fresh"}, {"preset", "tiny"},   {"runs", 2},
                         {"seed", 5},       {"adaptation", false}, {"figures", false}};
  plan["base"] = {{"modes", {"soop-f2"}},
                  {"controllers", {"ffnc"}},
                  {"run",
                   {{"generations_phase1", 0}, {"generations_phase2", 3}, {"population", 8}, {"groups", 1},
                    {"max_steps", 60}, {"maze_schedule", "fresh"}, {"mazes_per_evaluation", 2},
                    {"fresh_mazes", {{{"family", "grid"}, {"params", {{"cell", 12}}}, {"seeds", {100, 999}}}}}}}};
  plan["variants"] = {{{"label", "fresh"}, {"override", nlohmann::json::object()}}};
  const auto file = fresh("fresh_plan") + ".json";
  evonav::io::write_file_atomic(file, plan.dump());
  const auto cache = [](const std::string& d) { return fmt::format("EVONAV_CACHE_DIR={} ", d); };
  const auto shared = fresh("fresh_cache_shared"), own = fresh("fresh_cache_own"), other = fresh("fresh_cache_other");
  const auto one = fresh("fresh1");
  const auto r1 = run_evonav(fmt::format("study --plan {} --quiet --out {}", file, one), cache(own));
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  for (const auto& [label, dir] : {std::pair{"cold", shared}, std::pair{"warm", shared}, std::pair{"other", other}}) {
    const auto three = fresh(std::string("fresh3_") + label);
    const auto r3 = run_evonav(fmt::format("study --plan {} --quiet --out {}", file, three),
                               cache(dir) + mpirun(3) + " -x EVONAV_CACHE_DIR");
    ASSERT_EQ(r3.exit_code, 0) << label << ": " << r3.err;
    expect_same_tree(one, three);
    fs::remove_all(three);
  }
  EXPECT_TRUE(fs::exists(fs::path(shared) / "mazes")) << "the ranks wrote no maze to their cache";
  for (const auto& d : {one, shared, own, other, file}) fs::remove_all(d);
}

TEST(ClusterMpi, AStoppedJobContinuesWithAnotherNumberOfProcesses) {
  if (!mpi_available()) GTEST_SKIP() << "no mpirun or no libevonav_mpi.so";
  const auto d = fresh("stopped"), err = d + ".err";
  const pid_t job = spawn_mpirun(3, kJob + d, err);
  for (int i = 0; i < 30000 && !fs::exists(d + "/runs/cpnc-soop-f1/run-01/checkpoint.json"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  // SIGTERM to every rank, as a cluster's scheduler stops a job (scancel signals all its tasks): whether mpirun
  // forwards a signal it receives to the ranks differs between installations.
  for (int rank = 0; rank < 3; ++rank) {
    if (const pid_t pid = rank_pid(d, rank)) ::kill(pid, SIGTERM);
  }
  const int code = wait_exit(job);
  if (code == 0) GTEST_SKIP() << "the job finished before the signal";
  // The signal lands during the runs, or on a fast machine after them, in the analysis: either stage stops the job
  // with its message, and the next launch must finish it to the same bytes.
  const auto message = slurp(err);
  EXPECT_TRUE(message.find("runs interrupted by SIGTERM") != std::string::npos ||
              message.find("analysis interrupted by SIGTERM") != std::string::npos)
      << message;
  const auto r = run_evonav(kJob + d, mpirun(2));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_tree(reference(), d);
  fs::remove_all(d);
  fs::remove(err);
}

TEST(ClusterMpi, AKilledWorkerEndsTheJobAndTheNextLaunchCompletes) {
  if (!mpi_available()) GTEST_SKIP() << "no mpirun or no libevonav_mpi.so";
  const auto d = fresh("killed"), err = d + ".err";
  const pid_t job = spawn_mpirun(3, kJob + d, err);
  pid_t worker = 0;
  for (int i = 0; i < 30000 && (worker = rank_pid(d, 1)) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_NE(worker, 0);
  for (int i = 0; i < 30000 && !fs::exists(d + "/runs.csv"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ::kill(worker, SIGKILL);
  const int code = wait_exit(job);
  if (code == 0) GTEST_SKIP() << "the job finished before the kill";
  const auto r = run_evonav(kJob + d, mpirun(3));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_tree(reference(), d);
  fs::remove_all(d);
  fs::remove(err);
}

TEST(ClusterMpi, ARankRunningAnotherBinaryIsRefused) {
  if (!mpi_available()) GTEST_SKIP() << "no mpirun or no libevonav_mpi.so";
  const auto d = fresh("mismatch");
  fs::create_directories(d);
  const auto other = d + "/evonav-other";
  fs::copy_file(EVONAV_BINARY, other);
  std::ofstream(other, std::ios::app) << "another build";  // an ELF binary ignores trailing bytes: it still runs
  fs::permissions(other, fs::perms::owner_all);
  // The copy finds the MPI library through the environment (it is not in the build tree).
  const auto library = fs::path(EVONAV_BINARY).parent_path().parent_path() / "study" / "libevonav_mpi.so";
  const std::string cmd = fmt::format(
      "EVONAV_MPI_LIBRARY={} {} -x EVONAV_MPI_LIBRARY -np 1 {} {}{}/out : -x EVONAV_MPI_LIBRARY -np 1 {} {}{}/out",
      library.string(), kMpirun, EVONAV_BINARY, kJob, d, other, kJob, d);
  const int status = std::system((cmd + " 2>" + d + "/err.txt").c_str());
  EXPECT_NE(status, 0);
  const std::string err = slurp(d + "/err.txt");
  EXPECT_NE(err.find("evonav: rank 1 runs another evonav build"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(d + "/out"));
  fs::remove_all(d);
}

TEST(ClusterMpi, WithoutItsMpiLibraryEvonavSaysSoUnderMpirun) {
  if (!mpi_available()) GTEST_SKIP() << "no mpirun or no libevonav_mpi.so";
  // A copy of the binary away from the build tree finds no libevonav_mpi.so, as a build without MPI has none.
  const auto d = fresh("nompi");
  fs::create_directories(d);
  fs::copy_file(EVONAV_BINARY, d + "/evonav");
  const int status =
      std::system(fmt::format("{} -np 2 {}/evonav {}{}/out 2>{}/err.txt", kMpirun, d, kJob, d, d).c_str());
  EXPECT_NE(status, 0);
  const std::string err = slurp(d + "/err.txt");
  EXPECT_NE(err.find("evonav: started by mpirun with 2 processes, but this evonav was built without MPI"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(d + "/out"));
  // Without mpirun the same binary runs as ever.
  EXPECT_EQ(std::system(fmt::format("{}/evonav --version >/dev/null", d).c_str()), 0);
  fs::remove_all(d);
}

TEST(ClusterMpi, OtherCommandsRunWithoutMpirunOnly) {
  if (!mpi_available()) GTEST_SKIP() << "no mpirun or no libevonav_mpi.so";
  const auto r = run_evonav("sense --maze " + evonav::testing::source("mazes/testing.json") + " --start 0", mpirun(2));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("under mpirun only 'experiment', 'study' and 'test' spread their work"), std::string::npos)
      << r.err;
}

TEST(MpiScheduler, ATrialJobOfTheOodMeasureCarriesEachGenomesRunConfig) {
  // The OOD reference of a run's genome replays its run's episodes, so a worker reads the run's config.json too.
  const auto dir = ::testing::TempDir() + "evonav_wire_run";
  std::filesystem::create_directories(dir);
  auto c = std::make_shared<evolution::EvolutionConfig>();
  c->maze = mazes::load_maze(evonav::testing::source("mazes/training.json"));
  c->seed = 17;
  io::write_file_atomic(dir + "/config.json", evolution::to_json(*c).dump());
  auto rng = evolution::stream(2, "wire");
  const trials::TrialGenome g{"front.json#0", evolution::random_genome("ffnc", {}, rng), c, dir + "/config.json"};
  const std::vector<trials::TrialMaze> mazes{{"m", c->maze, {0}, std::nullopt}};
  trials::TrialOptions o;
  o.ood = true;
  const auto job = study::trial_job_of(study::trial_job_message({g}, mazes, o, 1));
  ASSERT_EQ(job.genomes.size(), 1u);
  ASSERT_TRUE(job.genomes[0].run);
  EXPECT_EQ(job.genomes[0].run_file, dir + "/config.json");
  EXPECT_EQ(evolution::config_hash(*job.genomes[0].run), evolution::config_hash(*c));
  // Without the OOD measure the run is not needed, and the message stays as it was.
  o.ood = false;
  EXPECT_FALSE(study::trial_job_of(study::trial_job_message({g}, mazes, o, 1)).genomes[0].run);
}
