// Drawing from the command line through the renderer library, opened on first use (render/plugin.hpp), so that
// commands that draw nothing never load OSMesa.
#pragma once

#include "render/figure.hpp"

#include <string>
#include <vector>

namespace evonav::tools {

void draw_paths(const mazes::Maze& maze, const std::vector<render::PathSpec>& paths,
                const render::FigureOptions& options, const std::string& png_path);
void draw_maze(const mazes::Maze& maze, const render::FigureOptions& options, const std::string& png_path);
void draw_sheet(const std::vector<mazes::Maze>& mazes, const std::vector<std::string>& labels, int columns, int cell_px,
                const std::string& title, const std::string& png_path);

}  // namespace evonav::tools
