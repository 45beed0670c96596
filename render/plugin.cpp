#include "render/plugin.hpp"

void evonav_render_paths(const evonav::mazes::Maze& maze, const std::vector<evonav::render::PathSpec>& paths,
                         const evonav::render::FigureOptions& options, const std::string& png_path) {
  evonav::render::render_paths(maze, paths, options, png_path);
}

void evonav_render_maze(const evonav::mazes::Maze& maze, const evonav::render::FigureOptions& options,
                        const std::string& png_path) {
  evonav::render::render_maze(maze, options, png_path);
}

void evonav_render_sheet(const std::vector<evonav::mazes::Maze>& mazes, const std::vector<std::string>& labels,
                         int columns, int cell_px, const std::string& title, const std::string& png_path) {
  evonav::render::render_sheet(mazes, labels, columns, cell_px, title, png_path);
}

bool evonav_render_animation(const evonav::mazes::Maze& maze, const evonav::render::AnimationSpec& spec,
                             const evonav::render::AnimationOptions& options, const std::string& path) {
  return evonav::render::write_animation(maze, spec, options, path);
}
