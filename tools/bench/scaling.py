#!/usr/bin/env python3
"""Thread scaling from the `scaling` job of tools/bench/whole-runs.sh (the thread-scaling goal).

Each round of that job times one CPNC MOOP run at 1 thread pinned to CPU 0, at 1 thread pinned to CPU 1, and at
2 threads. On a shared virtual machine the two cores often run at different speeds for minutes at a time (1.5 s
on one and 2.0 s on the other, here), and a 2-thread run is as fast as both together, so a round's speed-up is
the mean of its two 1-thread times over its 2-thread time. The serial share that this speed-up implies by
Amdahl's law on 2 cores is s = 2 / speed-up - 1 (it also counts what the cores lose by running together).

Usage: tools/bench/scaling.py [CSV] [--commit C]
  CSV defaults to tools/bench/results/whole-runs-cpp-2core.csv; only rows of commit C (default: the commit of the
  last scaling row) are read.
"""
import argparse
import collections
import csv
import statistics
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv", nargs="?", default="tools/bench/results/whole-runs-cpp-2core.csv")
    ap.add_argument("--commit", help="rows of this commit only (default: that of the last scaling row)")
    a = ap.parse_args()
    try:
        rows = [r for r in csv.DictReader(open(a.csv)) if r["job"].startswith("scaling-")]
    except OSError as e:
        sys.exit(f"scaling.py: {a.csv}: {e.strerror}")
    except KeyError:
        sys.exit(f"scaling.py: {a.csv}: no 'job' column (expected the header of whole-runs.sh)")
    if not rows:
        sys.exit(f"scaling.py: {a.csv}: no scaling rows (run tools/bench/whole-runs.sh --only scaling ...)")
    commit = a.commit or rows[-1]["commit"]
    rounds = collections.defaultdict(dict)  # (label, repeat) -> part -> seconds
    for r in rows:
        if r["commit"] == commit:
            rounds[(r["binary"], r["repeat"])][r["job"]] = float(r["seconds"])
    if not rounds:
        sys.exit(f"scaling.py: {a.csv}: no scaling rows of commit {commit}")
    per_label = collections.defaultdict(list)
    for (label, _), parts in rounds.items():
        if {"scaling-cpu0", "scaling-cpu1", "scaling-2t"} <= parts.keys():
            per_label[label].append((parts["scaling-cpu0"], parts["scaling-cpu1"], parts["scaling-2t"]))
    print(f"commit {commit}: medians over rounds")
    print("binary      rounds  1t cpu0  1t cpu1       2t  speed-up  serial share")
    for label, rs in per_label.items():
        speedups = [(c0 + c1) / 2 / t2 for c0, c1, t2 in rs]
        s = statistics.median(speedups)
        print(f"{label:<10} {len(rs):>7} {statistics.median(r[0] for r in rs):>8.3f} "
              f"{statistics.median(r[1] for r in rs):>8.3f} {statistics.median(r[2] for r in rs):>8.3f} "
              f"{s:>9.3f} {2 / s - 1:>12.1%}")


if __name__ == "__main__":
    main()
