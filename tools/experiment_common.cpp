#include "tools/experiment_common.hpp"

#include "evolution/config_file.hpp"
#include "evolution/evaluate.hpp"
#include "evolution/genome_file.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "render/charts.hpp"
#include "render/figure.hpp"
#include "study/figure_plan.hpp"
#include "tools/cli_common.hpp"
#include "tools/renderer.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <filesystem>

namespace evonav::tools {

namespace fs = std::filesystem;

study::ExperimentConfig bundled_experiment(const std::string& preset, bool suite) {
  auto c = study::experiment_preset(preset);
  c.run.maze_file = default_maze("training");
  c.run.maze = mazes::load_maze(c.run.maze_file, c.run.robot.radius);
  if (preset == "generalise") {  // the bundled set's train split
    const nlohmann::json j = {{"training_mazes", default_maze("sets/generalisation") + ":train"}};
    c.run.training_mazes =
        mazes::maze_list_from(io::JsonFields(j, "preset generalise"), "training_mazes", c.run.robot.radius);
    c.run.maze = c.run.training_mazes.mazes.front();
    c.run.maze_file = mazes::maze_ref(c.run.training_mazes, 0);
  }
  if (preset == "generalist") {  // Study III's maze set and students, bundled
    // Absolute, so that experiment.json's recorded sets resolve from any folder the experiment is continued in.
    const auto set = fs::absolute(default_maze("sets/study-3")).string();
    auto j = study::generalist_run(set);
    c.run = evolution::config_from_json(j, "preset generalist", c.run);
    c.test_sets = {set + ":test", set + ":ood"};
    for (const auto& k : c.controllers) c.initial_genomes[k] = generalist_student(k);
  }
  c.testing_maze_file = default_maze("testing");
  c.testing_maze = mazes::load_maze(c.testing_maze_file, c.run.robot.radius);
  if (suite) {
    for (const auto& name : study::kSuiteMazes) {
      c.suite_files.push_back(default_maze("suite/" + name));
      c.suite.push_back(mazes::load_maze(c.suite_files.back(), c.run.robot.radius));
    }
  }
  return c;
}

std::string generalist_student(const std::string& kind) {
  return fs::absolute(default_maze("students/study-3-" + kind)).string();
}

void warn_unreachable_mazes(const study::ExperimentConfig& c, const std::string& command) {
  const double r = c.run.robot.radius;
  warn_if_unreachable(c.run.maze, c.run.maze_file, r, command);
  warn_if_unreachable(c.testing_maze, c.testing_maze_file, r, command);
  for (std::size_t i = 0; i < c.suite.size() && i < c.suite_files.size(); ++i)
    warn_if_unreachable(c.suite[i], c.suite_files[i], r, command);
}

void draw_path_figures(const study::ExperimentConfig& c, const study::ExperimentResults& r, const std::string& out,
                       std::vector<study::ReportFigure>& figures, const Each& each) {
  for (std::size_t i = 0; i < r.path_figures.size(); ++i) {
    each(i, r.path_figures.size());
    const auto& pf = r.path_figures[i];
    const auto g = evolution::load_genome((fs::path(out) / pf.genome_file).string());
    render::PathSpec p;
    p.label = g.origin ? g.origin->run : g.kind;
    p.episode = study::path_figure_episode(c, out, pf);
    p.colour = g.kind_ref().learns() && pf.testing ? render::PathColour::klass : render::PathColour::time;
    if (p.colour == render::PathColour::klass && p.episode.trajectory.back().controller_class < 0)
      p.colour = render::PathColour::time;
    render::FigureOptions fo;
    fo.robot_radius = c.run.robot.radius;
    fo.title = pf.title;
    fo.caption = fmt::format("{} (start {}): F1 {:.3f}  F2 {:.3f}  {} steps  end {}", p.label, pf.start, p.episode.f1,
                             p.episode.f2, p.episode.steps, engine::to_string(p.episode.end));
    io::make_own_folder((fs::path(out) / "figures").string());
    draw_paths(pf.testing ? c.testing_maze : c.run.maze, {p}, fo, (fs::path(out) / "figures" / pf.file).string());
    figures.push_back({"figures/" + pf.file, pf.title + " - " + fo.caption, true});
  }
}

void draw_charts(const study::ExperimentConfig& c, const std::string& out, bool gnuplot,
                 std::vector<study::ReportFigure>& figures, const Each& each) {
  const fs::path dir = fs::path(out) / "figures";
  io::make_own_folder(dir.string());
  const auto has_series = [&](const std::string& name) { return fs::exists(fs::path(out) / "series" / name); };
  const auto plans = study::chart_plan(c, has_series);
  for (std::size_t i = 0; i < plans.size(); ++i) {
    each(i, plans.size());
    const auto& plan = plans[i];
    render::ChartSpec spec;
    spec.kind = plan.kind == study::ChartKind::boxes     ? render::ChartKind::boxes
                : plan.kind == study::ChartKind::scatter ? render::ChartKind::scatter
                                                         : render::ChartKind::lines;
    spec.title = plan.title;
    spec.xlabel = plan.xlabel;
    spec.ylabel = plan.ylabel;
    spec.png = plan.png;
    spec.unit_y = plan.unit_y;
    for (const auto& s : plan.series) spec.series.push_back({s.csv, s.label, s.colour, s.outliers});
    const auto script = (dir / (spec.png.substr(0, spec.png.size() - 4) + ".gp")).string();
    render::write_chart_script(spec, script);
    bool drawn = false;
    if (gnuplot) {
      drawn = render::run_gnuplot(script);
      if (!drawn) fs::remove(dir / spec.png);
    }
    figures.push_back({"figures/" + spec.png, plan.title, drawn});
  }
}

}  // namespace evonav::tools
