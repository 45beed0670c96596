"""NSGA-II from DEAP (Debian's python3-deap) over evonav.evaluate: an outside optimiser evolving evonav controllers.

DEAP does the selection (tools.selNSGA2, tournaments by crowding), SBX crossover and polynomial mutation within
evonav.gene_bounds; evonav scores each generation's new genomes in one batch (F1, F2 from the training maze's four
starts, both maximised). A CPNC is Lamarckian: the genes after its Interact #a (return_learnt) replace its genes, as
evonav's own runs do. At the end the front's hypervolume (reference (0, 0)) and the evaluations per second, inside
evaluate and for the whole loop, are printed, and the best-F2 genome is saved with its objectives and origin.

Usage: PYTHONPATH=build/python /usr/bin/python3 examples/python/deap_nsga2.py [--kind ffnc|cpnc]
       [--population 56] [--generations 300] [--seed 1] [--out best_f2.json]
"""
import argparse
import os
import random
import time

import numpy as np
from deap import base, creator, tools

import evonav

HERE = os.path.dirname(os.path.abspath(__file__))
TRAINING = os.path.join(HERE, "..", "..", "mazes", "training.json")

ap = argparse.ArgumentParser()
ap.add_argument("--kind", default="ffnc", choices=["ffnc", "cpnc"])
ap.add_argument("--population", type=int, default=56, help="a multiple of 4 (DEAP's selTournamentDCD)")
ap.add_argument("--generations", type=int, default=300)
ap.add_argument("--seed", type=int, default=1)
ap.add_argument("--out", default="")
args = ap.parse_args()
if args.population % 4 or args.population < 4:
    ap.error("--population: a multiple of 4, at least 4")

random.seed(args.seed)
maze = evonav.Maze.load(TRAINING)
bounds = evonav.gene_bounds(args.kind)
low, up = list(bounds[:, 0]), list(bounds[:, 1])
n = len(low)
starts = [0, 1, 2, 3]

creator.create("Fitness", base.Fitness, weights=(1.0, 1.0))
creator.create("Individual", list, fitness=creator.Fitness)
toolbox = base.Toolbox()
toolbox.register("individual", lambda: creator.Individual(random.uniform(a, b) for a, b in zip(low, up)))
toolbox.register("mate", tools.cxSimulatedBinaryBounded, low=low, up=up, eta=20.0)
toolbox.register("mutate", tools.mutPolynomialBounded, low=low, up=up, eta=20.0, indpb=1.0 / n)

inside = [0.0, 0]  # seconds inside evaluate, evaluations


def evaluate(individuals):
    if not individuals:
        return
    t0 = time.perf_counter()
    F, learnt = evonav.evaluate(np.array(individuals), maze, kind=args.kind, starts=starts, return_learnt=True)
    inside[0] += time.perf_counter() - t0
    inside[1] += len(individuals)
    for ind, f, g in zip(individuals, F, learnt):
        ind[:] = list(g)  # Lamarckian write-back (the same genes for a kind that does not learn)
        ind.fitness.values = (float(f[0]), float(f[1]))


def hypervolume(points):
    """Area dominated by maximised (F1, F2) points, from the reference (0, 0)."""
    area, best_f2 = 0.0, 0.0
    for f1, f2 in sorted(points, reverse=True):
        if f2 > best_f2:
            area += f1 * (f2 - best_f2)
            best_f2 = f2
    return area


t_start = time.perf_counter()
pop = [toolbox.individual() for _ in range(args.population)]
evaluate(pop)
pop = tools.selNSGA2(pop, len(pop))  # assigns the crowding distances the tournament reads
for gen in range(1, args.generations + 1):
    offspring = [toolbox.clone(i) for i in tools.selTournamentDCD(pop, len(pop))]
    for a, b in zip(offspring[::2], offspring[1::2]):
        if random.random() <= 0.9:
            toolbox.mate(a, b)
        toolbox.mutate(a)
        toolbox.mutate(b)
        del a.fitness.values, b.fitness.values
    evaluate([i for i in offspring if not i.fitness.valid])
    pop = tools.selNSGA2(pop + offspring, args.population)
total = time.perf_counter() - t_start

front = tools.sortNondominated(pop, len(pop), first_front_only=True)[0]
points = sorted({tuple(i.fitness.values) for i in front})
print(f"{args.kind}, population {args.population}, {args.generations} generations, seed {args.seed}: "
      f"{inside[1]} evaluations")
print(f"front ({len(points)} points): " + ", ".join(f"({a:.3f}, {b:.3f})" for a, b in points))
print(f"hypervolume from (0, 0): {hypervolume(points):.4f}")
print(f"evaluations per second: {inside[1] / inside[0]:.0f} inside evaluate, {inside[1] / total:.0f} for the whole loop")
if args.out:
    best = max(pop, key=lambda i: i.fitness.values[1])
    g = evonav.Genome.from_genes(args.kind, np.array(best), objectives=best.fitness.values,
                                 origin={"run": "deap-nsga2", "case": f"{args.kind}-moop",
                                         "generation": args.generations, "seed": args.seed, "start": 0})
    g.save(args.out)
    print(f"best F2 {best.fitness.values[1]:.3f}: {args.out}")
