// Animated GIF files with giflib: one global palette fixed in the code (a 6x6x6 colour cube, a grey ramp and the
// figures' own colours), every pixel mapped to its nearest palette entry through a lookup table, frames after the
// first stored as the rectangle that changed. Written atomically (no partial file on failure); the same frames give
// the same bytes.
#pragma once

#include "render/png.hpp"

#include <memory>
#include <string>
#include <vector>

namespace evonav::render {

class GifWriter {
 public:
  // Starts `path` (written under a temporary name until finish()); the animation loops forever, each frame shown
  // `delay_cs` hundredths of a second. Throws io::InputError naming the path if it cannot be written.
  GifWriter(const std::string& path, int width, int height, int delay_cs);
  ~GifWriter();  // without finish(), removes the temporary file
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  void add(const Image& frame);  // of the writer's size
  void finish();                 // closes the file and renames it into place

 private:
  struct State;
  std::unique_ptr<State> s_;
};

// The frames of a GIF file, each composed over the previous one as a viewer shows it (RGB, top row first), and
// the frames' delays in hundredths of a second. Throws std::runtime_error if the file is not a readable GIF.
struct GifFrames {
  std::vector<Image> frames;
  std::vector<int> delays_cs;
};
GifFrames read_gif(const std::string& path);

}  // namespace evonav::render
