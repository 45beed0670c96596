// `evonav maze set`: a maze set's splits and their overlap check, and the mazes of one split written to a folder.
#include "mazes/maze_set.hpp"
#include "study/experiment.hpp"
#include "tools/cli_common.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

namespace evonav::tools {

namespace {

namespace fs = std::filesystem;

struct Args {
  std::string file, split, out, robot;
  int threads = 0;
};

void check(const Args& a) {
  if (a.out.empty() != a.split.empty()) throw InputError("give --split and --out together (or neither, for a summary)");
  if (a.threads < 0 || a.threads > 1024) throw InputError(fmt::format("--threads {}: allowed 0..1024", a.threads));
  if (!a.out.empty() && fs::exists(a.out) && !fs::is_directory(a.out))
    throw InputError(fmt::format("--out {}: exists and is not a folder", a.out));
}

int run(const Args& a) {
  const auto threads = limit_threads(a.threads);
  const auto robot = load_robot(a.robot);
  const auto set = mazes::load_maze_set(a.file);
  if (a.split.empty()) {
    study::load_set_split(a.file + ":" + set.split_names.front(), robot.radius, "maze set");  // the overlap check
    std::cout << fmt::format("maze set '{}' ({}): no maze in two splits\n", set.name, a.file);
    for (const auto& name : set.split_names) {
      const auto e = set.entries(name);
      std::cout << fmt::format("  {:<12} {:>6} mazes  {} .. {}\n", name, e.size(), e.front().label(), e.back().label());
    }
    return 0;
  }
  const auto m = study::load_set_split(a.file + ":" + a.split, robot.radius, "maze set");
  // One file per maze: two mazes that would take one file name (two maze files of one name in other folders) are
  // refused before anything is written.
  std::map<std::string, std::string> label_of;
  std::vector<std::string> names;
  for (const auto& label : m.labels) {
    names.push_back(fs::path(label).stem().string() + ".json");
    const auto [pos, fresh] = label_of.emplace(names.back(), label);
    if (!fresh)
      throw InputError(fmt::format("{}: split '{}': mazes {} and {} would both be written as {}; rename one", a.file,
                                   a.split, pos->second, label, names.back()));
  }
  const auto lock = lock_out(a.out, "maze set");
  for (std::size_t i = 0; i < m.mazes.size(); ++i)
    write_file_atomic((fs::path(a.out) / names[i]).string(), mazes::maze_text(m.mazes[i]));
  std::cerr << fmt::format("evonav maze set: {} mazes of split '{}' of '{}' in {}\n", m.mazes.size(), a.split, set.name,
                           a.out);
  return 0;
}

}  // namespace

void add_maze_set_command(CLI::App& maze, Runner& runner) {
  auto a = std::make_shared<Args>();
  auto* cmd = maze.add_subcommand("set", "A maze set's splits, checked for mazes in two splits; --split writes one");
  cmd->add_option("FILE", a->file, "maze set file (JSON)")->required();
  cmd->add_option("--split", a->split, "the split to write (train, validation, test, ...)");
  cmd->add_option("--out", a->out, "folder for the split's mazes");
  cmd->add_option("--robot", a->robot, "robot spec file: its radius for the reachability checks");
  cmd->add_option("--threads", a->threads, "worker threads (0: all cores)")->capture_default_str();
  bind(cmd, runner, a, check, run);
}

}  // namespace evonav::tools
