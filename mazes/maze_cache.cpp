#include "mazes/maze_cache.hpp"

#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/sha256.hpp"
#include "mazes/maze_set.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <list>
#include <memory>
#include <mutex>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace evonav::mazes {

namespace {

constexpr int kFormat = 1;
constexpr const char* kSuffix = ".maze";

MazeCacheLimits limits_from_environment() {
  MazeCacheLimits l;
  if (const char* mb = std::getenv("EVONAV_MAZE_CACHE_MB"); mb && *mb) {
    char* end = nullptr;
    const double v = std::strtod(mb, &end);
    // A value that is not a size leaves the default: the cache only saves time, and a run should not stop for it.
    if (end != mb && *end == '\0' && v >= 0.0) l.disk_bytes = static_cast<std::uint64_t>(v * 1024.0 * 1024.0);
  }
  return l;
}

struct Kept {
  std::shared_ptr<const Generated> maze;
  bool measured = false;
};

class Cache {
 public:
  Cache()
      : dir_(cache_dir().empty() ? "" : (fs::path(cache_dir()) / "mazes").string()),
        limits_(limits_from_environment()) {}

  std::optional<Kept> remembered(const std::string& key) {
    std::lock_guard lock(mutex_);
    const auto it = index_.find(key);
    if (it == index_.end()) return std::nullopt;
    order_.splice(order_.begin(), order_, it->second);  // the most recently used first
    return it->second->second;
  }

  void remember(const std::string& key, Kept k) {
    std::lock_guard lock(mutex_);
    if (limits_.memory_mazes == 0) return;
    if (const auto it = index_.find(key); it != index_.end()) {
      it->second->second = std::move(k);
      order_.splice(order_.begin(), order_, it->second);
      return;
    }
    order_.emplace_front(key, std::move(k));
    index_[key] = order_.begin();
    while (order_.size() > limits_.memory_mazes) {
      index_.erase(order_.back().first);
      order_.pop_back();
    }
  }

  // The file's maze when it is whole and of `recipe`; nothing when there is none, and `damaged` set when there is
  // one that cannot be trusted.
  std::optional<Kept> read(const std::string& recipe, const std::string& family, std::uint64_t seed, double radius,
                           bool& damaged) const {
    damaged = false;
    if (dir_.empty() || limits_.disk_bytes == 0) return std::nullopt;
    const auto path = maze_cache_file(dir_, recipe);
    std::error_code ec;
    if (!fs::exists(path, ec)) return std::nullopt;
    try {
      const std::string text = io::read_text_file(path, io::kAnySize);
      const auto eol = text.find('\n');
      if (eol == std::string::npos) throw io::InputError("no header line");
      const auto header = nlohmann::json::parse(text.substr(0, eol));
      const std::string body = text.substr(eol + 1);
      if (header.at("format").get<int>() != kFormat || header.at("recipe").get<std::string>() != recipe ||
          header.at("size").get<std::size_t>() != body.size() ||
          header.at("sha256").get<std::string>() != io::sha256_hex(body)) {
        throw io::InputError("header and contents disagree");
      }
      auto g = std::make_shared<Generated>();
      g->attempt = header.at("attempt").get<int>();
      g->maze = parse_maze(nlohmann::json::parse(body), path, radius);
      const auto& p = g->maze.generator;
      const bool measured = header.at("measured").get<bool>();
      if (!p || p->family != family || p->seed != seed || p->version != maze_family(family).version ||
          measured != g->maze.measures.has_value() || g->attempt < 0 || g->attempt >= kGenerateTries) {
        throw io::InputError("another maze");
      }
      fs::last_write_time(path, fs::file_time_type::clock::now(), ec);  // used: the last to be evicted
      return Kept{std::move(g), measured};
    } catch (const std::exception&) {
      damaged = true;
      return std::nullopt;
    }
  }

  void write(const std::string& recipe, const Generated& g) {
    if (dir_.empty() || limits_.disk_bytes == 0) return;
    const std::string body = maze_text(g.maze);
    const nlohmann::json header = {{"format", kFormat},    {"recipe", recipe},
                                   {"attempt", g.attempt}, {"measured", g.maze.measures.has_value()},
                                   {"size", body.size()},  {"sha256", io::sha256_hex(body)}};
    const std::string text = header.dump() + "\n" + body;
    const auto path = maze_cache_file(dir_, recipe);
    std::error_code ec;
    fs::create_directories(fs::path(path).parent_path(), ec);
    try {
      io::write_file_atomic(path, text, io::Durability::no_fsync);
    } catch (const std::exception&) {
      return;  // an unwritable cache only costs time
    }
    std::lock_guard lock(mutex_);
    if (!disk_known_) {
      disk_used_ = folder_bytes();
      disk_known_ = true;
    } else {
      disk_used_ += text.size();
    }
    if (disk_used_ > limits_.disk_bytes) evict();
  }

  void count(long MazeCacheCounts::*which) {
    std::lock_guard lock(mutex_);
    ++(counts_.*which);
  }
  MazeCacheCounts counts() {
    std::lock_guard lock(mutex_);
    return counts_;
  }
  std::string dir() const { return dir_; }
  MazeCacheLimits limits() const { return limits_; }

  void reset(const std::string& dir, const MazeCacheLimits& limits) {
    std::lock_guard lock(mutex_);
    dir_ = dir;
    limits_ = limits;
    order_.clear();
    index_.clear();
    counts_ = {};
    disk_known_ = false;
  }

 private:
  std::vector<std::pair<fs::file_time_type, fs::path>> files() const {
    std::vector<std::pair<fs::file_time_type, fs::path>> out;
    std::error_code ec;
    for (fs::recursive_directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->is_regular_file(ec) && it->path().extension() == kSuffix)
        out.emplace_back(it->last_write_time(ec), it->path());
    }
    return out;
  }

  std::uint64_t folder_bytes() const {
    std::uint64_t total = 0;
    std::error_code ec;
    for (const auto& [t, p] : files()) total += fs::file_size(p, ec);
    return total;
  }

  // The least recently used files go until the folder holds at most 80% of the bound (under mutex_).
  void evict() {
    auto all = files();
    std::sort(all.begin(), all.end());
    std::uint64_t total = 0;
    std::error_code ec;
    std::vector<std::uint64_t> sizes;
    for (const auto& [t, p] : all) {
      sizes.push_back(fs::file_size(p, ec));
      if (ec) sizes.back() = 0;
      total += sizes.back();
    }
    const auto keep = limits_.disk_bytes / 5 * 4;
    for (std::size_t i = 0; i < all.size() && total > keep; ++i) {
      if (fs::remove(all[i].second, ec)) ++counts_.evicted;
      total -= sizes[i];
    }
    disk_used_ = total;
  }

  std::string dir_;
  MazeCacheLimits limits_;
  std::mutex mutex_;
  std::list<std::pair<std::string, Kept>> order_;
  std::unordered_map<std::string, std::list<std::pair<std::string, Kept>>::iterator> index_;
  MazeCacheCounts counts_;
  bool disk_known_ = false;
  std::uint64_t disk_used_ = 0;
};

Cache& cache() {
  static Cache c;
  return c;
}

}  // namespace

std::string maze_recipe(const std::string& family, std::uint64_t seed, const MazeParams& params, double radius) {
  const auto& f = maze_family(family);
  std::string text = fmt::format("{} v{} seed={} r={}", f.name, f.version, seed, radius);
  for (const auto& [name, value] : resolve_params(f, params)) text += fmt::format(" {}={}", name, value);
  return text;
}

std::string maze_cache_file(const std::string& dir, const std::string& recipe) {
  const auto key = io::sha256_hex(recipe);
  return (fs::path(dir) / key.substr(0, 2) / (key + kSuffix)).string();
}

Generated cached_maze(const std::string& family, std::uint64_t seed, const MazeParams& params, double radius,
                      Measured measured) {
  auto& c = cache();
  const auto recipe = maze_recipe(family, seed, params, radius);
  const bool want_measures = measured == Measured::all;
  // What a caller gets does not depend on what the cache held: a request for the walls gets no measures.
  const auto as_asked = [want_measures](Generated g) {
    if (!want_measures) g.maze.measures.reset();
    return g;
  };
  if (const auto k = c.remembered(recipe); k && (k->measured || !want_measures)) {
    c.count(&MazeCacheCounts::memory_hits);
    return as_asked(*k->maze);
  }
  bool damaged = false;
  if (auto k = c.read(recipe, family, seed, radius, damaged); k && (k->measured || !want_measures)) {
    c.count(&MazeCacheCounts::disk_hits);
    Generated out = as_asked(*k->maze);
    c.remember(recipe, std::move(*k));
    return out;
  }
  if (damaged) c.count(&MazeCacheCounts::damaged);
  auto made = std::make_shared<Generated>(generate_maze(family, seed, params, radius, measured));
  c.count(&MazeCacheCounts::made);
  c.write(recipe, *made);
  Generated out = *made;
  c.remember(recipe, {std::move(made), want_measures});
  return out;
}

std::string maze_cache_dir() { return cache().dir(); }
MazeCacheLimits maze_cache_limits() { return cache().limits(); }
MazeCacheCounts maze_cache_counts() { return cache().counts(); }
void set_maze_cache(const std::string& dir, const MazeCacheLimits& limits) { cache().reset(dir, limits); }

}  // namespace evonav::mazes
