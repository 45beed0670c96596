"""Study II's script and analysis (tools/generalisation-study.sh, tools/generalisation-study.py): the statistics
against values worked out by hand, and the whole study in its tiny version (2 arms x 2 kinds x 2 seeds, a tiny budget,
a set of its own) end to end, with the analysis."""
import csv
import importlib.util
import json
import os
import subprocess

import pytest

SRC = os.environ.get("EVONAV_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BIN = os.environ.get("EVONAV_BINARY", os.path.join(SRC, "build", "tools", "evonav"))


def load(name, file):
    spec = importlib.util.spec_from_file_location(name, os.path.join(SRC, "tools", file))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


study = load("study", "generalisation-study.py")
arms = load("arms", "cpnc-arms.py")


def test_exact_tests_by_hand():
    # Rank sum: 3 against 3 fully apart is the most extreme of C(6, 3) = 20 splits, on both sides: p = 2/20.
    assert arms.rank_sum_p([1, 2, 3], [4, 5, 6]) == pytest.approx(0.1)
    # 4 against 4 apart: 2/70.
    assert arms.rank_sum_p([1, 2, 3, 4], [5, 6, 7, 8]) == pytest.approx(2 / 70)
    # Identical samples: every split is at least as far from the mean as 0: p = 1.
    assert arms.rank_sum_p([1, 1], [1, 1]) == pytest.approx(1.0)
    # Signed rank: four positive differences of distinct size: only all-plus and all-minus reach |W| = 10: 2/16.
    assert arms.signed_rank_p([2, 3, 4, 5], [1, 1, 1, 1]) == pytest.approx(2 / 16)
    # Holm: sorted p times (m - rank), running maximum, capped at 1.
    assert study.holm([0.01, 0.04, 0.03]) == pytest.approx([0.03, 0.06, 0.06])


def test_verdicts_follow_the_floor_and_the_threshold():
    f = lambda m: {"median": m}
    assert study.verdict("cpnc", "ffnc", f(0.04), f(0.01), 0.001) == "neither generalises (both medians below 5%)"
    assert study.verdict("cpnc", "ffnc", f(0.30), f(0.10), 0.01) == "cpnc generalises better than ffnc"
    assert study.verdict("cpnc", "ffnc", f(0.10), f(0.30), 0.01) == "ffnc generalises better than cpnc"
    assert study.verdict("cpnc", "ffnc", f(0.30), f(0.27), 0.01) == "no practical difference"  # under 5 points
    assert study.verdict("cpnc", "ffnc", f(0.30), f(0.10), 0.2) == "no practical difference"  # not significant


def test_the_tiny_study_runs_end_to_end(tmp_path):
    d = str(tmp_path)
    with open(os.path.join(d, "set.json"), "w") as f:
        json.dump({"name": "tiny", "parts": [
            {"family": "grid", "params": {"cell": 12},
             "splits": {"train": [0, 3], "validation": [10, 11], "test": [20, 22]}},
            {"family": "pillars", "splits": {"ood": [30, 31]}}]}, f)
    s = os.path.join(d, "set.json")
    base = {"controller": "ffnc", "population": 8, "groups": 2, "generations_phase1": 0, "generations_phase2": 100000,
            "max_steps": 60, "maze_schedule": "fresh", "mazes_per_evaluation": 2,
            "fresh_mazes": [{"family": "grid", "params": {"cell": 12}, "seeds": [100, 999],
                             "exclude": [s + ":test", s + ":ood"]}],
            "start_poses": "random", "validation_mazes": s + ":validation", "validation_every": 2,
            "champion": "validation"}
    with open(os.path.join(d, "base.json"), "w") as f:
        json.dump(base, f)
    r1 = {"controller": "cpnc", "training_mazes": s + ":train", "mazes_per_evaluation": 2, "maze_schedule": "rotate",
          "maze_rotate_every": 2, "aggregate": "mean", "start_poses": "random", "population": 8, "groups": 2,
          "max_steps": 60, "generations_phase1": 1}
    with open(os.path.join(d, "r1.json"), "w") as f:
        json.dump(r1, f)
    env = dict(os.environ, SEEDS="2", BUDGET="400", KINDS="ffnc cpnc", SET=s, BASE=os.path.join(d, "base.json"),
               R1=os.path.join(d, "r1.json"))
    out = os.path.join(d, "out")
    r = subprocess.run(["bash", os.path.join(SRC, "tools", "generalisation-study.sh"), BIN, out, "r1",
                        "cmaes-progress"], env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    with open(os.path.join(out, "results", "runs.csv")) as f:
        runs = list(csv.DictReader(f))
    assert len(runs) == 2 * 2 * 2
    assert {(r["arm"], r["kind"]) for r in runs} == {(a, k) for a in ("r1", "cmaes-progress") for k in ("ffnc", "cpnc")}
    for r in runs:
        assert 0.0 <= float(r["test_reach"]) <= 1.0 and int(r["episodes"]) <= 400
    # Each run's test reach is its share of the 3 test mazes in trials.csv.
    with open(os.path.join(out, "test", "r1", "ffnc", "trials.csv")) as f:
        trials = list(csv.DictReader(f))
    assert len(trials) == 2 * 3
    seed1 = [t for t in trials if t["genome"].endswith(os.path.join("seed-1", "best_f2.json"))]
    mine = next(r for r in runs if (r["arm"], r["kind"], r["seed"]) == ("r1", "ffnc", "1"))
    assert float(mine["test_reach"]) == pytest.approx(sum(t["end"] == "reached" for t in seed1) / 3)
    verdicts = open(os.path.join(out, "results", "verdicts.md")).read()
    assert "Winning arm on test" in verdicts and "cpnc vs ffnc" in verdicts
    arms_md = open(os.path.join(out, "results", "arms.md")).read()
    assert "| baseline | wall_follow (test)" in arms_md and "| baseline | bug (ood)" in arms_md
    assert os.path.exists(os.path.join(out, "results", "breakdown.md"))
