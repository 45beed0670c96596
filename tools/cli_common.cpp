#include "tools/cli_common.hpp"

#include "evolution/training.hpp"
#include "io/files.hpp"
#include "mazes/cspace.hpp"
#include "tools/mpi.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <mutex>
#include <numbers>
#include <set>
#include <thread>

namespace evonav::tools {

namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const auto comma = text.find(',', begin);
    parts.push_back(text.substr(begin, comma - begin));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return parts;
}

volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int sig) { g_signal = sig; }

}  // namespace

std::vector<double> parse_numbers(const std::string& text, const std::string& what, std::size_t count) {
  const auto parts = split(text);
  if (parts.size() != count) {
    throw InputError(
        fmt::format("{} '{}': expected {} comma-separated numbers, got {}", what, text, count, parts.size()));
  }
  std::vector<double> out;
  for (const auto& p : parts) {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), v);
    if (p.empty() || ec != std::errc() || end != p.data() + p.size()) {
      throw InputError(fmt::format("{} '{}': '{}' is not a number", what, text, p));
    }
    if (!std::isfinite(v)) throw InputError(fmt::format("{} '{}': '{}' is not a finite number", what, text, p));
    out.push_back(v);
  }
  return out;
}

engine::Pose parse_pose(const std::string& text, const std::string& what) {
  const auto v = parse_numbers(text, what + " (X,Y,HEADING_DEG)", 3);
  const double heading = v[2] * std::numbers::pi / 180.0;
  if (!std::isfinite(heading)) {
    throw InputError(
        fmt::format("{} '{}': heading {} degrees is too large (allowed: |heading| < 1e300 degrees)", what, text, v[2]));
  }
  return {v[0], v[1], heading};
}

std::vector<int> parse_indices(const std::string& text, const std::string& what) {
  std::vector<int> out;
  if (text.empty()) return out;
  for (const auto& p : split(text)) {
    int v = 0;
    const auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), v);
    if (p.empty() || ec != std::errc() || end != p.data() + p.size() || v < 0) {
      throw InputError(fmt::format("{} '{}': '{}' is not a non-negative integer", what, text, p));
    }
    out.push_back(v);
  }
  return out;
}

engine::RobotSpec load_robot(const std::string& path) {
  return path.empty() ? engine::RobotSpec{} : engine::load_robot_spec(path);
}

mazes::Maze load_maze_for(const std::string& path, const engine::RobotSpec& robot) {
  return mazes::load_maze_ref(path, robot.radius);  // a file, or SETFILE:SPLIT#LABEL
}

void warn_if_unreachable(const mazes::Maze& maze, const std::string& file, double radius, const std::string& command) {
  static std::mutex mu;
  static std::set<std::pair<std::string, double>> seen;
  {
    std::lock_guard lock(mu);
    if (!seen.insert({file, radius}).second) return;
  }
  if (maze.measures && maze.measures->radius == radius) {
    if (!maze.measures->reachable) {
      std::cerr << fmt::format("evonav {}: warning: {}: a target cannot be reached (its recorded measures)\n", command,
                               file);
    }
    return;
  }
  mazes::CheckOptions o;
  o.radius = radius;
  const auto c = mazes::check_maze(maze, o);
  if (!c.reachable()) {
    std::cerr << fmt::format("evonav {}: warning: {}: {} (see evonav maze check)\n", command, file,
                             mazes::unreachable_message(c));
  }
}

engine::Pose choose_start(const mazes::Maze& maze, const engine::RobotSpec& robot, int start_index,
                          const std::string& pose_text) {
  const bool by_index = start_index >= 0;
  if (by_index == !pose_text.empty()) throw InputError("give exactly one of --start K and --pose X,Y,HEADING_DEG");
  if (by_index) {
    if (start_index >= static_cast<int>(maze.starts.size())) {
      throw InputError(
          fmt::format("--start {}: the maze '{}' has starts 0..{}", start_index, maze.name, maze.starts.size() - 1));
    }
    const auto& s = maze.starts[start_index];
    return {s.position.x, s.position.y, s.heading};
  }
  const engine::Pose p = parse_pose(pose_text, "--pose");
  if (p.x < 0.0 || p.x > maze.width || p.y < 0.0 || p.y > maze.height) {
    throw InputError(fmt::format("--pose {}: lies outside maze '{}' (allowed: x in 0..{}, y in 0..{} cm)", pose_text,
                                 maze.name, maze.width, maze.height));
  }
  const double c = mazes::clearance(maze, p.position());
  if (c <= robot.radius) {
    throw InputError(
        fmt::format("--pose {}: the robot disc (radius {} cm) {} a wall or obstacle of maze '{}' "
                    "(clearance {:.4g} cm)",
                    pose_text, robot.radius, c < 0 ? "lies inside" : "overlaps or touches", maze.name, c));
  }
  return p;
}

std::string default_maze(const std::string& name) {
  const std::string local = "mazes/" + name + ".json";
  if (std::filesystem::exists(local)) return local;
  // The bundled mazes beside the binary: PREFIX/share/evonav/mazes when installed; in a build tree BUILD/share/evonav
  // links to the source's mazes, and the path is given through the link as the source's own.
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  const auto bundled = exe.parent_path().parent_path() / "share" / "evonav" / local;
  if (!ec && std::filesystem::exists(bundled, ec)) return std::filesystem::canonical(bundled, ec).string();
  return local;  // not found: the reader's error names it
}

namespace {
std::string g_command_line = "evonav";
}

void set_command_line(int argc, char** argv) {
  g_command_line = "evonav";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool plain = !arg.empty() && arg.find_first_not_of(
                                           "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                           "0123456789-_./:=,+@%") == std::string::npos;
    if (plain) {
      g_command_line += " " + arg;
      continue;
    }
    std::string quoted = "'";
    for (const char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    g_command_line += " " + quoted + "'";
  }
}

const std::string& command_line() { return g_command_line; }

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  return s >= 3600 ? fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60)
                   : fmt::format("{}:{:02}", s / 60, s % 60);
}

void install_stop_signals() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

int stop_signal() { return g_signal; }

std::string stop_signal_name() { return stop_signal() == SIGTERM ? "SIGTERM" : "SIGINT"; }

int stop_exit_code() { return 128 + (stop_signal() != 0 ? stop_signal() : SIGINT); }

std::unique_ptr<io::FolderLock> lock_out(const std::string& out, const std::string& command) {
  auto lock = std::make_unique<io::FolderLock>(out);
  io::remove_stale_temporaries(out);  // of a write that a kill interrupted here (before the note, which ends the start)
  if (!lock->note().empty()) std::cerr << fmt::format("evonav {}: {}\n", command, lock->note());
  return lock;
}

std::unique_ptr<tbb::global_control> limit_threads(int threads) {
  if (threads < 0 || threads > 1024)
    throw InputError(fmt::format("--threads {}: allowed 1..1024 (0 = all cores)", threads));
  const int n = threads == 0 ? default_threads() : threads;
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, n);
}

std::pair<int, int> parse_generations(const std::string& text) {
  const auto plus = text.find('+');
  const auto bad = [&] {
    return InputError(
        fmt::format("--generations '{}': expected P1+P2 (phase-1 and phase-2 generations, e.g. 50+250) or N (N phase-2 "
                    "generations, phase 1 as configured)",
                    text));
  };
  if (plus == std::string::npos) {
    const auto n = parse_indices(text, "--generations");
    if (n.size() != 1) throw bad();
    if (n[0] < 1) throw InputError(fmt::format("--generations '{}': needs at least one generation", text));
    return {-1, n[0]};
  }
  const auto p1 = parse_indices(text.substr(0, plus), "--generations");
  const auto p2 = parse_indices(text.substr(plus + 1), "--generations");
  if (p1.size() != 1 || p2.size() != 1) throw bad();
  if (p1[0] + p2[0] < 1) throw InputError(fmt::format("--generations '{}': needs at least one generation", text));
  return {p1[0], p2[0]};
}

void set_field(nlohmann::json& j, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(
        fmt::format("--set '{}': expected KEY=VALUE, KEY a config field by dotted path (e.g. "
                    "robot.ir_range=4, params.neurons=12)",
                    assignment));
  }
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  // A value that reads as JSON (a number, true/false, null, an array or object, a quoted string) is that; anything
  // else is a string, so mode=soop-f1 needs no quotes.
  nlohmann::json value = nlohmann::json::parse(text, nullptr, false);
  if (value.is_discarded()) value = text;
  nlohmann::json* at = &j;
  std::size_t from = 0;
  while (true) {
    const auto dot = key.find('.', from);
    const std::string part = key.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    if (part.empty()) throw InputError(fmt::format("--set '{}': empty field name in '{}'", assignment, key));
    if (!at->is_object()) {
      throw InputError(fmt::format("--set '{}': {} is not an object", assignment, key.substr(0, from - 1)));
    }
    if (dot == std::string::npos) {
      (*at)[part] = value;
      return;
    }
    at = &(*at)[part];
    if (at->is_null()) *at = nlohmann::json::object();
    from = dot + 1;
  }
}

}  // namespace evonav::tools
