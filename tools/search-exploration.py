#!/usr/bin/env python3
"""Tabulates tools/search-exploration.sh's tests: per arm, each run's reach share on the test mazes (median [q1, q3]
over the seeds), the pooled reach with its 95% Wilson interval, the champion's reach on the validation mazes that
chose it (median over the seeds), the last curriculum level reached (when there is one) and the training episodes
each run spent.

    python3 tools/search-exploration.py OUT     (writes OUT/exploration.md and OUT/exploration.csv)
"""
import csv
import json
import math
import os
import statistics
import sys


def wilson(k, n, z=1.959963984540054):
    if n == 0:
        return 0.0, 1.0
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return max(0.0, c - h) if k > 0 else 0.0, min(1.0, c + h) if k < n else 1.0


def quartiles(xs):
    xs = sorted(xs)
    if len(xs) == 1:
        return xs[0], xs[0], xs[0]
    q = statistics.quantiles(xs, n=4, method="inclusive")
    return q[1], q[0], q[2]


def last_row(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return rows[-1] if rows else {}


def main(out):
    rows = []
    for arm in sorted(os.listdir(os.path.join(out, "test"))):
        trials = os.path.join(out, "test", arm, "trials.csv")
        if not os.path.exists(trials):
            continue
        per = {}
        with open(trials) as f:
            for r in csv.DictReader(f):
                k, n = per.get(r["genome"], (0, 0))
                per[r["genome"]] = (k + (r["end"] == "reached"), n + 1)
        shares = [k / n for k, n in per.values()]
        k = sum(k for k, _ in per.values())
        n = sum(n for _, n in per.values())
        lo, hi = wilson(k, n)
        med, q1, q3 = quartiles(shares)
        episodes, validation, levels = [], [], []
        for g in per:
            run = os.path.dirname(g)
            s = last_row(os.path.join(run, "summary.csv"))
            if "episodes" in s:
                episodes.append(int(s["episodes"]))
            with open(g) as f:
                validation.append(json.load(f).get("validation_objectives", {}).get("reached", float("nan")))
            if os.path.exists(os.path.join(run, "curriculum.csv")):
                levels.append(int(last_row(os.path.join(run, "curriculum.csv"))["level"]))
        rows.append({"arm": arm, "runs": len(per), "median": med, "q1": q1, "q3": q3, "reached": k, "trials": n,
                     "pooled": k / n, "wilson_low": lo, "wilson_high": hi,
                     "validation_median": statistics.median(validation),
                     "last_level_max": max(levels) if levels else "",
                     "episodes_min": min(episodes) if episodes else "", "episodes_max": max(episodes) if episodes else ""})
    with open(os.path.join(out, "exploration.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()) if rows else ["arm"])
        w.writeheader()
        w.writerows(rows)
    pct = lambda x: f"{100 * x:.1f}"
    lines = ["| arm | runs | test reach per run, median [q1, q3] (%) | pooled test reach (%) [95% Wilson] | "
             "validation reach, median (%) | highest last level | episodes per run |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        level = r["last_level_max"] if r["last_level_max"] != "" else "-"
        lines.append(f"| {r['arm']} | {r['runs']} | {pct(r['median'])} [{pct(r['q1'])}, {pct(r['q3'])}] | "
                     f"{pct(r['pooled'])} [{pct(r['wilson_low'])}, {pct(r['wilson_high'])}] | "
                     f"{pct(r['validation_median'])} | {level} | {r['episodes_min']}-{r['episodes_max']} |")
    with open(os.path.join(out, "exploration.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
