#include "render/canvas.hpp"

#include <GL/gl.h>
#include <GL/osmesa.h>

#define STB_EASY_FONT_IMPLEMENTATION
#include <stb/stb_easy_font.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <numbers>
#include <stdexcept>

namespace evonav::render {

namespace {

constexpr double kPi = std::numbers::pi;

std::mutex g_gl;  // OSMesa's single context: one canvas draws at a time
std::atomic<int> g_creations{0};

OSMesaContext context() {
  static OSMesaContext ctx = [] {
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    if (c == nullptr) throw std::runtime_error("OSMesa: cannot create an off-screen context");
    ++g_creations;
    return c;
  }();
  return ctx;
}

void colour(Rgb c) { glColor3f(c.r, c.g, c.b); }

}  // namespace

int context_creations() { return g_creations.load(); }

Canvas::Canvas(int width, int height, Rgb bg) : width_(width), height_(height) {
  if (width < 1 || height < 1) throw std::runtime_error("canvas size must be positive");
  g_gl.lock();
  try {
    OSMesaContext ctx = context();
    GLint max_w = 4096, max_h = 4096;
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_w);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_h);
    ss_ = std::clamp(std::min(max_w / width, max_h / height), 1, 3);
    if (width > max_w || height > max_h) {
      throw std::runtime_error("figure of " + std::to_string(width) + "x" + std::to_string(height) +
                               " pixels exceeds OSMesa's limit " + std::to_string(max_w) + "x" + std::to_string(max_h));
    }
    buffer_.assign(static_cast<std::size_t>(width_ * ss_) * height_ * ss_ * 4, 0);
    if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width_ * ss_, height_ * ss_)) {
      throw std::runtime_error("OSMesa: cannot make the context current");
    }
  } catch (...) {
    g_gl.unlock();
    throw;
  }
  glViewport(0, 0, width_ * ss_, height_ * ss_);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width_, 0, height_, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glClearColor(bg.r, bg.g, bg.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

Canvas::~Canvas() { g_gl.unlock(); }

void Canvas::triangle(Vec2 a, Vec2 b, Vec2 c, Rgb col) {
  colour(col);
  glBegin(GL_TRIANGLES);
  glVertex2d(a.x, a.y);
  glVertex2d(b.x, b.y);
  glVertex2d(c.x, c.y);
  glEnd();
}

void Canvas::disc(Vec2 c, double r, Rgb col) {
  const int n = std::clamp(static_cast<int>(r * ss_ * 2), 12, 96);
  colour(col);
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(c.x, c.y);
  for (int i = 0; i <= n; ++i) glVertex2d(c.x + r * std::cos(2 * kPi * i / n), c.y + r * std::sin(2 * kPi * i / n));
  glEnd();
}

void Canvas::ring(Vec2 c, double r, double w, Rgb col) {
  const int n = std::clamp(static_cast<int>(r * ss_ * 2), 16, 128);
  colour(col);
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i <= n; ++i) {
    const double a = 2 * kPi * i / n;
    glVertex2d(c.x + (r - w / 2) * std::cos(a), c.y + (r - w / 2) * std::sin(a));
    glVertex2d(c.x + (r + w / 2) * std::cos(a), c.y + (r + w / 2) * std::sin(a));
  }
  glEnd();
}

void Canvas::line(Vec2 a, Vec2 b, double w, Rgb col) {
  const Vec2 d = b - a;
  const double len = mazes::norm(d);
  if (len > 0) {
    const Vec2 n{-d.y / len * w / 2, d.x / len * w / 2};
    colour(col);
    glBegin(GL_QUADS);
    glVertex2d(a.x + n.x, a.y + n.y);
    glVertex2d(b.x + n.x, b.y + n.y);
    glVertex2d(b.x - n.x, b.y - n.y);
    glVertex2d(a.x - n.x, a.y - n.y);
    glEnd();
  }
}

void Canvas::polyline(const std::vector<Vec2>& pts, double w, Rgb col, double dash) {
  if (pts.size() < 2) return;
  if (dash <= 0) {
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      line(pts[i], pts[i + 1], w, col);
      if (i > 0) disc(pts[i], w / 2, col);
    }
    return;
  }
  // Dashes laid along the arc length: on for `dash`, off for `dash`.
  double phase = 0.0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const Vec2 a = pts[i], b = pts[i + 1];
    const double len = mazes::distance(a, b);
    double t = 0.0;
    while (t < len) {
      const double in_period = std::fmod(phase, 2 * dash);
      const double step = std::min(len - t, (in_period < dash ? dash : 2 * dash) - in_period);
      if (in_period < dash) line(a + (t / len) * (b - a), a + ((t + step) / len) * (b - a), w, col);
      t += step;
      phase += step;
    }
  }
}

void Canvas::rect(Vec2 lo, Vec2 hi, Rgb col) {
  colour(col);
  glBegin(GL_QUADS);
  glVertex2d(lo.x, lo.y);
  glVertex2d(hi.x, lo.y);
  glVertex2d(hi.x, hi.y);
  glVertex2d(lo.x, hi.y);
  glEnd();
}

void Canvas::star(Vec2 c, double r, Rgb col) {
  colour(col);
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(c.x, c.y);
  for (int i = 0; i <= 10; ++i) {
    const double a = kPi / 2 + kPi * i / 5;
    const double rr = i % 2 == 0 ? r : r * 0.42;
    glVertex2d(c.x + rr * std::cos(a), c.y + rr * std::sin(a));
  }
  glEnd();
}

void Canvas::wedge(Vec2 apex, double r, double from, double to, Rgb col, double alpha) {
  const int n = std::clamp(static_cast<int>(r * (to - from) * ss_), 4, 96);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(col.r, col.g, col.b, static_cast<float>(std::clamp(alpha, 0.0, 1.0)));
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(apex.x, apex.y);
  for (int i = 0; i <= n; ++i) {
    const double a = from + (to - from) * i / n;
    glVertex2d(apex.x + r * std::cos(a), apex.y + r * std::sin(a));
  }
  glEnd();
  glDisable(GL_BLEND);
}

void Canvas::clip(Vec2 lo, Vec2 hi) {
  const int x0 = static_cast<int>(std::floor(lo.x * ss_)), y0 = static_cast<int>(std::floor(lo.y * ss_));
  const int x1 = static_cast<int>(std::ceil(hi.x * ss_)), y1 = static_cast<int>(std::ceil(hi.y * ss_));
  glEnable(GL_SCISSOR_TEST);
  glScissor(x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0));
}

void Canvas::unclip() { glDisable(GL_SCISSOR_TEST); }

void Canvas::cross(Vec2 c, double h, double w, Rgb col) {
  line({c.x - h, c.y - h}, {c.x + h, c.y + h}, w, col);
  line({c.x - h, c.y + h}, {c.x + h, c.y - h}, w, col);
}

double Canvas::text_width(const std::string& s, double size) {
  return stb_easy_font_width(const_cast<char*>(s.c_str())) * size / 7.0;
}

void Canvas::text(Vec2 at, const std::string& s, double size, Rgb col) {
  // stb_easy_font: quads in a y-down frame, capitals 7 units tall from y = 0 to 7 (the baseline at 7).
  static thread_local std::vector<char> buf(1 << 20);
  const int quads =
      stb_easy_font_print(0, 0, const_cast<char*>(s.c_str()), nullptr, buf.data(), static_cast<int>(buf.size()));
  const double k = size / 7.0;
  colour(col);
  glBegin(GL_QUADS);
  for (int q = 0; q < quads * 4; ++q) {
    const float* v = reinterpret_cast<const float*>(buf.data() + q * 16);
    glVertex2d(at.x + v[0] * k, at.y + (7.0 - v[1]) * k);
  }
  glEnd();
}

std::vector<std::uint8_t> Canvas::pixels() {
  glFinish();
  const int W = width_ * ss_;
  std::vector<std::uint8_t> out(static_cast<std::size_t>(width_) * height_ * 3);
  const int area = ss_ * ss_;
  for (int y = 0; y < height_; ++y) {
    const int row = height_ - 1 - y;  // the GL buffer is bottom-up, PNG rows top-down
    for (int x = 0; x < width_; ++x) {
      int sum[3] = {0, 0, 0};
      for (int dy = 0; dy < ss_; ++dy) {
        const std::uint8_t* p = buffer_.data() + (static_cast<std::size_t>(y * ss_ + dy) * W + x * ss_) * 4;
        for (int dx = 0; dx < ss_; ++dx, p += 4) {
          sum[0] += p[0];
          sum[1] += p[1];
          sum[2] += p[2];
        }
      }
      std::uint8_t* o = out.data() + (static_cast<std::size_t>(row) * width_ + x) * 3;
      for (int c = 0; c < 3; ++c) o[c] = static_cast<std::uint8_t>((sum[c] + area / 2) / area);
    }
  }
  return out;
}

}  // namespace evonav::render
