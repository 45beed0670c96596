#include "io/process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>

extern char** environ;

namespace evonav::io {

namespace {

std::vector<char*> arg_vector(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  return args;
}

int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Starts `argv` (searched on PATH) in `dir` (empty: here) with its standard input from `input` (-1: /dev/null) and
// its output on /dev/null. Returns the pid, or -1 with errno set.
pid_t start(const std::vector<std::string>& argv, int input, const std::string& dir) {
  auto args = arg_vector(argv);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (input >= 0) {
    posix_spawn_file_actions_adddup2(&fa, input, 0);
  } else {
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  }
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  if (!dir.empty()) posix_spawn_file_actions_addchdir_np(&fa, dir.c_str());
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    errno = rc;
    return -1;
  }
  return pid;
}

}  // namespace

int run_program(const std::vector<std::string>& argv, const std::string& dir) {
  const pid_t pid = start(argv, -1, dir);
  return pid < 0 ? -1 : wait_for(pid);
}

ProgramInput::ProgramInput(const std::vector<std::string>& argv) {
  int p[2];
  if (::pipe2(p, O_CLOEXEC) != 0) throw std::runtime_error("cannot make a pipe: " + std::string(std::strerror(errno)));
  const pid_t pid = start(argv, p[0], "");
  const int error = errno;
  ::close(p[0]);
  if (pid < 0) {
    ::close(p[1]);
    throw std::runtime_error("cannot start " + argv.front() + ": " + std::strerror(error));
  }
  fd_ = p[1];
  pid_ = pid;
}

ProgramInput::~ProgramInput() {
  if (pid_ >= 0) finish();
}

bool ProgramInput::write(const void* data, std::size_t size) {
  if (fd_ < 0) return false;
  // SIGPIPE is blocked in this thread while writing, and a pending one taken back, so that an encoder that exits
  // early shows as a failed write instead of ending the process.
  sigset_t pipe_set, old;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old);
  const char* p = static_cast<const char*>(data);
  bool ok = true;
  while (size > 0) {
    const ssize_t n = ::write(fd_, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ok = false;
      break;
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  if (!ok) {
    const timespec zero{0, 0};
    sigtimedwait(&pipe_set, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return ok;
}

int ProgramInput::finish() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  const int rc = pid_ >= 0 ? wait_for(pid_) : -1;
  pid_ = -1;
  return rc;
}

}  // namespace evonav::io
