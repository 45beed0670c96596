// The tables of a generalisation test: trials.csv, and the reach summaries by maze, run, family and difficulty.
#include "io/csv.hpp"
#include "io/number.hpp"
#include "trials/statistics.hpp"
#include "trials/trials.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace evonav::trials {

using io::number;

namespace {

std::string family_of(const mazes::Maze& m) { return m.generator ? m.generator->family : "file"; }

std::string case_of(const evolution::Genome& g) {
  return g.origin && !g.origin->case_name.empty() ? g.origin->case_name : g.kind;
}

}  // namespace

std::pair<double, double> wilson_interval(int k, int n, double z) {
  if (n <= 0) return {0.0, 0.0};
  const double p = static_cast<double>(k) / n, z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::string trials_csv(const std::vector<TrialGenome>& genomes, const std::vector<TrialMaze>& mazes,
                       const std::vector<Trial>& trials) {
  // Objectives besides F1 and F2 (of genomes evolved with them) add a column each, empty where a trial lacks it.
  std::vector<std::string> extra;
  for (const auto& t : trials) {
    for (const auto& [name, value] : t.episode.extra) {
      if (std::find(extra.begin(), extra.end(), name) == extra.end()) extra.push_back(name);
    }
  }
  // Mazes with measures (a test over a maze set) add their family and difficulty.
  const bool difficulty = std::any_of(mazes.begin(), mazes.end(), [](const TrialMaze& m) { return m.maze.measures; });
  std::string csv = "genome,kind,case,run,seed,maze,start,end,steps,first_touch_step,f1,f2,classes_used,path_length";
  for (const auto& name : extra) csv += "," + io::csv_cell(name);
  if (difficulty) csv += ",family,shortest_path_cm,min_clearance_cm,turns,line_of_sight,free_area_fraction";
  const bool ood = std::any_of(trials.begin(), trials.end(), [](const Trial& t) { return t.ood.has_value(); });
  if (ood) csv += ",ood_median,ood_p90,qe_ratio";
  // Only when some tested maze is a training maze of its genome, so that a clean test keeps its columns.
  const bool trained = std::any_of(trials.begin(), trials.end(), [](const Trial& t) { return t.training_maze; });
  if (trained) csv += ",training_maze";
  csv += "\n";
  for (const auto& t : trials) {
    const auto& g = genomes[t.genome].genome;
    const auto c = engine::cluster_stats(t.episode);
    // The start is always quoted (a pose holds commas); names are quoted when they need it.
    csv +=
        fmt::format("{},{},{},{},{},{},\"{}\",{},{},{},{},{},{},{}", io::csv_cell(genomes[t.genome].file), g.kind,
                    io::csv_cell(case_of(g)), io::csv_cell(g.origin ? g.origin->run : ""),
                    g.origin ? std::to_string(g.origin->seed) : "", io::csv_cell(mazes[t.maze].file), t.start,
                    engine::to_string(t.episode.end), t.episode.steps, t.episode.first_touch_step, number(t.episode.f1),
                    number(t.episode.f2), c.valid ? std::to_string(c.used) : "", number(t.episode.path_length));
    for (const auto& name : extra) {
      const auto it =
          std::find_if(t.episode.extra.begin(), t.episode.extra.end(), [&](const auto& e) { return e.first == name; });
      csv += "," + (it == t.episode.extra.end() ? std::string() : number(it->second));
    }
    if (difficulty) {
      const auto& m = mazes[t.maze].maze;
      csv += "," + io::csv_cell(family_of(m));
      if (m.measures) {
        const auto& x = *m.measures;
        csv += fmt::format(",{},{},{},{},{}", number(x.shortest_path_cm), number(x.min_clearance_cm), x.turns,
                           x.line_of_sight ? 1 : 0, number(x.free_area_fraction));
      } else {
        csv += ",,,,,";
      }
    }
    if (ood) {
      csv += t.ood ? fmt::format(",{},{},{}", number(t.ood->median), number(t.ood->p90),
                                 t.ood->qe_ratio < 0 ? std::string() : number(t.ood->qe_ratio))
                   : ",,,";
    }
    if (trained) csv += t.training_maze ? ",1" : ",0";
    csv += "\n";
  }
  return csv;
}

std::vector<ReachRow> reach_summary(const std::vector<TrialGenome>& genomes, const std::vector<TrialMaze>& mazes,
                                    const std::vector<Trial>& trials) {
  std::map<std::pair<std::string, std::size_t>, std::pair<int, int>> counts;
  for (const auto& t : trials) {
    auto& [n, r] = counts[{case_of(genomes[t.genome].genome), t.maze}];
    ++n;
    r += t.reached() ? 1 : 0;
  }
  std::vector<ReachRow> rows;
  for (const auto& [key, nr] : counts) {
    ReachRow row{key.first, mazes[key.second].file, nr.first, nr.second};
    std::tie(row.low, row.high) = wilson_interval(nr.second, nr.first);
    rows.push_back(row);
  }
  return rows;
}

namespace {

// A reach table's header and rows: the case, a second column (maze or run), trials, reached, share and the Wilson
// interval, as CSV and as markdown.
std::string reach_csv_header(const std::string& second) {
  return "case," + second + ",trials,reached,share,wilson_low,wilson_high\n";
}
std::string reach_csv_line(const std::string& case_name, const std::string& second, int trials, int reached, double low,
                           double high) {
  return fmt::format("{},{},{},{},{},{},{}\n", io::csv_cell(case_name), io::csv_cell(second), trials, reached,
                     number(trials ? static_cast<double>(reached) / trials : 0.0), number(low), number(high));
}
std::string reach_md_header(const std::string& second) {
  return "| case | " + second + " | trials | reached | share | 95% Wilson interval |\n|---|---|---:|---:|---:|---|\n";
}
std::string reach_md_line(const std::string& case_name, const std::string& second, int trials, int reached, double low,
                          double high) {
  return fmt::format("| {} | {} | {} | {} | {:.1f}% | [{:.1f}%, {:.1f}%] |\n", case_name, second, trials, reached,
                     trials ? 100.0 * reached / trials : 0.0, 100.0 * low, 100.0 * high);
}

}  // namespace

std::string reach_csv(const std::vector<ReachRow>& rows) {
  std::string csv = reach_csv_header("maze");
  for (const auto& r : rows) csv += reach_csv_line(r.case_name, r.maze, r.trials, r.reached, r.low, r.high);
  return csv;
}

std::string reach_markdown(const std::vector<ReachRow>& rows) {
  std::string md = reach_md_header("maze");
  for (const auto& r : rows) md += reach_md_line(r.case_name, r.maze, r.trials, r.reached, r.low, r.high);
  return md;
}

std::vector<RunReachRow> reach_by_run(const std::vector<TrialGenome>& genomes, const std::vector<Trial>& trials) {
  std::map<std::pair<std::string, std::string>, std::pair<int, int>> counts;
  for (const auto& t : trials) {
    const auto& g = genomes[t.genome];
    const std::string run =
        g.genome.origin ? fmt::format("{} (seed {})", g.genome.origin->run, g.genome.origin->seed) : "genome " + g.file;
    auto& [n, r] = counts[{case_of(g.genome), run}];
    ++n;
    r += t.reached() ? 1 : 0;
  }
  std::vector<RunReachRow> rows;
  for (const auto& [key, nr] : counts) {
    RunReachRow row{key.first, key.second, nr.first, nr.second};
    std::tie(row.low, row.high) = wilson_interval(nr.second, nr.first);
    rows.push_back(row);
  }
  return rows;
}

bool cases_span_runs(const std::vector<RunReachRow>& rows) {
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].case_name == rows[i - 1].case_name) return true;  // sorted by case, then run
  }
  return false;
}

std::string run_reach_csv(const std::vector<RunReachRow>& rows) {
  std::string csv = reach_csv_header("run");
  for (const auto& r : rows) csv += reach_csv_line(r.case_name, r.run, r.trials, r.reached, r.low, r.high);
  return csv;
}

std::string run_reach_markdown(const std::vector<RunReachRow>& rows) {
  std::string md = reach_md_header("run");
  for (const auto& r : rows) md += reach_md_line(r.case_name, r.run, r.trials, r.reached, r.low, r.high);
  return md;
}

namespace {

// Values equal to within rounding noise (1e-6 of the largest magnitude, at least 1e-9) made one value, the smallest
// of each run of them: a maze measure computed along different paths (a 12 cm gap as 11.9999998 and 12.0000000)
// must not be split across quartiles.
std::vector<double> snapped(const std::vector<double>& values) {
  double scale = 1.0;
  for (double v : values) scale = std::max(scale, std::abs(v));
  const double tol = std::max(1e-9, 1e-6 * scale);
  std::vector<std::size_t> order(values.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<double> out(values.size());
  double first = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const double v = values[order[k]];
    if (k == 0 || v - first > tol) first = v;
    out[order[k]] = first;
  }
  return out;
}

// Each maze's group of a measure over the mazes (1-based into the labels), and the labels "Q1 [lo, hi]": its
// quartile, by the type-7 quartiles q1, q2, q3. A value at which two or more quartile edges coincide (ties: 916 mazes
// of a 12 cm gap make q1 = q2 = q3 = 12) is a group of its own, named by the quartiles whose upper edges it is
// ("Q1-Q4 [12, 12]"), and the quartile below it holds only the smaller values ("Q1 [9.6, 12)").
std::pair<std::vector<int>, std::vector<std::string>> quartiles(const std::vector<double>& raw) {
  const std::vector<double> values = snapped(raw);
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  const double q1 = quantile(values, 0.25), q2 = quantile(values, 0.5), q3 = quantile(values, 0.75);
  const double edges[5] = {sorted.empty() ? 0 : sorted.front(), q1, q2, q3, sorted.empty() ? 0 : sorted.back()};
  // The tied edge values, each with the first and last quartile it is the upper edge of.
  std::vector<std::tuple<double, int, int>> ties;
  for (int k = 1; k <= 4; ++k) {
    int last = k;
    while (last < 4 && edges[last + 1] == edges[k]) ++last;
    if (last > k && (ties.empty() || std::get<0>(ties.back()) != edges[k])) ties.emplace_back(edges[k], k, last);
  }
  std::vector<std::string> labels;
  for (int k = 1; k <= 4; ++k) {
    const bool open = std::any_of(ties.begin(), ties.end(), [&](const auto& t) { return std::get<0>(t) == edges[k]; });
    labels.push_back(fmt::format("Q{} [{:.3g}, {:.3g}{}", k, edges[k - 1], edges[k], open ? ")" : "]"));
  }
  for (const auto& [t, first, last] : ties)
    labels.push_back(fmt::format("Q{}-Q{} [{:.3g}, {:.3g}]", first, last, t, t));
  std::vector<int> bin;
  for (double v : values) {
    int group = v <= q1 ? 1 : v <= q2 ? 2 : v <= q3 ? 3 : 4;
    for (std::size_t i = 0; i < ties.size(); ++i) {
      if (v == std::get<0>(ties[i])) group = static_cast<int>(5 + i);
    }
    bin.push_back(group);
  }
  return {bin, labels};
}

}  // namespace

std::vector<GroupRow> grouped_reach(const std::vector<TrialGenome>& genomes, const std::vector<TrialMaze>& mazes,
                                    const std::vector<Trial>& trials) {
  std::vector<double> path, gap;
  for (const auto& m : mazes) {
    path.push_back(m.maze.measures ? m.maze.measures->shortest_path_cm : 0.0);
    gap.push_back(m.maze.measures ? m.maze.measures->min_clearance_cm : 0.0);
  }
  const auto [path_bin, path_label] = quartiles(path);
  const auto [gap_bin, gap_label] = quartiles(gap);
  const bool ood = std::any_of(trials.begin(), trials.end(), [](const Trial& t) { return t.ood.has_value(); });
  std::vector<double> far;
  for (const auto& t : trials) far.push_back(t.ood ? t.ood->median : 0.0);
  const auto [far_bin, far_label] = quartiles(far);
  // (grouping order, group, case) -> kind, trials, reached
  std::map<std::tuple<int, std::string, std::string>, std::tuple<std::string, int, int>> counts;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const auto& t = trials[i];
    const auto& g = genomes[t.genome].genome;
    const auto c = case_of(g);
    std::vector<std::pair<int, std::string>> keys = {{0, "all"},
                                                     {1, family_of(mazes[t.maze].maze)},
                                                     {2, path_label[path_bin[t.maze] - 1]},
                                                     {3, gap_label[gap_bin[t.maze] - 1]}};
    if (ood) keys.push_back({4, far_label[far_bin[i] - 1]});
    for (const auto& [order, group] : keys) {
      auto& [kind, n, r] = counts[{order, group, c}];
      kind = g.kind;
      ++n;
      r += t.reached() ? 1 : 0;
    }
  }
  static const char* names[] = {"case", "family", "shortest_path_quartile", "clearance_quartile", "ood_quartile"};
  std::vector<GroupRow> rows;
  for (const auto& [key, v] : counts) {
    GroupRow row{names[std::get<0>(key)], std::get<1>(key), std::get<0>(v),
                 std::get<2>(key),        std::get<1>(v),   std::get<2>(v)};
    std::tie(row.low, row.high) = wilson_interval(row.reached, row.trials);
    rows.push_back(row);
  }
  return rows;
}

std::string grouped_csv(const std::vector<GroupRow>& rows) {
  std::string csv = "grouping,group,kind,case,trials,reached,share,wilson_low,wilson_high\n";
  for (const auto& r : rows) {
    csv += fmt::format(
        "{},{},{},{},{},{},{},{},{}\n", r.grouping, io::csv_cell(r.group), r.kind, io::csv_cell(r.case_name), r.trials,
        r.reached, number(r.trials ? static_cast<double>(r.reached) / r.trials : 0.0), number(r.low), number(r.high));
  }
  return csv;
}

std::string grouped_markdown(const std::vector<GroupRow>& rows, const std::string& level) {
  static const std::pair<const char*, const char*> titles[] = {
      {"case", "By case"},
      {"family", "By maze family"},
      {"shortest_path_quartile", "By shortest path (quartiles over the mazes, cm)"},
      {"clearance_quartile", "By narrowest gap (quartiles over the mazes, cm)"},
      {"ood_quartile",
       "By distance of the inputs from the training ones (quartiles over the trials of the OOD median)"}};
  std::string md;
  for (const auto& [grouping, title] : titles) {
    if (std::none_of(rows.begin(), rows.end(), [&](const GroupRow& r) { return r.grouping == grouping; })) continue;
    md += fmt::format(
        "{} {}\n\n| group | case | kind | trials | reached | share | 95% Wilson interval |\n"
        "|---|---|---|---:|---:|---:|---|\n",
        level, title);
    for (const auto& r : rows) {
      if (r.grouping != grouping) continue;
      md += fmt::format("| {} | {} | {} | {} | {} | {:.1f}% | [{:.1f}%, {:.1f}%] |\n", r.group, r.case_name, r.kind,
                        r.trials, r.reached, r.trials ? 100.0 * r.reached / r.trials : 0.0, 100.0 * r.low,
                        100.0 * r.high);
    }
    md += "\n";
  }
  return md;
}

std::vector<std::pair<std::string, std::string>> reach_by_value(const std::vector<TrialGenome>& genomes,
                                                                const std::vector<Trial>& trials,
                                                                const std::vector<double>& values,
                                                                const std::string& column, int bins) {
  std::map<std::string, std::vector<std::size_t>> by_kind;  // kind -> its trials
  for (std::size_t i = 0; i < trials.size(); ++i) by_kind[genomes[trials[i].genome].genome.kind].push_back(i);
  std::vector<std::pair<std::string, std::string>> out;
  for (auto& [kind, idx] : by_kind) {
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
    const int n = std::max(1, std::min(bins, static_cast<int>(idx.size())));
    std::string csv = column + ",share,wilson_low,wilson_high\n";
    for (int b = 0; b < n; ++b) {
      const std::size_t lo = idx.size() * b / n, hi = idx.size() * (b + 1) / n;
      std::vector<double> v;
      int reached = 0;
      for (std::size_t k = lo; k < hi; ++k) {
        v.push_back(values[idx[k]]);
        reached += trials[idx[k]].reached() ? 1 : 0;
      }
      const int count = static_cast<int>(hi - lo);
      const auto [wl, wh] = wilson_interval(reached, count);
      csv += fmt::format("{},{},{},{}\n", number(quantile(v, 0.5)), number(static_cast<double>(reached) / count),
                         number(wl), number(wh));
    }
    out.emplace_back(kind, csv);
  }
  return out;
}

std::map<std::string, std::pair<int, int>> reach_by_kind(const std::vector<TrialGenome>& genomes,
                                                         const std::vector<Trial>& trials) {
  std::map<std::string, std::pair<int, int>> out;
  for (const auto& t : trials) {
    auto& [n, k] = out[genomes[t.genome].genome.kind];
    ++n;
    k += t.reached() ? 1 : 0;
  }
  return out;
}

}  // namespace evonav::trials
