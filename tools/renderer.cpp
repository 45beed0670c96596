#include "tools/renderer.hpp"

#include "render/plugin.hpp"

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

}  // namespace evonav::tools
