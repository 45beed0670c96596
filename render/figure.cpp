#include "render/figure.hpp"

#include "render/painter.hpp"
#include "render/png.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>

namespace evonav::render {

namespace {

constexpr double kLeft = 70, kRight = 270, kTop = 60, kBottom = 84;  // margins in pixels

Rgb path_colour(const PathSpec& p, std::size_t index, int step, int steps) {
  switch (p.colour) {
    case PathColour::time: return sequential(steps > 0 ? static_cast<double>(step) / steps : 0.0);
    case PathColour::klass: return categorical(std::max(0, p.episode.trajectory[step].controller_class));
    case PathColour::solid: return categorical(static_cast<int>(index));
  }
  return kInk;
}

}  // namespace

Rgb sequential(double t) {
  // Viridis, sampled at 9 points and interpolated.
  static const Rgb v[] = {{0.267f, 0.005f, 0.329f}, {0.283f, 0.141f, 0.458f}, {0.254f, 0.265f, 0.530f},
                          {0.207f, 0.372f, 0.553f}, {0.164f, 0.471f, 0.558f}, {0.128f, 0.567f, 0.551f},
                          {0.135f, 0.659f, 0.518f}, {0.267f, 0.749f, 0.441f}, {0.478f, 0.821f, 0.318f}};
  // The last viridis yellows vanish on white paper: stop at light green.
  t = std::clamp(t, 0.0, 1.0) * 8.0;
  const int i = std::min(7, static_cast<int>(t));
  return mix(v[i], v[i + 1], t - i);
}

Rgb categorical(int i) {
  static const Rgb c[] = {{0.12f, 0.47f, 0.71f}, {0.84f, 0.15f, 0.16f}, {0.17f, 0.63f, 0.17f}, {0.58f, 0.40f, 0.74f},
                          {1.00f, 0.50f, 0.05f}, {0.55f, 0.34f, 0.29f}, {0.89f, 0.47f, 0.76f}, {0.50f, 0.50f, 0.50f},
                          {0.74f, 0.74f, 0.13f}, {0.09f, 0.75f, 0.81f}, {0.0f, 0.0f, 0.5f},    {0.5f, 0.0f, 0.0f}};
  return c[((i % 12) + 12) % 12];
}

Frame figure_frame(const mazes::Maze& maze, const FigureOptions& o) {
  Frame f;
  f.scale = o.scale;
  f.left = kLeft;
  f.bottom = kBottom;
  f.width = static_cast<int>(std::ceil(kLeft + maze.width * o.scale + kRight));
  f.height = static_cast<int>(std::ceil(kBottom + maze.height * o.scale + kTop));
  return f;
}

namespace {

// The legend, right of the arena: each path, the time ramp, the Kohonen winners drawn, and the markers.
void legend(Painter& p, Canvas& c, const Frame& f, const mazes::Maze& maze, const FigureOptions& o,
            const std::vector<PathSpec>& paths, const std::set<int>& classes) {
  const double lx = f.left + maze.width * o.scale + 24;
  double ly = f.height - kTop - 8;
  const auto entry = [&](const std::string& s) {
    c.text({lx + 34, ly - 5}, s, 12, kInk);
    ly -= 24;
  };
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const auto& path = paths[k];
    const int steps = static_cast<int>(path.episode.trajectory.size()) - 1;
    if (paths.size() > 1 || path.colour == PathColour::solid) {
      c.polyline({{lx, ly}, {lx + 26, ly}}, 3.5, path_colour(path, k, 0, steps), path.dashed ? 7.0 : 0.0);
      entry(path.label.empty() ? fmt::format("path {}", k + 1) : path.label);
    }
    if (path.colour == PathColour::time) {
      for (int i = 0; i < 26; ++i) c.rect({lx + i, ly - 6}, {lx + i + 1.2, ly + 6}, sequential(i / 25.0));
      entry(fmt::format("step 0 .. {}", steps));
    }
  }
  if (!classes.empty()) {
    c.text({lx, ly - 5}, "Kohonen winner:", 12, kInk);
    ly -= 22;
    for (int k : classes) {
      c.rect({lx + 6, ly - 6}, {lx + 20, ly + 6}, categorical(std::max(0, k)));
      entry(fmt::format("neuron {}", k));
    }
  }
  ly -= 6;
  p.arrow(Vec2{(lx + 2 - f.left) / f.scale, (ly - f.bottom) / f.scale}, 0.0, 26.0 / f.scale, kInk, 2.5);
  entry("start");
  c.disc({lx + 13, ly}, p.px(1.0), kTarget);
  entry("target");
  c.ring({lx + 13, ly}, p.px(0.9), 2.0, kConsumed);
  entry("target consumed");
  c.cross({lx + 13, ly}, 7, 3, kCollision);
  entry("collision");
  c.star({lx + 13, ly}, 10, kReached);
  entry("target reached");
  c.disc({lx + 13, ly}, 5, kMuted);
  entry("steps ran out");
  c.ring({lx + 13, ly}, 8, 1.6, kMuted);
  entry(o.body_every > 0 ? fmt::format("robot every {} steps", o.body_every) : "robot at the end");
}

}  // namespace

Frame render_paths(const mazes::Maze& maze, const std::vector<PathSpec>& paths, const FigureOptions& o,
                   const std::string& png_path) {
  const Frame f = figure_frame(maze, o);
  Canvas c(f.width, f.height);
  Painter p{c, f, maze, o};
  p.grid_and_axes();
  p.obstacles();
  p.targets(paths.empty() ? std::vector<bool>(maze.targets.size(), false)
                          : consumed_by(maze, paths[0].episode.trajectory,
                                        static_cast<int>(paths[0].episode.trajectory.size()) - 1),
            false);

  std::set<int> classes;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const auto& path = paths[k];
    const auto& traj = path.episode.trajectory;
    const int steps = static_cast<int>(traj.size()) - 1;
    for (const auto& r : path.rays) c.line(p.at(r[0]), p.at(r[1]), 1.0, kRay);
    const double w = std::max(2.5, p.px(0.3));
    if (path.colour == PathColour::solid || path.dashed) {
      std::vector<Vec2> pts;
      for (const auto& s : traj) pts.push_back(p.at(s.pose.position()));
      c.polyline(pts, w, path_colour(path, k, 0, steps), path.dashed ? 12.0 : 0.0);
    } else {
      for (int i = 0; i < steps; ++i) {
        const Rgb col = path_colour(path, k, i + 1, steps);
        c.line(p.at(traj[i].pose.position()), p.at(traj[i + 1].pose.position()), w, col);
        c.disc(p.at(traj[i + 1].pose.position()), w / 2, col);
        if (path.colour == PathColour::klass) classes.insert(traj[i + 1].controller_class);
      }
    }
    for (int i = 0; i <= steps; ++i) {
      const bool last = i == steps;
      if (last || (o.body_every > 0 && i > 0 && i % o.body_every == 0)) {
        p.body(traj[i].pose, last ? kInk : mix(path_colour(path, k, i, steps), Rgb{1, 1, 1}, 0.15));
      }
    }
    if (!traj.empty()) p.arrow(traj[0].pose.position(), traj[0].pose.heading, 6.0, kInk);
    p.end_marker(path.episode, path_colour(path, k, steps, steps));
  }

  legend(p, c, f, maze, o, paths, classes);

  p.scale_bar();
  p.title_and_caption();
  write_png(png_path, {f.width, f.height, c.pixels()});
  return f;
}

Frame render_maze(const mazes::Maze& maze, const FigureOptions& o, const std::string& png_path) {
  const Frame f = figure_frame(maze, o);
  Canvas c(f.width, f.height);
  Painter p{c, f, maze, o};
  p.grid_and_axes();
  p.obstacles();
  p.targets(std::vector<bool>(maze.targets.size(), false), true);
  for (std::size_t i = 0; i < maze.starts.size(); ++i) {
    const auto& s = maze.starts[i];
    p.arrow(s.position, s.heading, 6.0, kInk);
    c.ring(p.at(s.position), p.px(o.robot_radius), 1.6, kMuted);
    c.text(p.at(s.position) + Vec2{-4, -p.px(o.robot_radius) - 16}, fmt::format("S{}", i), 12, kInk);
  }
  const double lx = f.left + maze.width * o.scale + 24;
  double ly = f.height - kTop - 8;
  c.text({lx, ly - 5}, fmt::format("{} targets, {} starts", maze.targets.size(), maze.starts.size()), 12, kInk);
  ly -= 28;
  c.disc({lx + 13, ly}, p.px(1.0), kTarget);
  c.text({lx + 34, ly - 5}, "target (index)", 12, kInk);
  ly -= 24;
  p.arrow(Vec2{(lx + 2 - f.left) / f.scale, (ly - f.bottom) / f.scale}, 0.0, 26.0 / f.scale, kInk, 2.5);
  c.text({lx + 34, ly - 5}, "start Sk", 12, kInk);
  p.scale_bar();
  p.title_and_caption();
  write_png(png_path, {f.width, f.height, c.pixels()});
  return f;
}

void render_sheet(const std::vector<mazes::Maze>& mazes, const std::vector<std::string>& labels, int columns,
                  int cell_px, const std::string& title, const std::string& png_path) {
  if (mazes.empty()) throw std::invalid_argument("render_sheet: no mazes");
  columns = std::max(1, std::min(columns, static_cast<int>(mazes.size())));
  const int rows = (static_cast<int>(mazes.size()) + columns - 1) / columns;
  double aspect = 0.0;  // the tallest maze for its width sets the cells' height
  for (const auto& m : mazes) aspect = std::max(aspect, m.height / m.width);
  const double pad = 12, label = 18, head = title.empty() ? 0 : 36;
  const double inner = cell_px - 2 * pad;
  const int cell_h = static_cast<int>(std::ceil(inner * aspect + 2 * pad + label));
  const int width = columns * cell_px, height = rows * cell_h + static_cast<int>(head);
  Canvas c(width, height);
  if (!title.empty()) c.text({pad, height - 26.0}, title, 14, kInk);
  FigureOptions o;
  for (std::size_t i = 0; i < mazes.size(); ++i) {
    const auto& m = mazes[i];
    const int col = static_cast<int>(i) % columns, row = static_cast<int>(i) / columns;
    Frame f;
    f.scale = inner / std::max(m.width, m.height / aspect);
    f.width = width;
    f.height = height;
    f.left = col * cell_px + pad;
    f.bottom = height - head - (row + 1) * cell_h + pad + label;
    o.scale = f.scale;
    Painter p{c, f, m, o};
    p.obstacles();
    p.targets(std::vector<bool>(m.targets.size(), false), false);
    for (const auto& s : m.starts) {
      c.ring(p.at(s.position), p.px(o.robot_radius), 1.4, kMuted);
      p.arrow(s.position, s.heading, 5.0, kInk, 2.0);
    }
    if (i < labels.size()) c.text({f.left, f.bottom - label + 2}, labels[i], 11, kInk);
  }
  write_png(png_path, {width, height, c.pixels()});
}

}  // namespace evonav::render
