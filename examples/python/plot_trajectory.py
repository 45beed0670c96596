"""Draws one episode's path over the maze with matplotlib, to a PNG.

Usage: PYTHONPATH=build/python /usr/bin/python3 examples/python/plot_trajectory.py [--genome G] [--maze M]
       [--start K] [--steps 200] [--out path.png]
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import evonav  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ap = argparse.ArgumentParser()
ap.add_argument("--genome", default=os.path.join(HERE, "..", "..", "docs", "experiment", "genomes", "figures",
                                                 "fig10a-cpnc-soop-f2-best-f2.json"))
ap.add_argument("--maze", default=os.path.join(HERE, "..", "..", "mazes", "training.json"))
ap.add_argument("--start", type=int, default=None)
ap.add_argument("--steps", type=int, default=200)
ap.add_argument("--out", default="path.png")
args = ap.parse_args()

maze = evonav.Maze.load(args.maze)
genome = evonav.Genome.load(args.genome)
# default: the start the genome was scored from (its origin), else 0
start = args.start if args.start is not None else ((genome.origin or {}).get("start", -1) if genome.origin else -1)
start = start if start is not None and start >= 0 else 0
e = evonav.run_episode(maze, genome, start=start, steps=args.steps)
t = e.trajectory

fig, ax = plt.subplots(figsize=(10, 6))
ax.plot([0, maze.width, maze.width, 0, 0], [0, 0, maze.height, maze.height, 0], "k-", lw=2)
for x0, y0, x1, y1 in maze.segments:
    ax.plot([x0, x1], [y0, y1], "k-", lw=2)
for x0, y0, x1, y1 in maze.boxes:
    ax.add_patch(plt.Rectangle((x0, y0), x1 - x0, y1 - y0, color="0.4"))
for cx, cy, r in maze.circles:
    ax.add_patch(plt.Circle((cx, cy), r, color="0.4"))
ax.scatter(maze.targets[:, 0], maze.targets[:, 1], c="tab:orange", s=40, label="targets", zorder=3)
sc = ax.scatter(t["x"], t["y"], c=t["step"], cmap="viridis", s=8, zorder=4)
fig.colorbar(sc, ax=ax, label="step")
ax.set_aspect("equal")
ax.set_xlabel("x (cm)")
ax.set_ylabel("y (cm)")
ax.set_title(f"{genome.kind} from start {start}: F1 {e.f1:.3f}, F2 {e.f2:.3f}, {e.steps} steps, end {e.end}")
fig.savefig(args.out, dpi=100, bbox_inches="tight")
print(f"wrote {args.out}")
