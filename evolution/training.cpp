#include "evolution/training.hpp"

#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/random.hpp"
#include "io/sha256.hpp"
#include "mazes/cspace.hpp"
#include "mazes/distance_field.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace evonav::evolution {

using io::InputError;

int sample_epoch(MazeSchedule schedule, int rotate_every, int generation) {
  switch (schedule) {
    case MazeSchedule::fixed: return 0;
    case MazeSchedule::rotate: return (generation - 1) / std::max(1, rotate_every);
    case MazeSchedule::per_generation:
    case MazeSchedule::fresh: return generation - 1;
  }
  return 0;
}

std::vector<int> maze_sample(MazeSchedule schedule, int n, int k, std::uint64_t seed, int epoch) {
  std::vector<int> idx(static_cast<std::size_t>(n));
  std::iota(idx.begin(), idx.end(), 0);
  if (schedule != MazeSchedule::fixed && schedule != MazeSchedule::fresh) {  // fresh: its own K mazes, in order
    io::Rng rng = io::stream(seed, "mazes", static_cast<std::uint64_t>(epoch));
    for (int i = 0; i < k; ++i) {
      const int j = i + static_cast<int>(rng.below(static_cast<std::uint64_t>(n - i)));
      std::swap(idx[static_cast<std::size_t>(i)], idx[static_cast<std::size_t>(j)]);
    }
  }
  idx.resize(static_cast<std::size_t>(k));
  return idx;
}

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr int kBatch = 16;       // candidate poses per reachability check
constexpr int kMaxDraws = 4096;  // per maze and epoch
// Candidates stand this far beyond the radius from every wall, so that Box2D's contact skin never sees a touch.
constexpr double kStartMargin = 0.1;

bool touches_target(const mazes::Maze& maze, mazes::Vec2 p, double touch) {
  for (const auto& t : maze.targets) {
    if (mazes::distance(p, t) <= touch) return true;
  }
  return false;
}

}  // namespace

std::vector<engine::Pose> slot_poses(const mazes::Maze& maze, int m, int slots, const StartSampling& how,
                                     std::uint64_t seed, int epoch, const mazes::SharedDistanceField* shared) {
  std::vector<engine::Pose> out;
  const auto e = static_cast<std::uint64_t>(epoch), mi = static_cast<std::uint64_t>(m);
  const mazes::CheckOptions check{how.radius + kStartMargin, how.touch_radius};
  if (how.poses == StartPoses::fixed) {
    io::Rng rng = io::stream(seed, "jitter", e, mi);
    for (int s = 0; s < slots; ++s) {
      const auto& base = maze.starts[static_cast<std::size_t>(s) % maze.starts.size()];
      engine::Pose pose{base.position.x, base.position.y, base.heading};
      if (how.jitter_cm > 0.0 || how.jitter_deg > 0.0) {
        // The first of up to kBatch jittered poses that stays free and reaching, else the start as it is.
        std::vector<mazes::Vec2> points;
        std::vector<double> headings;
        for (int d = 0; d < kBatch; ++d) {
          const double r = how.jitter_cm * std::sqrt(rng.uniform()), a = 2.0 * std::numbers::pi * rng.uniform();
          points.push_back({pose.x + r * std::cos(a), pose.y + r * std::sin(a)});
          headings.push_back(pose.heading + how.jitter_deg * kDegree * rng.uniform(-1.0, 1.0));
        }
        const auto ok = mazes::reachable_points(maze, points, check);
        for (int d = 0; d < kBatch; ++d) {
          if (ok[static_cast<std::size_t>(d)] && !touches_target(maze, points[d], how.touch_radius)) {
            pose = {points[d].x, points[d].y, headings[d]};
            break;
          }
        }
      }
      out.push_back(pose);
    }
    return out;
  }
  io::Rng rng = io::stream(seed, "starts", e, mi);
  std::unique_ptr<mazes::DistanceField> own;
  const mazes::DistanceField* field = nullptr;
  if (how.min_path_cm > 0.0) {
    if (shared && shared->radius() == how.radius && shared->touch_radius() == how.touch_radius) {
      field = &shared->get();
    } else {
      own = std::make_unique<mazes::DistanceField>(maze, how.radius, how.touch_radius);
      field = own.get();
    }
  }
  const auto far_enough = [&](mazes::Vec2 p) {
    if (!field) return true;
    for (int t = 0; t < field->targets(); ++t) {
      if (field->distance(t, p) - field->cell() < how.min_path_cm) return false;
    }
    return true;
  };
  const double lo_x = how.radius, hi_x = maze.width - how.radius;
  const double lo_y = how.radius, hi_y = maze.height - how.radius;
  for (int drawn = 0; static_cast<int>(out.size()) < slots; drawn += kBatch) {
    if (drawn >= kMaxDraws) {
      // The maze and the settings do not suit each other: bad input, named by the setting that asks too much.
      throw io::InputError(fmt::format(
          "maze '{}': no free start that reaches every target{} in {} random draws{}", maze.name,
          how.min_path_cm > 0.0 ? fmt::format(" from {} cm of path or more", how.min_path_cm) : "", kMaxDraws,
          how.min_path_cm > 0.0 ? "; start_min_path_cm: give a shorter path (or 0) for this maze" : ""));
    }
    std::vector<mazes::Vec2> points;
    std::vector<double> headings;
    for (int d = 0; d < kBatch; ++d) {
      points.push_back({rng.uniform(lo_x, hi_x), rng.uniform(lo_y, hi_y)});
      headings.push_back(rng.uniform(how.heading_min_deg, how.heading_max_deg) * kDegree);
    }
    const auto ok = mazes::reachable_points(maze, points, check);
    for (int d = 0; d < kBatch && static_cast<int>(out.size()) < slots; ++d) {
      if (ok[static_cast<std::size_t>(d)] && !touches_target(maze, points[d], how.touch_radius) &&
          far_enough(points[d])) {
        out.push_back({points[d].x, points[d].y, headings[d]});
      }
    }
  }
  return out;
}

}  // namespace evonav::evolution
