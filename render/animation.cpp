#include "render/animation.hpp"

#include "io/json_fields.hpp"
#include "io/process.hpp"
#include "render/gif.hpp"
#include "render/painter.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace evonav::render {

namespace {

constexpr double kPanel = 210, kTitle = 24, kMargin = 12;
const Rgb kIrBar{0.12f, 0.47f, 0.71f}, kBarBack{0.93f, 0.93f, 0.93f};

Rgb trail_colour(const std::vector<engine::StepRecord>& t, int i) {
  const int k = t[i].controller_class;
  return k >= 0 ? categorical(k) : sequential(static_cast<double>(i) / std::max<std::size_t>(1, t.size() - 1));
}

// The sensors at `pose` as their readings `x` imply them: target cones (under everything) and IR rays.
void draw_senses(Painter& p, const engine::RobotSpec& robot, const engine::Pose& pose, const controllers::Inputs& x,
                 bool rays) {
  const double span = robot.target_span_deg * kPi / 180.0;
  for (int k = 0; k < engine::kSensorPlaces; ++k) {
    const double phi = pose.heading + robot.places[k].phi_deg * kPi / 180.0;
    const double psi = pose.heading + robot.places[k].psi_deg * kPi / 180.0;
    const Vec2 origin = pose.position() + robot.radius * Vec2{std::cos(phi), std::sin(phi)};
    if (!rays) {
      const double v = x[8 + k];
      const double reach = v > 0 ? (1 - v) * robot.target_range : 1.2 * robot.radius;
      p.c.wedge(p.at(origin), p.px(reach), psi - span / 2, psi + span / 2, kTarget, v > 0 ? 0.08 + 0.30 * v : 0.08);
    } else {
      const double v = x[k];
      const Vec2 end = origin + (1 - v) * robot.ir_range * Vec2{std::cos(psi), std::sin(psi)};
      p.c.line(p.at(origin), p.at(end), v > 0 ? 2.2 : 1.0, v > 0 ? kCollision : kRay);
    }
  }
}

void bars(Canvas& c, Vec2 at, double width, double height, const controllers::Inputs* x, int first, Rgb fill) {
  const double w = width / 8;
  for (int k = 0; k < 8; ++k) {
    const Vec2 lo = at + Vec2{k * w, 0};
    c.rect(lo, lo + Vec2{w - 3, height}, kBarBack);
    const double v = x ? std::clamp((*x)[first + k], 0.0, 1.0) : 0.0;
    if (v > 0) c.rect(lo, lo + Vec2{w - 3, v * height}, fill);
    c.text(lo + Vec2{(w - 3) / 2 - 2.5, -11}, std::to_string(k), 8, kMuted);
  }
}

void wheel_bar(Canvas& c, Vec2 at, double width, const std::string& name, double v, double max) {
  c.text(at + Vec2{0, 1}, name, 10, kInk);
  const Vec2 lo = at + Vec2{14, 0};
  const double half = (width - 14) / 2;
  c.rect(lo, lo + Vec2{2 * half, 10}, kBarBack);
  const double t = max > 0 ? std::clamp(v / max, -1.0, 1.0) : 0.0;
  const Vec2 mid = lo + Vec2{half, 0};
  c.rect(t >= 0 ? mid : mid + Vec2{t * half, 0}, t >= 0 ? mid + Vec2{t * half, 10} : mid + Vec2{0, 10}, kIrBar);
  c.line(mid + Vec2{0, -2}, mid + Vec2{0, 12}, 1.0, kInk);
}

void side_panel(Canvas& c, const AnimationSpec& spec, int step, int height) {
  const auto& t = spec.episode.trajectory;
  const int last = static_cast<int>(t.size()) - 1;
  const engine::StepRecord* next = step < last ? &t[step + 1] : nullptr;
  const double x0 = c.width() - kPanel + 6, w = kPanel - 18;
  const double bh = std::clamp((height - 215.0) / 2, 16.0, 70.0);
  // A cursor down the panel: each item's baseline.
  double y = height - 20;
  c.text({x0, y}, fmt::format("step {} / {}", step, last), 12, kInk);
  y -= 18;
  c.text({x0, y}, "IR inputs x0..x7", 10, kInk);
  y -= 4 + bh;
  bars(c, {x0, y}, w, bh, next ? &next->inputs : nullptr, 0, kIrBar);
  y -= 32;
  c.text({x0, y}, "target inputs x8..x15", 10, kInk);
  y -= 4 + bh;
  bars(c, {x0, y}, w, bh, next ? &next->inputs : nullptr, 8, kTarget);
  y -= 32;
  c.text({x0, y}, "wheels (rad/s)", 10, kInk);
  y -= 16;
  wheel_bar(c, {x0, y}, w, "L", next ? next->wheel_left : 0.0, spec.robot.max_wheel);
  y -= 16;
  wheel_bar(c, {x0, y}, w, "R", next ? next->wheel_right : 0.0, spec.robot.max_wheel);
  y -= 22;
  const int k = next ? next->controller_class : -1;
  if (k >= 0) c.rect({x0, y - 1}, {x0 + 12, y + 11}, categorical(k));
  c.text({x0 + (k >= 0 ? 18 : 0), y}, k >= 0 ? fmt::format("class {}", k) : "class -", 11, kInk);
  double f1 = 0, f2 = 0;
  for (int i = 1; i <= step; ++i) f1 += t[i].f1_term, f2 += t[i].f2_term;
  const double n = std::max(1, spec.max_steps);
  y -= 18;
  c.text({x0, y}, fmt::format("F1 {:.3f}   F2 {:.3f}", f1 / n, f2 / n), 11, kInk);
  if (!next) c.text({x0, y - 18}, fmt::format("end: {}", engine::to_string(spec.episode.end)), 11, kInk);
}

}  // namespace

Frame animation_frame_geometry(const mazes::Maze& maze, const AnimationOptions& o) {
  const double aw = o.width - (o.panel ? kPanel : 0.0) - 2 * kMargin, ah = o.height - kTitle - 2 * kMargin;
  Frame f;
  f.scale = std::max(0.1, std::min(aw / maze.width, ah / maze.height));
  f.left = kMargin + (aw - maze.width * f.scale) / 2;
  f.bottom = kMargin + (ah - maze.height * f.scale) / 2;
  f.width = o.width;
  f.height = o.height;
  return f;
}

Image animation_frame(const mazes::Maze& maze, const AnimationSpec& spec, const AnimationOptions& o, int step) {
  const auto& t = spec.episode.trajectory;
  if (t.empty()) throw std::invalid_argument("animation: the episode has no trajectory");
  step = std::clamp(step, 0, static_cast<int>(t.size()) - 1);
  const Frame f = animation_frame_geometry(maze, o);
  Canvas c(f.width, f.height);
  FigureOptions fo;
  fo.scale = f.scale;
  fo.robot_radius = spec.robot.radius;
  Painter p{c, f, maze, fo};
  c.rect(p.at({0, 0}), p.at({maze.width, maze.height}), {0.985f, 0.985f, 0.975f});
  p.obstacles();
  p.targets(consumed_by(maze, t, step), false);
  const bool sensed = step + 1 < static_cast<int>(t.size());
  if (sensed) {
    c.clip(p.at({0, 0}), p.at({maze.width, maze.height}));
    draw_senses(p, spec.robot, t[step].pose, t[step + 1].inputs, false);
    c.unclip();
  }
  const double w = std::max(2.0, p.px(0.3));
  for (int i = 0; i < step; ++i) {
    const Rgb col = trail_colour(t, i + 1);
    c.line(p.at(t[i].pose.position()), p.at(t[i + 1].pose.position()), w, col);
    c.disc(p.at(t[i + 1].pose.position()), w / 2, col);
  }
  p.arrow(t[0].pose.position(), t[0].pose.heading, 5.0, kMuted, 2.0);
  if (sensed) draw_senses(p, spec.robot, t[step].pose, t[step + 1].inputs, true);
  const auto& pose = t[step].pose;
  const Vec2 centre = p.at(pose.position());
  const double r = p.px(spec.robot.radius);
  c.disc(centre, r, {0.8f, 0.86f, 0.95f});
  c.ring(centre, r, 1.6, kInk);
  c.line(centre, centre + r * Vec2{std::cos(pose.heading), std::sin(pose.heading)}, 2.0, kInk);
  if (!sensed && spec.episode.end == engine::EndReason::collision) c.cross(centre, 7, 3, kCollision);
  if (!spec.title.empty()) {  // stops at the panel
    c.clip({0, f.height - kTitle}, {f.width - (o.panel ? kPanel : 0.0) - 4, static_cast<double>(f.height)});
    c.text({kMargin, f.height - 18.0}, spec.title, 12, kInk);
    c.unclip();
  }
  if (o.panel) side_panel(c, spec, step, f.height);
  return {f.width, f.height, c.pixels()};
}

bool ffmpeg_available() { return io::run_program({"ffmpeg", "-hide_banner", "-version"}) == 0; }

namespace {

bool stopped(const AnimationOptions& o) { return o.should_stop && o.should_stop(); }

bool write_gif(const mazes::Maze& maze, const AnimationSpec& spec, const AnimationOptions& o, const std::string& path) {
  GifWriter gif(path, o.width, o.height, std::max(2, static_cast<int>(std::lround(100.0 / o.fps))));
  for (int s : animation_steps(static_cast<int>(spec.episode.trajectory.size()) - 1, o.frame_every)) {
    if (stopped(o)) return false;  // the writer removes its temporary file
    gif.add(animation_frame(maze, spec, o, s));
  }
  gif.finish();
  return true;
}

bool write_mp4(const mazes::Maze& maze, const AnimationSpec& spec, const AnimationOptions& o, const std::string& path) {
  if (!ffmpeg_available()) {
    throw io::InputError(
        fmt::format("{}: an MP4 needs the ffmpeg program, which is not installed (Debian: apt-get install ffmpeg); "
                    "a .gif needs nothing more",
                    path));
  }
  namespace fs = std::filesystem;
  const fs::path target(path);
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid()) + ".mp4";
  io::ProgramInput ffmpeg({"ffmpeg",
                           "-hide_banner",
                           "-loglevel",
                           "error",
                           "-y",
                           "-f",
                           "rawvideo",
                           "-pix_fmt",
                           "rgb24",
                           "-video_size",
                           fmt::format("{}x{}", o.width, o.height),
                           "-framerate",
                           fmt::format("{}", o.fps),
                           "-i",
                           "pipe:0",
                           "-vf",
                           "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                           "-c:v",
                           "libx264",
                           "-pix_fmt",
                           "yuv420p",
                           "-movflags",
                           "+faststart",
                           tmp});
  bool fed = true;
  for (int s : animation_steps(static_cast<int>(spec.episode.trajectory.size()) - 1, o.frame_every)) {
    if (stopped(o)) break;
    const Image im = animation_frame(maze, spec, o, s);
    if (!(fed = ffmpeg.write(im.rgb.data(), im.rgb.size()))) break;
  }
  const int rc = ffmpeg.finish();
  std::error_code ec;
  if (stopped(o)) {  // a signal to the process group also stops ffmpeg
    fs::remove(tmp, ec);
    return false;
  }
  if (!fed || rc != 0) {
    fs::remove(tmp, ec);
    throw io::InputError(fmt::format("{}: ffmpeg failed (exit {}); no file written", path, rc));
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw io::InputError(fmt::format("{}: cannot write the file", path));
  }
  return true;
}

}  // namespace

bool write_animation(const mazes::Maze& maze, const AnimationSpec& spec, const AnimationOptions& o,
                     const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (spec.episode.trajectory.empty()) throw std::invalid_argument("animation: the episode has no trajectory");
  if (ext == ".gif") return write_gif(maze, spec, o, path);
  if (ext == ".mp4") return write_mp4(maze, spec, o, path);
  throw io::InputError(fmt::format("{}: an animation is a .gif or a .mp4 file", path));
}

}  // namespace evonav::render
