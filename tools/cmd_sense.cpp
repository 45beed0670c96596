// `evonav sense`: the 16 sensor values at one pose, as JSON.
#include "engine/sensors.hpp"
#include "engine/targets.hpp"
#include "engine/world.hpp"
#include "tools/cli_common.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

namespace evonav::tools {

void add_sense_command(CLI::App& app, Runner& run) {
  struct Args {
    std::string maze, pose, consumed, robot;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("sense", "Print the 16 sensor values at a pose: {\"ir\":[8],\"target\":[8]}");
  cmd->add_option("--maze", args->maze, "maze file (JSON)")->required();
  cmd->add_option("--pose", args->pose, "robot pose X,Y,HEADING_DEG (cm, cm, degrees)")->required();
  cmd->add_option("--consumed", args->consumed, "comma-separated indices of targets already consumed");
  cmd->add_option("--robot", args->robot, "robot spec file (JSON); default: Khepera (SPEC 2-3)");
  cmd->callback([&run, args] {
    run = [args] {
      const auto robot = load_robot(args->robot);
      const auto maze = load_maze_for(args->maze, robot);
      const auto pose = choose_start(maze, robot, -1, args->pose);
      engine::TargetField targets(maze.targets, robot.radius);
      for (int i : parse_indices(args->consumed, "--consumed")) {
        if (i >= targets.size()) {
          throw InputError(fmt::format("--consumed: target {} does not exist (maze '{}' has targets 0..{})", i,
                                       maze.name, targets.size() - 1));
        }
        try {
          targets.consume(i);
        } catch (const std::invalid_argument&) {
          throw InputError("--consumed: cannot consume every target (they would all reappear at once)");
        }
      }
      engine::World world(maze, robot);
      world.place(pose);
      controllers::Inputs x{};
      engine::SensorArray(robot).read(world, targets, x);
      nlohmann::json out;
      out["ir"] = std::vector<double>(x.begin(), x.begin() + engine::kSensorPlaces);
      out["target"] = std::vector<double>(x.begin() + engine::kSensorPlaces, x.end());
      std::cout << out.dump() << "\n";
      return 0;
    };
  });
}

}  // namespace evonav::tools
