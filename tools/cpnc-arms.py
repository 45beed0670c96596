#!/usr/bin/env python3
"""Tabulates tools/cpnc-arms.sh: per arm, the best training F2 of each run (best_f2.json, median [q1, q3] over the
seeds) and how many runs passed 0.1, each run's reach share on the 50 validation and the 1,000 test mazes (median [q1, q3]) with the pooled reach
and its 95% Wilson interval, the classes the population used at the last generation (summary.csv, median) and the
classes each tested controller used per test trial (median over the trials), and for every arm but `reset` the
two-sided Wilcoxon rank-sum p of its best training F2 against reset's (exact: the permutation distribution of the
mid-ranks), and the exact signed-rank p paired by seed (a seed's runs meet the same sample epochs), each
Holm-adjusted over those arms.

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


def rank_sum_p(x, y):
    """Two-sided exact p of the Wilcoxon rank-sum test: the share of the C(n, len(x)) splits of the pooled mid-ranks
    whose rank sum for x lies at least as far from its mean as the observed one."""
    pooled = sorted((v, i) for i, v in enumerate(list(x) + list(y)))
    twice = [0] * len(pooled)  # mid-ranks doubled, so that they are integers
    i = 0
    while i < len(pooled):
        j = i
        while j + 1 < len(pooled) and pooled[j + 1][0] == pooled[i][0]:
            j += 1
        for k in range(i, j + 1):
            twice[pooled[k][1]] = i + j + 2
        i = j + 1
    n, m = len(pooled), len(x)
    observed = sum(twice[:m])
    counts = [dict() for _ in range(m + 1)]  # counts[k][s]: subsets of k ranks with doubled sum s
    counts[0][0] = 1
    for r in twice:
        for k in range(m, 0, -1):
            for t, c in counts[k - 1].items():
                counts[k][t + r] = counts[k].get(t + r, 0) + c
    mean = m * (n + 1)  # of the doubled sum
    far = abs(observed - mean)
    total = sum(counts[m].values())
    return sum(c for t, c in counts[m].items() if abs(t - mean) >= far) / total


def signed_rank_p(x, y):
    """Two-sided exact p of the Wilcoxon signed-rank test of the pairs (x[i], y[i]): zero differences dropped, mid-ranks
    of |x - y| for ties, and the share of the 2^n sign patterns whose signed rank sum is at least as far from 0."""
    d = [a - b for a, b in zip(x, y) if a != b]
    order = sorted(range(len(d)), key=lambda i: abs(d[i]))
    twice = [0] * len(d)  # mid-ranks doubled
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and abs(d[order[j + 1]]) == abs(d[order[i]]):
            j += 1
        for k in range(i, j + 1):
            twice[order[k]] = i + j + 2
        i = j + 1
    observed = abs(sum(r if v > 0 else -r for r, v in zip(twice, d)))
    sums = {0: 1}  # signed sums of the ranks so far, with their counts
    for r in twice:
        nxt = {}
        for t, c in sums.items():
            nxt[t + r] = nxt.get(t + r, 0) + c
            nxt[t - r] = nxt.get(t - r, 0) + c
        sums = nxt
    return sum(c for t, c in sums.items() if abs(t) >= observed) / 2 ** len(d) if d else 1.0


def holm_adjust(ps):
    """Holm's step-down adjustment of the p-values `ps`, in their order (running maximum, capped at 1)."""
    order = sorted(range(len(ps)), key=lambda i: ps[i])
    adjusted, running = [0.0] * len(ps), 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (len(ps) - rank) * ps[i]))
        adjusted[i] = running
    return adjusted


def holm(rows):
    """Each row but reset's gets p_train_f2 (against reset, by rank sum), p_paired (the signed-rank test paired by
    seed: a seed's runs meet the same sample epochs of mazes and starts) and their Holm adjustments over those rows."""
    base = next((r for r in rows if r["arm"] == "reset"), None)
    others = [r for r in rows if base is not None and r is not base]
    for r in rows:
        r["p_train_f2"] = r["p_holm"] = r["p_paired"] = r["p_paired_holm"] = ""
    for r in others:
        r["p_train_f2"] = rank_sum_p(r["_f2"], base["_f2"])
        r["p_paired"] = signed_rank_p(r["_f2"], base["_f2"])
    for key, adjusted in (("p_train_f2", "p_holm"), ("p_paired", "p_paired_holm")):
        for r, p in zip(others, holm_adjust([r[key] for r in others])):
            r[adjusted] = p
    for r in rows:
        del r["_f2"]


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
            u = last_row(os.path.join(os.path.dirname(g), "summary.csv")).get("classes_used", "")
            if u != "":  # kinds without classes leave it empty
                used.append(float(u))
        f2_med, f2_q1, f2_q3 = quartiles(f2)
        row = {"arm": arm, "runs": len(per), "train_f2_median": f2_med, "train_f2_q1": f2_q1, "train_f2_q3": f2_q3,
               "escaped": sum(v > 0.1 for v in f2),
               "classes_used_last_generation": statistics.median(used) if used else "",
               "classes_used_test": statistics.median(classes) if classes else ""}
        row["_f2"] = f2
        row.update({f"validation_{k}": v for k, v in validation.items()})
        row.update({f"test_{k}": v for k, v in test.items()})
        rows.append(row)
    holm(rows)
    with open(os.path.join(out, "arms.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()) if rows else ["arm"])
        w.writeheader()
        w.writerows(rows)
    pct = lambda x: f"{100 * x:.1f}"
    fmt = lambda x: "-" if x == "" else f"{x:g}"
    pvalue = lambda x: "-" if x == "" else f"{x:.2g}"
    lines = ["| arm | runs | best training F2, median [q1, q3] | runs above F2 0.1 | validation reach per run, median [q1, q3] (%) | "
             "test reach per run, median [q1, q3] (%) | pooled test reach (%) [95% Wilson] | classes used (training, "
             "test) | training F2 against reset: rank-sum p, Holm | paired by seed: signed-rank p, Holm |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(
            f"| {r['arm']} | {r['runs']} | {r['train_f2_median']:.3f} [{r['train_f2_q1']:.3f}, {r['train_f2_q3']:.3f}] "
            f"| {r['escaped']} "
            f"| {pct(r['validation_median'])} [{pct(r['validation_q1'])}, {pct(r['validation_q3'])}] "
            f"| {pct(r['test_median'])} [{pct(r['test_q1'])}, {pct(r['test_q3'])}] "
            f"| {pct(r['test_pooled'])} [{pct(r['test_wilson_low'])}, {pct(r['test_wilson_high'])}] "
            f"| {fmt(r['classes_used_last_generation'])}, {fmt(r['classes_used_test'])} "
            f"| {pvalue(r['p_train_f2'])}, {pvalue(r['p_holm'])} | {pvalue(r['p_paired'])}, {pvalue(r['p_paired_holm'])} |")
    with open(os.path.join(out, "arms.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:] or ["reset", "carry", "learn_first", "no_learning", "mean_write_back",
                                       "fixed_starts", "groups_by_maze", "no_learning_no_mutation",
                                       "kohonen_mutation", "one_maze", "conscience", "ffnc", "elman"])
