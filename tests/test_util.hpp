// Small helpers shared by the tests: building mazes in code, degrees, running the CLI.
#pragma once

#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/sha256.hpp"
#include "mazes/maze.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <unistd.h>
#include <array>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>

extern char** environ;
#include <numbers>
#include <string>
#include <vector>

namespace evonav::testing {

inline constexpr double kDeg = std::numbers::pi / 180.0;

// An empty arena with optional inner geometry; one start at its centre unless given.
inline mazes::Maze arena(double w, double h, std::vector<mazes::Segment> segments = {},
                         std::vector<mazes::Vec2> targets = {}, std::vector<mazes::Box> boxes = {},
                         std::vector<mazes::Circle> circles = {}) {
  mazes::Maze m;
  m.name = "test";
  m.width = w;
  m.height = h;
  m.segments = std::move(segments);
  m.boxes = std::move(boxes);
  m.circles = std::move(circles);
  m.targets = targets.empty() ? std::vector<mazes::Vec2>{{w - 5, h - 5}} : std::move(targets);
  m.starts = {{{w / 2, h / 2}, 0.0}};
  return m;
}

// The message of the io::InputError that f throws, or "no error".
inline std::string input_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "no error";
}

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs the evonav binary with `args` (a shell-quoted string).
inline CommandResult run_evonav(const std::string& args, const std::string& env = "") {
  static int counter = 0;
  const std::string err_path =
      ::testing::TempDir() + "evonav_err_" + std::to_string(::getpid()) + "_" + std::to_string(++counter) + ".txt";
  const std::string cmd = env + " " EVONAV_BINARY " " + args + " 2>" + err_path;
  CommandResult r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (FILE* f = std::fopen(err_path.c_str(), "r")) {
    while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) r.err.append(buf.data(), n);
    std::fclose(f);
  }
  std::remove(err_path.c_str());
  return r;
}

// Starts the evonav binary with `args` (split on spaces) in the background, stderr to `err_path`; returns its pid.
inline pid_t spawn(const std::string& args, const std::string& err_path = "/dev/null") {
  std::vector<std::string> parts = {EVONAV_BINARY};
  std::istringstream in(args);
  for (std::string w; in >> w;) parts.push_back(w);
  std::vector<char*> argv;
  for (auto& p : parts) argv.push_back(p.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

// The bytes of a file ("" if it cannot be read).
inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes an edited checkpoint as a run writes one: an unfinished one (it carries a digest) sealed again, so that a
// test of the checks behind the digest reaches them.
inline void write_sealed_checkpoint(const std::string& path, nlohmann::json cp) {
  if (cp.is_object() && cp.contains("digest")) cp["digest"] = std::string(64, '0');
  io::write_file_atomic(path, io::seal_digest(cp.dump() + "\n", "digest"));
}

inline std::string source(const std::string& rel) { return std::string(EVONAV_SOURCE_DIR) + "/" + rel; }

}  // namespace evonav::testing
