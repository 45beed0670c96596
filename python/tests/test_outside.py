"""The API for optimisers outside evonav: gene layouts, genomes from genes, batch evaluation of arrays, learnt genes."""
import json
import os
import subprocess
import tempfile

import numpy as np
import pytest

import evonav

SRC = os.environ.get("EVONAV_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BIN = os.environ.get("EVONAV_BINARY", os.path.join(SRC, "build", "tools", "evonav"))
TRAINING = os.path.join(SRC, "mazes", "training.json")


def cli(*args):
    r = subprocess.run([BIN, *args], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout


def random_rows(kind, n, seed, config=None):
    b = evonav.gene_bounds(kind, config)
    return np.random.default_rng(seed).uniform(b[:, 0], b[:, 1], size=(n, b.shape[0]))


def test_gene_layout():
    # A CPNC of K neurons: K prototypes of 16 inputs, K pairs of Grossberg weights, the slope (docs/controllers.md).
    for k in (4, 9):
        assert evonav.gene_count("cpnc", {"params": {"neurons": k}}) == 16 * k + 2 * k + 1
    assert evonav.gene_count("cpnc") == 16 * 9 + 2 * 9 + 1
    # The FFNC's count is the CLI's genome's, and every gene it draws lies within the bounds.
    with tempfile.TemporaryDirectory() as d:
        cli("genome", "random", "--kind", "ffnc", "--seed", "3", "--out", f"{d}/g.json")
        genes = np.array(json.load(open(f"{d}/g.json"))["genes"])
    b = evonav.gene_bounds("ffnc")
    assert b.shape == (evonav.gene_count("ffnc"), 2) == (len(genes), 2)
    assert np.all(b[:, 0] <= genes) and np.all(genes <= b[:, 1])
    assert np.all(b[:, 0] < b[:, 1])
    # A config file says the same as its dict.
    with tempfile.TemporaryDirectory() as d:
        json.dump({"params": {"neurons": 5}}, open(f"{d}/c.json", "w"))
        assert evonav.gene_count("cpnc", f"{d}/c.json") == evonav.gene_count("cpnc", {"params": {"neurons": 5}})
    with pytest.raises(ValueError, match="did you mean 'neurons'"):
        evonav.gene_count("cpnc", {"params": {"neuron": 5}})
    with pytest.raises(ValueError, match="controller"):
        evonav.gene_count("cpnc", {"controller": "ffnc"})


def test_from_genes_round_trip():
    x = random_rows("cpnc", 1, 2)[0]
    origin = {"run": "deap", "case": "cpnc-moop", "generation": 7, "seed": 11, "start": 2}
    g = evonav.Genome.from_genes("cpnc", x, objectives=(0.25, 1.5), origin=origin)
    assert np.array_equal(g.genes, x) and g.kind == "cpnc"
    with tempfile.TemporaryDirectory() as d:
        g.save(f"{d}/g.json")
        back = evonav.Genome.load(f"{d}/g.json")
        assert np.array_equal(back.genes, x)
        assert back.objectives == (0.25, 1.5)
        assert back.origin == origin
        # The file runs in the CLI like any other genome file.
        cli("drive", "--maze", TRAINING, "--start", "0", "--genome", f"{d}/g.json", "--steps", "20")
    g.objectives = (0.5, 0.75)
    assert g.objectives == (0.5, 0.75)
    with pytest.raises(ValueError, match="out of range|bounds"):
        evonav.Genome.from_genes("cpnc", x * 0 + 99.0)
    with pytest.raises(ValueError, match="gene"):
        evonav.Genome.from_genes("cpnc", x[:-1])
    with pytest.raises(ValueError, match="objectives"):
        g.objectives = (float("nan"), 1.0)


def test_an_array_batch_equals_per_genome_evaluation():
    maze = evonav.Maze.load(TRAINING)
    X = random_rows("ffnc", 6, 5)
    F = evonav.evaluate(X, maze, kind="ffnc", starts=[0, 1])
    one_by_one = np.vstack([evonav.evaluate([evonav.Genome.from_genes("ffnc", x)], maze, starts=[0, 1]) for x in X])
    assert np.array_equal(F, one_by_one)
    assert np.array_equal(F, evonav.evaluate(X, maze, kind="ffnc", starts=[0, 1], threads=1))
    # Starts per genome: each row as its own call with its own starts.
    per = [[0], [1], [2], [3], [0, 2], [1, 3]]
    F_per = evonav.evaluate(X, maze, kind="ffnc", starts=per)
    for i, s in enumerate(per):
        assert np.array_equal(F_per[i], evonav.evaluate(X[i:i + 1], maze, kind="ffnc", starts=s)[0])
    with pytest.raises(ValueError, match="kind="):
        evonav.evaluate(X, maze)
    with pytest.raises(ValueError, match="one per genome"):
        evonav.evaluate(X, maze, kind="ffnc", starts=[[0], [1]])
    with pytest.raises(ValueError, match="genomes\\[0\\]"):
        evonav.evaluate(X + 99.0, maze, kind="ffnc")


def test_learnt_genes_equal_those_the_cli_writes():
    maze = evonav.Maze.load(TRAINING)
    Y = random_rows("cpnc", 3, 9)
    F, L = evonav.evaluate(Y, maze, kind="cpnc", starts=[[0], [1], [2]], return_learnt=True)
    assert L.shape == Y.shape and not np.array_equal(L, Y)  # the Kohonen layer learnt
    with tempfile.TemporaryDirectory() as d:
        for i, start in enumerate([0, 1, 2]):
            evonav.Genome.from_genes("cpnc", Y[i]).save(f"{d}/g{i}.json")
            cli("drive", "--maze", TRAINING, "--start", str(start), "--genome", f"{d}/g{i}.json", "--learn",
                "--save-learnt", f"{d}/l{i}.json")
            assert np.array_equal(L[i], evonav.Genome.load(f"{d}/l{i}.json").genes), i
    # A frozen FFNC learns nothing: its genes come back as they went in.
    X = random_rows("ffnc", 2, 4)
    _, LX = evonav.evaluate(X, maze, kind="ffnc", return_learnt=True)
    assert np.array_equal(LX, X)


def test_a_baseline_is_a_genome_of_its_built_in_genes(tmp_path):
    for kind in ("wall_follow", "bug"):
        genes = evonav.baseline_genes(kind)
        assert len(genes) == evonav.gene_count(kind)
        b = evonav.gene_bounds(kind)
        assert np.all(genes >= b[:, 0]) and np.all(genes <= b[:, 1])
        g = evonav.Genome.from_genes(kind, genes)
        named = evonav.Genome.load("baseline:" + kind)  # as `render --genome baseline:NAME` loads it
        assert named.kind == kind and np.array_equal(named.genes, genes)
        path = str(tmp_path / (kind + ".json"))
        g.save(path)
        # The same trial as `evonav test --baseline` gives: the genome file and the baseline reach alike.
        maze = os.path.join(SRC, "mazes", "training.json")
        a, c = str(tmp_path / (kind + "-a")), str(tmp_path / (kind + "-b"))
        cli("test", "--genomes", path, "--maze", maze, "--quiet", "--out", a)
        cli("test", "--baseline", kind, "--maze", maze, "--quiet", "--out", c)
        ends = lambda d: [line.split(",")[7] for line in open(os.path.join(d, "trials.csv")).read().splitlines()[1:]]
        assert ends(a) == ends(c)
    with pytest.raises(ValueError, match="ffnc is not a baseline"):
        evonav.baseline_genes("ffnc")
