// The work-unit scheduler across the processes of an MPI job, behind the same interface as the local one
// (ExperimentHooks::run_units). Rank 0 schedules and writes every output file; every other rank takes one unit at a
// time, computes it in a private temporary folder and sends back what it produced. A unit is one evolution run (the
// files of its folder go out, to continue an interrupted run, and come back) or a block of test trials (the
// genomes and mazes go out once, the episodes come back). No shared filesystem is needed.
//
// The messages travel through a Transport, which the command line gets from the MPI library (tools/mpi.cpp);
// nothing here depends on MPI.
#pragma once

#include "study/experiment.hpp"
#include "study/mpi/wire.hpp"
#include "trials/trials.hpp"

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace evonav::study {

struct Message {
  int from = -1;
  int tag = 0;
  std::string bytes;
};

class Transport {
 public:
  virtual ~Transport() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  virtual int ranks_on_node() const = 0;  // of the job, on this rank's machine
  virtual void send(int to, int tag, const std::string& bytes) = 0;
  // A message for this process that has arrived, or nullopt. (The scheduler polls with short sleeps: a blocking
  // MPI receive spins, and would take a core from rank 0's analysis while the workers wait.)
  virtual std::optional<Message> receive() = 0;
};

// Rank 0, at the start of the job: tells every other rank this build's identity and waits for each to agree. A rank
// that runs another build makes it throw io::InputError naming that rank and both builds.
void greet_workers(Transport& t, const std::string& identity);
// Rank 0: runs `refs` over the job (rank 0 computes one unit at a time too); the same contract as run_runs.
// `threads` is --threads for every rank (0: each rank takes its share of its machine's cores). An error stops new
// units, asks the units out to stop at their next generation and writes the checkpoints they send back (not
// complete), waits for rank 0's own unit to stop the same way, then throws io::InputError with the first error.
bool run_runs_on_cluster(Transport& t, const std::vector<RunRef>& refs, const std::string& stage,
                         const ExperimentHooks& hooks, int threads);
// Rank 0: the trials of evonav test over the job, in blocks (rank 0 runs blocks too); the same contract as
// run_trials (`total` trials; Interrupted when should_stop ends it). The inputs travel with the job, so no rank
// reads a file, except the training mazes of --learn training without --training-maze.
std::vector<trials::Trial> run_trials_on_cluster(Transport& t, const std::vector<trials::TrialGenome>& genomes,
                                                 const std::vector<trials::TrialMaze>& mazes,
                                                 const trials::TrialOptions& options, std::size_t total, int threads);
// Rank 0, at the end: tells every other rank to stop serving, and waits until each has.
void dismiss_workers(Transport& t);

// Every rank but 0: answers the greeting and units until dismissed. Returns 0, or 2 when this rank's build differs
// from rank 0's (it says so on stderr).
int serve_units(Transport& t, const std::string& identity, const std::function<bool()>& should_stop);

// The worker threads of a rank for --threads `threads`: itself if positive, else the cores the launcher bound the
// process to, else its share of the machine's cores.
int threads_of_rank(int threads, int ranks_on_node);

}  // namespace evonav::study
