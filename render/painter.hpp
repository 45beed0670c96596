// The drawing pieces shared by the figures and the animation frames (not a public header): colours, and a painter
// of a maze's parts into a Frame of a Canvas.
#pragma once

#include "engine/episode.hpp"
#include "mazes/maze.hpp"
#include "render/canvas.hpp"
#include "render/figure.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace evonav::render {

inline constexpr double kPi = std::numbers::pi;
inline const Rgb kInk{0.08f, 0.08f, 0.1f}, kGrid{0.9f, 0.9f, 0.9f}, kSolid{0.38f, 0.38f, 0.42f},
    kMuted{0.45f, 0.45f, 0.45f};
inline const Rgb kTarget{0.85f, 0.33f, 0.1f}, kConsumed{0.62f, 0.62f, 0.62f}, kCollision{0.84f, 0.1f, 0.11f};
inline const Rgb kReached{0.95f, 0.7f, 0.05f}, kRay{0.9f, 0.45f, 0.45f};

inline Rgb mix(Rgb a, Rgb b, double t) {
  return {static_cast<float>(a.r + (b.r - a.r) * t), static_cast<float>(a.g + (b.g - a.g) * t),
          static_cast<float>(a.b + (b.b - a.b) * t)};
}

// Which targets are consumed after step `step` of trajectory `t` (all present again after a reappearance).
inline std::vector<bool> consumed_by(const mazes::Maze& maze, const std::vector<engine::StepRecord>& t, int step) {
  std::vector<bool> consumed(maze.targets.size(), false);
  for (int i = 1; i <= step; ++i) {
    if (t[i].reappeared) std::fill(consumed.begin(), consumed.end(), false);
    for (int k : t[i].touched) {
      if (!t[i].reappeared) consumed[k] = true;
    }
  }
  return consumed;
}

struct Painter {
  Canvas& c;
  const Frame& f;
  const mazes::Maze& maze;
  const FigureOptions& o;
  double px(double cm) const { return cm * f.scale; }
  Vec2 at(Vec2 w) const { return f.to_canvas(w); }

  void grid_and_axes() {
    const double fs = 12;
    for (int x = 0; x <= static_cast<int>(maze.width); x += 10) {
      c.line(at({double(x), 0}), at({double(x), maze.height}), 1.0, kGrid);
      c.line(at({double(x), 0}), at({double(x), 0}) - Vec2{0, 6}, 1.2, kInk);
      const auto s = std::to_string(x);
      c.text(at({double(x), 0}) - Vec2{Canvas::text_width(s, fs) / 2, 8 + fs}, s, fs, kInk);
    }
    for (int y = 0; y <= static_cast<int>(maze.height); y += 10) {
      c.line(at({0, double(y)}), at({maze.width, double(y)}), 1.0, kGrid);
      c.line(at({0, double(y)}), at({0, double(y)}) - Vec2{6, 0}, 1.2, kInk);
      const auto s = std::to_string(y);
      c.text(at({0, double(y)}) - Vec2{10 + Canvas::text_width(s, fs), fs / 2}, s, fs, kInk);
    }
    const Vec2 xl = at({maze.width / 2, 0}) - Vec2{Canvas::text_width("x (cm)", fs) / 2, 2 * fs + 16};
    c.text(xl, "x (cm)", fs, kInk);
    c.text(at({0, maze.height}) + Vec2{-52, 12}, "y (cm)", fs, kInk);
  }

  void obstacles() {
    for (const auto& b : maze.boxes) c.rect(at(b.lo), at(b.hi), kSolid);
    for (const auto& ci : maze.circles) c.disc(at(ci.centre), px(ci.radius), kSolid);
    const double w = std::max(3.0, px(0.45));
    for (const auto& s : maze.all_segments()) {
      c.line(at(s.a), at(s.b), w, kInk);
      c.disc(at(s.a), w / 2, kInk);
      c.disc(at(s.b), w / 2, kInk);
    }
  }

  void targets(const std::vector<bool>& consumed, bool numbers) {
    for (std::size_t i = 0; i < maze.targets.size(); ++i) {
      const Vec2 p = at(maze.targets[i]);
      if (consumed[i]) {
        c.ring(p, px(0.9), 2.0, kConsumed);
      } else {
        c.disc(p, px(1.0), kTarget);
      }
      if (numbers) c.text(p + Vec2{px(1.2), px(0.6)}, std::to_string(i), 11, kTarget);
    }
  }

  void arrow(Vec2 from_w, double heading, double len_cm, Rgb col, double width = 3.0) {
    const Vec2 a = at(from_w);
    const Vec2 d{std::cos(heading), std::sin(heading)};
    const Vec2 b = a + px(len_cm) * d;
    c.line(a, b - 9.0 * d, width, col);
    const Vec2 n{-d.y, d.x};
    c.triangle(b, b - 12.0 * d + 6.0 * n, b - 12.0 * d - 6.0 * n, col);
    c.disc(a, width, col);
  }

  void body(const engine::Pose& p, Rgb col) {
    const double r = px(o.robot_radius);
    const Vec2 centre = at(p.position());
    c.ring(centre, r, 1.6, col);
    c.line(centre, centre + r * Vec2{std::cos(p.heading), std::sin(p.heading)}, 1.6, col);
  }

  void end_marker(const engine::EpisodeResult& e, Rgb path_colour) {
    const Vec2 p = at(e.final_pose.position());
    switch (e.end) {
      case engine::EndReason::collision: c.cross(p, 9, 3.5, kCollision); break;
      case engine::EndReason::reached:
        c.star(p, 13, kReached);
        c.ring(p, 13.5, 1.0, kInk);
        break;
      case engine::EndReason::budget:
        c.disc(p, 6, path_colour);
        c.ring(p, 6, 1.2, kInk);
        break;
    }
  }

  // A 10 cm bar in the legend column, at its bottom.
  void scale_bar() {
    const Vec2 a{f.left + maze.width * f.scale + 24, f.bottom + 8};
    c.line(a, a + Vec2{px(10), 0}, 3, kInk);
    c.line(a + Vec2{0, -5}, a + Vec2{0, 5}, 2, kInk);
    c.line(a + Vec2{px(10), -5}, a + Vec2{px(10), 5}, 2, kInk);
    c.text(a + Vec2{px(5) - Canvas::text_width("10 cm", 12) / 2, 9}, "10 cm", 12, kInk);
  }

  void title_and_caption() {
    if (!o.title.empty()) {
      const double cx = f.left + maze.width * f.scale / 2;
      c.text({cx - Canvas::text_width(o.title, 15) / 2, static_cast<double>(f.height) - 30}, o.title, 15, kInk);
    }
    if (!o.caption.empty()) c.text({f.left, 14}, o.caption, 12, kMuted);
  }
};

}  // namespace evonav::render
