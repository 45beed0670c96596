#include "evolution/run.hpp"

#include "evolution/checkpoint.hpp"
#include "evolution/config_file.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/run_checks.hpp"
#include "evolution/run_files.hpp"

#include "io/csv.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/lock.hpp"
#include "io/number.hpp"
#include "io/sha256.hpp"

#include <fmt/format.h>
#include <tbb/task_group.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <limits>
#include <set>

namespace evonav::evolution {

namespace fs = std::filesystem;
using io::InputError;
using run_checks::damaged;
using run_checks::kFinishedFiles;
using run_checks::record_of;

namespace {

const char* kSummaryHeader =
    "generation,phase,best_f1,best_f2,s_measure,front_size,mean_f1,mean_f2,reached_fraction,evaluations,"
    "classes_used,classes_used_5pct,dead_prototypes,top_class_share,quantisation_error\n";
// The summary header of run folders written before the clustering columns (they resume in their own format).
const char* kSummaryHeaderV1 =
    "generation,phase,best_f1,best_f2,s_measure,front_size,mean_f1,mean_f2,reached_fraction,evaluations\n";

std::string path_in(const std::string& dir, const char* name) { return (fs::path(dir) / name).string(); }

// The CSV headers of a run: the objectives besides F1 and F2 add a column each to generations.csv (after f2) and
// best_NAME, mean_NAME to summary.csv (at the end).
std::string generations_header(const EvolutionConfig& c) {
  std::string h = "generation,individual,group,f1,f2";
  for (const auto& n : extra_objectives(c)) h += "," + n;
  return h + ",rank,survived\n";
}

std::string summary_header(const EvolutionConfig& c) {
  std::string h = kSummaryHeader;
  h.pop_back();
  for (const auto& n : extra_objectives(c)) h += fmt::format(",best_{},mean_{}", n, n);
  if (c.budgeted()) h += ",episodes";  // only then, so that an unbudgeted run keeps its columns
  return h + "\n";
}

std::string rows_text(int generation, const GenerationRecord& rec) {
  std::string out;
  for (const auto& r : rec.rows) {
    out += fmt::format("{},{},{},{},{}", generation, r.id, r.start, io::number(r.f1), io::number(r.f2));
    for (double v : r.extra) out += "," + io::number(v);
    out += fmt::format(",{},{}\n", r.rank, r.survived ? 1 : 0);
  }
  return out;
}

// One summary row; the clustering columns are empty for kinds without classes, absent in a V1 folder.
std::string summary_text(const Summary& s, bool clustering_columns) {
  std::string row = fmt::format("{},{},{},{},{},{},{},{},{},{}", s.generation, s.phase, io::number(s.best_f1),
                                io::number(s.best_f2), io::number(s.s_measure), s.front_size, io::number(s.mean_f1),
                                io::number(s.mean_f2), io::number(s.reached_fraction), s.evaluations);
  if (clustering_columns) {
    const Clustering& c = s.clustering;
    row += c.valid ? fmt::format(",{},{},{},{},{}", io::number(c.used), io::number(c.used_5pct), io::number(c.dead),
                                 io::number(c.top_share), io::number(c.quantisation_error))
                   : std::string(",,,,,");
  }
  for (std::size_t k = 0; k < s.best_extra.size(); ++k) {
    row += fmt::format(",{},{}", io::number(s.best_extra[k]), io::number(s.mean_extra[k]));
  }
  if (s.episodes >= 0) row += fmt::format(",{}", s.episodes);
  return row + "\n";
}

bool has_clustering_columns(const std::string& summary_csv) {
  const std::string text = io::read_text_file(summary_csv, io::kAnySize);
  return text.substr(0, text.find('\n') + 1) != kSummaryHeaderV1;
}

// A CSV file a run appends to, hashed as it grows (the checkpoint and the manifest record its digest without
// reading it again). Rows wait in memory until the next checkpoint or 1 MiB, so that a generation costs no file
// operation (1.6% of a run, on the serial path). A kill loses only rows after the last checkpoint, which
// a resume cuts off and replays anyway.
struct Log {
  explicit Log(std::string file) : path(std::move(file)) {}
  std::string path;
  io::Sha256 hash;
  std::string pending;

  void append(const std::string& rows) {
    hash.update(rows);
    pending += rows;
    if (pending.size() >= (1u << 20)) flush();
  }
  void flush() {
    if (pending.empty()) return;
    io::append_file(path, pending);
    pending.clear();
  }
};

struct Logs {
  explicit Logs(const std::string& dir)
      : generations(path_in(dir, "generations.csv")), summary(path_in(dir, "summary.csv")) {}
  Log generations, summary;
  std::string config_sha256;  // of config.json, which an unfinished checkpoint records
  void flush() {
    generations.flush();
    summary.flush();
  }
};

nlohmann::json file_record(std::uintmax_t size, const std::string& sha256) {
  return {{"size", size}, {"sha256", sha256}};
}

// The checkpoint, after the rows it covers are in their files.
void write_checkpoint(const std::string& dir, const Evolution& evo, Logs& logs, bool complete) {
  logs.flush();
  nlohmann::json j = to_json(evo.state());
  j["complete"] = complete;
  j["files"] = {{"generations.csv", file_record(logs.generations.hash.size(), logs.generations.hash.hex())},
                {"summary.csv", file_record(logs.summary.hash.size(), logs.summary.hash.hex())}};
  // An unfinished checkpoint is trusted at resume only when its own digest and its record of config.json match;
  // the final one (complete) keeps the bytes it always had, and the manifest vouches for the finished files.
  if (!complete) {
    j["config_sha256"] = logs.config_sha256;
    j["digest"] = std::string(64, '0');
  }
  // Per-generation checkpoints skip fsync (300 of them cost about 15% of a run); the rename keeps them
  // atomic against a killed process, and the final one (complete) is synced.
  io::write_file_atomic(path_in(dir, "checkpoint.json"), io::seal_digest(j.dump() + "\n", "digest"),
                        complete ? io::Durability::fsync : io::Durability::no_fsync);
}

void write_manifest(const std::string& dir, Logs& logs, bool validated, const std::vector<std::string>& more) {
  logs.flush();
  nlohmann::json files = nlohmann::json::object();
  auto names = kFinishedFiles;
  if (validated) names.push_back("validation.csv");
  names.insert(names.end(), more.begin(), more.end());
  for (const auto& name : names) {
    if (name == "generations.csv" || name == "summary.csv") {
      const auto& h = (name == "summary.csv" ? logs.summary : logs.generations).hash;
      files[name] = file_record(h.size(), h.hex());
    } else {
      const std::string text = io::read_text_file(path_in(dir, name.c_str()), io::kAnySize);
      files[name] = file_record(text.size(), io::sha256_hex(text));
    }
  }
  nlohmann::json manifest;
  manifest["files"] = files;
  io::write_file_atomic(path_in(dir, "manifest.json"), manifest.dump(1) + "\n");
}

// A task group that waits for its tasks when it goes out of scope (after an error elsewhere, whose report wins).
// Its context is isolated, so an error in another run beside this one cannot cancel a generation's logging.
struct Background {
  tbb::task_group_context context{tbb::task_group_context::isolated};
  tbb::task_group group{context};
  void wait() {
    if (group.wait() == tbb::canceled) throw std::runtime_error("a run's logging task was cancelled");
  }
  ~Background() {
    try {
      group.wait();
    } catch (...) {
    }
  }
};

bool run_loop(const std::string& dir, Evolution& evo, Logs& logs, const RunHooks& hooks) {
  const bool clustering_columns = has_clustering_columns(logs.summary.path);
  using clock = std::chrono::steady_clock;
  auto last = clock::now();
  // A generation's rows are formatted and hashed on a worker thread while the next generation is bred, which is
  // serial work; the logs are complete again after each wait.
  Background logging;
  while (!evo.done()) {
    auto rec = evo.step();
    const Summary summary = rec.summary;
    logging.wait();
    logging.group.run([&logs, log_rows = hooks.log_evaluations, clustering_columns, generation = evo.generation(),
                       rec = std::move(rec)] {
      if (log_rows) logs.generations.append(rows_text(generation, rec));
      logs.summary.append(summary_text(rec.summary, clustering_columns));
    });
    if (hooks.on_generation) hooks.on_generation(evo, summary);
    const bool stop = !evo.done() && hooks.should_stop && hooks.should_stop();
    if (stop || std::chrono::duration<double>(clock::now() - last).count() >= hooks.checkpoint_seconds) {
      logging.wait();
      if (!evo.done()) write_checkpoint(dir, evo, logs, false);  // the last generation's is the final one below
      last = clock::now();
    }
    if (stop) return false;
  }
  logging.wait();
  const auto more = write_final(dir, evo);
  // before the checkpoint that says complete, which it backs
  write_manifest(dir, logs, !evo.config().validation_mazes.empty(), more);
  write_checkpoint(dir, evo, logs, true);
  return true;
}

int data_rows(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')) - 1; }

// An unfinished run: cuts its CSV files back to the checkpoint, after checking that the part the checkpoint covers
// is intact, and returns their hash states.
Logs restore_logs(const std::string& dir, const nlohmann::json& checkpoint, int generation) {
  const auto cp_path = path_in(dir, "checkpoint.json");
  const io::JsonFields cp(checkpoint, cp_path);
  const io::JsonFields files = cp.object("files");
  Logs logs(dir);
  std::vector<std::pair<std::string, std::uintmax_t>> cuts;
  for (const std::string name : {"generations.csv", "summary.csv"}) {
    const auto want = record_of(files, name);
    const auto path = path_in(dir, name.c_str());
    if (!fs::exists(path)) damaged(path, "missing (the run's checkpoint needs it)");
    std::string text = io::read_text_file(path, io::kAnySize);
    if (text.size() < want.size) {
      damaged(path,
              fmt::format("shorter than its checkpoint says (size {}, expected at least {})", text.size(), want.size));
    }
    text.resize(want.size);  // rows of a generation that did not reach its checkpoint are dropped
    if (!want.sha256.empty() && io::sha256_hex(text) != want.sha256) {
      damaged(path, "does not match its checkpoint (the rows the checkpoint covers were changed)");
    }
    if (name == "summary.csv" && data_rows(text) != generation) {
      damaged(path, fmt::format("holds {} generation rows where its checkpoint says {}", data_rows(text), generation));
    }
    (name == "summary.csv" ? logs.summary : logs.generations).hash.update(text);
    cuts.emplace_back(path, want.size);
  }
  for (const auto& [path, size] : cuts) fs::resize_file(path, size);
  return logs;
}

// The CSV files of a run with their headers only.
Logs fresh_logs(const std::string& dir, const EvolutionConfig& config) {
  Logs logs(dir);
  for (Log* log : {&logs.generations, &logs.summary}) {
    const std::string header = log == &logs.summary ? summary_header(config) : generations_header(config);
    log->hash.update(header);
    // No fsync: until the first checkpoint, a resume starts over and writes the headers again.
    io::write_file_atomic(log->path, header, io::Durability::no_fsync);
  }
  return logs;
}

void note_takeover(const io::FolderLock& lock, const RunHooks& hooks) {
  if (!lock.note().empty() && hooks.on_note) hooks.on_note(lock.note());
}

}  // namespace

double run_fraction(const EvolutionConfig& c, const Summary& s) {
  double f = c.generations() > 0 ? static_cast<double>(s.generation) / c.generations() : 1.0;
  if (c.budget_evaluations > 0) f = std::max(f, static_cast<double>(s.evaluations) / c.budget_evaluations);
  if (c.budget_episodes > 0 && s.episodes >= 0)
    f = std::max(f, static_cast<double>(s.episodes) / static_cast<double>(c.budget_episodes));
  return std::clamp(f, 0.0, 1.0);
}

bool has_run(const std::string& dir) { return fs::exists(path_in(dir, "config.json")); }

bool run_complete(const std::string& dir) {
  if (!fs::exists(path_in(dir, "checkpoint.json"))) return false;
  const auto cp = run_checks::read_checkpoint(dir);
  return io::JsonFields(cp, path_in(dir, "checkpoint.json")).boolean_or("complete", false);
}

EvolutionConfig load_run_config(const std::string& dir) {
  const auto path = path_in(dir, "config.json");
  return config_from_file(path);
}

bool start_run(const std::string& dir, const EvolutionConfig& config, const RunHooks& hooks) {
  const io::FolderLock lock(dir);
  note_takeover(lock, hooks);
  if (has_run(dir)) {
    throw InputError(
        fmt::format("{}: already holds a run (continue it with --resume {}, or choose another --out)", dir, dir));
  }
  io::remove_stale_temporaries(dir);
  std::set<std::string> before;
  for (const auto& e : fs::directory_iterator(dir)) before.insert(e.path().filename().string());
  try {
    validate(config, "config");
    Evolution evo(config);
    nlohmann::json cj = to_json(config);
    cj["version"] = EVONAV_VERSION;
    Logs logs = fresh_logs(dir, config);
    const std::string config_text = cj.dump(2) + "\n";
    logs.config_sha256 = io::sha256_hex(config_text);
    io::write_file_atomic(path_in(dir, "config.json"), config_text);
    return run_loop(dir, evo, logs, hooks);
  } catch (...) {
    // A start refused before its first checkpoint leaves nothing that would block the next command: what it wrote
    // goes (the lock takes the folder too if it made it). A later failure keeps the run to resume.
    if (!fs::exists(path_in(dir, "checkpoint.json"))) {
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(dir, ec)) {
        const auto name = e.path().filename().string();
        if (name != ".lock" && !before.count(name)) fs::remove_all(e.path(), ec);
      }
    }
    throw;
  }
}

bool resume_run(const std::string& dir, const RunHooks& hooks) {
  if (!has_run(dir)) throw InputError(fmt::format("{}: holds no run to resume (no config.json)", dir));
  const io::FolderLock lock(dir);
  note_takeover(lock, hooks);
  io::remove_stale_temporaries(dir);
  const EvolutionConfig config = load_run_config(dir);
  const std::string config_text = io::read_text_file(path_in(dir, "config.json"));
  if (!fs::exists(path_in(dir, "checkpoint.json"))) {
    // Interrupted before the first generation finished: start over in place.
    Logs logs = fresh_logs(dir, config);
    logs.config_sha256 = io::sha256_hex(config_text);
    Evolution evo(config);
    return run_loop(dir, evo, logs, hooks);
  }
  const auto cp_path = path_in(dir, "checkpoint.json");
  const std::string cp_text = io::read_text_file(cp_path);  // read once: parsed here, and its digest checked
  const auto cp = io::parse_json(cp_text, cp_path);
  const io::JsonFields cpf(cp, cp_path);
  if (cpf.boolean_or("complete", false)) {
    run_checks::verify_finished(dir, config, cp);
    return true;
  }
  run_checks::check_unfinished_checkpoint(dir, cp_text, cp, config_text);
  auto state = state_from_json(cp, cp_path);
  if (state.generation < 1 || state.generation >= config.generations()) {
    cpf.fail("generation", fmt::format("{} is outside 1..{} (the run has {} generations and is not complete)",
                                       state.generation, config.generations() - 1, config.generations()));
  }
  Logs logs = restore_logs(dir, cp, state.generation);
  logs.config_sha256 = io::sha256_hex(config_text);
  Evolution evo(config, std::move(state));
  return run_loop(dir, evo, logs, hooks);
}

}  // namespace evonav::evolution
