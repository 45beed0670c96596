// Helpers shared by the `evonav` subcommands: strict number parsing, input loading, atomic output files.
#pragma once

#include "engine/pose.hpp"
#include "engine/robot.hpp"
#include "io/enum_names.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/lock.hpp"
#include "io/number.hpp"
#include "mazes/maze.hpp"

#include <CLI/CLI.hpp>

#include <tbb/global_control.h>

#include <chrono>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace evonav::tools {

using io::InputError;
using io::number;
using io::write_file_atomic;

// What a subcommand runs after parsing; returns the exit code.
using Runner = std::function<int()>;

// Comma-separated finite numbers; `what` names the option in messages ("--pose").
std::vector<double> parse_numbers(const std::string& text, const std::string& what, std::size_t count);
// "X,Y,HEADING_DEG" -> pose in cm and radians.
engine::Pose parse_pose(const std::string& text, const std::string& what);
// Comma-separated non-negative integers.
std::vector<int> parse_indices(const std::string& text, const std::string& what);

// Loads the robot spec (defaults when path is empty) and the maze validated for that robot's radius: a maze file, or
// a maze of a set split as SETFILE:SPLIT#LABEL (as genomes record their training mazes).
engine::RobotSpec load_robot(const std::string& path);
mazes::Maze load_maze_for(const std::string& path, const engine::RobotSpec& robot);
// Warns on stderr ("evonav COMMAND: warning: FILE: target 1 cannot be reached ...") when a maze has an unreachable
// target or a sealed start for a robot of `radius`. A generated maze's recorded measures answer when they were made
// for that radius; other mazes are checked (mazes/cspace.hpp). Each file is checked once per process.
void warn_if_unreachable(const mazes::Maze& maze, const std::string& file, double radius, const std::string& command);

// The start pose from --start K or --pose X,Y,H (exactly one given), checked against the maze.
engine::Pose choose_start(const mazes::Maze& maze, const engine::RobotSpec& robot, int start_index,
                          const std::string& pose_text);

// SIGINT/SIGTERM set a flag that long commands poll between generations; stop_signal() is it (0 = none).
void install_stop_signals();
int stop_signal();
// "SIGTERM" or "SIGINT" for the signal that stopped the command, and its exit code 128 + signal (130 if none).
std::string stop_signal_name();
int stop_exit_code();
// Locks the output folder of a command (OUT/.lock, io::FolderLock; a second process on it exits 2 naming the
// holder's pid) and prints the note "evonav COMMAND: took over ..." when a killed process had left the lock; removes
// the temporary files that writes of processes no longer running left in OUT (io::remove_stale_temporaries).
std::unique_ptr<io::FolderLock> lock_out(const std::string& out, const std::string& command);
// Limits oneTBB to `threads` workers (0 = all cores) for the lifetime of the returned object.
std::unique_ptr<tbb::global_control> limit_threads(int threads);
// --generations: "P1+P2", or "N" for N phase-2 generations with phase 1 as configured (P1 returned as -1).
std::pair<int, int> parse_generations(const std::string& text);
// --set KEY=VALUE into a config's JSON, KEY a dotted path (robot.ir_range); the config's reader checks the field.
void set_field(nlohmann::json& j, const std::string& assignment);

// One progress line: on a terminal rewritten in place and cleared to its end; into a file or pipe (a log), a plain
// line at most every 30 seconds; nothing when quiet.
class ProgressLine {
 public:
  ProgressLine(bool tty, bool quiet) : tty_(tty), quiet_(quiet) {}
  void show(const std::string& text) {
    if (quiet_) return;
    if (tty_) {
      std::cerr << "\r" << text << "\x1b[K" << std::flush;
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (printed_ && now - last_ < std::chrono::seconds(30)) return;
    printed_ = true;
    last_ = now;
    std::cerr << text << "\n" << std::flush;
  }
  void done() {
    if (tty_ && !quiet_) std::cerr << "\n";
  }

 private:
  bool tty_, quiet_;
  bool printed_ = false;
  std::chrono::steady_clock::time_point last_;
};

// The command that runs: "evonav" and the arguments as given, each quoted for a POSIX shell where it needs it
// (set_command_line records them at start).
void set_command_line(int argc, char** argv);
const std::string& command_line();

// "1:02:03" (or "2:03" under an hour) for a duration in seconds, for progress lines.
std::string clock_text(double seconds);

// A bundled maze ("training", "testing"): mazes/NAME.json if it exists here, else the one in the source tree.
std::string default_maze(const std::string& name);

// The value `text` names in `names`; throws InputError "OPTION: 'x' is unknown (allowed: a, b)" otherwise.
template <class E, std::size_t N>
E option_choice(const io::EnumNames<E, N>& names, const std::string& text, const std::string& option) {
  if (const auto v = io::find_value(names, text)) return *v;
  throw InputError(option + ": " + io::unknown_name(names, text));
}

// Binds a parsed subcommand to its work: after parsing, `runner` becomes check(args) then run(args). Every
// subcommand is an Args struct, a check(const Args&) that throws InputError for bad input before anything is
// written, and a run(const Args&) returning the exit code.
template <class Args>
void bind(CLI::App* cmd, Runner& runner, std::shared_ptr<Args> args, void (*check)(const Args&),
          int (*run)(const Args&)) {
  cmd->callback([&runner, args, check, run] {
    runner = [args, check, run] {
      check(*args);
      return run(*args);
    };
  });
}

// Registration of each subcommand (one file each).
void add_sense_command(CLI::App& app, Runner& run);
void add_drive_command(CLI::App& app, Runner& run);
void add_genome_random_command(CLI::App& genome, Runner& run);
void add_genome_eval_command(CLI::App& genome, Runner& run);
void add_genome_inspect_command(CLI::App& genome, Runner& run);
void add_evolve_command(CLI::App& app, Runner& run);
void add_config_defaults_command(CLI::App& config, Runner& run);
void add_config_algorithms_command(CLI::App& config, Runner& run);
void add_render_command(CLI::App& app, Runner& run);
void add_maze_render_command(CLI::App& maze, Runner& run);
void add_maze_check_command(CLI::App& maze, Runner& run);
void add_maze_generate_command(CLI::App& maze, Runner& run);
void add_maze_set_command(CLI::App& maze, Runner& run);
void add_experiment_command(CLI::App& app, Runner& run);
void add_test_command(CLI::App& app, Runner& run);
void add_imitate_command(CLI::App& app, Runner& run);
void add_study_command(CLI::App& app, Runner& run);
void add_compare_command(CLI::App& app, Runner& run);
void add_view_command(CLI::App& app, Runner& run);

}  // namespace evonav::tools
