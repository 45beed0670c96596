#include "render/gif.hpp"

#include "io/json_fields.hpp"
#include "render/painter.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <gif_lib.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace evonav::render {

namespace {

constexpr int kBins = 32;  // the lookup table's steps per channel (5 bits)

std::array<GifColorType, 256> palette() {
  std::array<GifColorType, 256> p{};
  int n = 0;
  const auto add = [&](int r, int g, int b) {
    p[n++] = {static_cast<GifByteType>(r), static_cast<GifByteType>(g), static_cast<GifByteType>(b)};
  };
  for (int r = 0; r < 6; ++r) {
    for (int g = 0; g < 6; ++g) {
      for (int b = 0; b < 6; ++b) add(r * 51, g * 51, b * 51);
    }
  }
  const auto add_rgb = [&](Rgb c) {
    add(static_cast<int>(c.r * 255 + 0.5f), static_cast<int>(c.g * 255 + 0.5f), static_cast<int>(c.b * 255 + 0.5f));
  };
  for (const Rgb& c : {kInk, kGrid, kSolid, kMuted, kTarget, kConsumed, kCollision, kReached, kRay}) add_rgb(c);
  for (int i = 0; i < 12; ++i) add_rgb(categorical(i));
  for (int i = 1; n < 256; ++i) add(i * 255 / 20, i * 255 / 20, i * 255 / 20);  // greys between the cube's
  return p;
}

// Nearest palette entry (squared RGB distance, the lower index on a tie) of every 5-bit colour bin.
const std::vector<std::uint8_t>& lookup() {
  static const std::vector<std::uint8_t> table = [] {
    const auto p = palette();
    std::vector<std::uint8_t> t(kBins * kBins * kBins);
    for (int r = 0; r < kBins; ++r) {
      for (int g = 0; g < kBins; ++g) {
        for (int b = 0; b < kBins; ++b) {
          const int cr = r * 255 / (kBins - 1), cg = g * 255 / (kBins - 1), cb = b * 255 / (kBins - 1);
          int best = 0, best_d = 1 << 30;
          for (int i = 0; i < 256; ++i) {
            const int dr = cr - p[i].Red, dg = cg - p[i].Green, db = cb - p[i].Blue;
            const int d = dr * dr + dg * dg + db * db;
            if (d < best_d) best_d = d, best = i;
          }
          t[(r * kBins + g) * kBins + b] = static_cast<std::uint8_t>(best);
        }
      }
    }
    return t;
  }();
  return table;
}

int bin(std::uint8_t v) { return (v * (kBins - 1) + 127) / 255; }

}  // namespace

struct GifWriter::State {
  std::string path, tmp;
  int width = 0, height = 0, delay_cs = 10;
  GifFileType* gif = nullptr;
  ColorMapObject* map = nullptr;
  std::vector<std::uint8_t> previous;
  bool first = true;

  void check(int rc, const char* what) const {
    if (rc != GIF_OK) throw io::InputError(fmt::format("{}: cannot write the GIF ({}: {})", path, what, gif->Error));
  }
};

GifWriter::GifWriter(const std::string& path, int width, int height, int delay_cs) : s_(std::make_unique<State>()) {
  s_->path = path;
  s_->tmp = path + ".tmp-" + std::to_string(::getpid());
  s_->width = width;
  s_->height = height;
  s_->delay_cs = delay_cs;
  int error = 0;
  // Opened here rather than by giflib, which would make the file readable by its owner only.
  const int fd = ::open(s_->tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  s_->gif = fd < 0 ? nullptr : EGifOpenFileHandle(fd, &error);
  if (fd >= 0 && s_->gif == nullptr) ::close(fd);
  if (s_->gif == nullptr) {
    if (fd < 0) throw io::InputError(fmt::format("{}: cannot write the file ({})", path, std::strerror(errno)));
    throw io::InputError(fmt::format("{}: cannot write the file ({})", path, GifErrorString(error)));
  }
  auto p = palette();
  s_->map = GifMakeMapObject(256, p.data());
  EGifSetGifVersion(s_->gif, true);
  s_->check(EGifPutScreenDesc(s_->gif, width, height, 8, 0, s_->map), "screen");
  // Loop forever (the NETSCAPE2.0 application extension).
  s_->check(EGifPutExtensionLeader(s_->gif, APPLICATION_EXT_FUNC_CODE), "loop");
  s_->check(EGifPutExtensionBlock(s_->gif, 11, "NETSCAPE2.0"), "loop");
  const GifByteType loop[3] = {1, 0, 0};
  s_->check(EGifPutExtensionBlock(s_->gif, 3, loop), "loop");
  s_->check(EGifPutExtensionTrailer(s_->gif), "loop");
}

GifWriter::~GifWriter() {
  if (s_->gif != nullptr) {
    int error = 0;
    EGifCloseFile(s_->gif, &error);
    std::error_code ec;
    std::filesystem::remove(s_->tmp, ec);
  }
  if (s_->map != nullptr) GifFreeMapObject(s_->map);
}

void GifWriter::add(const Image& frame) {
  State& s = *s_;
  if (frame.width != s.width || frame.height != s.height) {
    throw std::invalid_argument(
        fmt::format("GIF frame of {}x{} in an animation of {}x{}", frame.width, frame.height, s.width, s.height));
  }
  const auto& table = lookup();
  std::vector<std::uint8_t> index(static_cast<std::size_t>(s.width) * s.height);
  for (std::size_t i = 0; i < index.size(); ++i) {
    const std::uint8_t* p = frame.rgb.data() + 3 * i;
    index[i] = table[(bin(p[0]) * kBins + bin(p[1])) * kBins + bin(p[2])];
  }
  // After the first frame only the rectangle that changed is stored (drawn over the previous frame).
  int x0 = 0, y0 = 0, x1 = s.width - 1, y1 = s.height - 1;
  if (!s.first) {
    x0 = s.width, y0 = s.height, x1 = -1, y1 = -1;
    for (int y = 0; y < s.height; ++y) {
      for (int x = 0; x < s.width; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * s.width + x;
        if (index[i] != s.previous[i]) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = y;
      }
    }
    if (x1 < 0) x0 = x1 = y0 = y1 = 0;  // an unchanged frame: one pixel, for its delay
  }
  GraphicsControlBlock gcb{DISPOSE_DO_NOT, false, s.delay_cs, NO_TRANSPARENT_COLOR};
  GifByteType ext[4];
  EGifGCBToExtension(&gcb, ext);
  s.check(EGifPutExtension(s.gif, GRAPHICS_EXT_FUNC_CODE, 4, ext), "frame delay");
  const int w = x1 - x0 + 1;
  s.check(EGifPutImageDesc(s.gif, x0, y0, w, y1 - y0 + 1, false, nullptr), "frame");
  for (int y = y0; y <= y1; ++y) {
    s.check(EGifPutLine(s.gif, index.data() + static_cast<std::size_t>(y) * s.width + x0, w), "frame");
  }
  s.previous = std::move(index);
  s.first = false;
}

void GifWriter::finish() {
  int error = 0;
  const int rc = EGifCloseFile(s_->gif, &error);
  s_->gif = nullptr;
  std::error_code ec;
  if (rc != GIF_OK) {
    std::filesystem::remove(s_->tmp, ec);
    throw io::InputError(fmt::format("{}: cannot write the GIF ({})", s_->path, GifErrorString(error)));
  }
  std::filesystem::rename(s_->tmp, s_->path, ec);
  if (ec) {
    std::filesystem::remove(s_->tmp, ec);
    throw io::InputError(fmt::format("{}: cannot write the file", s_->path));
  }
}

GifFrames read_gif(const std::string& path) {
  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  if (gif == nullptr) throw std::runtime_error(fmt::format("{}: not a readable GIF ({})", path, GifErrorString(error)));
  if (DGifSlurp(gif) != GIF_OK) {
    const std::string why = GifErrorString(gif->Error);
    DGifCloseFile(gif, &error);
    throw std::runtime_error(fmt::format("{}: not a readable GIF ({})", path, why));
  }
  GifFrames out;
  Image canvas{gif->SWidth, gif->SHeight, std::vector<std::uint8_t>(3u * gif->SWidth * gif->SHeight, 0)};
  for (int i = 0; i < gif->ImageCount; ++i) {
    const SavedImage& im = gif->SavedImages[i];
    const ColorMapObject* map = im.ImageDesc.ColorMap ? im.ImageDesc.ColorMap : gif->SColorMap;
    for (int y = 0; y < im.ImageDesc.Height; ++y) {
      for (int x = 0; x < im.ImageDesc.Width; ++x) {
        const GifColorType c = map->Colors[im.RasterBits[y * im.ImageDesc.Width + x]];
        std::uint8_t* o = canvas.rgb.data() +
                          3 * (static_cast<std::size_t>(y + im.ImageDesc.Top) * canvas.width + x + im.ImageDesc.Left);
        o[0] = c.Red, o[1] = c.Green, o[2] = c.Blue;
      }
    }
    GraphicsControlBlock gcb{};
    DGifSavedExtensionToGCB(gif, i, &gcb);
    out.frames.push_back(canvas);
    out.delays_cs.push_back(gcb.DelayTime);
  }
  DGifCloseFile(gif, &error);
  return out;
}

}  // namespace evonav::render
