// Which genomes a path names for the test: genome files, population and front files, run and experiment folders.
#include "evolution/config_file.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/run_files.hpp"
#include "io/csv.hpp"
#include "io/files.hpp"
#include "trials/trials.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <memory>

namespace evonav::trials {

namespace fs = std::filesystem;
using evolution::Environment;
using io::InputError;

namespace {

bool is_run_folder(const fs::path& p) {
  return fs::is_regular_file(p / "config.json") && fs::is_regular_file(p / "front.json");
}

using RunConfig = std::shared_ptr<const evolution::EvolutionConfig>;

// The config.json in `dir`, read once for every genome of the run; nullptr when there is none.
RunConfig config_in(const fs::path& dir) {
  const auto file = dir / "config.json";
  if (!fs::is_regular_file(file)) return nullptr;
  return std::make_shared<const evolution::EvolutionConfig>(evolution::config_from_file(file.string()));
}

fs::path folder_of(const fs::path& file) { return file.parent_path().empty() ? fs::path(".") : file.parent_path(); }

// A genome file, with the config of its run (nullptr for a file on its own).
TrialGenome genome_file(const fs::path& file, RunConfig run) {
  TrialGenome g{file.string(), evolution::load_genome(file.string()), std::move(run), ""};
  if (g.run) g.run_file = (file.parent_path() / "config.json").string();
  return g;
}

// A genome file, with the config of the run folder it lies in.
TrialGenome genome_file(const fs::path& file) {
  return genome_file(file, is_run_folder(folder_of(file)) ? config_in(folder_of(file)) : nullptr);
}

// The members of a population.json or front.json, each under the environment of its run's config (`run`).
std::vector<TrialGenome> members_of(const fs::path& file, const RunConfig& run) {
  std::optional<Environment> env;
  if (run) env = evolution::environment_of(*run);
  const auto j = io::read_json_file(file.string());
  if (!j.is_object() || !j.contains("individuals") || !j.at("individuals").is_array())
    throw InputError(fmt::format("{}: not a population file (no \"individuals\" array)", file.string()));
  std::vector<TrialGenome> out;
  const auto& all = j.at("individuals");
  const auto config = (file.parent_path() / "config.json").string();
  for (std::size_t i = 0; i < all.size(); ++i) {
    auto g = evolution::genome_from_json(all[i], fmt::format("{}: individuals[{}]", file.string(), i));
    if (!g.environment) g.environment = env;
    out.push_back({fmt::format("{}#{}", file.string(), i), std::move(g), run, run ? config : ""});
  }
  return out;
}

// A run folder's controllers: its final front for a MOOP run, its best_f1.json and best_f2.json for a SOOP run, its
// best_OBJECTIVE.json for mode soop; the config read once for them all.
std::vector<TrialGenome> run_genomes(const fs::path& dir) {
  const auto run = config_in(dir);
  if (run->mode == evolution::Mode::moop) return members_of(dir / "front.json", run);
  if (run->mode == evolution::Mode::soop) return {genome_file(dir / evolution::single_best_file(*run), run)};
  std::vector<TrialGenome> out;
  for (const auto* f : {"best_f1.json", "best_f2.json"}) out.push_back(genome_file(dir / f, run));
  return out;
}

}  // namespace

std::vector<TrialGenome> baseline_trial_genomes(const std::vector<std::string>& names) {
  std::vector<TrialGenome> out;
  for (const auto& b : names) {
    TrialGenome t;  // at its built-in parameters, under the default robot
    t.file = "baseline:" + b;
    t.genome = evolution::baseline_genome(b, "--baseline " + b);
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<TrialGenome> collect_trial_genomes(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(fmt::format("{}: no such file or folder", path));
  if (fs::is_directory(path) && is_run_folder(path)) return run_genomes(path);
  if (!fs::is_directory(path)) {
    const auto j = io::read_json_file(path);
    if (j.is_object() && j.contains("individuals")) return members_of(path, config_in(folder_of(path)));
    return {genome_file(path)};
  }
  std::vector<std::string> files;
  std::vector<fs::path> runs;
  if (fs::exists(fs::path(path) / "experiment.json")) {
    // An experiment folder: the controllers its report names (its generalisation table).
    const auto table = (fs::path(path) / "tables" / "generalisation.csv").string();
    const auto csv = io::read_csv(table);
    if (csv.header().size() < 4 || csv.header()[3] != "genome") {
      throw InputError(fmt::format("{}:1: not a generalisation table (its fourth column is not 'genome')", table));
    }
    for (std::size_t r = 0; r < csv.rows(); ++r) {
      if (csv.cell(r, 3).empty()) throw InputError(fmt::format("{}: no genome file in the row", csv.where(r, 3)));
      files.push_back((fs::path(path) / csv.cell(r, 3)).string());
    }
  } else {
    // A folder: its genome files, and the controllers of the run folders in it (not their other files).
    for (auto it = fs::recursive_directory_iterator(path); it != fs::recursive_directory_iterator(); ++it) {
      if (it->is_directory() && is_run_folder(it->path())) {
        runs.push_back(it->path());
        it.disable_recursion_pending();
      } else if (it->is_regular_file() && it->path().extension() == ".json") {
        files.push_back(it->path().string());
      }
    }
    std::sort(files.begin(), files.end());
    std::sort(runs.begin(), runs.end());
    if (files.empty() && runs.empty())
      throw InputError(fmt::format("{}: the folder holds no genome files (*.json) or run folders", path));
  }
  std::vector<TrialGenome> out;
  for (const auto& f : files) out.push_back(genome_file(f));
  for (const auto& r : runs) {
    for (auto& g : run_genomes(r)) out.push_back(std::move(g));
  }
  return out;
}

}  // namespace evonav::trials
