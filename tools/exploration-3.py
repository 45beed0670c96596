#!/usr/bin/env python3
"""Exploration III's summary and figure (docs/generalisation/exploration-3/PLAN.md) from the runs of
tools/exploration-3.sh: per (arm, kind) the dev reach of each seed, the runs at or above 25%, the median; and
figures/reach-vs-episodes.png, the validation reach of every run against its training episodes, one panel per kind,
one colour per arm, a tick where each restart began.
Usage: tools/exploration-3.py WORK_DIR OUT_DIR"""
import csv
import os
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ARMS = ["reference", "ipop", "bipop", "warm"]
KINDS = ["ffnc", "elman", "cpnc", "cpnc-nolearn"]
COLOURS = {"reference": "#1f77b4", "ipop": "#d62728", "bipop": "#2ca02c", "warm": "#9467bd"}


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def dev_share(run):
    for r in rows(os.path.join(run, "dev", "summary.csv")):
        if r["grouping"] == "case":
            return float(r["share"])
    raise SystemExit(f"{run}: no case row in dev/summary.csv")


def curve(run):
    """(episodes, validation reach) at each validation, and the episodes where each restart began."""
    episodes = {int(r["generation"]): int(r["episodes"]) for r in rows(os.path.join(run, "summary.csv"))}
    points = [(episodes[int(r["generation"])], float(r["reached"])) for r in rows(os.path.join(run, "validation.csv"))]
    starts = []
    path = os.path.join(run, "restarts.csv")
    if os.path.exists(path):
        starts = [episodes.get(int(r["first_generation"]) - 1, 0) for r in rows(path)[1:]]
    return points, starts


def main(work, out):
    os.makedirs(os.path.join(out, "figures"), exist_ok=True)
    table = ["| arm | kind | dev reach by seed (1, 2, 3) | runs >= 25% | median |", "|---|---|---|---:|---:|"]
    fig, axes = plt.subplots(2, 2, figsize=(12, 8), sharex=True, sharey=True)
    for kind, ax in zip(KINDS, axes.flat):
        for arm in ARMS:
            shares = []
            for seed in (1, 2, 3):
                run = os.path.join(work, f"{arm}-{kind}-{seed}")
                if not os.path.exists(os.path.join(run, "dev", "summary.csv")):
                    continue
                shares.append(dev_share(run))
                points, starts = curve(run)
                ax.plot([p[0] for p in points], [p[1] for p in points], color=COLOURS[arm], lw=1.2, alpha=0.8,
                        label=arm if seed == 1 else None)
                for x in starts:
                    ax.axvline(x, color=COLOURS[arm], ls=":", lw=0.8)
            if shares:
                by_seed = ", ".join(f"{100 * s:.1f}%" for s in shares)
                above = sum(s >= 0.25 for s in shares)
                table.append(f"| {arm} | {kind} | {by_seed} | {above} of {len(shares)} | "
                             f"{100 * statistics.median(shares):.1f}% |")
        ax.set_title(kind)
        ax.set_ylim(0, 1)
        ax.grid(color="#dddddd")
    for ax in axes[1]:
        ax.set_xlabel("training episodes")
    for ax in axes[:, 0]:
        ax.set_ylabel("validation reach")
    axes[0, 0].legend(loc="upper left")
    fig.suptitle("Exploration III: the validated member's reach on the validation mazes (dotted: a restart began)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "figures", "reach-vs-episodes.png"), dpi=110)
    print("\n".join(table))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    main(sys.argv[1], sys.argv[2])
