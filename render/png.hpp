// PNG files with libpng: 8-bit RGB, written atomically (no partial file on failure).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace evonav::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // top row first
  const std::uint8_t* at(int x, int y) const { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
};

// Throws io::InputError naming the path if it cannot be written.
void write_png(const std::string& path, const Image& image);
// Throws std::runtime_error if the file is not a readable PNG.
Image read_png(const std::string& path);

}  // namespace evonav::render
