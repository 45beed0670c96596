#include "tools/renderer.hpp"

#include "io/json_fields.hpp"
#include "render/plugin.hpp"
#include "tools/cli_common.hpp"

#include <dlfcn.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>

namespace evonav::tools {

namespace {

// The renderer library: $EVONAV_RENDER_LIBRARY, else next to the build tree's binary (BUILD/render/), else the
// loader's search (the binary's run path).
void* renderer() {
  static std::once_flag once;
  static void* handle = nullptr;
  static std::string error;
  std::call_once(once, [] {
    std::vector<std::string> tried;
    if (const char* env = std::getenv("EVONAV_RENDER_LIBRARY")) tried.push_back(env);
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) tried.push_back((exe.parent_path().parent_path() / "render" / "libevonav_render.so").string());
    tried.push_back("libevonav_render.so");
    for (const auto& path : tried) {
      handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (handle) return;
      error += fmt::format("\n  {}: {}", path, ::dlerror());
    }
  });
  if (!handle) throw std::runtime_error("cannot open the renderer library libevonav_render.so:" + error);
  return handle;
}

template <class F>
F* entry(const char* name) {
  void* f = ::dlsym(renderer(), name);
  if (!f) throw std::runtime_error(fmt::format("the renderer library has no {}", name));
  return reinterpret_cast<F*>(f);
}

}  // namespace

void draw_paths(const mazes::Maze& maze, const std::vector<render::PathSpec>& paths,
                const render::FigureOptions& options, const std::string& png_path) {
  entry<decltype(evonav_render_paths)>("evonav_render_paths")(maze, paths, options, png_path);
}

void draw_maze(const mazes::Maze& maze, const render::FigureOptions& options, const std::string& png_path) {
  entry<decltype(evonav_render_maze)>("evonav_render_maze")(maze, options, png_path);
}

void draw_sheet(const std::vector<mazes::Maze>& mazes, const std::vector<std::string>& labels, int columns, int cell_px,
                const std::string& title, const std::string& png_path) {
  entry<decltype(evonav_render_sheet)>("evonav_render_sheet")(mazes, labels, columns, cell_px, title, png_path);
}

void add_animation_options(CLI::App* cmd, int& frame_every, double& fps, std::string& size, bool& panel) {
  cmd->add_option("--frame-every", frame_every, "animation: steps per frame (the last step always has one)")
      ->capture_default_str();
  cmd->add_option("--fps", fps, "animation: frames per second")->capture_default_str();
  cmd->add_option("--size", size, "animation: frame size WIDTHxHEIGHT in pixels")->capture_default_str();
  cmd->add_flag("--panel,!--no-panel", panel,
                "animation: the side panel of inputs, wheels, class, step and F1, F2 (default: on)");
}

render::AnimationOptions animation_options(const std::string& size, int frame_every, double fps, bool panel) {
  render::AnimationOptions o;
  if (frame_every < 1 || frame_every > 100000) {
    throw io::InputError(fmt::format("--frame-every {}: allowed 1..100000", frame_every));
  }
  if (!(fps >= 1 && fps <= 50)) throw io::InputError(fmt::format("--fps {}: allowed 1..50", fps));
  const auto x = size.find('x');
  std::size_t used_w = 0, used_h = 0;
  try {
    if (x == std::string::npos) throw std::invalid_argument(size);
    o.width = std::stoi(size.substr(0, x), &used_w);
    o.height = std::stoi(size.substr(x + 1), &used_h);
  } catch (const std::exception&) {
    used_w = 0;
  }
  const int min_w = panel ? 400 : 160, min_h = panel ? 240 : 120;
  if (used_w == 0 || used_w != x || used_h != size.size() - x - 1 || o.width < min_w || o.width > 3840 ||
      o.height < min_h || o.height > 2160) {
    throw io::InputError(fmt::format("--size {}: allowed WIDTHxHEIGHT from {}x{} to 3840x2160 pixels{}", size, min_w,
                                     min_h, panel ? " (with the panel)" : ""));
  }
  o.frame_every = frame_every;
  o.fps = fps;
  o.panel = panel;
  o.should_stop = [] { return stop_signal() != 0; };  // the command's stop signals (install_stop_signals)
  return o;
}

bool draw_animation(const mazes::Maze& maze, const render::AnimationSpec& spec, const render::AnimationOptions& options,
                    const std::string& path) {
  return entry<decltype(evonav_render_animation)>("evonav_render_animation")(maze, spec, options, path);
}

}  // namespace evonav::tools
