// Checks of a test's inputs: every maze once, and which tested mazes a genome was trained on.
#include "evolution/training.hpp"
#include "io/json_fields.hpp"
#include "mazes/maze_set.hpp"
#include "trials/trials.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <map>
#include <set>

namespace evonav::trials {

using io::InputError;

void check_distinct(const std::vector<TrialMaze>& mazes) {
  std::map<std::string, std::size_t> seen;  // geometry hash -> first maze with it
  for (std::size_t i = 0; i < mazes.size(); ++i) {
    const auto [it, fresh] = seen.emplace(mazes::geometry_hash(mazes[i].maze), i);
    if (!fresh && mazes[it->second].file == mazes[i].file)
      throw InputError(
          fmt::format("maze '{}' is given twice; a test counts each maze once: give it once", mazes[i].file));
    if (!fresh) {
      throw InputError(fmt::format(
          "mazes '{}' and '{}' are one maze (the same walls, by the geometry hash that maze sets use); a test counts "
          "each maze once: give it once",
          mazes[it->second].file, mazes[i].file));
    }
  }
}

void check_distinct(const std::vector<TrialGenome>& genomes) {
  // By the file each came from, as a path (`run/./best_f2.json` is `run/best_f2.json`) with its `#member` if any.
  const auto key = [](const std::string& file) {
    if (file.rfind("baseline:", 0) == 0) return file;
    const auto hash = file.find('#');
    std::error_code ec;
    const auto path = std::filesystem::weakly_canonical(file.substr(0, hash), ec);
    return (ec ? file.substr(0, hash) : path.string()) + (hash == std::string::npos ? "" : file.substr(hash));
  };
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    const auto [it, fresh] = seen.emplace(key(genomes[i].file), i);
    if (fresh) continue;
    if (genomes[i].file.rfind("baseline:", 0) == 0) {
      throw InputError(fmt::format("--baseline {} is given twice; a test counts each genome once: give it once",
                                   genomes[i].file.substr(9)));
    }
    throw InputError(fmt::format(
        "genome '{}' is given twice{}; a test counts each genome once: give it once", genomes[i].file,
        genomes[it->second].file == genomes[i].file ? "" : fmt::format(" (also as '{}')", genomes[it->second].file)));
  }
}

namespace {

// The geometry hashes of the mazes genome `tg` was trained on: its run's training list, else the maze its
// environment names (found as trials do; none when that cannot be read).
std::set<std::string> training_hashes(const TrialGenome& tg) {
  std::set<std::string> out;
  if (tg.run) {
    if (tg.run->training_mazes.empty()) {
      out.insert(mazes::geometry_hash(tg.run->maze));
    } else {
      for (const auto& m : tg.run->training_mazes.mazes) out.insert(mazes::geometry_hash(m));
    }
    return out;
  }
  const auto& env = tg.genome.environment;
  if (!env || env->training_maze.empty()) return out;
  try {
    const auto ref = mazes::resolve_maze_ref(env->training_maze, tg.file.substr(0, tg.file.rfind('#')));
    out.insert(mazes::geometry_hash(mazes::load_maze_ref(ref, env->robot.radius)));
  } catch (const InputError&) {
    // A training maze that is not on this machine cannot be compared; the test goes on without the check.
  }
  return out;
}

}  // namespace

std::vector<std::vector<bool>> training_overlap(const std::vector<TrialGenome>& genomes,
                                                const std::vector<TrialMaze>& mazes) {
  std::vector<std::string> hashes;
  for (const auto& m : mazes) hashes.push_back(mazes::geometry_hash(m.maze));
  std::map<const evolution::EvolutionConfig*, std::set<std::string>> by_run;  // a run's members share its list
  std::vector<std::vector<bool>> out(genomes.size(), std::vector<bool>(mazes.size(), false));
  for (std::size_t g = 0; g < genomes.size(); ++g) {
    const auto* run = genomes[g].run.get();
    std::set<std::string> own;
    const std::set<std::string>* trained = &own;
    if (run) {
      auto it = by_run.find(run);
      if (it == by_run.end()) it = by_run.emplace(run, training_hashes(genomes[g])).first;
      trained = &it->second;
    } else {
      own = training_hashes(genomes[g]);
    }
    for (std::size_t m = 0; m < mazes.size(); ++m) out[g][m] = trained->count(hashes[m]) > 0;
  }
  return out;
}

std::vector<std::string> training_warnings(const std::vector<TrialGenome>& genomes, const std::vector<TrialMaze>& mazes,
                                           const std::vector<std::vector<bool>>& trained) {
  std::vector<std::string> out;
  for (std::size_t m = 0; m < mazes.size(); ++m) {
    std::vector<std::string> who;
    for (std::size_t g = 0; g < genomes.size(); ++g) {
      if (trained[g][m]) who.push_back(genomes[g].file);
    }
    if (who.empty()) continue;
    const auto shown = who.size() > 3 ? fmt::format("{}, {}, {} and {} more", who[0], who[1], who[2], who.size() - 3)
                                      : fmt::format("{}", fmt::join(who, ", "));
    out.push_back(fmt::format("maze {} is a training maze of {}; those trials are marked training_maze=1 in trials.csv",
                              mazes[m].file, shown));
  }
  return out;
}

std::string training_note(const std::vector<TrialMaze>& mazes, const std::vector<Trial>& trials) {
  std::set<std::size_t> which;
  std::size_t n = 0;
  for (const auto& t : trials) {
    if (!t.training_maze) continue;
    which.insert(t.maze);
    ++n;
  }
  if (which.empty()) return "";
  std::vector<std::string> names;
  for (const auto m : which) names.push_back("`" + mazes[m].file + "`");
  return fmt::format(
      "**Not all of this is a generalisation test.** {} of the {} mazes are training mazes of a tested genome: {}. "
      "Their {} trials are marked `training_maze` = 1 in trials.csv and are counted in the shares below.\n\n",
      which.size(), mazes.size(), fmt::join(names, ", "), n);
}

}  // namespace evonav::trials
