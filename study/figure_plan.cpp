#include "study/figure_plan.hpp"

#include "study/experiment.hpp"

#include <fmt/format.h>

#include <map>

namespace evonav::study {

using evolution::Mode;

std::string SeriesNames::box(const std::string& c, const std::string& metric) {
  return fmt::format("box_{}_{}.csv", c, metric);
}
std::string SeriesNames::box_outliers(const std::string& c, const std::string& metric) {
  return fmt::format("box_{}_{}_outliers.csv", c, metric);
}
std::string SeriesNames::fronts(const std::string& c) { return fmt::format("fronts_{}.csv", c); }
std::string SeriesNames::combined_front(const std::string& c) { return fmt::format("combined_front_{}.csv", c); }
std::string SeriesNames::class_usage(const std::string& c) { return fmt::format("class_usage_{}.csv", c); }
std::string SeriesNames::adapt_best_f1(const std::string& name) { return fmt::format("adapt_{}_best_f1.csv", name); }
std::string SeriesNames::adapt_best_f1_outliers(const std::string& name) {
  return fmt::format("adapt_{}_best_f1_outliers.csv", name);
}
std::string SeriesNames::adapt_reach(Mode m) { return fmt::format("adapt_{}_reach.csv", evolution::to_string(m)); }

std::string path_figure_name(const std::string& figure, const std::string& controller, const std::string& what) {
  const std::map<std::string, std::string> letter = {{"cpnc", "a"}, {"ffnc", "b"}};
  const std::string l = letter.count(controller) ? letter.at(controller) : controller;
  return fmt::format("fig{}{}-{}-{}", figure.substr(0, 2), figure.size() > 2 ? l + figure.substr(2) : l, controller,
                     what);
}

namespace {

std::string colour(const std::string& k) {
  static const std::map<std::string, std::string> c = {
      {"cpnc", "#1f77b4"},    {"ffnc", "#d62728"},    {"pretrained", "#1f77b4"}, {"random", "#2ca02c"},
      {"soop-f1", "#2ca02c"}, {"soop-f2", "#ff7f0e"}, {"moop", "#1f77b4"}};
  return c.count(k) ? c.at(k) : std::string("#555555");
}

std::string in_series(const std::string& file) { return "../series/" + file; }

}  // namespace

std::vector<ChartPlan> chart_plan(const ExperimentConfig& c,
                                  const std::function<bool(const std::string&)>& has_series) {
  std::vector<ChartPlan> charts;
  const auto boxes = [&](const std::string& png, const std::string& title, const std::string& ylabel, Mode m,
                         const std::string& metric) {
    ChartPlan s;
    s.kind = ChartKind::boxes;
    s.title = title;
    s.xlabel = "generation";
    s.ylabel = ylabel;
    s.png = png;
    for (const auto& k : c.controllers) {
      const std::string name = evolution::case_name(k, m);
      s.series.push_back({in_series(SeriesNames::box(name, metric)), k, colour(k),
                          in_series(SeriesNames::box_outliers(name, metric))});
    }
    charts.push_back(s);
  };
  boxes("fig06-soop-f1-best-f1.png", "Figure 6: SOOP-F1, best F1 over runs", "best F1", Mode::soop_f1, "best_f1");
  boxes("fig07-soop-f2-best-f2.png", "Figure 7: SOOP-F2, best F2 over runs", "best F2", Mode::soop_f2, "best_f2");
  boxes("fig13-moop-s-measure.png", "Figure 13: MOOP, S-measure over runs", "S-measure", Mode::moop, "s_measure");
  for (const auto& k : c.controllers) {
    ChartPlan s;
    s.kind = ChartKind::scatter;
    s.title = fmt::format("Figure 12: {} MOOP, final fronts of every run and the combined front", k);
    s.xlabel = "F1";
    s.ylabel = "F2";
    s.png = fmt::format("fig12-{}-moop-fronts.png", k);
    const std::string name = evolution::case_name(k, Mode::moop);
    s.series.push_back({in_series(SeriesNames::fronts(name)), "run fronts (colour = run)", colour(k), ""});
    s.series.push_back({in_series(SeriesNames::combined_front(name)), "combined front", "#000000", ""});
    charts.push_back(s);
  }
  {
    ChartPlan s;
    s.kind = ChartKind::lines;
    s.title = "Clustering: controllers by Kohonen classes used (>= 5% of the steps), scored training episodes";
    s.xlabel = "classes used";
    s.ylabel = "controllers";
    s.png = "clustering-class-usage.png";
    s.unit_y = false;
    for (const auto& k : c.controllers) {
      for (const auto m : c.modes) {
        const std::string name = evolution::case_name(k, m);
        if (!has_series(SeriesNames::class_usage(name))) continue;
        s.series.push_back(
            {in_series(SeriesNames::class_usage(name)) + ":2", name, colour(evolution::to_string(m)), ""});
      }
    }
    if (!s.series.empty()) charts.push_back(s);
  }
  if (c.adaptation_runs > 0) {
    for (const auto m : c.adaptation_modes) {
      const std::string mode = evolution::to_string(m);
      ChartPlan s;
      s.kind = ChartKind::boxes;
      s.title = fmt::format("Figures 17/18: adaptation in the testing maze ({}), best F1 over runs", mode);
      s.xlabel = "generation";
      s.ylabel = "best F1";
      s.png = fmt::format("fig17-18-adapt-{}-best-f1.png", mode);
      for (const char* init : {"pretrained", "random"}) {
        const std::string name = fmt::format("{}-{}", mode, init);
        s.series.push_back({in_series(SeriesNames::adapt_best_f1(name)), init, colour(init),
                            in_series(SeriesNames::adapt_best_f1_outliers(name))});
      }
      charts.push_back(s);
      ChartPlan l;
      l.kind = ChartKind::lines;
      l.title =
          fmt::format("Figure 19: adaptation ({}), fraction of the population reaching the target (median)", mode);
      l.xlabel = "generation";
      l.ylabel = "fraction reaching the target";
      l.png = fmt::format("fig19-adapt-{}-reach.png", mode);
      l.series.push_back({in_series(SeriesNames::adapt_reach(m)) + ":2", "pre-trained", colour("pretrained"), ""});
      l.series.push_back({in_series(SeriesNames::adapt_reach(m)) + ":3", "random", colour("random"), ""});
      charts.push_back(l);
    }
  }
  return charts;
}

}  // namespace evonav::study
