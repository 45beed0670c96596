// Off-screen drawing with OSMesa (no display, no X server, no GPU).
//
// One OSMesa context is created per process, on first use, and reused for every figure. A Canvas draws in
// image pixels (origin bottom-left, y up) into a buffer `supersample` times larger in each direction, then
// box-filters it down: that is the anti-aliasing, and it is deterministic (identical input, identical bytes).
// All shapes are triangles, so line widths, round joins and dashes look the same at every size.
#pragma once

#include "mazes/geometry.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace evonav::render {

struct Rgb {
  float r = 0, g = 0, b = 0;
};

using mazes::Vec2;

class Canvas {
 public:
  // An image of width x height pixels filled with `background`. Throws std::runtime_error if OSMesa fails or the
  // size is beyond its limits.
  Canvas(int width, int height, Rgb background = {1, 1, 1});
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  void line(Vec2 a, Vec2 b, double width, Rgb c);
  // A polyline with round joins; `dash` > 0 draws dashes of that length with equal gaps.
  void polyline(const std::vector<Vec2>& pts, double width, Rgb c, double dash = 0.0);
  void disc(Vec2 centre, double radius, Rgb c);
  void ring(Vec2 centre, double radius, double width, Rgb c);
  void rect(Vec2 lo, Vec2 hi, Rgb c);
  void triangle(Vec2 a, Vec2 b, Vec2 c, Rgb colour);
  void star(Vec2 centre, double radius, Rgb c);
  void cross(Vec2 centre, double half, double width, Rgb c);
  // A circular sector from angle `from` to `to` (radians, counter-clockwise), blended over what is drawn with
  // opacity `alpha` in [0, 1].
  void wedge(Vec2 apex, double radius, double from, double to, Rgb c, double alpha);
  // Until unclip(), draws only inside the rectangle lo..hi (image pixels).
  void clip(Vec2 lo, Vec2 hi);
  void unclip();
  // Text with its baseline-left corner at (x, y); `size` is the cap height in pixels (built-in stb_easy_font).
  void text(Vec2 at, const std::string& s, double size, Rgb c);
  static double text_width(const std::string& s, double size);

  // The finished image, RGB, top row first.
  std::vector<std::uint8_t> pixels();

 private:
  int width_, height_, ss_;
  std::vector<std::uint8_t> buffer_;
};

// How many OSMesa contexts this process has created (1 after the first figure, forever).
int context_creations();

}  // namespace evonav::render
