// Running an experiment's runs on this process (run_runs, RunTally) and checking that a run folder holds the run
// asked for (check_run_folder); declared in experiment.hpp.
#include "study/experiment.hpp"

#include "evolution/config_file.hpp"
#include "evolution/run.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <exception>
#include <filesystem>
#include <mutex>

namespace evonav::study {

using namespace evolution;

namespace fs = std::filesystem;
using io::InputError;

namespace {

std::string run_label(const RunRef& r) { return fmt::format("{} #{}", r.case_name, r.index); }

}  // namespace

void RunTally::started(const RunRef& r, double from) {
  running_.insert(run_label(r));
  if (from >= 0.0) fractions_[run_label(r)] = {from, from};
}

void RunTally::advanced(const RunRef& r, double fraction) {
  const auto [it, fresh] = fractions_.try_emplace(run_label(r), fraction, fraction);
  if (!fresh) it->second.second = fraction;
}

void RunTally::finished(const RunRef& r, bool complete, bool before) {
  const auto label = run_label(r);
  running_.erase(label);
  if (complete) {
    ++done_;
    finished_before_ += before;
    if (const auto it = fractions_.find(label); it != fractions_.end() && !before) work_here_ += 1.0 - it->second.first;
  }
  fractions_.erase(label);
  report();
}

void RunTally::report() const {
  if (!hooks_.on_progress) return;
  ExperimentProgress p;
  p.done = done_;
  p.finished_before = finished_before_;
  p.total = total_;
  p.stage = stage_;
  p.running.assign(running_.begin(), running_.end());
  p.work_here = work_here_;
  p.work_left = total_ - done_;
  for (const auto& [label, f] : fractions_) {
    p.work_here += f.second - f.first;
    p.work_left -= f.second;
  }
  hooks_.on_progress(p);
}

bool run_one(const RunRef& r, const RunHooks& hooks) {
  return has_run(r.dir) ? resume_run(r.dir, hooks) : start_run(r.dir, r.config, hooks);
}

void check_run_folder(const RunRef& r, const std::string& linked_runs, const std::string& root) {
  if (const auto link = io::first_link_below(root, fs::path(r.dir).parent_path().string()); !link.empty()) {
    throw InputError(
        fmt::format("{}: is a symbolic link; evonav makes this folder itself and does not write through "
                    "links in {}: remove it",
                    link, root));
  }
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(r.dir, ec))) {
    const std::string to = fs::read_symlink(r.dir, ec).string();
    if (linked_runs.empty()) {
      throw InputError(
          fmt::format("{}: is a symbolic link (to {}), which evonav does not make here; remove it to "
                      "compute the run in its own folder",
                      r.dir, to));
    }
    const std::string expected = (fs::path(linked_runs) / evolution::config_hash(r.config)).string();
    if (fs::is_symlink(fs::symlink_status(expected, ec)) || !fs::exists(expected, ec) ||
        !fs::equivalent(r.dir, expected, ec)) {
      throw InputError(
          fmt::format("{}: links to {}, but its run is {}; remove the link to make it again", r.dir, to, expected));
    }
  }
  if (!has_run(r.dir)) return;
  const EvolutionConfig stored = load_run_config(r.dir);
  const std::string have = evolution::config_hash(stored), want = evolution::config_hash(r.config);
  if (have != want) {
    throw InputError(
        fmt::format("{}: holds a run of seed {} (config hash {}), but {} #{} is the run of seed {} "
                    "(config hash {}); remove the folder to compute the run asked for",
                    r.dir, stored.seed, have, r.case_name, r.index, r.config.seed, want));
  }
}

bool run_runs(const std::vector<RunRef>& refs, const std::string& stage, const ExperimentHooks& hooks) {
  if (hooks.run_units) {
    ExperimentHooks local = hooks;
    local.run_units = nullptr;
    return hooks.run_units(refs, stage, local);
  }
  // An error in one run stops the others at their next generation (with a checkpoint, not complete) and no new
  // run starts; the first error is rethrown once every run has stopped. It must not leave the parallel loop as an
  // exception: TBB would cancel the loop's context, and with it work the other runs are doing.
  std::atomic<bool> stopped{false}, failed{false};
  std::exception_ptr error;
  std::mutex mu;
  RunTally tally(hooks, stage, static_cast<int>(refs.size()));
  const auto should_stop = [&] { return failed || (hooks.should_stop && hooks.should_stop()); };
  tbb::parallel_for(std::size_t{0}, refs.size(), std::size_t{1}, [&](std::size_t i) {
    const auto& r = refs[i];
    if (stopped || should_stop()) {
      stopped = true;
      return;
    }
    {
      std::lock_guard lock(mu);
      tally.started(r, has_run(r.dir) ? -1.0 : 0.0);
    }
    RunHooks rh;
    rh.should_stop = should_stop;
    rh.log_evaluations = hooks.log_evaluations;
    rh.on_generation = [&](const Evolution& evo, const Summary& s) {
      std::lock_guard lock(mu);
      tally.advanced(r, run_fraction(evo.config(), s));
      tally.report();
    };
    try {
      const bool before = run_complete(r.dir);
      const bool complete = run_one(r, rh);
      if (!complete) stopped = true;
      std::lock_guard lock(mu);
      tally.finished(r, complete, before);
    } catch (...) {
      std::lock_guard lock(mu);
      if (!error) error = std::current_exception();
      failed = stopped = true;
      tally.finished(r, false, false);
    }
  });
  if (error) std::rethrow_exception(error);
  return !stopped;
}

}  // namespace evonav::study
