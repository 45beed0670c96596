#include "study/mpi/mpi_scheduler.hpp"

#include "evolution/config_file.hpp"
#include "evolution/genome_file.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/lock.hpp"

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <nlohmann/json.hpp>

#include <sched.h>
#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <deque>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

namespace evonav::study {

namespace fs = std::filesystem;
using io::InputError;

namespace {

enum Tag : int {
  kHello = 1,
  kReady = 2,
  kMismatch = 3,
  kUnit = 4,
  kResult = 5,
  kQuit = 6,
  kBye = 7,
  kTrialJob = 8,
  kTrialBlock = 9,
  kTrialResult = 10,
  kStop = 11
};

// A message that has arrived, or nullopt after a 2 ms nap.
std::optional<Message> poll(Transport& t) {
  auto m = t.receive();
  if (!m) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  return m;
}

// The next message for this process.
Message next_message(Transport& t) {
  while (true) {
    if (auto m = poll(t)) return std::move(*m);
  }
}

// A worker's answer to one unit: the run computed in a private temporary folder, then its files.
std::string compute_unit(const Transport& t, const std::string& message, const std::function<bool()>& should_stop) {
  auto files = unpack_files(message);
  const auto head = io::parse_json(files.at("@unit"), "unit message");
  files.erase("@unit");
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                    threads_of_rank(head.at("threads").get<int>(), t.ranks_on_node()));
  const auto dir = fs::temp_directory_path() / fmt::format("evonav-unit-{}-rank{}", ::getpid(), t.rank());
  fs::remove_all(dir);
  fs::create_directories(dir);
  nlohmann::json answer;
  try {
    write_files(dir.string(), files);
    RunRef r;
    r.dir = dir.string();
    r.config = evolution::config_from_json(head.at("config"), "unit config");
    evolution::RunHooks rh;
    rh.should_stop = should_stop;
    rh.log_evaluations = head.at("log_evaluations").get<bool>();
    answer["complete"] = run_one(r, rh);
    files = folder_files(dir.string());
  } catch (const InputError& e) {
    answer["error"] = e.what();
    files.clear();
  }
  fs::remove_all(dir);
  files["@result"] = answer.dump();
  return pack_files(files);
}

}  // namespace

int threads_of_rank(int threads, int ranks_on_node) {
  if (threads > 0) return threads;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // A launcher that binds the process (mpirun binds each rank to a core when it starts at most 2) has chosen
  // its cores already.
  cpu_set_t allowed;
  if (::sched_getaffinity(0, sizeof allowed, &allowed) == 0 && CPU_COUNT(&allowed) < cores) {
    return std::max(1, CPU_COUNT(&allowed));
  }
  return std::max(1, cores / std::max(1, ranks_on_node));
}

void greet_workers(Transport& t, const std::string& identity) {
  for (int r = 1; r < t.size(); ++r) t.send(r, kHello, identity);
  std::string mismatch;
  for (int answers = 1; answers < t.size(); ++answers) {
    const auto m = next_message(t);
    if (m.tag == kMismatch && mismatch.empty()) {
      mismatch = fmt::format(
          "rank {} runs another evonav build ({}) than rank 0 ({}); byte-identical results need the "
          "same binary and maths library on every node",
          m.from, m.bytes, identity);
    }
  }
  if (!mismatch.empty()) {
    dismiss_workers(t);
    throw InputError(mismatch);
  }
}

namespace {

// Rank 0's side of a job: items handed out one at a time to a thread of rank 0 and to every worker rank, a worker's
// next item sent when its result is back, until none is left, the job is stopped or an item failed. After an error
// no new item goes out and the items out are asked to stop at their next check (kStop); their results are still
// taken (a stopped run's checkpoint is written), then the first error is thrown.
class Schedule {
 public:
  Schedule(Transport& t, std::function<bool()> should_stop) : t_(t), should_stop_(std::move(should_stop)) {}

  std::mutex mu;  // guards the callers' state that the local thread shares with the loop, and `stopped`
  bool stopped = false;
  std::atomic<bool> failed{false};
  // Records the first error (takes the lock).
  void fail(const std::string& what) {
    std::lock_guard lock(mu);
    if (error_.empty()) error_ = what;
    failed = true;
  }
  // What the local thread polls between generations or trials.
  bool should_stop() const { return failed || (should_stop_ && should_stop_()); }

  // take: the next item under the lock, or none; here: computes one on rank 0; send: hands one to a worker
  // (false: it needed no worker); receive: a worker's result for its item. Each may throw.
  template <class Item>
  void run(const std::function<std::optional<Item>()>& take, const std::function<void(const Item&)>& here,
           const std::function<bool(int, const Item&)>& send, int result_tag,
           const std::function<void(const Item&, const Message&)>& receive) {
    const auto next = [&]() -> std::optional<Item> {
      std::lock_guard lock(mu);
      if (should_stop_ && should_stop_()) stopped = true;
      if (stopped || failed) return std::nullopt;
      return take();
    };
    std::thread local([&] {
      while (const auto item = next()) attempt([&] { here(*item); }, "");
    });
    std::map<int, Item> out;
    const auto hand_out = [&](int worker) {
      while (const auto item = next()) {
        bool sent = false;
        attempt([&] { sent = send(worker, *item); }, "");
        if (sent) {
          out.emplace(worker, *item);
          return;
        }
      }
    };
    try {
      for (int w = 1; w < t_.size(); ++w) hand_out(w);
      bool asked_to_stop = false;
      while (!out.empty()) {
        if (failed && !asked_to_stop) {
          for (const auto& [worker, item] : out) t_.send(worker, kStop, "");
          asked_to_stop = true;
        }
        const auto got = poll(t_);  // not next_message: a failure of the local thread must end the wait
        if (!got || got->tag != result_tag || !out.count(got->from)) continue;
        const Item item = out.at(got->from);
        out.erase(got->from);
        attempt([&] { receive(item, *got); }, fmt::format(" (computed by rank {})", got->from));
        hand_out(got->from);
      }
    } catch (...) {
      failed = true;  // a transport error: the local thread stops too before the error goes on
      local.join();
      throw;
    }
    local.join();
    if (!error_.empty()) throw InputError(error_);
  }

 private:
  void attempt(const std::function<void()>& f, const std::string& where) {
    try {
      f();
    } catch (const std::exception& e) {
      fail(e.what() + where);
    }
  }

  Transport& t_;
  std::function<bool()> should_stop_;
  std::string error_;  // under mu
};

}  // namespace

bool run_runs_on_cluster(Transport& t, const std::vector<RunRef>& refs, const std::string& stage,
                         const ExperimentHooks& hooks, int threads) {
  Schedule schedule(t, hooks.should_stop);
  std::deque<std::size_t> queue;
  for (std::size_t i = 0; i < refs.size(); ++i) queue.push_back(i);
  RunTally tally(hooks, stage, static_cast<int>(refs.size()));
  std::map<std::size_t, std::unique_ptr<io::FolderLock>> locks;  // a run folder out stays locked (under mu)
  const auto take = [&]() -> std::optional<std::size_t> {
    if (queue.empty()) return std::nullopt;
    const auto i = queue.front();
    queue.pop_front();
    tally.started(refs[i]);
    return i;
  };
  const auto finish = [&](std::size_t i, bool complete, bool before) {
    std::lock_guard lock(schedule.mu);
    if (!complete) schedule.stopped = true;
    tally.finished(refs[i], complete, before);
    locks.erase(i);
  };
  const auto here = [&](const std::size_t& i) {
    evolution::RunHooks rh;
    rh.should_stop = [&] { return schedule.should_stop(); };
    rh.log_evaluations = hooks.log_evaluations;
    rh.on_generation = [&](const evolution::Evolution& evo, const evolution::Summary& s) {
      std::lock_guard lock(schedule.mu);
      tally.advanced(refs[i], evolution::run_fraction(evo.config(), s));
      tally.report();
    };
    const bool before = evolution::run_complete(refs[i].dir);
    finish(i, run_one(refs[i], rh), before);
  };
  const auto send = [&](int worker, const std::size_t& i) {
    auto lock = std::make_unique<io::FolderLock>(refs[i].dir);
    if (evolution::run_complete(refs[i].dir)) {  // finished before: verified here, nothing to send
      lock.reset();
      finish(i, run_one(refs[i], {}), true);
      return false;
    }
    t.send(worker, kUnit, unit_message(refs[i], hooks.log_evaluations, threads));
    std::lock_guard guard(schedule.mu);
    locks[i] = std::move(lock);
    return true;
  };
  const auto receive = [&](const std::size_t& i, const Message& m) {
    const auto r = read_result(m.bytes);
    if (!r.error.empty()) throw InputError(r.error);
    write_files(refs[i].dir, r.files);
    finish(i, r.complete, false);
  };
  schedule.run<std::size_t>(take, here, send, kResult, receive);
  return !schedule.stopped;
}

std::vector<trials::Trial> run_trials_on_cluster(Transport& t, const std::vector<trials::TrialGenome>& genomes,
                                                 const std::vector<trials::TrialMaze>& mazes,
                                                 const trials::TrialOptions& options, std::size_t total, int threads) {
  // Blocks small enough to balance the load (about 8 per process), large enough to keep messages few.
  const std::size_t block = std::max<std::size_t>(1, total / (8 * static_cast<std::size_t>(t.size())));
  using Block = std::pair<std::size_t, std::size_t>;  // first trial, count
  Schedule schedule(t, options.should_stop);
  std::vector<trials::Trial> trials(total);
  std::size_t next_first = 0;
  int done = 0;
  const auto take = [&]() -> std::optional<Block> {
    if (next_first >= total) return std::nullopt;
    const std::size_t first = next_first, count = std::min(block, total - next_first);
    next_first += count;
    return Block{first, count};
  };
  const auto store = [&](std::size_t first, std::vector<trials::Trial> got) {
    std::lock_guard lock(schedule.mu);
    for (std::size_t k = 0; k < got.size(); ++k) trials[first + k] = std::move(got[k]);
    done += static_cast<int>(got.size());
    if (options.on_progress) options.on_progress(done, static_cast<int>(total));
  };
  const auto stop = [&] {
    std::lock_guard lock(schedule.mu);
    schedule.stopped = true;
  };
  const auto here = [&](const Block& b) {
    trials::TrialOptions o = options;
    o.first = b.first;
    o.count = b.second;
    o.on_progress = nullptr;
    o.should_stop = [&] { return schedule.should_stop(); };
    try {
      store(b.first, trials::run_trials(genomes, mazes, o));
    } catch (const trials::Interrupted&) {
      stop();
    }
  };
  const auto send = [&](int worker, const Block& b) {
    t.send(worker, kTrialBlock, nlohmann::json{{"first", b.first}, {"count", b.second}}.dump());
    return true;
  };
  const auto receive = [&](const Block&, const Message& m) {
    const auto j = io::parse_json(m.bytes, "trial result");
    if (j.contains("error")) throw InputError(j.at("error").get<std::string>());
    if (j.contains("stopped")) return stop();
    store(j.at("first").get<std::size_t>(), trials_of(j));
  };
  const std::string job = trial_job_message(genomes, mazes, options, threads);
  for (int w = 1; w < t.size(); ++w) t.send(w, kTrialJob, job);
  schedule.run<Block>(take, here, send, kTrialResult, receive);
  if (schedule.stopped) throw trials::Interrupted("test interrupted");
  return trials;
}

void dismiss_workers(Transport& t) {
  for (int r = 1; r < t.size(); ++r) t.send(r, kQuit, "");
  for (int left = t.size() - 1; left > 0;) {
    const auto m = next_message(t);
    left -= m.tag == kBye;
  }
}

namespace {

// A worker's answer to one block of trials of the job it was sent.
std::string trial_answer(const Transport& t, const std::optional<TrialJob>& job, const std::string& message,
                         const std::function<bool()>& should_stop) {
  nlohmann::json answer;
  try {
    if (!job) throw InputError(fmt::format("rank {}: a trial block arrived before its trial job", t.rank()));
    const auto b = io::parse_json(message, "trial block");
    trials::TrialOptions o = job->options;
    o.first = b.at("first").get<std::size_t>();
    o.count = b.at("count").get<std::size_t>();
    o.should_stop = should_stop;
    const tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                      threads_of_rank(job->threads, t.ranks_on_node()));
    return trials_message(o.first, trials::run_trials(job->genomes, job->mazes, o));
  } catch (const trials::Interrupted&) {
    answer["stopped"] = true;
  } catch (const InputError& e) {
    answer["error"] = e.what();
  }
  return answer.dump();
}

}  // namespace

int serve_units(Transport& t, const std::string& identity, const std::function<bool()>& should_stop) {
  int code = 0;
  std::optional<TrialJob> trial_job;
  // While a unit computes, rank 0 may ask it to stop (kStop, after an error elsewhere): the unit polls for that
  // between generations or trials. Anything else that arrives meanwhile waits in `pending`.
  std::deque<Message> pending;
  bool stop_asked = false;
  const auto unit_should_stop = [&] {
    while (auto got = t.receive()) {
      if (got->tag == kStop) {
        stop_asked = true;
      } else {
        pending.push_back(std::move(*got));
      }
    }
    return stop_asked || should_stop();
  };
  for (bool serving = true; serving;) {
    Message m;
    if (pending.empty()) {
      m = next_message(t);
    } else {
      m = std::move(pending.front());
      pending.pop_front();
    }
    stop_asked = false;
    switch (m.tag) {
      case kHello:
        if (m.bytes != identity) {
          std::cerr << fmt::format("evonav (rank {}): this build ({}) is not rank 0's ({}); stopping\n", t.rank(),
                                   identity, m.bytes);
          t.send(0, kMismatch, identity);
          code = 2;
        } else {
          t.send(0, kReady, "");
        }
        break;
      case kUnit: t.send(0, kResult, compute_unit(t, m.bytes, unit_should_stop)); break;
      case kTrialJob: trial_job = trial_job_of(m.bytes); break;
      case kTrialBlock: t.send(0, kTrialResult, trial_answer(t, trial_job, m.bytes, unit_should_stop)); break;
      case kQuit: serving = false; break;
      default: break;  // kStop after its unit had finished
    }
  }
  t.send(0, kBye, "");
  return code;
}

}  // namespace evonav::study
