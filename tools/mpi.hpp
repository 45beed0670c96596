// Running as one process of an MPI job: `mpirun -np N evonav experiment|study ...`. Every rank but 0
// serves units (study/mpi_scheduler.hpp) and exits; rank 0 runs the command, its runs spread over the job.
// libevonav_mpi.so is opened only when the environment says this process was started by mpirun or srun with more
// than one process, so plain commands never load MPI.
#pragma once

#include "study/mpi/mpi_scheduler.hpp"

#include <optional>
#include <string>

namespace evonav::tools {

// Called first by main. Without a job of several processes: nullopt (a plain run). A serving rank returns its exit
// code when dismissed. Rank 0 returns nullopt after the greeting; an evonav built without MPI exits 2, saying so.
std::optional<int> start_cluster(int& argc, char**& argv);
// The job's transport on rank 0, or nullptr without a job.
study::Transport* cluster();
// Rank 0, when the command is done: dismisses the other ranks and ends MPI.
void end_cluster();
// Ends every rank of the job at once with `code` (after an error in the middle of scheduling).
[[noreturn]] void abort_cluster(int code);
// "evonav 0.1.0, binary sha256 0123456789abcdef, glibc 2.36": what every rank must share.
std::string build_identity();
// Rank 0 of a job: lets `hooks` spread the runs over the job (an error ends the job with exit code 2, after the
// message). Without a job it leaves them alone.
void spread_over_cluster(study::ExperimentHooks& hooks, int threads);
// The same for the trials of evonav test (a stop still throws trials::Interrupted).
void spread_over_cluster(trials::TrialOptions& options, int threads);
// The default --threads: all cores, or this rank's share of its machine under a job.
int default_threads();

}  // namespace evonav::tools
