#include "evolution/run.hpp"

#include "evolution/checkpoint.hpp"
#include "evolution/config_file.hpp"
#include "evolution/genome_file.hpp"

#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/number.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>

namespace evonav::evolution {

namespace fs = std::filesystem;
using io::InputError;

namespace {

const char* kGenerationsHeader = "generation,individual,group,f1,f2,rank,survived\n";
const char* kSummaryHeader =
    "generation,phase,best_f1,best_f2,s_measure,front_size,mean_f1,mean_f2,reached_fraction,evaluations,"
    "classes_used,classes_used_5pct,dead_prototypes,top_class_share,quantisation_error\n";
// The summary header of run folders written before the clustering columns (they resume in their own format).
const char* kSummaryHeaderV1 =
    "generation,phase,best_f1,best_f2,s_measure,front_size,mean_f1,mean_f2,reached_fraction,evaluations\n";

std::string path_in(const std::string& dir, const char* name) { return (fs::path(dir) / name).string(); }


std::string rows_text(int generation, const GenerationRecord& rec) {
  std::string out;
  for (const auto& r : rec.rows) {
    out += fmt::format("{},{},{},{},{},{},{}\n", generation, r.id, r.start, io::number(r.f1), io::number(r.f2), r.rank,
                       r.survived ? 1 : 0);
  }
  return out;
}

// One summary row; the clustering columns are empty for kinds without classes, absent in a V1 folder.
std::string summary_text(const Summary& s, bool clustering_columns) {
  std::string row = fmt::format("{},{},{},{},{},{},{},{},{},{}", s.generation, s.phase, io::number(s.best_f1), io::number(s.best_f2),
                                io::number(s.s_measure), s.front_size, io::number(s.mean_f1), io::number(s.mean_f2),
                                io::number(s.reached_fraction), s.evaluations);
  if (clustering_columns) {
    const Clustering& c = s.clustering;
    row += c.valid ? fmt::format(",{},{},{},{},{}", io::number(c.used), io::number(c.used_5pct), io::number(c.dead), io::number(c.top_share),
                                 io::number(c.quantisation_error))
                   : std::string(",,,,,");
  }
  return row + "\n";
}

bool has_clustering_columns(const std::string& summary_csv) {
  const std::string text = io::read_text_file(summary_csv);
  return text.substr(0, text.find('\n') + 1) != kSummaryHeaderV1;
}

std::string genomes_text(const Evolution& evo, const std::vector<int>& members) {
  std::string out = fmt::format("{{\"generation\": {}, \"case\": \"{}\", \"individuals\": [\n", evo.generation(),
                                evo.config().case_name());
  for (std::size_t i = 0; i < members.size(); ++i) {
    out += to_json(evo.genome_of(evo.population()[members[i]])).dump();
    out += i + 1 < members.size() ? ",\n" : "\n";
  }
  return out + "]}\n";
}

void write_checkpoint(const std::string& dir, const Evolution& evo, bool complete) {
  nlohmann::json j = to_json(evo.state());
  j["complete"] = complete;
  j["files"] = {{"generations.csv", fs::file_size(path_in(dir, "generations.csv"))},
                {"summary.csv", fs::file_size(path_in(dir, "summary.csv"))}};
  // Per-generation checkpoints skip fsync (300 of them cost about 15% of a run, issue 12); the rename keeps them
  // atomic against a killed process, and the final one (complete) is synced.
  io::write_file_atomic(path_in(dir, "checkpoint.json"), j.dump() + "\n",
                        complete ? io::Durability::fsync : io::Durability::no_fsync);
}

void write_final(const std::string& dir, const Evolution& evo) {
  std::vector<int> all(evo.population().size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  io::write_file_atomic(path_in(dir, "population.json"), genomes_text(evo, all));
  io::write_file_atomic(path_in(dir, "front.json"), genomes_text(evo, evo.first_front()));
  // Standalone genome files carry the run's environment (population.json and front.json have config.json beside them).
  for (const bool f2 : {false, true}) {
    auto g = evo.genome_of(evo.population()[evo.best(f2)]);
    g.environment = environment_of(evo.config());
    save_genome(path_in(dir, f2 ? "best_f2.json" : "best_f1.json"), g);
  }
}

bool run_loop(const std::string& dir, Evolution& evo, const RunHooks& hooks) {
  const std::string gen_csv = path_in(dir, "generations.csv"), sum_csv = path_in(dir, "summary.csv");
  const bool clustering_columns = has_clustering_columns(sum_csv);
  using clock = std::chrono::steady_clock;
  auto last = clock::now();
  while (!evo.done()) {
    const auto rec = evo.step();
    if (hooks.log_evaluations) io::append_file(gen_csv, rows_text(evo.generation(), rec));
    io::append_file(sum_csv, summary_text(rec.summary, clustering_columns));
    if (hooks.on_generation) hooks.on_generation(evo, rec.summary);
    const bool stop = !evo.done() && hooks.should_stop && hooks.should_stop();
    if (stop || std::chrono::duration<double>(clock::now() - last).count() >= hooks.checkpoint_seconds) {
      if (!evo.done()) write_checkpoint(dir, evo, false);  // the last generation's is the final one below
      last = clock::now();
    }
    if (stop) return false;
  }
  write_final(dir, evo);
  write_checkpoint(dir, evo, true);
  return true;
}

nlohmann::json read_checkpoint(const std::string& dir) { return io::read_json_file(path_in(dir, "checkpoint.json")); }

}  // namespace

bool has_run(const std::string& dir) { return fs::exists(path_in(dir, "config.json")); }

bool run_complete(const std::string& dir) {
  if (!fs::exists(path_in(dir, "checkpoint.json"))) return false;
  return read_checkpoint(dir).value("complete", false);
}

EvolutionConfig load_run_config(const std::string& dir) {
  const auto path = path_in(dir, "config.json");
  return config_from_json(io::read_json_file(path), path);
}

bool start_run(const std::string& dir, const EvolutionConfig& config, const RunHooks& hooks) {
  if (fs::exists(dir) && !fs::is_directory(dir)) throw InputError(fmt::format("{}: exists and is not a folder", dir));
  if (has_run(dir)) {
    throw InputError(fmt::format("{}: already holds a run (continue it with --resume {}, or choose another --out)", dir, dir));
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(fmt::format("{}: cannot create the run folder ({})", dir, ec.message()));
  validate(config, "config");
  Evolution evo(config);
  nlohmann::json cj = to_json(config);
  cj["version"] = EVONAV_VERSION;
  io::write_file_atomic(path_in(dir, "generations.csv"), kGenerationsHeader);
  io::write_file_atomic(path_in(dir, "summary.csv"), kSummaryHeader);
  io::write_file_atomic(path_in(dir, "config.json"), cj.dump(2) + "\n");
  return run_loop(dir, evo, hooks);
}

bool resume_run(const std::string& dir, const RunHooks& hooks) {
  if (!has_run(dir)) throw InputError(fmt::format("{}: holds no run to resume (no config.json)", dir));
  const EvolutionConfig config = load_run_config(dir);
  if (!fs::exists(path_in(dir, "checkpoint.json"))) {
    // Interrupted before the first generation finished: start over in place.
    io::write_file_atomic(path_in(dir, "generations.csv"), kGenerationsHeader);
    io::write_file_atomic(path_in(dir, "summary.csv"), kSummaryHeader);
    Evolution evo(config);
    return run_loop(dir, evo, hooks);
  }
  const auto cp = read_checkpoint(dir);
  if (cp.value("complete", false)) return true;
  for (const char* name : {"generations.csv", "summary.csv"}) {
    const auto want = cp.at("files").at(name).get<std::uintmax_t>();
    const auto path = path_in(dir, name);
    if (!fs::exists(path) || fs::file_size(path) < want) {
      throw InputError(fmt::format("{}: shorter than its checkpoint says; the run folder is damaged", path));
    }
    fs::resize_file(path, want);  // drop rows of a generation that did not reach its checkpoint
  }
  Evolution evo(config, state_from_json(cp, path_in(dir, "checkpoint.json")));
  return run_loop(dir, evo, hooks);
}

}  // namespace evonav::evolution
