#!/usr/bin/env python3
"""Study II's analysis (docs/generalisation/study-2/PLAN.md) of tools/generalisation-study.sh's folder:

    python3 tools/generalisation-study.py OUT [ARM ...]

writes into OUT/results:
  runs.csv        one row per run: arm, kind, seed, test and ood reach, the episodes it spent, its training seconds
  arms.md/.csv    per arm x kind: median [q1, q3] of per-run reach and the pooled reach with its 95% Wilson interval,
                  on test and on ood, with the baselines' rows
  breakdown.md    pooled test reach by family and by quartile of the shortest path (quartiles over the test mazes)
  verdicts.md     the plan's decision rule: the winning arm, then its three pairwise exact rank-sum tests with Holm,
                  the 5-point threshold and the floor rule, on test and (beside) on ood
  figures/        reach-vs-episodes.png (validation reach of the median and the best run against the episodes spent,
                  per arm and kind; the median episodes of the runs at each validation)
                  and reach-by-difficulty.png (the winning arm's kinds beside the baselines); skipped without matplotlib
"""
import csv
import importlib.util
import os
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def _load(name, file):
    spec = importlib.util.spec_from_file_location(name, os.path.join(HERE, file))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


_exploration = _load("exploration", "search-exploration.py")
_arms = _load("cpnc_arms", "cpnc-arms.py")
wilson, quartiles = _exploration.wilson, _exploration.quartiles
rank_sum_p, holm = _arms.rank_sum_p, _arms.holm_adjust
KINDS = ["cpnc", "ffnc", "elman"]
FLOOR, THRESHOLD, ALPHA = 0.05, 0.05, 0.05


def read_trials(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def per_genome(trials):
    """genome -> (reached, trials), in the order the genomes first appear."""
    out = {}
    for t in trials:
        k, n = out.get(t["genome"], (0, 0))
        out[t["genome"]] = (k + (t["end"] == "reached"), n + 1)
    return out


def seed_of(genome):
    return int(os.path.basename(os.path.dirname(genome)).split("-")[-1])


def figures(trials):
    per = per_genome(trials)
    shares = [k / n for k, n in per.values()]
    k, n = sum(k for k, _ in per.values()), sum(n for _, n in per.values())
    med, q1, q3 = quartiles(shares) if shares else (0.0, 0.0, 0.0)
    lo, hi = wilson(k, n)
    return {"runs": len(per), "median": med, "q1": q1, "q3": q3, "reached": k, "trials": n,
            "pooled": k / n if n else 0.0, "low": lo, "high": hi, "shares": shares, "per": per}


def training_seconds(out):
    starts, took = {}, {}
    path = os.path.join(out, "times.txt")
    if not os.path.exists(path):
        return took
    for line in open(path):
        parts = line.split()
        if parts[0] == "start":
            starts[(parts[1], parts[2])] = int(parts[-1])
        elif parts[0] == "end" and (parts[1], parts[2]) in starts:
            took[(parts[1], parts[2])] = int(parts[-1]) - starts[(parts[1], parts[2])]
    return took


def last_episodes(run):
    with open(os.path.join(run, "summary.csv")) as f:
        rows = list(csv.DictReader(f))
    return int(rows[-1]["episodes"]) if rows and rows[-1].get("episodes") else 0


def pct(x):
    return f"{100 * x:.1f}"


def cell(f):
    return f"{pct(f['median'])} [{pct(f['q1'])}, {pct(f['q3'])}]", f"{pct(f['pooled'])} [{pct(f['low'])}, {pct(f['high'])}]"


def verdict(a, b, fa, fb, p):
    if fa["median"] < FLOOR and fb["median"] < FLOOR:
        return "neither generalises (both medians below 5%)"
    if p < ALPHA and fa["median"] - fb["median"] >= THRESHOLD:
        return f"{a} generalises better than {b}"
    if p < ALPHA and fb["median"] - fa["median"] >= THRESHOLD:
        return f"{b} generalises better than {a}"
    return "no practical difference"


def decide(results, arms, took, split, winner=None):
    """The plan's rule on one split: the ranking of the arms by their best kind, then the pairwise tests in `winner`
    (the test split's winning arm; by default this split's own)."""
    best = []
    for arm in arms:
        kinds = [k for k in KINDS if (arm, k) in results[split]]
        if not kinds:
            continue
        top = max(kinds, key=lambda k: (results[split][(arm, k)]["median"], results[split][(arm, k)]["pooled"]))
        seconds = sum(v for (a, _), v in took.items() if a.startswith(arm + "/"))
        best.append((arm, top, results[split][(arm, top)], seconds))
    if not best:
        return None, []
    best.sort(key=lambda t: (-t[2]["median"], -t[2]["pooled"], t[3]))
    winner = winner or best[0][0]
    pairs = [("cpnc", "ffnc"), ("elman", "ffnc"), ("cpnc", "elman")]
    present = [(a, b) for a, b in pairs if (winner, a) in results[split] and (winner, b) in results[split]]
    ps = [rank_sum_p(results[split][(winner, a)]["shares"], results[split][(winner, b)]["shares"]) for a, b in present]
    rows = []
    for (a, b), p, ph in zip(present, ps, holm(ps)):
        fa, fb = results[split][(winner, a)], results[split][(winner, b)]
        rows.append((a, b, fa["median"], fb["median"], p, ph, verdict(a, b, fa, fb, ph)))
    return (winner, best), rows


def breakdown(trials_by_row):
    """Pooled reach by family and by shortest-path quartile (quartiles over the distinct test mazes)."""
    paths = {}
    for trials in trials_by_row.values():
        for t in trials:
            paths[t["maze"]] = float(t["shortest_path_cm"])
    cuts = statistics.quantiles(sorted(paths.values()), n=4, method="inclusive") if len(paths) > 1 else []
    quart = lambda m: sum(paths[m] > c for c in cuts) + 1
    families = sorted({t["family"] for ts in trials_by_row.values() for t in ts})
    head = "| row | " + " | ".join(families) + " | " + " | ".join(f"Q{q}" for q in range(1, len(cuts) + 2)) + " |"
    lines = [head, "|" + "---|" * (1 + len(families) + len(cuts) + 1)]
    for name, trials in trials_by_row.items():
        cells = []
        for fam in families:
            sel = [t for t in trials if t["family"] == fam]
            cells.append(share_cell(sel))
        for q in range(1, len(cuts) + 2):
            cells.append(share_cell([t for t in trials if quart(t["maze"]) == q]))
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    bounds = [min(paths.values())] + cuts + [max(paths.values())] if paths else []
    note = ", ".join(f"Q{i + 1} [{bounds[i]:.0f}, {bounds[i + 1]:.0f}] cm" for i in range(len(bounds) - 1))
    return lines, note


def share_cell(trials):
    k = sum(t["end"] == "reached" for t in trials)
    n = len(trials)
    lo, hi = wilson(k, n)
    return f"{pct(k / n)} [{pct(lo)}, {pct(hi)}]" if n else "-"


def draw(out, arms, results, winner, took):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return "matplotlib is missing: no figures"
    fig_dir = os.path.join(out, "results", "figures")
    os.makedirs(fig_dir, exist_ok=True)
    fig, axes = plt.subplots(1, len(arms), figsize=(3.2 * len(arms), 3.2), sharey=True, squeeze=False)
    for ax, arm in zip(axes[0], arms):
        for kind in KINDS:
            base = os.path.join(out, "runs", arm, kind)
            if not os.path.isdir(base):
                continue
            curves = []
            for seed in sorted(os.listdir(base)):
                run = os.path.join(base, seed)
                episodes = {}
                with open(os.path.join(run, "summary.csv")) as f:
                    for r in csv.DictReader(f):
                        episodes[int(r["generation"])] = int(r["episodes"] or 0)
                path = os.path.join(run, "validation.csv")
                if not os.path.exists(path):
                    continue
                with open(path) as f:
                    curves.append([(episodes.get(int(r["generation"]), 0), float(r["reached"]))
                                   for r in csv.DictReader(f)])
            if not curves:
                continue
            n = min(len(c) for c in curves)
            xs = [statistics.median(c[i][0] for c in curves) for i in range(n)]
            ys = [100 * statistics.median(c[i][1] for c in curves) for i in range(n)]
            top = [100 * max(c[i][1] for c in curves) for i in range(n)]
            line, = ax.plot(xs, ys, label=f"{kind}, median run")
            ax.plot(xs, top, linestyle="--", color=line.get_color(), alpha=0.7, label=f"{kind}, best run")
        ax.set_title(arm, fontsize=9)
        ax.set_xlabel("training episodes")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("validation reach (%)")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, "reach-vs-episodes.png"), dpi=110)
    plt.close(fig)
    # Reach by difficulty: the winning arm's kinds beside the baselines, by shortest-path quartile on test.
    rows = {f"{winner} {k}": results["trials"][("test", winner, k)] for k in KINDS
            if ("test", winner, k) in results["trials"]}
    for b in ("wall_follow", "bug"):
        sel = [t for t in results["trials"].get(("test", "baselines", ""), []) if t["kind"] == b]
        if sel:
            rows[b] = sel
    paths = {t["maze"]: float(t["shortest_path_cm"]) for ts in rows.values() for t in ts}
    cuts = statistics.quantiles(sorted(paths.values()), n=4, method="inclusive")
    fig, ax = plt.subplots(figsize=(7, 3.6))
    width = 0.8 / max(1, len(rows))
    for i, (name, trials) in enumerate(rows.items()):
        ys = []
        for q in range(4):
            sel = [t for t in trials if sum(paths[t["maze"]] > c for c in cuts) == q]
            ys.append(100 * sum(t["end"] == "reached" for t in sel) / max(1, len(sel)))
        ax.bar([q + i * width for q in range(4)], ys, width, label=name)
    ax.set_xticks([q + 0.4 - width / 2 for q in range(4)], [f"Q{q + 1}" for q in range(4)])
    ax.set_xlabel("shortest path quartile of the test mazes (Q1 shortest)")
    ax.set_ylabel("test reach, pooled (%)")
    ax.legend(fontsize=8)
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, "reach-by-difficulty.png"), dpi=110)
    plt.close(fig)
    return "figures/reach-vs-episodes.png, figures/reach-by-difficulty.png"


def main(out, arms):
    took = training_seconds(out)
    results = {"test": {}, "ood": {}, "trials": {}}
    runs = []
    for split in ("test", "ood"):
        for arm in arms:
            for kind in KINDS:
                path = os.path.join(out, split, arm, kind, "trials.csv")
                if os.path.exists(path):
                    trials = read_trials(path)
                    results["trials"][(split, arm, kind)] = trials
                    results[split][(arm, kind)] = figures(trials)
        path = os.path.join(out, split, "baselines", "trials.csv")
        if os.path.exists(path):
            results["trials"][(split, "baselines", "")] = read_trials(path)
    for (arm, kind), f in results["test"].items():
        ood = results["ood"].get((arm, kind), {"per": {}})["per"]
        for genome, (k, n) in f["per"].items():
            run = os.path.dirname(genome)
            s = seed_of(genome)
            ko, no = ood.get(genome, (0, 0))
            runs.append({"arm": arm, "kind": kind, "seed": s, "test_reach": k / n,
                         "ood_reach": ko / no if no else "", "episodes": last_episodes(run),
                         "training_seconds": took.get((f"{arm}/{kind}", f"seed-{s}"), "")})
    res = os.path.join(out, "results")
    os.makedirs(res, exist_ok=True)
    with open(os.path.join(res, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["arm", "kind", "seed", "test_reach", "ood_reach", "episodes",
                                          "training_seconds"])
        w.writeheader()
        w.writerows(sorted(runs, key=lambda r: (arms.index(r["arm"]), KINDS.index(r["kind"]), r["seed"])))
    # arms.md / arms.csv
    lines = ["| arm | kind | runs | test reach per run, median [q1, q3] (%) | pooled test (%) [95% Wilson] | best run, "
             "runs at 25% or more (test) | ood reach per run, median [q1, q3] (%) | pooled ood (%) [95% Wilson] | "
             "training min, all runs |",
             "|---|---|---|---|---|---|---|---|---|"]
    table = []
    for arm in arms:
        for kind in KINDS:
            if (arm, kind) not in results["test"]:
                continue
            t, o = results["test"][(arm, kind)], results["ood"].get((arm, kind))
            tc, tp = cell(t)
            oc, op = cell(o) if o else ("-", "-")
            minutes = sum(v for (a, _), v in took.items() if a == f"{arm}/{kind}") / 60
            best, above = max(t["shares"]), sum(v >= 0.25 for v in t["shares"])
            lines.append(f"| {arm} | {kind} | {t['runs']} | {tc} | {tp} | {pct(best)}, {above} | {oc} | {op} | "
                         f"{minutes:.1f} |")
            table.append({"arm": arm, "kind": kind, "runs": t["runs"], "test_median": t["median"], "test_q1": t["q1"],
                          "test_q3": t["q3"], "test_pooled": t["pooled"], "test_low": t["low"], "test_high": t["high"],
                          "test_best": max(t["shares"]), "test_runs_25": sum(v >= 0.25 for v in t["shares"]),
                          "ood_median": o["median"] if o else "", "ood_pooled": o["pooled"] if o else "",
                          "ood_low": o["low"] if o else "", "ood_high": o["high"] if o else "",
                          "training_minutes": minutes})
    for split in ("test", "ood"):
        base = results["trials"].get((split, "baselines", ""), [])
        for b in ("wall_follow", "bug"):
            sel = [t for t in base if t["kind"] == b]
            if sel:
                lines.append(f"| baseline | {b} ({split}) | - | - | {share_cell(sel)} | - | - | - | - |")
    with open(os.path.join(res, "arms.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(res, "arms.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(table[0].keys()) if table else ["arm"])
        w.writeheader()
        w.writerows(table)
    # breakdown.md
    rows = {f"{arm} {kind}": results["trials"][("test", arm, kind)] for arm in arms for kind in KINDS
            if ("test", arm, kind) in results["trials"]}
    for b in ("wall_follow", "bug"):
        sel = [t for t in results["trials"].get(("test", "baselines", ""), []) if t["kind"] == b]
        if sel:
            rows[b] = sel
    blines, note = breakdown(rows) if rows else ([], "")
    with open(os.path.join(res, "breakdown.md"), "w") as f:
        f.write("Pooled test reach (%) [95% Wilson] by family and by quartile of the shortest path: " + note + ".\n\n")
        f.write("\n".join(blines) + "\n")
    # verdicts.md
    vlines = []
    winner = None
    for split in ("test", "ood"):
        # ood is reported beside: its ranking, and the pairwise tests in the arm the test split chose.
        chosen, pairs = decide(results, arms, took, split, winner)
        if chosen is None:
            continue
        w, ranking = chosen
        if split == "test":
            winner = w
        vlines.append(f"## {split}{' (reported beside; it chooses nothing)' if split == 'ood' else ''}\n")
        vlines.append("| rank | arm | its best kind | median per-run reach (%) | pooled (%) | training s |")
        vlines.append("|---|---|---|---|---|---|")
        for i, (arm, kind, f, seconds) in enumerate(ranking):
            vlines.append(f"| {i + 1} | {arm} | {kind} | {pct(f['median'])} | {pct(f['pooled'])} | {seconds} |")
        vlines.append(f"\nWinning arm on {split}: **{ranking[0][0]}**." +
                      (f" The pairs below are those of the test split's winning arm, {w}.\n" if split == "ood" else "\n"))
        vlines.append("| pair | medians (%) | exact rank-sum p | Holm | verdict |")
        vlines.append("|---|---|---|---|---|")
        for a, b, ma, mb, p, ph, v in pairs:
            vlines.append(f"| {a} vs {b} | {pct(ma)} vs {pct(mb)} | {p:.3g} | {ph:.3g} | {v} |")
        vlines.append("")
    fig_note = draw(out, arms, results, winner, took) if winner else "no figures"
    with open(os.path.join(res, "verdicts.md"), "w") as f:
        f.write("\n".join(vlines) + f"\nFigures: {fig_note}\n")
    print("\n".join(lines))
    print("\n".join(vlines))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:] or ["r1", "nsga2-progress", "cmaes-progress", "novelty-progress",
                                       "cmaes-curriculum"])
