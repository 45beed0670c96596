// A study's tables: study.csv and study.md, from the results of its variants.
#include "io/csv.hpp"
#include "io/number.hpp"
#include "study/study.hpp"
#include "trials/statistics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

namespace evonav::study {

using evolution::Mode;
using io::number;

namespace {

const std::vector<std::string> kCases = {"cpnc-moop", "cpnc-soop-f1", "cpnc-soop-f2",
                                         "ffnc-moop", "ffnc-soop-f1", "ffnc-soop-f2"};

std::string counts(const std::map<std::string, std::pair<int, int>>& m, const std::string& name) {
  const auto it = m.find(name);
  return it == m.end() ? "" : fmt::format("{}/{}", it->second.second, it->second.first);
}

}  // namespace

std::string study_csv(const std::vector<VariantResult>& rows) {
  std::string csv = "variant";
  for (const char* m : {"s", "f1", "f2"}) {
    csv += fmt::format(
        ",{0}_cpnc_median,{0}_cpnc_q1,{0}_cpnc_q3,{0}_ffnc_median,{0}_ffnc_q1,{0}_ffnc_q3,{0}_p,"
        "{0}_rank_biserial,{0}_p_holm",
        m);
  }
  csv += ",cpnc_moop_classes_5pct,cpnc_moop_dead";
  for (const auto& c : kCases) csv += ",reach_" + c;
  for (const auto& c : kCases) csv += ",suite_" + c;
  csv += ",verdict_f1_equal,verdict_f2,verdict_s,verdict_reach,verdict_ffnc,verdicts_passed\n";
  for (const auto& r : rows) {
    csv += r.label;
    for (const MetricRow* m : {&r.s, &r.f1, &r.f2}) {
      csv += fmt::format(",{},{},{},{},{},{},{},{},{}", number(m->cpnc_median), number(m->cpnc_q1), number(m->cpnc_q3),
                         number(m->ffnc_median), number(m->ffnc_q1), number(m->ffnc_q3), number(m->p),
                         number(m->rank_biserial), number(m->p_holm));
    }
    csv += fmt::format(",{},{}", number(r.classes_5pct), number(r.dead));
    for (const auto& c : kCases) csv += "," + counts(r.reach, c);
    for (const auto& c : kCases) csv += "," + counts(r.suite, c);
    const auto& v = r.verdicts;
    csv += fmt::format(",{},{},{},{},{},{}\n", int(v.f1_equal), int(v.f2), int(v.s), int(v.reach), int(v.ffnc),
                       v.passed());
  }
  return csv;
}

namespace {

// The generalisation gap of the variants whose runs validate (empty when none does).
std::string gap_markdown(const std::vector<VariantResult>& rows) {
  std::string md;
  const auto mq = [](const std::vector<double>& v) {
    return fmt::format("{:.3f} [{:.3f}, {:.3f}]", trials::median(v), trials::quantile(v, 0.25),
                       trials::quantile(v, 0.75));
  };
  for (const auto& r : rows) {
    for (const auto& [case_name, g] : r.gaps) {
      md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", r.label, case_name, g.gap_f2.size(), mq(g.gap_f2),
                        mq(g.validation_f2), mq(g.validation_reached));
    }
  }
  if (md.empty()) return md;
  return "\n## Generalisation gap (variants with validation)\n\nEach run's last validation: the validated members' "
         "mean training F2 minus their mean F2 on the validation mazes (the gap), their validation F2 and the share of "
         "validation episodes that reached a target; medians [q1, q3] over the runs.\n\n"
         "| variant | case | runs | F2 gap | validation F2 | validation reach |\n|---|---|---|---|---|---|\n" +
         md;
}

}  // namespace

std::string study_markdown(const StudyPlan& p, const std::vector<VariantResult>& rows) {
  const auto cell = [](const MetricRow& m) {
    return fmt::format("{:.3f} [{:.3f}, {:.3f}] / {:.3f} [{:.3f}, {:.3f}]", m.cpnc_median, m.cpnc_q1, m.cpnc_q3,
                       m.ffnc_median, m.ffnc_q1, m.ffnc_q3);
  };
  const auto test = [](const MetricRow& m) {
    return fmt::format("p {:.3g} (Holm {:.3g}), r {:+.2f}", m.p, m.p_holm, m.rank_biserial);
  };
  const auto yes = [](bool b) { return b ? "yes" : "no"; };
  std::string md = fmt::format(
      "# Study '{}'\n\n{} variants, {} runs per case, seed {}. Medians [IQR] CPNC / FFNC; "
      "Wilcoxon rank-sum p, Holm-corrected across the variants, and the rank-biserial r "
      "(positive: CPNC higher). Verdicts as defined in docs/reproduction/PLAN.md (alpha {}, "
      "reach share {}).\n\n",
      p.name, rows.size(), p.runs, p.seed, p.rules.alpha, p.rules.reach_share);
  md +=
      "## Training (Table 1)\n\n| variant | S (MOOP) | test | best F1 (SOOP-F1) | test | best F2 (SOOP-F2) | test | "
      "classes at 5% / dead (CPNC MOOP) |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} / {} |\n", r.label, cell(r.s), test(r.s), cell(r.f1),
                      test(r.f1), cell(r.f2), test(r.f2), r.classes_5pct, r.dead);
  }
  md +=
      "\n## Generalisation: reached / tested\n\nTesting maze per case, then the suite's mazes pooled (trials from "
      "every start).\n\n| variant |";
  for (const auto& c : kCases) md += " " + c + " |";
  for (const auto& c : kCases) md += " suite " + c + " |";
  md += "\n|---|";
  for (std::size_t i = 0; i < 2 * kCases.size(); ++i) md += "---|";
  md += "\n";
  for (const auto& r : rows) {
    md += "| " + r.label + " |";
    for (const auto& c : kCases) md += " " + counts(r.reach, c) + " |";
    for (const auto& c : kCases) md += " " + counts(r.suite, c) + " |";
    md += "\n";
  }
  md +=
      "\n## Verdicts\n\n| variant | F1 equal | F2 higher | S higher | reach | FFNC none | passed "
      "|\n|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    const auto& v = r.verdicts;
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {}/5 |\n", r.label, yes(v.f1_equal), yes(v.f2), yes(v.s),
                      yes(v.reach), yes(v.ffnc), v.passed());
  }
  // The ranking rule of docs/reproduction/PLAN.md: verdicts passed, then the pooled CPNC reach share in the testing
  // maze, then the pooled CPNC reach share over the suite.
  std::vector<const VariantResult*> order;
  for (const auto& r : rows) order.push_back(&r);
  const auto key = [](const VariantResult* r) {
    return std::make_tuple(r->verdicts.passed(), reach_share(pooled_reach(r->reach, "cpnc")),
                           reach_share(pooled_reach(r->suite, "cpnc")));
  };
  std::stable_sort(order.begin(), order.end(), [&](auto* a, auto* b) { return key(a) > key(b); });
  md +=
      "\n## Ranking\n\nBy verdicts passed, then the CPNC reach share (MOOP front + SOOP-F2 bests, pooled) in the "
      "testing maze, then the same share over the suite (PLAN.md's rule for choosing the next round).\n\n"
      "| rank | variant | passed | CPNC reach, testing | FFNC reach, testing | CPNC reach, suite | FFNC reach, suite "
      "|\n"
      "|---|---|---|---|---|---|---|\n";
  const auto pct = [](std::pair<int, int> nr) {
    return fmt::format("{}/{} ({:.1f}%)", nr.second, nr.first, 100.0 * reach_share(nr));
  };
  for (std::size_t i = 0; i < order.size(); ++i) {
    const auto* r = order[i];
    md += fmt::format("| {} | {} | {}/5 | {} | {} | {} | {} |\n", i + 1, r->label, r->verdicts.passed(),
                      pct(pooled_reach(r->reach, "cpnc")), pct(pooled_reach(r->reach, "ffnc")),
                      pct(pooled_reach(r->suite, "cpnc")), pct(pooled_reach(r->suite, "ffnc")));
  }
  md += gap_markdown(rows);
  md += "\nEvery variant's own report: `variants/LABEL/report.md`; the numbers above: `study.csv`.\n";
  return md;
}

}  // namespace evonav::study
