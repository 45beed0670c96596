// `evonav maze generate`: N seeded mazes of one family (mazes/generate.hpp), each reachable, into a folder as
// <family>-<seed>.json. Nothing is written unless every maze came out.
#include "mazes/generate.hpp"
#include "tools/cli_common.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <atomic>
#include <charconv>
#include <cstdint>
#include <limits>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>

namespace evonav::tools {

namespace {

namespace fs = std::filesystem;

struct Args {
  std::string family, out, robot;
  std::optional<std::string> seed_text;
  long long count = 1;
  std::vector<std::string> params;
  int threads = 0;
  bool list = false, quiet = false;
};

mazes::MazeParams parse_params(const std::vector<std::string>& texts) {
  mazes::MazeParams out;
  for (const auto& t : texts) {
    const auto eq = t.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError(fmt::format("--param '{}': expected NAME=VALUE", t));
    out[t.substr(0, eq)] = parse_numbers(t.substr(eq + 1), "--param " + t.substr(0, eq), 1)[0];
  }
  return out;
}

constexpr std::uint64_t kMaxSeed = std::numeric_limits<std::uint64_t>::max();

// --seed as a whole number with SEED + COUNT - 1 in range: no sign, no wrap-round to seed 0.
std::uint64_t first_seed(const Args& a) {
  const std::string& t = *a.seed_text;
  const auto range = fmt::format("allowed whole numbers 0 to {}, with SEED + COUNT - 1 at most {}", kMaxSeed, kMaxSeed);
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || end != t.data() + t.size())
    throw InputError(fmt::format("--seed {}: {}", t, range));
  if (a.count >= 1 && v > kMaxSeed - static_cast<std::uint64_t>(a.count - 1))
    throw InputError(fmt::format("--seed {} with --count {}: the last seed would pass {}; {}", t, a.count, kMaxSeed,
                                 range));
  return v;
}

void check(const Args& a) {
  if (a.list) return;
  if (a.family.empty()) throw InputError("--family is required (see --list)");
  if (!a.seed_text) throw InputError("--seed is required");
  if (a.out.empty()) throw InputError("--out is required");
  if (a.count < 1 || a.count > 1'000'000) throw InputError(fmt::format("--count {}: allowed 1..1000000", a.count));
  first_seed(a);
  if (a.threads < 0 || a.threads > 1024) throw InputError(fmt::format("--threads {}: allowed 0..1024", a.threads));
  mazes::resolve_params(mazes::maze_family(a.family), parse_params(a.params));
  if (fs::exists(a.out) && !fs::is_directory(a.out))
    throw InputError(fmt::format("--out {}: exists and is not a folder", a.out));
}

std::string family_list() {
  std::string out;
  for (const auto& f : mazes::maze_families()) {
    out += fmt::format("{} (version {}): {}\n", f.name, f.version, f.doc);
    for (const auto& p : f.params) {
      out += fmt::format("  {:<14} default {:<6} range {:<16} {}\n", p.name, number(p.fallback),
                         fmt::format("{}..{}{}", number(p.lo), number(p.hi), p.integer ? " whole" : ""), p.doc);
    }
  }
  return out;
}

int run(const Args& a) {
  if (a.list) {
    std::cout << family_list();
    return 0;
  }
  const auto threads = limit_threads(a.threads);
  const auto robot = load_robot(a.robot);
  const auto params = parse_params(a.params);
  const auto n = static_cast<std::size_t>(a.count);
  const std::uint64_t seed = first_seed(a);
  std::vector<mazes::Generated> made(n);
  std::vector<std::string> errors(n);
  std::atomic<int> done{0};
  std::mutex mu;
  ProgressLine line(::isatty(2) != 0, a.quiet);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
    try {
      made[i] = mazes::generate_maze(a.family, seed + i, params, robot.radius);
    } catch (const InputError& e) {
      errors[i] = e.what();
    }
    const int k = ++done;
    std::lock_guard lock(mu);
    if (k % 50 == 0 || k == static_cast<int>(n)) line.show(fmt::format("[maze generate] {}/{}", k, n));
  });
  line.done();
  for (const auto& e : errors) {
    if (!e.empty()) throw InputError(e);
  }
  const auto lock = lock_out(a.out, "maze generate");
  int retried = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& g = made[i];
    if (g.attempt > 0) {
      ++retried;
      if (!a.quiet) {
        std::cerr << fmt::format("evonav maze generate: {}: tries 0..{} had an unreachable target; used sub-seed {}\n",
                                 g.maze.name, g.attempt - 1, g.attempt);
      }
    }
    write_file_atomic((fs::path(a.out) / (g.maze.name + ".json")).string(), mazes::maze_text(g.maze));
  }
  if (!a.quiet) {
    std::cerr << fmt::format("evonav maze generate: {} {} mazes (seeds {}..{}) in {}{}\n", n, a.family, seed,
                             seed + n - 1, a.out, retried ? fmt::format("; {} needed a retry", retried) : "");
  }
  return 0;
}

}  // namespace

void add_maze_generate_command(CLI::App& maze, Runner& runner) {
  auto a = std::make_shared<Args>();
  auto* cmd = maze.add_subcommand("generate", "Seeded mazes of a family, each checked reachable (see --list)");
  cmd->add_option("--family", a->family, "grid, rooms, pillars or corridors");
  cmd->add_option("--seed", a->seed_text, "seed of the first maze (0 to 18446744073709551615)");
  cmd->add_option("--count", a->count, "number of mazes: seeds SEED .. SEED + COUNT - 1")->capture_default_str();
  cmd->add_option("--param", a->params, "a family parameter NAME=VALUE; repeatable (see --list)");
  cmd->add_option("--out", a->out, "folder for <family>-<seed>.json");
  cmd->add_option("--robot", a->robot, "robot spec file: its radius for the reachability check");
  cmd->add_option("--threads", a->threads, "worker threads (0: all cores)")->capture_default_str();
  cmd->add_flag("--list", a->list, "print every family with its parameters (default, range) and exit");
  cmd->add_flag("--quiet", a->quiet, "no progress line or notes");
  bind(cmd, runner, a, check, run);
}

}  // namespace evonav::tools
