#!/usr/bin/env python3
"""The verdicts of docs/generalisation/PLAN.md from the folders tools/generalisation-study.sh writes.

    tools/generalisation-analysis.py OUT > results.md

Reads OUT/test/R-KIND-MODE/trials.csv (the 1,000 test mazes), OUT/validation/... (the 50 validation mazes),
OUT/suite/... (the paper's testing maze and the suite) and OUT/compare/R-MODE/compare.csv (CPNC against FFNC:
the Wilcoxon rank-sum that `evonav compare` computed). Prints markdown: the primary verdicts (Holm over the 8
(regime, mode) pairs, the 5-point threshold and the floor rule), the ranking of the regimes, the choice of the
generalise preset on validation, and the descriptive tables. Only the standard library and numpy.
"""
import csv
import math
import os
import sys

import numpy as np

REGIMES = ["R0", "R1", "R2", "R3"]
MODES = ["moop", "soop-f2"]
KINDS = ["cpnc", "ffnc"]
ALPHA, THRESHOLD, FLOOR = 0.05, 0.05, 0.05


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def shares(trials):
    """Each controller's reach share, in first-row order."""
    count, reached = {}, {}
    for r in trials:
        g = r["genome"]
        count[g] = count.get(g, 0) + 1
        reached[g] = reached.get(g, 0) + (r["end"] == "reached")
    return np.array([reached[g] / count[g] for g in count])


def wilson(k, n, z=1.959963984540054):
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def holm(ps):
    order = sorted(range(len(ps)), key=lambda i: ps[i])
    out, running = [0.0] * len(ps), 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (len(ps) - rank) * ps[i]))
        out[i] = running
    return out


def average_ranks(x):
    order = np.argsort(x, kind="mergesort")
    ranks = np.empty(len(x))
    xs = x[order]
    i = 0
    while i < len(x):
        j = i
        while j + 1 < len(x) and xs[j + 1] == xs[i]:
            j += 1
        ranks[order[i:j + 1]] = (i + j) / 2 + 1
        i = j + 1
    return ranks


def spearman(x, y):
    rx, ry = average_ranks(np.asarray(x, float)), average_ranks(np.asarray(y, float))
    if rx.std() == 0 or ry.std() == 0:
        return float("nan")
    return float(np.corrcoef(rx, ry)[0, 1])


def pct(v):
    return f"{100 * v:.2f}%"


def main(out):
    test, valid, suite, cmp = {}, {}, {}, {}
    for r in REGIMES:
        for k in KINDS:
            for m in MODES:
                key = (r, k, m)
                test[key] = rows(os.path.join(out, "test", f"{r}-{k}-{m}", "trials.csv"))
                valid[key] = rows(os.path.join(out, "validation", f"{r}-{k}-{m}", "trials.csv"))
                suite[key] = rows(os.path.join(out, "suite", f"{r}-{k}-{m}", "trials.csv"))
        for m in MODES:
            c = rows(os.path.join(out, "compare", f"{r}-{m}", "compare.csv"))
            assert len(c) == 1 and c[0]["quantity"] == "reach_share", c
            cmp[(r, m)] = c[0]

    print("## Primary verdicts: CPNC against FFNC, reach share on the 1,000 test mazes\n")
    print("Per tested controller, the share of the 1,000 test mazes it reached (500 steps, frozen, no noise). "
          "Medians [q1, q3] over the 30 controllers of a case; two-sided Wilcoxon rank-sum (`evonav compare`), "
          "Holm-adjusted over the 8 pairs.\n")
    pairs = [(r, m) for r in REGIMES for m in MODES]
    adj = holm([float(cmp[p]["p"]) for p in pairs])
    print("| regime | mode | CPNC median [q1, q3] | FFNC median [q1, q3] | W | p | Holm p | verdict |")
    print("|---|---|---|---|---|---|---|---|")
    for (r, m), pa in zip(pairs, adj):
        c = cmp[(r, m)]
        mc, mf = float(c["median_a"]), float(c["median_b"])
        if mc < FLOOR and mf < FLOOR:
            verdict = "neither generalises (floor)"
        elif pa < ALPHA and mc - mf >= THRESHOLD:
            verdict = "CPNCs generalise better"
        elif pa < ALPHA and mf - mc >= THRESHOLD:
            verdict = "FFNCs generalise better"
        else:
            verdict = "no difference shown"
        print(f"| {r} | {m} | {pct(mc)} [{pct(float(c['q1_a']))}, {pct(float(c['q3_a']))}] | "
              f"{pct(mf)} [{pct(float(c['q1_b']))}, {pct(float(c['q3_b']))}] | {c['w']} | {float(c['p']):.3g} | "
              f"{pa:.3g} | {verdict} |")

    print("\n## Ranking of the regimes (median reach share over the 120 tested controllers)\n")
    print("| regime | median | q1 | q3 | mean | pooled reached / trials [95% Wilson] |")
    print("|---|---|---|---|---|---|")
    ranking = []
    for r in REGIMES:
        s = np.concatenate([shares(test[(r, k, m)]) for k in KINDS for m in MODES])
        n = sum(len(test[(r, k, m)]) for k in KINDS for m in MODES)
        hit = sum(t["end"] == "reached" for k in KINDS for m in MODES for t in test[(r, k, m)])
        lo, hi = wilson(hit, n)
        ranking.append((float(np.median(s)), float(s.mean()), r))
        print(f"| {r} | {pct(np.median(s))} | {pct(np.quantile(s, 0.25))} | {pct(np.quantile(s, 0.75))} | "
              f"{pct(s.mean())} | {hit}/{n} = {pct(hit / n)} [{pct(lo)}, {pct(hi)}] |")
    order = sorted(ranking, key=lambda t: (-t[0], -t[1]))
    print("\nRank by median (mean breaks ties): " + " > ".join(t[2] for t in order) + "\n")

    print("## The generalise preset, chosen on the validation split\n")
    print("| regime | median validation reach (120 controllers) | mean | pooled |")
    print("|---|---|---|---|")
    cheap = {"R1": 0, "R3": 1, "R2": 2}
    best = None
    for r in REGIMES:
        s = np.concatenate([shares(valid[(r, k, m)]) for k in KINDS for m in MODES])
        n = sum(len(valid[(r, k, m)]) for k in KINDS for m in MODES)
        hit = sum(t["end"] == "reached" for k in KINDS for m in MODES for t in valid[(r, k, m)])
        print(f"| {r} | {pct(np.median(s))} | {pct(s.mean())} | {hit}/{n} = {pct(hit / n)} |")
        if r != "R0":
            key = (float(np.median(s)), -cheap[r])
            if best is None or key > best[0]:
                best = (key, r)
    print(f"\nThe rule (PLAN.md, amendment 5) chooses **{best[1]}** among R1-R3.\n")

    print("## Descriptive: pooled reach per case (trials are not independent; the intervals describe)\n")
    print("| regime | case | test mazes | testing maze | suite (7 mazes) |")
    print("|---|---|---|---|---|")
    for r in REGIMES:
        for k in KINDS:
            for m in MODES:
                t = test[(r, k, m)]
                s = suite[(r, k, m)]
                testing = [x for x in s if x["maze"].endswith("mazes/testing.json")]
                rest = [x for x in s if not x["maze"].endswith("mazes/testing.json")]

                def cell(v):
                    hit = sum(x["end"] == "reached" for x in v)
                    lo, hi = wilson(hit, len(v))
                    return f"{hit}/{len(v)} = {pct(hit / len(v))} [{pct(lo)}, {pct(hi)}]"
                print(f"| {r} | {k}-{m} | {cell(t)} | {cell(testing)} | {cell(rest)} |")

    print("\n## Descriptive: reach by difficulty and by the OOD measure (test mazes, pooled per kind)\n")
    print("Quartiles over the 1,000 test mazes (the same bins in every folder). Spearman: a trial's `ood_median` "
          "against whether it reached (1) or not (0).\n")
    print("| regime | kind | path Q1 | Q2 | Q3 | Q4 | gap Q1 | Q2 | Q3 | Q4 | OOD Q1 | Q2 | Q3 | Q4 | Spearman(OOD, reached) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    allt = [t for key in test for t in test[key]]
    cuts = {}
    for col in ("shortest_path_cm", "min_clearance_cm", "ood_median"):
        v = np.array([float(t[col]) for t in allt])
        cuts[col] = np.quantile(v, [0.25, 0.5, 0.75])
    for r in REGIMES:
        for k in KINDS:
            t = [x for m in MODES for x in test[(r, k, m)]]
            cells = []
            for col in ("shortest_path_cm", "min_clearance_cm", "ood_median"):
                v = np.array([float(x[col]) for x in t])
                hit = np.array([x["end"] == "reached" for x in t])
                q = np.searchsorted(cuts[col], v, side="left")
                for b in range(4):
                    sel = q == b
                    cells.append(pct(hit[sel].mean()) if sel.any() else "-")
            rho = spearman([float(x["ood_median"]) for x in t], [x["end"] == "reached" for x in t])
            print(f"| {r} | {k} | " + " | ".join(cells) + f" | {rho:+.3f} |")
    print("\nBins pooled over every folder's trials: shortest path " +
          ", ".join(f"{c:.0f}" for c in cuts["shortest_path_cm"]) + " cm; narrowest gap " +
          ", ".join(f"{c:.1f}" for c in cuts["min_clearance_cm"]) + " cm; OOD " +
          ", ".join(f"{c:.3f}" for c in cuts["ood_median"]) + ".")


if __name__ == "__main__":
    main(sys.argv[1])
