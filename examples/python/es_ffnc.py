"""A (1+1)-ES that improves an FFNC's F1 in the training maze through evonav.evaluate (the hook for DEAP, pyribs).

Usage: PYTHONPATH=build/python /usr/bin/python3 examples/python/es_ffnc.py [--iterations 200] [--seed 1]
"""
import argparse
import os

import numpy as np

import evonav

HERE = os.path.dirname(os.path.abspath(__file__))
TRAINING = os.path.join(HERE, "..", "..", "mazes", "training.json")

ap = argparse.ArgumentParser()
ap.add_argument("--iterations", type=int, default=200)
ap.add_argument("--seed", type=int, default=1)
ap.add_argument("--sigma", type=float, default=0.2)
args = ap.parse_args()

rng = np.random.default_rng(args.seed)
maze = evonav.Maze.load(TRAINING)
parent = evonav.Genome.random("ffnc", args.seed)
lo = np.full(163, -1.0)
hi = np.full(163, 1.0)
lo[162], hi[162] = 0.5, 5.0  # the slope gene (SPEC 5, A9)


def score(genomes):
    # mean F1 over the four training starts, frozen (an FFNC does not learn)
    return evonav.evaluate(genomes, maze, starts=[0, 1, 2, 3], steps=200, learn=False)[:, 0]


best = score([parent])[0]
print(f"start: F1 = {best:.4f}")
for it in range(args.iterations):
    child = evonav.Genome.random("ffnc", 0)
    child.genes = np.clip(parent.genes + args.sigma * rng.standard_normal(163) * (hi - lo) / 2, lo, hi)
    f = score([child])[0]
    if f >= best:
        parent, best = child, f
    if (it + 1) % max(1, args.iterations // 5) == 0:
        print(f"iteration {it + 1}: best F1 = {best:.4f}")
print(f"final: F1 = {best:.4f}")
