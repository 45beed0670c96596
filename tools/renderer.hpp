// Drawing from the command line through the renderer library, opened on first use (render/plugin.hpp), so that
// commands that draw nothing never load OSMesa.
#pragma once

#include "render/animation.hpp"
#include "render/figure.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace evonav::tools {

void draw_paths(const mazes::Maze& maze, const std::vector<render::PathSpec>& paths,
                const render::FigureOptions& options, const std::string& png_path);
void draw_maze(const mazes::Maze& maze, const render::FigureOptions& options, const std::string& png_path);
void draw_sheet(const std::vector<mazes::Maze>& mazes, const std::vector<std::string>& labels, int columns, int cell_px,
                const std::string& title, const std::string& png_path);
// The animation options of a command: --frame-every, --fps, --size WxH and --panel/--no-panel.
void add_animation_options(CLI::App* cmd, int& frame_every, double& fps, std::string& size, bool& panel);
// Checks them (io::InputError naming the option and the allowed range) and returns them.
render::AnimationOptions animation_options(const std::string& size, int frame_every, double fps, bool panel);

// False when a stop signal abandoned it (no file is left).
bool draw_animation(const mazes::Maze& maze, const render::AnimationSpec& spec, const render::AnimationOptions& options,
                    const std::string& path);

}  // namespace evonav::tools
