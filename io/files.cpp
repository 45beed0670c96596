#include "io/files.hpp"

#include "io/json_fields.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace evonav::io {

std::string read_text_file(const std::string& path, std::uintmax_t max_bytes) {
  if (path.empty()) throw InputError("(an empty path): cannot open it; give a file path");
  // O_NONBLOCK: opening a FIFO must not wait for a writer (it is refused below).
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    const int err = errno;
    if (err == EISDIR) throw InputError(fmt::format("{}: is a folder, expected a file", path));
    throw InputError(fmt::format("{}: cannot open file for reading ({})", path, std::strerror(err)));
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw InputError(fmt::format("{}: cannot read ({})", path, std::strerror(errno)));
  if (S_ISDIR(st.st_mode)) throw InputError(fmt::format("{}: is a folder, expected a file", path));
  if (!S_ISREG(st.st_mode)) {
    throw InputError(
        fmt::format("{}: is not a regular file (a device, pipe or socket); evonav reads regular files only", path));
  }
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    throw InputError(
        fmt::format("{}: is {} bytes; evonav reads input files of at most {} MiB", path, st.st_size, max_bytes >> 20));
  }
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(fmt::format("{}: cannot read ({})", path, std::strerror(errno)));
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) {  // grew while being read
      throw InputError(fmt::format("{}: is over {} MiB; evonav reads input files of at most {} MiB", path,
                                   max_bytes >> 20, max_bytes >> 20));
    }
  }
  return text;
}

nlohmann::json parse_json(const std::string& text, const std::string& what) {
  // Deeper values are refused while parsing (the callback sees each value's depth), so no later dump() or
  // destructor recurses through 10^5 levels.
  struct TooDeep {};
  const nlohmann::json::parser_callback_t depth_cap = [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
    if (depth >= kMaxJsonDepth) throw TooDeep{};  // depth counts from 0 at the outermost value
    return true;
  };
  try {
    return nlohmann::json::parse(text, depth_cap);
  } catch (const TooDeep&) {
    throw InputError(
        fmt::format("{}: JSON nested deeper than {} levels (evonav files need a handful)", what, kMaxJsonDepth));
  } catch (const nlohmann::json::exception& e) {
    // e.what() reads "[json.exception.parse_error.101] parse error at line 3, column 5: ..."
    std::string message = e.what();
    const auto at = message.find("parse error");
    throw InputError(
        fmt::format("{}: malformed JSON: {}", what, at == std::string::npos ? message : message.substr(at)));
  }
}

nlohmann::json read_json_file(const std::string& path) {
  if (!path.empty() && std::filesystem::is_directory(path)) {
    throw InputError(fmt::format("{}: is a folder, expected a JSON file", path));
  }
  return parse_json(read_text_file(path), path);
}

void write_file_atomic(const std::string& path, const std::string& content, Durability d) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (fs::is_directory(target)) throw InputError(fmt::format("{}: is a directory, expected a file path", path));
  // A name of this process's own, made exclusively: whatever sits at another name (a file left by a killed
  // process, or a link planted there) is never written through.
  static std::atomic<unsigned> serial{0};
  fs::path tmp;
  int fd = -1;
  for (int attempt = 0; fd < 0; ++attempt) {
    tmp = target.parent_path() / fmt::format(".{}.tmp{}-{}", target.filename().string(), ::getpid(), serial++);
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0 && (errno != EEXIST || attempt >= 100)) {
      throw InputError(fmt::format("{}: cannot write ({})", path, std::strerror(errno)));
    }
  }
  const auto fail = [&](const char* what) {
    const int err = errno;
    ::close(fd);
    std::error_code ec;
    fs::remove(tmp, ec);
    throw InputError(fmt::format("{}: {} ({})", path, what, std::strerror(err)));
  };
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed");
    }
    done += static_cast<std::size_t>(n);
  }
  if (d == Durability::fsync && ::fsync(fd) != 0) fail("write failed");
  if (::close(fd) != 0) {
    const int err = errno;
    std::error_code ec;
    fs::remove(tmp, ec);
    throw InputError(fmt::format("{}: write failed ({})", path, std::strerror(err)));
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(fmt::format("{}: cannot rename temporary file into place ({})", path, ec.message()));
  }
}

namespace {

// The pid of a temporary file name `.NAME.tmpPID-N`, or -1.
long temporary_pid(const std::string& name) {
  if (name.size() < 2 || name[0] != '.') return -1;
  const auto tmp = name.rfind(".tmp");
  const auto dash = name.rfind('-');
  if (tmp == std::string::npos || tmp == 0 || dash == std::string::npos || dash < tmp + 5 || dash + 1 == name.size())
    return -1;
  const auto digits = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i) {
      if (name[i] < '0' || name[i] > '9') return false;
    }
    return to > from;
  };
  if (!digits(tmp + 4, dash) || !digits(dash + 1, name.size()) || dash - tmp - 4 > 9) return -1;
  return std::stol(name.substr(tmp + 4, dash - tmp - 4));
}

}  // namespace

int remove_stale_temporaries(const std::string& dir) {
  namespace fs = std::filesystem;
  int removed = 0;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (it.depth() >= 2) it.disable_recursion_pending();  // a run folder and its figures/, an experiment's tables/
    if (it->is_symlink(ec) || !it->is_regular_file(ec)) continue;
    const long pid = temporary_pid(it->path().filename().string());
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // running, or not ours to judge
    std::error_code rm;
    if (fs::remove(it->path(), rm)) ++removed;
  }
  return removed;
}

bool make_folder(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(path, ec)) && !fs::exists(path, ec)) {
    throw InputError(
        fmt::format("{}: is a symbolic link to a missing target ({})", path, fs::read_symlink(path, ec).string()));
  }
  if (fs::exists(path, ec)) {
    if (!fs::is_directory(path, ec)) throw InputError(fmt::format("{}: exists and is not a folder", path));
    return false;
  }
  fs::create_directories(path, ec);
  if (ec) throw InputError(fmt::format("{}: cannot create the folder ({})", path, ec.message()));
  return true;
}

void make_own_folder(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(path, ec))) {
    throw InputError(
        fmt::format("{}: is a symbolic link (to {}); evonav makes this folder itself and does not write "
                    "through links in its output: remove it",
                    path, fs::read_symlink(path, ec).string()));
  }
  make_folder(path);
}

std::string first_link_below(const std::string& root, const std::string& path) {
  namespace fs = std::filesystem;
  fs::path at(root);
  std::error_code ec;
  for (const auto& part : fs::path(path).lexically_relative(root)) {
    if (part == "." || part.empty()) continue;
    at /= part;
    if (fs::is_symlink(fs::symlink_status(at, ec))) return at.string();
  }
  return "";
}

void append_file(const std::string& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0 && errno == ELOOP) {
    throw InputError(fmt::format("{}: is a symbolic link; evonav writes its own files, not through links", path));
  }
  if (fd < 0) throw InputError(fmt::format("{}: cannot write ({})", path, std::strerror(errno)));
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      throw InputError(fmt::format("{}: write failed ({})", path, std::strerror(err)));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) throw InputError(fmt::format("{}: write failed ({})", path, std::strerror(errno)));
}

}  // namespace evonav::io
