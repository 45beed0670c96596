// `evonav sense`: the 16 sensor values at one pose, as JSON.
#include "engine/sensors.hpp"
#include "tools/cli_common.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

namespace evonav::tools {

namespace {

struct Args {
  std::string maze, pose, consumed, robot;
};

void check(const Args&) {}  // every input is checked where it is read, before anything is printed

int run(const Args& a) {
  const auto robot = load_robot(a.robot);
  const auto maze = load_maze_for(a.maze, robot);
  const auto pose = choose_start(maze, robot, -1, a.pose);
  controllers::Inputs x{};
  try {
    x = engine::sense_at(maze, robot, pose, parse_indices(a.consumed, "--consumed"));
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("--consumed {}: {}", a.consumed, e.what()));
  }
  nlohmann::json out;
  out["ir"] = std::vector<double>(x.begin(), x.begin() + engine::kSensorPlaces);
  out["target"] = std::vector<double>(x.begin() + engine::kSensorPlaces, x.end());
  std::cout << out.dump() << "\n";
  return 0;
}

}  // namespace

void add_sense_command(CLI::App& app, Runner& runner) {
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("sense", "Print the 16 sensor values at a pose: {\"ir\":[8],\"target\":[8]}");
  cmd->add_option("--maze", a->maze, "maze file (JSON)")->required();
  cmd->add_option("--pose", a->pose, "robot pose X,Y,HEADING_DEG (cm, cm, degrees)")->required();
  cmd->add_option("--consumed", a->consumed, "comma-separated indices of targets already consumed");
  cmd->add_option("--robot", a->robot, "robot spec file (JSON); default: Khepera (SPEC 2-3)");
  bind(cmd, runner, a, check, run);
}

}  // namespace evonav::tools
