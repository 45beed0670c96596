// The checks a run folder passes before a resume trusts it (run_checks.hpp).
#include "evolution/run_checks.hpp"

#include "io/csv.hpp"
#include "io/files.hpp"
#include "io/sha256.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <limits>

namespace evonav::evolution::run_checks {

namespace fs = std::filesystem;
using io::InputError;

namespace {

std::string path_in(const std::string& dir, const char* name) { return (fs::path(dir) / name).string(); }

}  // namespace

nlohmann::json read_checkpoint(const std::string& dir) { return io::read_json_file(path_in(dir, "checkpoint.json")); }

void check_unfinished_checkpoint(const std::string& dir, const std::string& text, const nlohmann::json& cp,
                                 const std::string& config_text) {
  const auto cp_path = path_in(dir, "checkpoint.json");
  switch (io::check_digest(text, "digest")) {
    case io::Seal::absent:
      damaged(cp_path, "digest: missing (an unfinished run's checkpoint carries the SHA-256 of its own text)");
    case io::Seal::broken:
      damaged(cp_path, "does not match its digest (the file was changed after the run wrote it)");
    case io::Seal::intact:
      break;
  }
  const io::JsonFields f(cp, cp_path);
  if (f.string("config_sha256") != io::sha256_hex(config_text)) {
    throw InputError(fmt::format(
        "{}: changed since the run's last checkpoint (its SHA-256 is not the one {} records), so a resume would "
        "continue under other settings; restore the file, or remove the run folder to start over",
        path_in(dir, "config.json"), cp_path));
  }
}

[[noreturn]] void damaged(const std::string& path, const std::string& what) {
  throw InputError(fmt::format("{}: {}; remove the run folder to recompute it", path, what));
}

FileRecord record_of(const io::JsonFields& files, const std::string& name) {
  const auto& v = files.require(name);
  if (v.is_number_unsigned()) return {v.get<std::uintmax_t>(), ""};
  const io::JsonFields r = files.object(name);
  FileRecord out{static_cast<std::uintmax_t>(r.integer("size", 0, std::numeric_limits<long long>::max())),
                 r.string("sha256")};
  if (out.sha256.size() != 64) r.fail("sha256", "expected 64 hex digits");
  return out;
}

// A finished run: every file its complete flag implies, checked against the manifest.
void verify_finished(const std::string& dir, const EvolutionConfig& config, const nlohmann::json& checkpoint) {
  const auto cp_path = path_in(dir, "checkpoint.json");
  const io::JsonFields cp(checkpoint, cp_path);
  const long long generation = cp.integer("generation", 0, std::numeric_limits<int>::max());
  // A run ends at its last generation, or before it at an early stop or its budget.
  const bool early = config.early_stop_patience > 0 || config.budgeted();
  if (generation != config.generations() && !(early && generation >= 1 && generation < config.generations())) {
    cp.fail("generation",
            fmt::format("{}, but the run is marked complete and has {} generations", generation, config.generations()));
  }
  const auto manifest_path = path_in(dir, "manifest.json");
  if (!fs::exists(manifest_path)) {
    // A run finished by a version before manifests: its files must be there and its summary whole. Its final
    // checkpoint records the CSV files' sizes, and their SHA-256 since the version that writes manifests: a
    // removed manifest does not switch verification off.
    for (const auto& name : kFinishedFiles) {
      if (!fs::exists(path_in(dir, name.c_str())))
        damaged(path_in(dir, name.c_str()), "missing, but the run is marked complete");
    }
    if (cp.has("files")) {
      const io::JsonFields files = cp.object("files");
      for (const std::string name : {"generations.csv", "summary.csv"}) {
        const auto want = record_of(files, name);
        const auto path = path_in(dir, name.c_str());
        const std::string text = io::read_text_file(path, io::kAnySize);
        if (text.size() != want.size || (!want.sha256.empty() && io::sha256_hex(text) != want.sha256)) {
          damaged(path, fmt::format("does not match the run's final checkpoint (size {}, expected {}{})", text.size(),
                                    want.size, want.sha256.empty() ? "" : ", and its recorded SHA-256"));
        }
      }
      if (!record_of(files, "summary.csv").sha256.empty()) {
        damaged(manifest_path, "missing, but the run's checkpoint is of a version that writes one");
      }
    }
    const auto summary = io::read_csv(path_in(dir, "summary.csv"));
    if (static_cast<long long>(summary.rows()) != generation) {
      damaged(path_in(dir, "summary.csv"),
              fmt::format("holds {} generation rows, the run has {}", summary.rows(), generation));
    }
    return;
  }
  const auto manifest_json = io::read_json_file(manifest_path);
  const io::JsonFields manifest(manifest_json, manifest_path);
  const io::JsonFields files = manifest.object("files");
  for (const auto& name : kFinishedFiles) {
    const auto want = record_of(files, name);
    const auto path = path_in(dir, name.c_str());
    if (!fs::exists(path)) damaged(path, "missing (the run's manifest lists it)");
    const std::string text = io::read_text_file(path, io::kAnySize);
    if (text.size() != want.size) {
      damaged(path, fmt::format("does not match the run's manifest (size {}, expected {})", text.size(), want.size));
    }
    if (io::sha256_hex(text) != want.sha256) {
      damaged(path,
              fmt::format("does not match the run's manifest (size {} as expected, but other content)", text.size()));
    }
  }
}

}  // namespace evonav::evolution::run_checks
