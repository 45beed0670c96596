// The renderer as a library loaded on demand: OSMesa (and the LLVM it pulls in) costs about a tenth of a second at
// process start, so the command line opens libevonav_render.so only when a command draws. These entry points have
// C names so that dlsym finds them; they take and throw C++ types (one toolchain builds both sides).
#pragma once

#include "render/animation.hpp"
#include "render/figure.hpp"

extern "C" {
// render::render_paths and render::render_maze, writing the PNG; they throw what those throw.
void evonav_render_paths(const evonav::mazes::Maze& maze, const std::vector<evonav::render::PathSpec>& paths,
                         const evonav::render::FigureOptions& options, const std::string& png_path);
void evonav_render_maze(const evonav::mazes::Maze& maze, const evonav::render::FigureOptions& options,
                        const std::string& png_path);
void evonav_render_sheet(const std::vector<evonav::mazes::Maze>& mazes, const std::vector<std::string>& labels,
                         int columns, int cell_px, const std::string& title, const std::string& png_path);
bool evonav_render_animation(const evonav::mazes::Maze& maze, const evonav::render::AnimationSpec& spec,
                             const evonav::render::AnimationOptions& options, const std::string& path);
}
