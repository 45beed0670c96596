#include "evolution/study/cluster.hpp"

#include "evolution/config_file.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/lock.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <deque>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <set>
#include <thread>
#include <unistd.h>

namespace evonav::study {

namespace fs = std::filesystem;
using io::InputError;

namespace {

enum Tag : int { kHello = 1, kReady = 2, kMismatch = 3, kUnit = 4, kResult = 5, kQuit = 6, kBye = 7 };

// The files of a run folder (its lock excluded).
std::map<std::string, std::string> folder_files(const std::string& dir) {
  std::map<std::string, std::string> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const auto name = e.path().filename().string();
    if (e.is_regular_file() && name != ".lock") files[name] = io::read_text_file(e.path().string());
  }
  return files;
}

// Writes the files into `dir`, the checkpoint last: it is what says how far the run got, so a kill in between
// leaves a folder that resumes.
void write_files(const std::string& dir, const std::map<std::string, std::string>& files) {
  for (const auto& [name, bytes] : files) {
    if (name != "checkpoint.json") io::write_file_atomic((fs::path(dir) / name).string(), bytes);
  }
  if (const auto cp = files.find("checkpoint.json"); cp != files.end()) {
    io::write_file_atomic((fs::path(dir) / cp->first).string(), cp->second);
  }
}

struct UnitResult {
  bool complete = false;
  std::string error;  // an io::InputError on the worker (a damaged run folder)
  std::map<std::string, std::string> files;
};

std::string unit_message(const RunRef& r, bool log_evaluations, int threads) {
  nlohmann::json head = {{"label", fmt::format("{} #{}", r.case_name, r.index)},
                         {"config", evolution::to_json(r.config)},
                         {"log_evaluations", log_evaluations},
                         {"threads", threads}};
  auto files = folder_files(r.dir);
  files["@unit"] = head.dump();
  return pack_files(files);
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

UnitResult read_result(const std::string& message) {
  UnitResult out;
  out.files = unpack_files(message);
  const auto head = io::parse_json(out.files.at("@result"), "unit result");
  out.files.erase("@result");
  out.complete = head.value("complete", false);
  out.error = head.value("error", "");
  return out;
}

}  // namespace

std::string pack_files(const std::map<std::string, std::string>& files) {
  std::string out;
  for (const auto& [name, bytes] : files) out += fmt::format("{}\n{}\n", name, bytes.size()) + bytes;
  return out;
}

std::map<std::string, std::string> unpack_files(const std::string& bytes) {
  std::map<std::string, std::string> files;
  std::size_t at = 0;
  while (at < bytes.size()) {
    const auto name_end = bytes.find('\n', at);
    const auto size_end = name_end == std::string::npos ? name_end : bytes.find('\n', name_end + 1);
    std::size_t size = 0;
    const char* first = size_end == std::string::npos ? nullptr : bytes.data() + name_end + 1;
    if (!first || std::from_chars(first, bytes.data() + size_end, size).ptr != bytes.data() + size_end ||
        size > bytes.size() - size_end - 1) {
      throw InputError(fmt::format("a message between the job's processes is malformed at byte {}", at));
    }
    files[bytes.substr(at, name_end - at)] = bytes.substr(size_end + 1, size);
    at = size_end + 1 + size;
  }
  return files;
}

int threads_of_rank(int threads, int ranks_on_node) {
  if (threads > 0) return threads;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, cores / std::max(1, ranks_on_node));
}

void greet_workers(Transport& t, const std::string& identity) {
  for (int r = 1; r < t.size(); ++r) t.send(r, kHello, identity);
  std::string mismatch;
  for (int answers = 1; answers < t.size(); ++answers) {
    const auto m = t.receive(true);
    if (m->tag == kMismatch && mismatch.empty()) {
      mismatch = fmt::format("rank {} runs another evonav build ({}) than rank 0 ({}); byte-identical results need the "
                             "same binary and maths library on every node",
                             m->from, m->bytes, identity);
    }
  }
  if (!mismatch.empty()) {
    dismiss_workers(t);
    throw InputError(mismatch);
  }
}

bool run_runs_on_cluster(Transport& t, const std::vector<RunRef>& refs, const std::string& stage,
                         const ExperimentHooks& hooks, int threads) {
  std::mutex mu;  // guards everything below that the local thread shares with the scheduling loop
  std::deque<std::size_t> queue;
  for (std::size_t i = 0; i < refs.size(); ++i) queue.push_back(i);
  int done = 0;
  bool stopped = false;
  std::atomic<bool> failed{false};  // an error anywhere stops the local run too
  std::string error;
  std::set<std::string> running;
  const auto label = [&](std::size_t i) { return fmt::format("{} #{}", refs[i].case_name, refs[i].index); };
  const auto report = [&] {  // with mu held
    if (!hooks.on_progress) return;
    ExperimentProgress p;
    p.done = done;
    p.total = static_cast<int>(refs.size());
    p.stage = stage;
    p.running.assign(running.begin(), running.end());
    hooks.on_progress(p);
  };
  const auto should_stop = [&] { return hooks.should_stop && hooks.should_stop(); };
  // The next unit to hand out, or none (queue empty, stopped, or failed).
  const auto next = [&]() -> std::optional<std::size_t> {
    std::lock_guard lock(mu);
    if (should_stop()) stopped = true;
    if (stopped || !error.empty() || queue.empty()) return std::nullopt;
    const auto i = queue.front();
    queue.pop_front();
    running.insert(label(i));
    return i;
  };
  const auto finish = [&](std::size_t i, bool complete) {
    std::lock_guard lock(mu);
    running.erase(label(i));
    if (complete) {
      ++done;
    } else {
      stopped = true;
    }
    report();
  };
  // Rank 0 computes too, one unit at a time, in its own folders.
  std::thread local([&] {
    while (const auto i = next()) {
      try {
        evolution::RunHooks rh;
        rh.should_stop = [&] { return failed || should_stop(); };
        rh.log_evaluations = hooks.log_evaluations;
        rh.on_generation = [&](const evolution::Evolution&, const evolution::Summary&) {
          std::lock_guard lock(mu);
          report();
        };
        finish(*i, run_one(refs[*i], rh));
      } catch (const std::exception& e) {
        std::lock_guard lock(mu);
        error = e.what();
        failed = true;
      }
    }
  });
  // Every other rank: a unit out, its result back, the next unit out. The run folder stays locked meanwhile.
  std::map<int, std::pair<std::size_t, std::unique_ptr<io::FolderLock>>> out;
  const auto hand_out = [&](int worker) {
    while (const auto i = next()) {
      try {
        auto lock = std::make_unique<io::FolderLock>(refs[*i].dir);
        if (evolution::run_complete(refs[*i].dir)) {  // finished before: verified here, nothing to send
          lock.reset();
          finish(*i, run_one(refs[*i], {}));
          continue;
        }
        t.send(worker, kUnit, unit_message(refs[*i], hooks.log_evaluations, threads));
        out[worker] = {*i, std::move(lock)};
        return;
      } catch (const std::exception& e) {
        std::lock_guard lock(mu);
        error = e.what();
        failed = true;
      }
    }
  };
  try {
    for (int w = 1; w < t.size(); ++w) hand_out(w);
    while (true) {
      if (failed) break;  // the job is ended by the caller (an MPI job aborts); units out there are lost, as by a kill
      if (out.empty()) {
        std::lock_guard lock(mu);
        if (queue.empty() || stopped || !error.empty()) break;
      }
      const auto m = t.receive(false);
      if (!m) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        continue;
      }
      if (m->tag != kResult || !out.count(m->from)) continue;
      const auto i = out[m->from].first;
      try {
        const auto r = read_result(m->bytes);
        if (!r.error.empty()) throw InputError(r.error);
        write_files(refs[i].dir, r.files);
        out.erase(m->from);
        finish(i, r.complete);
      } catch (const std::exception& e) {
        out.erase(m->from);
        std::lock_guard lock(mu);
        error = fmt::format("{} (computed by rank {})", e.what(), m->from);
        failed = true;
      }
      hand_out(m->from);
    }
  } catch (...) {
    failed = true;  // a transport error: the local run stops too before the error goes on
    local.join();
    throw;
  }
  local.join();
  if (!error.empty()) throw InputError(error);
  return !stopped;
}

void dismiss_workers(Transport& t) {
  for (int r = 1; r < t.size(); ++r) t.send(r, kQuit, "");
  for (int left = t.size() - 1; left > 0;) {
    const auto m = t.receive(true);
    left -= m->tag == kBye;
  }
}

int serve_units(Transport& t, const std::string& identity, const std::function<bool()>& should_stop) {
  int code = 0;
  while (true) {
    const auto m = t.receive(true);
    if (m->tag == kQuit) break;
    if (m->tag == kHello) {
      if (m->bytes != identity) {
        std::cerr << fmt::format("evonav (rank {}): this build ({}) is not rank 0's ({}); stopping\n", t.rank(), identity,
                                 m->bytes);
        t.send(0, kMismatch, identity);
        code = 2;
      } else {
        t.send(0, kReady, "");
      }
    } else if (m->tag == kUnit) {
      t.send(0, kResult, compute_unit(t, m->bytes, should_stop));
    }
  }
  t.send(0, kBye, "");
  return code;
}

}  // namespace evonav::study
