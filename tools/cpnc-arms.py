#!/usr/bin/env python3
"""Tabulates tools/cpnc-arms.sh: per arm, the best training F2 of each run (best_f2.json, median [q1, q3] over the
seeds), each run's reach share on the 50 validation and the 1,000 test mazes (median [q1, q3]) with the pooled reach
and its 95% Wilson interval, the classes the population used at the last generation (summary.csv, median) and the
classes each tested controller used per test trial (median over the trials).

    python3 tools/cpnc-arms.py OUT [ARM ...]     (writes OUT/arms.md and OUT/arms.csv)
"""
import csv
import importlib.util
import json
import os
import statistics
import sys

_spec = importlib.util.spec_from_file_location(
    "exploration", os.path.join(os.path.dirname(os.path.abspath(__file__)), "search-exploration.py"))
_exploration = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_exploration)
wilson, quartiles, last_row = _exploration.wilson, _exploration.quartiles, _exploration.last_row


def reach(path):
    """Per genome (reached, trials), and every trial's classes_used."""
    per, classes = {}, []
    with open(path) as f:
        for r in csv.DictReader(f):
            k, n = per.get(r["genome"], (0, 0))
            per[r["genome"]] = (k + (r["end"] == "reached"), n + 1)
            if r.get("classes_used", "") != "":
                classes.append(float(r["classes_used"]))
    return per, classes


def split_figures(out, split, arm):
    per, classes = reach(os.path.join(out, split, arm, "trials.csv"))
    shares = [k / n for k, n in per.values()]
    k, n = sum(k for k, _ in per.values()), sum(n for _, n in per.values())
    med, q1, q3 = quartiles(shares)
    lo, hi = wilson(k, n)
    return per, classes, {"median": med, "q1": q1, "q3": q3, "reached": k, "trials": n, "pooled": k / n,
                          "wilson_low": lo, "wilson_high": hi}


def main(out, arms):
    rows = []
    for arm in arms:
        if not os.path.exists(os.path.join(out, "test", arm, "trials.csv")):
            continue
        per, classes, test = split_figures(out, "test", arm)
        _, _, validation = split_figures(out, "validation", arm)
        f2, used = [], []
        for g in per:
            with open(g) as f:
                f2.append(json.load(f)["objectives"]["f2"])
            used.append(float(last_row(os.path.join(os.path.dirname(g), "summary.csv"))["classes_used"]))
        f2_med, f2_q1, f2_q3 = quartiles(f2)
        row = {"arm": arm, "runs": len(per), "train_f2_median": f2_med, "train_f2_q1": f2_q1, "train_f2_q3": f2_q3,
               "classes_used_last_generation": statistics.median(used),
               "classes_used_test": statistics.median(classes) if classes else ""}
        row.update({f"validation_{k}": v for k, v in validation.items()})
        row.update({f"test_{k}": v for k, v in test.items()})
        rows.append(row)
    with open(os.path.join(out, "arms.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()) if rows else ["arm"])
        w.writeheader()
        w.writerows(rows)
    pct = lambda x: f"{100 * x:.1f}"
    lines = ["| arm | runs | best training F2, median [q1, q3] | validation reach per run, median [q1, q3] (%) | "
             "test reach per run, median [q1, q3] (%) | pooled test reach (%) [95% Wilson] | classes used (training, "
             "test) |", "|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(
            f"| {r['arm']} | {r['runs']} | {r['train_f2_median']:.3f} [{r['train_f2_q1']:.3f}, {r['train_f2_q3']:.3f}] "
            f"| {pct(r['validation_median'])} [{pct(r['validation_q1'])}, {pct(r['validation_q3'])}] "
            f"| {pct(r['test_median'])} [{pct(r['test_q1'])}, {pct(r['test_q3'])}] "
            f"| {pct(r['test_pooled'])} [{pct(r['test_wilson_low'])}, {pct(r['test_wilson_high'])}] "
            f"| {r['classes_used_last_generation']:g}, {r['classes_used_test']:g} |")
    with open(os.path.join(out, "arms.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:] or ["reset", "carry", "learn_first", "no_learning", "mean_write_back",
                                       "fixed_starts", "groups_by_maze", "no_learning_no_mutation",
                                       "kohonen_mutation", "one_maze", "conscience", "ffnc", "elman"])
