// The messages between the processes of an MPI job (study/mpi_scheduler.hpp), as bytes: a test's trial job and its
// results as JSON (doubles print as the shortest text that reads back, so they travel exactly), and the files of a
// run folder packed into one string.
#pragma once

#include "study/experiment.hpp"
#include "trials/trials.hpp"

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace evonav::study {

// A test's trials as one job: the genomes, the mazes and the options every block of it shares.
struct TrialJob {
  std::vector<trials::TrialGenome> genomes;
  std::vector<trials::TrialMaze> mazes;
  trials::TrialOptions options;
  int threads = 0;
};
std::string trial_job_message(const std::vector<trials::TrialGenome>& genomes,
                              const std::vector<trials::TrialMaze>& mazes, const trials::TrialOptions& o, int threads);
TrialJob trial_job_of(const std::string& message);

// A block of trials from `first`, with their episodes (trajectories included), and one episode back.
std::string trials_message(std::size_t first, const std::vector<trials::Trial>& trials);
engine::EpisodeResult episode_of(const nlohmann::json& j);
// The trials of a trials_message, parsed.
std::vector<trials::Trial> trials_of(const nlohmann::json& j);

// Files of a folder as one byte string and back ("NAME\nSIZE\nBYTES" each). unpack_files throws io::InputError for
// a malformed string.
std::string pack_files(const std::map<std::string, std::string>& files);
std::map<std::string, std::string> unpack_files(const std::string& bytes);

// A run folder's files (its lock excluded), and written back into a folder with the checkpoint last: it says how far
// the run got, so a kill in between leaves a folder that resumes.
std::map<std::string, std::string> folder_files(const std::string& dir);
void write_files(const std::string& dir, const std::map<std::string, std::string>& files);

// One evolution run as a unit for a worker (its config, its folder's files to continue from, how to run it), and
// the worker's answer: complete or not, an io::InputError it met (a damaged run folder), the folder's files.
std::string unit_message(const RunRef& r, bool log_evaluations, int threads);
struct UnitResult {
  bool complete = false;
  std::string error;
  std::map<std::string, std::string> files;
};
UnitResult read_result(const std::string& message);

}  // namespace evonav::study
