#include "io/lock.hpp"

#include "io/files.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>

namespace evonav::io {

namespace {

// The pid a lock file holds: its first few bytes, if they are a number; "" otherwise (a file that is not
// evonav's is never echoed).
std::string read_pid(int fd) {
  char buf[24];
  const ssize_t n = ::pread(fd, buf, sizeof buf, 0);
  std::string text(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  if (text.empty() || text.size() > 10 || text.find_first_not_of("0123456789") != std::string::npos) return "";
  return text;
}

bool process_alive(const std::string& pid) {
  const long p = std::stol(pid);
  return p > 0 && p <= 4194304 && (::kill(static_cast<pid_t>(p), 0) == 0 || errno == EPERM);
}

}  // namespace

FolderLock::FolderLock(const std::string& folder)
    : folder_(folder), path_((std::filesystem::path(folder) / ".lock").string()) {
  created_ = make_folder(folder);
  const auto fail = [&](const std::string& what) {
    const int err = errno;
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    std::error_code ec;
    if (created_) std::filesystem::remove(folder_, ec);
    throw InputError(fmt::format("{}: {} ({})", path_, what, std::strerror(err)));
  };
  for (;;) {
    // Never through a link: a planted .lock link would make evonav write its pid into the link's target.
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
    if (fd_ < 0 && errno == ELOOP) {
      throw InputError(
          fmt::format("{}: is a symbolic link; evonav's lock files are regular files it makes itself: "
                      "remove it",
                      path_));
    }
    if (fd_ < 0) fail("cannot create the lock file");
    struct stat st {};
    if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
      ::close(fd_);
      fd_ = -1;
      throw InputError(
          fmt::format("{}: is not a regular file; evonav's lock files are regular files: remove it", path_));
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      if (errno != EWOULDBLOCK) fail("cannot lock");
      const std::string holder = read_pid(fd_);
      ::close(fd_);
      fd_ = -1;
      throw InputError(
          fmt::format("{}: in use by another evonav process ({}); wait for it to end or stop it, then "
                      "run the command again",
                      folder_, holder.empty() ? "its lock file holds no pid yet" : "pid " + holder));
    }
    // The file may have been removed by its previous holder between open and flock: lock the file at the path.
    struct stat held {
    }, now{};
    if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &now) == 0 && held.st_ino == now.st_ino &&
        held.st_dev == now.st_dev) {
      break;
    }
    ::close(fd_);
  }
  const std::string previous = read_pid(fd_);
  if (!previous.empty()) {
    note_ = process_alive(previous)
                ? fmt::format(
                      "took over {} left by pid {}, which is running but does not hold the lock (the file was "
                      "left behind or copied)",
                      path_, previous)
                : fmt::format("took over {} left by pid {}, which has ended", path_, previous);
  }
  const std::string pid = fmt::format("{}\n", ::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    ::unlink(path_.c_str());
    fail("cannot write the lock file");
  }
}

FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while still holding it (see the inode check above)
  ::close(fd_);
  std::error_code ec;
  if (created_ && std::filesystem::is_empty(folder_, ec)) std::filesystem::remove(folder_, ec);
}

}  // namespace evonav::io
