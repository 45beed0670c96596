// Path figures like the paper's Figures 9, 10, 14, 15 and 16: the maze to scale, its targets and start, and one or
// more robot paths, drawn off-screen into a PNG. The renderer draws plain data; it never runs a simulation.
#pragma once

#include "engine/episode.hpp"
#include "mazes/maze.hpp"
#include "render/canvas.hpp"

#include <array>
#include <string>
#include <vector>

namespace evonav::render {

enum class PathColour { time, klass, solid };

struct PathSpec {
  std::string label;
  engine::EpisodeResult episode;         // with its trajectory (EpisodeOptions::record)
  PathColour colour = PathColour::time;  // time: sequential palette; klass: one colour per controller class
  bool dashed = false;
  std::vector<std::array<mazes::Vec2, 2>> rays;  // optional overlay (e.g. IR fans at the drawn poses), in cm
};

struct FigureOptions {
  double scale = 10.0;  // pixels per cm
  int body_every = 10;  // draw the robot body every k steps (and at the end); 0 = only at the end
  double robot_radius = 2.75;
  std::string title;
  std::string caption;  // e.g. controller kind, mode, start, F1, F2, steps, end reason
};

// Where the arena lies in the image: world (cm) to image pixel (column, row from the top).
struct Frame {
  double scale = 10.0;
  double left = 0.0, bottom = 0.0;  // pixels from the image's left and bottom edges to the arena origin
  int width = 0, height = 0;        // image size
  Vec2 to_canvas(Vec2 w) const { return {left + w.x * scale, bottom + w.y * scale}; }
  std::array<int, 2> pixel(Vec2 w) const {
    const Vec2 c = to_canvas(w);
    return {static_cast<int>(c.x), height - 1 - static_cast<int>(c.y)};
  }
};

Frame figure_frame(const mazes::Maze& maze, const FigureOptions& options);

// Writes a PNG of the paths in the maze. Throws io::InputError for an unwritable path (no file is left).
Frame render_paths(const mazes::Maze& maze, const std::vector<PathSpec>& paths, const FigureOptions& options,
                   const std::string& png_path);
// The maze alone, with its targets (numbered) and start poses (numbered arrows).
Frame render_maze(const mazes::Maze& maze, const FigureOptions& options, const std::string& png_path);

// A contact sheet: every maze scaled into a cell of `cell_px` pixels (width), `columns` per row, each with its
// walls, targets, starts and its label under it.
void render_sheet(const std::vector<mazes::Maze>& mazes, const std::vector<std::string>& labels, int columns,
                  int cell_px, const std::string& title, const std::string& png_path);

// Palettes: a sequential one (viridis) for t in [0, 1], a categorical one for classes and paths.
Rgb sequential(double t);
Rgb categorical(int i);

}  // namespace evonav::render
