#!/usr/bin/env python3
"""Study III's analysis (docs/generalisation/study-3/PLAN.md) of tools/study-3.sh's folder:

    python3 tools/study-3.py OUT [ARM ...]

writes into OUT/results:
  runs.csv        one row per run: arm, kind, seed, test and ood reach, episodes spent, restarts, training seconds
  arms.md/.csv    per arm x kind, on test and ood: median [q1, q3] of per-run reach, the pooled reach with its 95%
                  Wilson interval, the runs at 25% and at 50% or more, the best run; then the baselines' and the
                  students' rows (the students: the warm arm's first means, before evolution)
  breakdown.md    pooled test reach by family and by quartile of the shortest path
  verdicts.md     the plan's rule: the winning arm; its four pairwise exact rank-sum tests with Holm, the 5-point
                  threshold and the floor rule; whether each kind beats the baselines; the goals. Test judges, ood
                  is reported beside.
  figures/        reach-vs-episodes.png (every run's validation reach against the episodes it spent, per arm and
                  kind, a mark where a restart began) and reach-by-difficulty.png (the winning arm's kinds beside the
                  baselines, by quartile of the test mazes' shortest path); skipped without matplotlib
"""
import csv
import importlib.util
import os
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
_spec = importlib.util.spec_from_file_location("study2", os.path.join(HERE, "generalisation-study.py"))
study2 = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(study2)
wilson, rank_sum_p, holm = study2.wilson, study2.rank_sum_p, study2.holm
figures, read_trials, pct, cell, share_cell = study2.figures, study2.read_trials, study2.pct, study2.cell, study2.share_cell

ARMS = ["reference", "warm", "ipop-floor"]
KINDS = ["ffnc", "elman", "cpnc", "cpnc-nolearn"]
PAIRS = [("cpnc", "ffnc"), ("cpnc-nolearn", "ffnc"), ("elman", "ffnc"), ("cpnc", "cpnc-nolearn")]
BASELINES = ["wall_follow", "bug"]
FLOOR, THRESHOLD, ALPHA = study2.FLOOR, study2.THRESHOLD, study2.ALPHA


def load(out, arms):
    """results[split][(arm, kind)] -> figures; trials[(split, arm, kind)] -> trial rows; baselines and students by
    (split, name) -> trial rows."""
    results, trials, refs = {"test": {}, "ood": {}}, {}, {}
    for split in ("test", "ood"):
        for arm in arms:
            for kind in KINDS:
                path = os.path.join(out, split, arm, kind, "trials.csv")
                if os.path.exists(path):
                    trials[(split, arm, kind)] = read_trials(path)
                    results[split][(arm, kind)] = figures(trials[(split, arm, kind)])
        path = os.path.join(out, split, "baselines", "trials.csv")
        for t in read_trials(path) if os.path.exists(path) else []:
            refs.setdefault((split, t["kind"]), []).append(t)
        path = os.path.join(out, split, "students", "trials.csv")
        for t in read_trials(path) if os.path.exists(path) else []:
            refs.setdefault((split, "student " + os.path.basename(os.path.dirname(t["genome"]))), []).append(t)
    return results, trials, refs


def restarts_of(run):
    """(first generation of each restart after the first, ...) from the run's restarts.csv."""
    path = os.path.join(run, "restarts.csv")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [int(r["first_generation"]) for r in csv.DictReader(f) if int(r["restart"]) > 0]


def pooled(rows):
    k, n = sum(t["end"] == "reached" for t in rows), len(rows)
    lo, hi = wilson(k, n)
    return k / n if n else 0.0, lo, hi


def beats_baselines(f, refs, split):
    """The plan's rule: the kind's median run above the better baseline's pooled reach, and the Wilson intervals of
    the kind's pooled reach and the better baseline's apart."""
    base = [(name, pooled(refs[(split, name)])) for name in BASELINES if (split, name) in refs]
    if not base:
        return None, "no baselines"
    name, (share, lo, hi) = max(base, key=lambda b: b[1][0])
    ok = f["median"] > share and f["low"] > hi
    return ok, f"{name} {pct(share)} [{pct(lo)}, {pct(hi)}]"


def rank(results, arms, took, split):
    best = []
    for arm in arms:
        kinds = [k for k in KINDS if (arm, k) in results[split]]
        if kinds:
            top = max(kinds, key=lambda k: (results[split][(arm, k)]["median"], results[split][(arm, k)]["pooled"]))
            seconds = sum(v for (a, _), v in took.items() if a.startswith(arm + "/"))
            best.append((arm, top, results[split][(arm, top)], seconds))
    best.sort(key=lambda t: (-t[2]["median"], -t[2]["pooled"], t[3]))
    return best


def pair_rows(results, winner, split):
    present = [(a, b) for a, b in PAIRS if (winner, a) in results[split] and (winner, b) in results[split]]
    ps = [rank_sum_p(results[split][(winner, a)]["shares"], results[split][(winner, b)]["shares"]) for a, b in present]
    rows = []
    for (a, b), p, ph in zip(present, ps, holm(ps)):
        fa, fb = results[split][(winner, a)], results[split][(winner, b)]
        rows.append((a, b, fa["median"], fb["median"], p, ph, study2.verdict(a, b, fa, fb, ph)))
    return rows


def arm_table(results, refs, arms, took):
    head = ("| arm | kind | runs | {s} reach per run, median [q1, q3] (%) | pooled {s} (%) [95% Wilson] | runs >= 25% | "
            "runs >= 50% | best run (%) |")
    lines, table = [], []
    for split in ("test", "ood"):
        lines += [f"### {split}\n", head.format(s=split), "|---|---|---:|---|---|---:|---:|---:|"]
        for arm in arms:
            for kind in KINDS:
                f = results[split].get((arm, kind))
                if not f:
                    continue
                med, pool = cell(f)
                r25, r50 = sum(v >= 0.25 for v in f["shares"]), sum(v >= 0.5 for v in f["shares"])
                lines.append(f"| {arm} | {kind} | {f['runs']} | {med} | {pool} | {r25} | {r50} | "
                             f"{pct(max(f['shares']))} |")
                minutes = sum(v for (a, _), v in took.items() if a == f"{arm}/{kind}") / 60
                table.append({"split": split, "arm": arm, "kind": kind, "runs": f["runs"], "median": f["median"],
                              "q1": f["q1"], "q3": f["q3"], "pooled": f["pooled"], "low": f["low"],
                              "high": f["high"], "runs_25": r25, "runs_50": r50, "best": max(f["shares"]),
                              "training_minutes": round(minutes, 2)})
        for (s, name), rows in sorted(refs.items()):
            if s == split:
                row = "student, before evolution" if name.startswith("student ") else "baseline"
                lines.append(f"| {row} | {name.removeprefix('student ')} | - | - | {share_cell(rows)} | - | - | - |")
        lines.append("")
    return lines, table


def verdict_lines(results, refs, arms, took):
    lines, winner = [], None
    for split in ("test", "ood"):
        ranking = rank(results, arms, took, split)
        if not ranking:
            continue
        if split == "test":
            winner = ranking[0][0]
        lines += [f"## {split}{' (reported beside; it chooses nothing)' if split == 'ood' else ''}\n",
                  "| rank | arm | its best kind | median per-run reach (%) | pooled (%) | training s |",
                  "|---|---|---|---|---|---|"]
        for i, (arm, kind, f, seconds) in enumerate(ranking):
            lines.append(f"| {i + 1} | {arm} | {kind} | {pct(f['median'])} | {pct(f['pooled'])} | {seconds} |")
        lines.append(f"\nBest arm on {split}: **{ranking[0][0]}**. The pairs and the baselines below are those of "
                     f"the test split's winning arm, **{winner}**.\n")
        lines += ["| pair | medians (%) | exact rank-sum p | Holm | verdict |", "|---|---|---|---|---|"]
        for a, b, ma, mb, p, ph, v in pair_rows(results, winner, split):
            lines.append(f"| {a} vs {b} | {pct(ma)} vs {pct(mb)} | {p:.3g} | {ph:.3g} | {v} |")
        lines += ["", "| kind | median run (%) | pooled (%) [95% Wilson] | better baseline, pooled | beats the baselines |",
                  "|---|---|---|---|---|"]
        for kind in KINDS:
            f = results[split].get((winner, kind))
            if f:
                ok, base = beats_baselines(f, refs, split)
                lines.append(f"| {kind} | {pct(f['median'])} | {cell(f)[1]} | {base} | "
                             f"{'-' if ok is None else ('yes' if ok else 'no')} |")
        lines.append("")
    if winner:
        lines += goal_lines(results, refs, winner)
    return lines, winner


def goal_lines(results, refs, winner):
    top = rank(results, [winner], {}, "test")[0]
    kind, f = top[1], top[2]
    best = max(f["shares"])
    base = [pooled(refs[("test", b)])[0] for b in BASELINES if ("test", b) in refs]
    ood = results["ood"].get((winner, kind))
    cpnc = [results["test"].get((winner, k)) for k in ("cpnc", "cpnc-nolearn")]
    above = [k for k, c in zip(("cpnc", "cpnc-nolearn"), cpnc) if c and c["median"] >= FLOOR]
    return ["## The goals\n", "| goal | reached | met |", "|---|---|---|",
            f"| the winning arm's median run reaches 50% of test | {kind}: {pct(f['median'])}% | "
            f"{'yes' if f['median'] >= 0.5 else 'no'} |",
            f"| its best controller reaches 75% of test, above both baselines | {pct(best)}% (baselines "
            f"{', '.join(pct(b) + '%' for b in base)}) | {'yes' if best >= 0.75 and all(best > b for b in base) else 'no'} |",
            f"| its best kind reaches 50% of ood, pooled | {pct(ood['pooled']) + '%' if ood else '-'} | "
            f"{'yes' if ood and ood['pooled'] >= 0.5 else 'no'} |",
            f"| the paper's question answered above the floor for the CPNC with and without learning | medians "
            f"{', '.join(pct(c['median']) + '%' if c else '-' for c in cpnc)} | "
            f"{'yes' if len(above) == 2 else 'no' if not above else 'only ' + above[0]} |", ""]


def curves(out, arm, kind):
    """[(episodes, reached share) per validation, [episodes at each restart's start]] for every run."""
    base, found = os.path.join(out, "runs", arm, kind), []
    if not os.path.isdir(base):
        return found
    for seed in sorted(os.listdir(base), key=lambda s: int(s.split("-")[-1])):
        run = os.path.join(base, seed)
        if not os.path.exists(os.path.join(run, "validation.csv")):
            continue
        with open(os.path.join(run, "summary.csv")) as f:
            episodes = {int(r["generation"]): int(r["episodes"] or 0) for r in csv.DictReader(f)}
        with open(os.path.join(run, "validation.csv")) as f:
            points = [(episodes.get(int(r["generation"]), 0), float(r["reached"])) for r in csv.DictReader(f)]
        found.append((points, [episodes.get(g - 1, 0) for g in restarts_of(run)]))
    return found


def draw(out, arms, results, refs, trials, winner):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return "matplotlib is missing: no figures"
    fig_dir = os.path.join(out, "results", "figures")
    os.makedirs(fig_dir, exist_ok=True)
    fig, axes = plt.subplots(len(arms), len(KINDS), figsize=(3.0 * len(KINDS), 2.5 * len(arms)), sharex=True,
                             sharey=True, squeeze=False)
    for i, arm in enumerate(arms):
        for j, kind in enumerate(KINDS):
            ax = axes[i][j]
            for points, starts in curves(out, arm, kind):
                xs, ys = [p[0] for p in points], [100 * p[1] for p in points]
                line, = ax.plot(xs, ys, linewidth=0.8, alpha=0.8)
                for s in starts:
                    ax.axvline(s, color=line.get_color(), linestyle=":", linewidth=0.7)
            ax.set_title(f"{arm}, {kind}", fontsize=8)
            ax.set_ylim(0, 100)
            ax.grid(alpha=0.3)
            if i == len(arms) - 1:
                ax.set_xlabel("training episodes")
        axes[i][0].set_ylabel("validation reach (%)")
    fig.suptitle("validation reach of every run (one line a seed; dotted: a restart begins)", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, "reach-vs-episodes.png"), dpi=100)
    plt.close(fig)
    rows = {f"{winner} {k}": trials[("test", winner, k)] for k in KINDS if ("test", winner, k) in trials}
    rows.update({b: refs[("test", b)] for b in BASELINES if ("test", b) in refs})
    paths = {t["maze"]: float(t["shortest_path_cm"]) for ts in rows.values() for t in ts}
    cuts = statistics.quantiles(sorted(paths.values()), n=4, method="inclusive") if len(paths) > 1 else []
    fig, ax = plt.subplots(figsize=(8, 3.6))
    width = 0.8 / max(1, len(rows))
    for i, (name, ts) in enumerate(rows.items()):
        ys = []
        for q in range(len(cuts) + 1):
            sel = [t for t in ts if sum(paths[t["maze"]] > c for c in cuts) == q]
            ys.append(100 * sum(t["end"] == "reached" for t in sel) / max(1, len(sel)))
        ax.bar([q + i * width for q in range(len(ys))], ys, width, label=name)
    ax.set_xticks([q + 0.4 - width / 2 for q in range(len(cuts) + 1)], [f"Q{q + 1}" for q in range(len(cuts) + 1)])
    ax.set_xlabel("quartile of the test mazes' shortest path (Q1 shortest)")
    ax.set_ylabel("test reach, pooled over runs (%)")
    ax.legend(fontsize=7)
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, "reach-by-difficulty.png"), dpi=110)
    plt.close(fig)
    return "figures/reach-vs-episodes.png, figures/reach-by-difficulty.png"


def run_rows(out, results, arms, took):
    rows = []
    for (arm, kind), f in results["test"].items():
        ood = results["ood"].get((arm, kind), {"per": {}})["per"]
        for genome, (k, n) in f["per"].items():
            run = os.path.dirname(genome)
            s = study2.seed_of(genome)
            ko, no = ood.get(genome, (0, 0))
            rows.append({"arm": arm, "kind": kind, "seed": s, "test_reach": k / n,
                         "ood_reach": ko / no if no else "", "episodes": study2.last_episodes(run),
                         "restarts": len(restarts_of(run)),
                         "training_seconds": took.get((f"{arm}/{kind}", f"seed-{s}"), "")})
    return sorted(rows, key=lambda r: (arms.index(r["arm"]), KINDS.index(r["kind"]), r["seed"]))


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()) if rows else ["arm"])
        w.writeheader()
        w.writerows(rows)


def main(out, arms):
    took = study2.training_seconds(out)
    results, trials, refs = load(out, arms)
    res = os.path.join(out, "results")
    os.makedirs(res, exist_ok=True)
    write_csv(os.path.join(res, "runs.csv"), run_rows(out, results, arms, took))
    lines, table = arm_table(results, refs, arms, took)
    with open(os.path.join(res, "arms.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    write_csv(os.path.join(res, "arms.csv"), table)
    rows = {f"{arm} {kind}": trials[("test", arm, kind)] for arm in arms for kind in KINDS if ("test", arm, kind) in trials}
    rows.update({name: ts for (s, name), ts in refs.items() if s == "test"})
    blines, note = study2.breakdown(rows) if rows else ([], "")
    with open(os.path.join(res, "breakdown.md"), "w") as f:
        f.write("Pooled test reach (%) [95% Wilson] by family and by quartile of the shortest path: " + note + ".\n\n")
        f.write("\n".join(blines) + "\n")
    vlines, winner = verdict_lines(results, refs, arms, took)
    fig_note = draw(out, arms, results, refs, trials, winner) if winner else "no figures"
    with open(os.path.join(res, "verdicts.md"), "w") as f:
        f.write("\n".join(vlines) + f"\nFigures: {fig_note}\n")
    print("\n".join(lines))
    print("\n".join(vlines))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:] or ARMS)
