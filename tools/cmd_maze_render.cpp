// `evonav maze render`: draw a maze with its targets and start poses.
#include "render/figure.hpp"
#include "tools/cli_common.hpp"
#include "tools/renderer.hpp"

#include <fmt/format.h>

#include <iostream>
#include <memory>

namespace evonav::tools {

namespace {

struct Args {
  std::string file, out, robot;
  double scale = 10.0;
};

void check(const Args& a) {
  if (!(a.scale >= 1.0 && a.scale <= 40.0)) throw InputError(fmt::format("--scale {}: allowed 1..40 px/cm", a.scale));
}

int run(const Args& a) {
  const auto robot = load_robot(a.robot);
  const auto maze = load_maze_for(a.file, robot);
  render::FigureOptions fo;
  fo.scale = a.scale;
  fo.robot_radius = robot.radius;
  fo.title = fmt::format("maze '{}' ({} x {} cm)", maze.name, maze.width, maze.height);
  fo.caption = a.file;
  draw_maze(maze, fo, a.out);
  std::cerr << fmt::format("evonav maze render: {} written\n", a.out);
  return 0;
}

}  // namespace

void add_maze_render_command(CLI::App& maze, Runner& runner) {
  auto a = std::make_shared<Args>();
  auto* cmd = maze.add_subcommand("render", "Draw a maze with its targets and start poses");
  cmd->add_option("FILE", a->file, "maze file (JSON)")->required();
  cmd->add_option("--out", a->out, "PNG file to write")->required();
  cmd->add_option("--scale", a->scale, "pixels per cm")->capture_default_str();
  cmd->add_option("--robot", a->robot, "robot spec file (JSON), for the clearance check and the drawn disc");
  bind(cmd, runner, a, check, run);
}

}  // namespace evonav::tools
