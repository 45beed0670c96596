#include "study/compare.hpp"

#include "io/csv.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/number.hpp"
#include "study/experiment.hpp"
#include "trials/statistics.hpp"
#include "trials/trials.hpp"

#include <fmt/format.h>

#include <array>
#include <filesystem>
#include <map>
#include <set>

namespace evonav::study {

namespace fs = std::filesystem;
using io::InputError;

namespace {

enum class FolderKind { experiment, test };

FolderKind kind_of(const std::string& dir) {
  if (fs::exists(fs::path(dir) / "experiment.json") && fs::exists(fs::path(dir) / "runs.csv")) {
    return FolderKind::experiment;
  }
  if (fs::exists(fs::path(dir) / "trials.csv")) return FolderKind::test;
  throw InputError(fmt::format(
      "{}: neither an experiment folder (experiment.json and runs.csv) nor a test folder (trials.csv)", dir));
}

Side side_of(const std::vector<double>& v) {
  Side s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  s.median = trials::median(v);
  s.q1 = trials::quantile(v, 0.25);
  s.q3 = trials::quantile(v, 0.75);
  return s;
}

CompareRow row_of(std::string group, std::string quantity, const std::vector<double>& a, const std::vector<double>& b) {
  CompareRow r;
  r.group = std::move(group);
  r.quantity = std::move(quantity);
  r.a = side_of(a);
  r.b = side_of(b);
  if (!a.empty() && !b.empty()) {
    const auto t = trials::wilcoxon_rank_sum(a, b);
    r.w = t.w;
    r.p = t.p;
    r.exact = t.exact;
  }
  return r;
}

// case -> metric -> the final value of every training run (runs.csv, each run's summary.csv).
using RunValues = std::map<std::string, std::map<std::string, std::vector<double>>>;

RunValues run_values(const std::string& dir) {
  const auto index = io::read_csv((fs::path(dir) / "runs.csv").string());
  const auto stage = index.column("stage"), case_col = index.column("case"), run_dir = index.column("dir");
  RunValues out;
  for (std::size_t r = 0; r < index.rows(); ++r) {
    if (index.cell(r, stage) != "training") continue;
    const auto summary = read_summary((fs::path(dir) / index.cell(r, run_dir)).string());
    for (const char* metric : {"best_f1", "best_f2", "s_measure"}) {
      const auto it = summary.find(metric);
      if (it == summary.end() || it->second.empty()) {
        throw InputError(fmt::format("{}: its summary.csv has no {} rows", index.cell(r, run_dir), metric));
      }
      out[index.cell(r, case_col)][metric].push_back(it->second.back());
    }
  }
  return out;
}

// case -> maze -> (trials, reached) of tables/suite.csv.
std::map<std::string, std::map<std::string, std::pair<long long, long long>>> suite_reach(const std::string& dir) {
  std::map<std::string, std::map<std::string, std::pair<long long, long long>>> out;
  const auto path = fs::path(dir) / "tables" / "suite.csv";
  if (!fs::exists(path)) return out;
  const auto t = io::read_csv(path.string());
  const auto c = t.column("case"), m = t.column("maze"), n = t.column("trials"), k = t.column("reached");
  for (std::size_t r = 0; r < t.rows(); ++r) {
    out[t.cell(r, c)][t.cell(r, m)] = {static_cast<long long>(t.number(r, n)), static_cast<long long>(t.number(r, k))};
  }
  return out;
}

void compare_experiments(Comparison& out) {
  const auto a = run_values(out.a), b = run_values(out.b);
  for (const auto& [case_name, metrics] : a) {
    const auto other = b.find(case_name);
    if (other == b.end()) continue;
    for (const auto& [metric, values] : metrics) {
      out.rows.push_back(row_of(case_name, metric, values, other->second.at(metric)));
    }
  }
  if (out.rows.empty()) {
    throw InputError(fmt::format("{} and {} share no case (controller and mode) to compare", out.a, out.b));
  }
  const auto ra = suite_reach(out.a), rb = suite_reach(out.b);
  for (const auto& [case_name, mazes] : ra) {
    const auto other = rb.find(case_name);
    if (other == rb.end()) continue;
    for (const auto& [maze, tr] : mazes) {
      const auto o = other->second.find(maze);
      if (o == other->second.end()) continue;
      out.reach.push_back({case_name, maze, tr.first, tr.second, o->second.first, o->second.second});
    }
  }
}

std::map<std::string, std::vector<ControllerReach>> by_case(const std::vector<ControllerReach>& v) {
  std::map<std::string, std::vector<ControllerReach>> out;
  for (const auto& c : v) out[c.case_name].push_back(c);
  return out;
}

void compare_tests(Comparison& out) {
  auto a = by_case(controller_reach((fs::path(out.a) / "trials.csv").string()));
  auto b = by_case(controller_reach((fs::path(out.b) / "trials.csv").string()));
  std::vector<std::pair<std::string, std::string>> pairs;  // (case in A, case in B)
  for (const auto& [name, _] : a) {
    if (b.count(name)) pairs.push_back({name, name});
  }
  if (pairs.empty() && a.size() == 1 && b.size() == 1) pairs.push_back({a.begin()->first, b.begin()->first});
  if (pairs.empty()) {
    throw InputError(fmt::format("{} and {} share no case to compare (and do not hold one case each)", out.a, out.b));
  }
  for (const auto& [ca, cb] : pairs) {
    std::vector<double> sa, sb;
    ReachPair pooled{ca == cb ? ca : ca + " / " + cb, "all"};
    for (const auto& c : a[ca]) {
      sa.push_back(c.share());
      pooled.trials_a += c.trials;
      pooled.reached_a += c.reached;
    }
    for (const auto& c : b[cb]) {
      sb.push_back(c.share());
      pooled.trials_b += c.trials;
      pooled.reached_b += c.reached;
    }
    out.rows.push_back(row_of(pooled.group, "reach_share", sa, sb));
    out.reach.push_back(pooled);
  }
}

std::string interval(long long k, long long n) {
  if (n == 0) return "-";
  const auto [lo, hi] = trials::wilson_interval(static_cast<int>(k), static_cast<int>(n));
  return fmt::format("{}/{} = {:.3f} [{:.3f}, {:.3f}]", k, n, static_cast<double>(k) / static_cast<double>(n), lo, hi);
}

std::string side_text(const Side& s) {
  return s.n == 0 ? "-" : fmt::format("{:.4g} [{:.4g}, {:.4g}] (n={})", s.median, s.q1, s.q3, s.n);
}

}  // namespace

std::vector<ControllerReach> controller_reach(const std::string& trials_csv) {
  const auto t = io::read_csv(trials_csv);
  const auto genome = t.column("genome"), case_col = t.column("case"), end = t.column("end");
  std::vector<ControllerReach> out;
  std::map<std::pair<std::string, std::string>, std::size_t> index;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const auto key = std::make_pair(t.cell(r, genome), t.cell(r, case_col));
    auto it = index.find(key);
    if (it == index.end()) {
      it = index.emplace(key, out.size()).first;
      out.push_back({key.first, key.second});
    }
    auto& c = out[it->second];
    ++c.trials;
    c.reached += t.cell(r, end) == "reached" ? 1 : 0;
  }
  return out;
}

std::string generalisation_gap_csv(const std::string& run_dir) {
  const auto path = (fs::path(run_dir) / "validation.csv").string();
  if (!fs::exists(path)) throw InputError(fmt::format("{}: no such file (the run has no validation_mazes)", path));
  const auto t = io::read_csv(path);
  const std::size_t gen = t.column("generation");
  const std::size_t cols[] = {t.column("train_f1"), t.column("f1"), t.column("train_f2"), t.column("f2"),
                              t.column("reached")};
  std::map<int, std::pair<int, std::array<double, 5>>> by;  // generation -> (members, sums)
  for (std::size_t r = 0; r < t.rows(); ++r) {
    auto& [n, sums] = by[static_cast<int>(t.number(r, gen))];
    ++n;
    for (std::size_t k = 0; k < 5; ++k) sums[k] += t.number(r, cols[k]);
  }
  std::string csv = "generation,train_f1,validation_f1,train_f2,validation_f2,gap_f1,gap_f2,validation_reached\n";
  for (const auto& [g, ns] : by) {
    const auto& [n, sums] = ns;
    std::array<double, 5> m{};
    for (std::size_t k = 0; k < 5; ++k) m[k] = sums[k] / n;
    csv += fmt::format("{},{},{},{},{},{},{},{}\n", g, io::number(m[0]), io::number(m[1]), io::number(m[2]),
                       io::number(m[3]), io::number(m[0] - m[1]), io::number(m[2] - m[3]), io::number(m[4]));
  }
  return csv;
}

Comparison compare_folders(const std::string& a, const std::string& b) {
  Comparison out;
  out.a = a;
  out.b = b;
  const auto ka = kind_of(a), kb = kind_of(b);
  if (ka != kb) {
    throw InputError(fmt::format("{} is {} folder and {} {}: compare two of the same kind", a,
                                 ka == FolderKind::experiment ? "an experiment" : "a test", b,
                                 kb == FolderKind::experiment ? "an experiment folder" : "a test folder"));
  }
  out.kind = ka == FolderKind::experiment ? "experiment" : "test";
  if (ka == FolderKind::experiment) {
    compare_experiments(out);
  } else {
    compare_tests(out);
  }
  return out;
}

std::string comparison_markdown(const Comparison& c) {
  std::string md = fmt::format("# {} against {}\n\nA = `{}`, B = `{}` ({} folders).\n\n",
                               fs::path(c.a).filename().string(), fs::path(c.b).filename().string(), c.a, c.b, c.kind);
  md += c.kind == "experiment"
            ? "Final value of each training run: median [q1, q3]; p: two-sided Wilcoxon rank-sum of A's runs against "
              "B's.\n\n"
            : "Reach share of each tested controller (its trials that reached the target): median [q1, q3]; p: "
              "two-sided Wilcoxon rank-sum of A's controllers against B's.\n\n";
  md += "| case | quantity | A | B | U | p |\n|---|---|---|---|---|---|\n";
  for (const auto& r : c.rows) {
    md += fmt::format("| {} | {} | {} | {} | {} | {:.4g}{} |\n", r.group, r.quantity, side_text(r.a), side_text(r.b),
                      io::number(r.w), r.p, r.exact ? " (exact)" : " (normal approx.)");
  }
  md +=
      "\nU: the Mann-Whitney U of A, the number of (A, B) pairs in which A's value is the larger, ties counting a half "
      "(A's rank sum less n_A (n_A + 1) / 2; R's wilcox.test reports it as W). p: exact where both sides have at most "
      "49 values (the permutation distribution of the rank sum, ties "
      "kept as mid-ranks); otherwise the normal approximation with tie and continuity corrections.\n";
  if (!c.reach.empty()) {
    md += "\nReach, pooled over the trials (95% Wilson interval):\n\n| case | maze | A | B |\n|---|---|---|---|\n";
    for (const auto& r : c.reach) {
      md += fmt::format("| {} | {} | {} | {} |\n", r.group, r.maze, interval(r.reached_a, r.trials_a),
                        interval(r.reached_b, r.trials_b));
    }
  }
  return md;
}

std::string comparison_csv(const Comparison& c) {
  std::string csv = "group,quantity,n_a,median_a,q1_a,q3_a,n_b,median_b,q1_b,q3_b,u,p,exact\n";
  for (const auto& r : c.rows) {
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", io::csv_cell(r.group), r.quantity, r.a.n,
                       io::number(r.a.median), io::number(r.a.q1), io::number(r.a.q3), r.b.n, io::number(r.b.median),
                       io::number(r.b.q1), io::number(r.b.q3), io::number(r.w), io::number(r.p), r.exact ? 1 : 0);
  }
  return csv;
}

}  // namespace evonav::study
