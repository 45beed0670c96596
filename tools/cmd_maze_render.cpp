// `evonav maze render`: draw a maze with its targets and start poses, or several as a contact sheet. It draws what
// the file holds; `evonav maze check` says whether every target can be reached.
#include "render/figure.hpp"
#include "tools/cli_common.hpp"
#include "tools/renderer.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

namespace evonav::tools {

namespace {

struct Args {
  std::vector<std::string> files;
  std::string out, robot, title;
  double scale = 10.0;
  int columns = 6, cell = 240;
};

void check(const Args& a) {
  if (!(a.scale >= 1.0 && a.scale <= 40.0)) throw InputError(fmt::format("--scale {}: allowed 1..40 px/cm", a.scale));
  if (a.columns < 1 || a.columns > 50) throw InputError(fmt::format("--columns {}: allowed 1..50", a.columns));
  if (a.cell < 60 || a.cell > 2000) throw InputError(fmt::format("--cell {}: allowed 60..2000 pixels", a.cell));
}

int run(const Args& a) {
  const auto robot = load_robot(a.robot);
  if (a.files.size() > 1) {
    std::vector<mazes::Maze> all;
    std::vector<std::string> labels;
    for (const auto& f : a.files) {
      all.push_back(load_maze_for(f, robot));
      labels.push_back(std::filesystem::path(f).stem().string());
    }
    draw_sheet(all, labels, a.columns, a.cell, a.title, a.out);
    std::cerr << fmt::format("evonav maze render: {} ({} mazes) written\n", a.out, all.size());
    return 0;
  }
  const auto maze = load_maze_for(a.files[0], robot);
  render::FigureOptions fo;
  fo.scale = a.scale;
  fo.robot_radius = robot.radius;
  fo.title = a.title.empty() ? fmt::format("maze '{}' ({} x {} cm)", maze.name, maze.width, maze.height) : a.title;
  fo.caption = a.files[0];
  draw_maze(maze, fo, a.out);
  std::cerr << fmt::format("evonav maze render: {} written\n", a.out);
  return 0;
}

}  // namespace

void add_maze_render_command(CLI::App& maze, Runner& runner) {
  auto a = std::make_shared<Args>();
  auto* cmd = maze.add_subcommand(
      "render", "Draw a maze with its targets and start poses, or several mazes as a contact sheet (no reachability "
                "check: see 'maze check')");
  cmd->add_option("FILE", a->files, "maze files (JSON); more than one draws a contact sheet")->required();
  cmd->add_option("--out", a->out, "PNG file to write")->required();
  cmd->add_option("--scale", a->scale, "pixels per cm (one maze)")->capture_default_str();
  cmd->add_option("--columns", a->columns, "mazes per row of a contact sheet")->capture_default_str();
  cmd->add_option("--cell", a->cell, "width in pixels of each maze of a contact sheet")->capture_default_str();
  cmd->add_option("--title", a->title, "title of the figure");
  cmd->add_option("--robot", a->robot, "robot spec file (JSON), for the clearance check and the drawn disc");
  bind(cmd, runner, a, check, run);
}

}  // namespace evonav::tools
