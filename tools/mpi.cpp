#include "tools/mpi.hpp"

#include "tools/cli_common.hpp"

#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/sha256.hpp"
#include "study/mpi/mpi_plugin.hpp"

#include <dlfcn.h>
#include <fmt/format.h>
#include <gnu/libc-version.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

namespace evonav::tools {

namespace {

// The size of the job from the launcher's environment (OpenMPI's mpirun, MPICH/Hydra and PMI, Slurm's srun); 1
// without one.
int job_size_from_environment() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "SLURM_STEP_NUM_TASKS"}) {
    if (const char* v = std::getenv(name)) return std::max(1, std::atoi(v));
  }
  return 1;
}

template <class F>
F* symbol(void* lib, const char* name) {
  void* f = ::dlsym(lib, name);
  if (!f) throw io::InputError(fmt::format("libevonav_mpi.so has no {}", name));
  return reinterpret_cast<F*>(f);
}

class MpiTransport final : public study::Transport {
 public:
  explicit MpiTransport(void* lib)
      : rank_fn_(symbol<decltype(evonav_mpi_rank)>(lib, "evonav_mpi_rank")),
        size_fn_(symbol<decltype(evonav_mpi_size)>(lib, "evonav_mpi_size")),
        local_fn_(symbol<decltype(evonav_mpi_local_size)>(lib, "evonav_mpi_local_size")),
        send_fn_(symbol<decltype(evonav_mpi_send)>(lib, "evonav_mpi_send")),
        probe_fn_(symbol<decltype(evonav_mpi_probe)>(lib, "evonav_mpi_probe")),
        recv_fn_(symbol<decltype(evonav_mpi_recv)>(lib, "evonav_mpi_recv")),
        finalize(symbol<decltype(evonav_mpi_finalize)>(lib, "evonav_mpi_finalize")),
        abort(symbol<decltype(evonav_mpi_abort)>(lib, "evonav_mpi_abort")) {}

  void start() {
    rank_ = rank_fn_();
    size_ = size_fn_();
    local_ = local_fn_();
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  int ranks_on_node() const override { return local_; }
  void send(int to, int tag, const std::string& bytes) override {
    if (send_fn_(to, tag, bytes.data(), static_cast<long long>(bytes.size())) != 0) {
      throw std::runtime_error(fmt::format("MPI: sending {} bytes to rank {} failed", bytes.size(), to));
    }
  }
  std::optional<study::Message> receive() override {
    study::Message m;
    long long size = 0;
    if (!probe_fn_(&m.from, &m.tag, &size)) return std::nullopt;
    m.bytes.resize(static_cast<std::size_t>(size));
    if (recv_fn_(m.from, m.tag, m.bytes.data(), size) != 0) throw std::runtime_error("MPI: receiving failed");
    return m;
  }

 private:
  decltype(evonav_mpi_rank)* rank_fn_;
  decltype(evonav_mpi_size)* size_fn_;
  decltype(evonav_mpi_local_size)* local_fn_;
  decltype(evonav_mpi_send)* send_fn_;
  decltype(evonav_mpi_probe)* probe_fn_;
  decltype(evonav_mpi_recv)* recv_fn_;
  int rank_ = 0, size_ = 1, local_ = 1;

 public:
  decltype(evonav_mpi_finalize)* finalize;
  decltype(evonav_mpi_abort)* abort;
};

std::unique_ptr<MpiTransport> g_job;

// libevonav_mpi.so: $EVONAV_MPI_LIBRARY, else beside the build tree's binary, else the loader's search.
void* open_mpi_library() {
  std::vector<std::string> tried;
  if (const char* env = std::getenv("EVONAV_MPI_LIBRARY")) tried.push_back(env);
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) tried.push_back((exe.parent_path().parent_path() / "study" / "libevonav_mpi.so").string());
  tried.push_back("libevonav_mpi.so");
  std::string errors;
  for (const auto& path : tried) {
    // RTLD_GLOBAL: OpenMPI opens its own components, which need its symbols.
    if (void* lib = ::dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL)) return lib;
    errors += fmt::format("\n  {}: {}", path, ::dlerror());
  }
  throw io::InputError(
      fmt::format("started by mpirun with {} processes, but this evonav was built without MPI "
                  "(install libopenmpi-dev and openmpi-bin, then rebuild), or its "
                  "libevonav_mpi.so cannot be opened:{}",
                  job_size_from_environment(), errors));
}

}  // namespace

std::string build_identity() {
  std::string binary = "unknown";
  try {
    binary = io::sha256_hex(io::read_text_file("/proc/self/exe", io::kAnySize)).substr(0, 16);
  } catch (const io::InputError&) {
  }
  return fmt::format("evonav {}, binary sha256 {}, glibc {}", EVONAV_VERSION, binary, gnu_get_libc_version());
}

std::optional<int> start_cluster(int& argc, char**& argv) {
  if (job_size_from_environment() <= 1) return std::nullopt;
  void* lib = nullptr;
  try {
    lib = open_mpi_library();
  } catch (const io::InputError& e) {
    std::cerr << "evonav: " << e.what() << "\n";
    return 2;
  }
  g_job = std::make_unique<MpiTransport>(lib);
  if (symbol<decltype(evonav_mpi_init)>(lib, "evonav_mpi_init")(&argc, &argv) != 0) {
    std::cerr << "evonav: MPI_Init failed\n";
    return 2;
  }
  g_job->start();
  if (g_job->size() != job_size_from_environment()) {
    // e.g. srun with an MPI built without Slurm's PMI: every process would be a rank 0 of its own.
    std::cerr << fmt::format(
        "evonav: the launcher started {} processes, but MPI sees a job of {}; launch with mpirun, "
        "or give srun the --mpi type your MPI library supports\n",
        job_size_from_environment(), g_job->size());
    g_job->finalize();
    return 2;
  }
  const std::string identity = build_identity();
  if (g_job->rank() != 0) {
    install_stop_signals();  // mpirun passes SIGINT/SIGTERM on: a unit in progress stops and its part comes back
    const int code = study::serve_units(*g_job, identity, [] { return stop_signal() != 0; });
    g_job->finalize();
    return code;
  }
  try {
    study::greet_workers(*g_job, identity);
  } catch (const io::InputError& e) {
    std::cerr << "evonav: " << e.what() << "\n";
    g_job->finalize();
    return 2;
  }
  return std::nullopt;
}

study::Transport* cluster() { return g_job.get(); }

void end_cluster() {
  if (!g_job) return;
  study::dismiss_workers(*g_job);
  g_job->finalize();
  g_job.reset();
}

void abort_cluster(int code) {
  if (g_job) g_job->abort(code);
  std::exit(code);
}

void spread_over_cluster(study::ExperimentHooks& hooks, int threads) {
  if (!g_job) return;
  hooks.run_units = [threads](const std::vector<study::RunRef>& refs, const std::string& stage,
                              const study::ExperimentHooks& h) {
    try {
      return study::run_runs_on_cluster(*g_job, refs, stage, h, threads);
    } catch (const std::exception& e) {
      std::cerr << "evonav: " << e.what() << "\n";
      abort_cluster(2);
    }
  };
}

void spread_over_cluster(trials::TrialOptions& options, int threads) {
  if (!g_job) return;
  options.run_units = [threads](const std::vector<trials::TrialGenome>& genomes,
                                const std::vector<trials::TrialMaze>& mazes, const trials::TrialOptions& o,
                                std::size_t total) {
    try {
      return study::run_trials_on_cluster(*g_job, genomes, mazes, o, total, threads);
    } catch (const trials::Interrupted&) {
      throw;
    } catch (const std::exception& e) {
      std::cerr << "evonav: " << e.what() << "\n";
      abort_cluster(2);
    }
  };
}

int default_threads() { return study::threads_of_rank(0, g_job ? g_job->ranks_on_node() : 1); }

}  // namespace evonav::tools
