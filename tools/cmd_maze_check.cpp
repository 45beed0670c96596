// `evonav maze check`: reachability and difficulty of maze files in configuration space (mazes/cspace.hpp), as a
// table or as JSON; exit 2 when a target is unreachable or a start sealed.
#include "mazes/cspace.hpp"
#include "tools/cli_common.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

namespace evonav::tools {

namespace {

struct Args {
  std::vector<std::string> files;
  std::string robot;
  bool json = false;
  double turn_deg = 20.0;
};

void check(const Args& a) {
  if (!(a.turn_deg > 0.0 && a.turn_deg <= 180.0))
    throw InputError(fmt::format("--turn-threshold {}: allowed (0, 180] degrees", a.turn_deg));
}

std::string table(const std::string& file, const mazes::MazeCheck& c) {
  std::string out = fmt::format("{}: {} walls, free area {:.1f}%, {}\n", file, c.wall_count,
                                100.0 * c.free_area_fraction,
                                c.reachable() ? "every target reachable from every start" : "NOT REACHABLE");
  out += "  start  target  reachable  path_cm  gap_cm  turns  line_of_sight\n";
  for (const auto& p : c.pairs) {
    out += p.reachable ? fmt::format("  {:>5}  {:>6}  {:>9}  {:>7.2f}  {:>6.2f}  {:>5}  {:>13}\n", p.start, p.target,
                                     "yes", p.shortest_path_cm, p.min_clearance_cm, p.turns,
                                     p.line_of_sight ? "yes" : "no")
                       : fmt::format("  {:>5}  {:>6}  {:>9}  {:>7}  {:>6}  {:>5}  {:>13}\n", p.start, p.target, "NO",
                                     "-", "-", "-", p.line_of_sight ? "yes" : "no");
  }
  return out;
}

int run(const Args& a) {
  const auto robot = load_robot(a.robot);
  mazes::CheckOptions o;
  o.radius = robot.radius;
  o.touch_radius = robot.touch_radius;
  o.turn_threshold_deg = a.turn_deg;
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  std::string text;
  int code = 0;
  for (const auto& f : a.files) {
    const auto c = mazes::check_maze(load_maze_for(f, robot), o);
    if (!c.reachable()) {
      std::cerr << fmt::format("evonav maze check: {}: {}\n", f, mazes::unreachable_message(c));
      code = 2;
    }
    all.push_back(mazes::check_json(f, c));
    text += table(f, c);
  }
  if (a.json) {
    std::cout << (all.size() == 1 ? all[0] : all).dump(2) << "\n";
  } else {
    std::cout << text;
  }
  return code;
}

}  // namespace

void add_maze_check_command(CLI::App& maze, Runner& runner) {
  auto a = std::make_shared<Args>();
  auto* cmd = maze.add_subcommand(
      "check", "Reachability and difficulty of mazes for the robot disc: exit 2 if a target cannot be reached");
  cmd->add_option("FILE", a->files, "maze files (JSON)")->required();
  cmd->add_option("--robot", a->robot, "robot spec file (JSON): its radius (default: the standard robot, 2.75 cm)");
  cmd->add_option("--turn-threshold", a->turn_deg, "a bend of the shortest path of at least this many degrees is a turn")
      ->capture_default_str();
  cmd->add_flag("--json", a->json, "print JSON: one object per file (an array for several files)");
  bind(cmd, runner, a, check, run);
}

}  // namespace evonav::tools
