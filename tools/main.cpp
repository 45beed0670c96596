// The `evonav` command line: one subcommand per file (tools/cmd_*.cpp; `genome random` is cmd_genome_random.cpp). Exit
// codes: 0 success, 2 bad input (file, field, option or value) or a file system that refuses (read-only, full, a
// dangling link), 1 internal error, 128 + signal when stopped by SIGINT/SIGTERM.
#include "tools/cli_common.hpp"
#include "tools/mpi.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <functional>
#include <iostream>

namespace {

// Every subcommand, each bound to `run`.
void add_commands(CLI::App& app, evonav::tools::Runner& run) {
  using namespace evonav::tools;
  add_sense_command(app, run);
  add_drive_command(app, run);
  auto* genome = app.add_subcommand("genome", "Make and inspect genome files");
  genome->require_subcommand(1);
  add_genome_random_command(*genome, run);
  add_genome_eval_command(*genome, run);
  add_genome_inspect_command(*genome, run);
  add_evolve_command(app, run);
  auto* config = app.add_subcommand("config", "Show configuration");
  config->require_subcommand(1);
  add_config_defaults_command(*config, run);
  add_config_algorithms_command(*config, run);
  add_render_command(app, run);
  auto* maze = app.add_subcommand("maze", "Maze files");
  maze->require_subcommand(1);
  add_maze_render_command(*maze, run);
  add_maze_check_command(*maze, run);
  add_maze_generate_command(*maze, run);
  add_maze_set_command(*maze, run);
  add_experiment_command(app, run);
  add_test_command(app, run);
  add_imitate_command(app, run);
  add_study_command(app, run);
  add_compare_command(app, run);
  add_view_command(app, run);
}

int run_command(int argc, char** argv) {
  using namespace evonav::tools;
  set_command_line(argc, argv);
  CLI::App app{"evonav: evolve and test neuro-controllers for a Khepera-like robot in Box2D mazes"};
  app.set_version_flag("--version", std::string("evonav ") + EVONAV_VERSION);
  app.require_subcommand(1);
  Runner run;
  add_commands(app, run);
  std::string names;
  bool known = false;
  for (const auto* sub : app.get_subcommands({})) {
    names += (names.empty() ? "" : ", ") + sub->get_name();
    known = known || (argc > 1 && sub->get_name() == argv[1]);
  }
  if (argc > 1 && argv[1][0] != '-' && !known) {
    std::cerr << "evonav: unknown command '" << argv[1] << "' (commands: " << names << ")\n";
    return 2;
  }
  const std::string command = argc > 1 ? argv[1] : "";
  if (cluster() && command != "experiment" && command != "study" && command != "test") {
    std::cerr
        << "evonav: under mpirun only 'experiment', 'study' and 'test' spread their work over the processes; run '"
        << (argc > 1 ? argv[1] : "evonav") << "' without mpirun\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "evonav: " << e.what() << "\nRun 'evonav --help' (or 'evonav COMMAND --help') for the options.\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << "evonav: " << e.what() << "\n";
    return 2;
  }
  // An option given an empty value ('--maze ""') is named here, not later as a file without a name.
  const std::function<void(const CLI::App*)> refuse_empty = [&](const CLI::App* sub) {
    for (const auto* opt : sub->get_options()) {
      if (opt->get_type_size() == 0) continue;  // a flag
      for (const auto& r : opt->results()) {
        if (r.empty())
          throw InputError(fmt::format("{} '': empty; expected: {}", opt->get_name(), opt->get_description()));
      }
    }
    for (const auto* child : sub->get_subcommands()) refuse_empty(child);
  };
  try {
    refuse_empty(&app);
  } catch (const InputError& e) {
    std::cerr << "evonav: " << e.what() << "\n";
    return 2;
  }
  try {
    return run ? run() : 2;
  } catch (const InputError& e) {
    std::cerr << "evonav: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // The environment refused (read-only, no space, permission): name the path and the OS reason.
    std::cerr << "evonav: " << e.path1().string() << ": " << e.code().message() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "evonav: internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Under mpirun every rank but 0 serves runs and ends here (tools/mpi.hpp).
  if (const auto code = evonav::tools::start_cluster(argc, argv)) return *code;
  const int code = run_command(argc, argv);
  evonav::tools::end_cluster();
  return code;
}
