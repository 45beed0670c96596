// `evonav imitate`: a student of a kind fitted to a teacher by DAgger (study/imitate.hpp) on a maze set's split, into
// OUT/imitate.csv, OUT/student.json and OUT/imitate.json. Everything is written at the end, so an interrupted or failed
// command leaves no partial output.
#include "evolution/genome_file.hpp"
#include "evolution/params_file.hpp"
#include "mazes/maze_list.hpp"
#include "study/imitate.hpp"
#include "tools/cli_common.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <unistd.h>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

namespace evonav::tools {

namespace fs = std::filesystem;

namespace {

struct Args {
  std::string teacher, kind, maze_set, out;
  std::vector<std::string> set;
  study::ImitateOptions options;
  int threads = 0;
  bool quiet = false;
};

void check(const Args& a) {
  if (a.threads < 0 || a.threads > 1024) throw InputError(fmt::format("--threads {}: allowed 0..1024", a.threads));
  mazes::parse_set_spec(a.maze_set, "--maze-set");
  if (fs::exists(a.out) && !fs::is_directory(a.out))
    throw InputError(fmt::format("--out {}: exists and is not a folder", a.out));
  if (fs::exists(fs::path(a.out) / "student.json"))
    throw InputError(fmt::format("--out {}: holds a student.json already; give a new folder", a.out));
}

// The student's params: the kind's defaults with --set KEY=VALUE on them.
controllers::ControllerParams student_params(const std::vector<std::string>& set) {
  nlohmann::json j = evolution::params_to_json({});
  for (const auto& s : set) set_field(j, s);
  return evolution::params_from_json(j, "--set", "params");
}

int run(const Args& a) {
  auto o = a.options;
  study::set_teacher(o, a.teacher);
  o.kind = a.kind;
  o.params = student_params(a.set);
  study::check_options(o);  // before the mazes are made
  const auto radius = o.teacher.environment ? o.teacher.environment->robot.radius : engine::RobotSpec{}.radius;
  o.mazes = mazes::load_set_split(a.maze_set, radius, "--maze-set").mazes;
  study::check(o);
  const auto threads = limit_threads(a.threads);
  ProgressLine progress(isatty(STDERR_FILENO) != 0, a.quiet);
  const auto began = std::chrono::steady_clock::now();
  const auto result = study::imitate(o, [&](const study::ImitateRow& r) {
    progress.show(fmt::format("evonav imitate: iteration {} of {}: {} steps, loss {:.4g}, reach {:.1f}%", r.iteration,
                              o.iterations, r.data, r.train_loss, 100.0 * r.reach));
  });
  progress.done();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  fs::create_directories(a.out);
  io::write_file_atomic((fs::path(a.out) / "imitate.csv").string(), study::imitate_csv(result));
  evolution::save_genome((fs::path(a.out) / "student.json").string(), result.student);
  const nlohmann::json summary = {{"teacher", a.teacher},
                                  {"teacher_sha256", o.teacher_sha256},
                                  {"kind", o.kind},
                                  {"params", evolution::params_to_json(o.params)},
                                  {"maze_set", a.maze_set},
                                  {"mazes", o.mazes.size()},
                                  {"iterations", o.iterations},
                                  {"steps", o.steps},
                                  {"fitter", o.fit.fitter},
                                  {"seed", o.fit.seed},
                                  {"teacher_reach", result.teacher_reach},
                                  {"student_reach", result.rows.back().reach}};
  io::write_file_atomic((fs::path(a.out) / "imitate.json").string(), summary.dump(2) + "\n");
  if (!a.quiet) {
    std::cerr << fmt::format(
        "evonav imitate: the {} student reaches {:.1f}% of the split's episodes (the teacher {:.1f}%) after {} "
        "iterations, {:.1f} s; results in {}/\n",
        o.kind, 100.0 * result.rows.back().reach, 100.0 * result.teacher_reach, o.iterations, seconds, a.out);
  }
  return 0;
}

}  // namespace

void add_imitate_command(CLI::App& app, Runner& runner) {
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("imitate",
                                 "Fit a controller of any kind to a teacher (DAgger), to ask what the kind "
                                 "can hold and to warm-start evolution from it");
  cmd->add_option("--teacher", a->teacher, "the teacher: a genome file, FILE#K or baseline:NAME")->required();
  cmd->add_option("--kind", a->kind, "the student's kind (ffnc, elman, cpnc, ctrnn, ...)")->required();
  cmd->add_option("--set", a->set, "a parameter of the student's kind, KEY=VALUE (neurons=36)");
  cmd->add_option("--maze-set", a->maze_set, "the mazes: SETFILE:SPLIT")->required();
  cmd->add_option("--out", a->out, "folder for imitate.csv, student.json and imitate.json")->required();
  auto& o = a->options;
  cmd->add_option("--iterations", o.iterations, "DAgger iterations after the teacher's own rollout")
      ->capture_default_str();
  cmd->add_option("--steps", o.steps, "steps of an episode")->capture_default_str();
  cmd->add_option("--fitter", o.fit.fitter, "es (any kind), adam (ffnc, elman, ctrnn) or rule (cpnc)")
      ->capture_default_str();
  cmd->add_option("--generations", o.fit.generations, "es: CMA-ES generations of each fit")->capture_default_str();
  cmd->add_option("--population", o.fit.population, "es: CMA-ES population (0: 4 + 3 ln genes)")->capture_default_str();
  cmd->add_option("--sigma", o.fit.sigma, "es: first step size, in half-widths of the genes' bounds")
      ->capture_default_str();
  cmd->add_option("--batch", o.fit.batch, "es: steps of a generation's minibatch")->capture_default_str();
  cmd->add_option("--epochs", o.fit.epochs, "adam: passes over the data of each fit")->capture_default_str();
  cmd->add_option("--learning-rate", o.fit.learning_rate, "adam: step size")->capture_default_str();
  cmd->add_option("--bptt", o.fit.bptt, "adam, elman and ctrnn: steps of a window of backpropagation through time")
      ->capture_default_str();
  cmd->add_option("--rule-iterations", o.fit.rule_iterations, "rule: competitive-learning iterations")
      ->capture_default_str();
  cmd->add_option("--seed", o.fit.seed, "seed of the fits and the noise")->capture_default_str();
  cmd->add_option("--threads", a->threads, "worker threads (0: all cores)")->capture_default_str();
  cmd->add_flag("--quiet", a->quiet, "no progress line");
  bind(cmd, runner, a, check, run);
}

}  // namespace evonav::tools
