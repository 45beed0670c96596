"""Study III's script and analysis (tools/study-3.sh, tools/study-3.py): its rules against cases worked out by hand,
and the whole study in its tiny version (2 arms x 2 kinds x 2 seeds at a tiny budget, with the warm arm's
imitations, on a set of its own) end to end, with the analysis."""
import csv
import importlib.util
import json
import os
import subprocess

import pytest

SRC = os.environ.get("EVONAV_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BIN = os.environ.get("EVONAV_BINARY", os.path.join(SRC, "build", "tools", "evonav"))

spec = importlib.util.spec_from_file_location("study3", os.path.join(SRC, "tools", "study-3.py"))
study = importlib.util.module_from_spec(spec)
spec.loader.exec_module(study)


def trials(reached, total):
    return [{"end": "reached" if i < reached else "timeout"} for i in range(total)]


def kind_figures(shares, reached, total):
    lo, hi = study.wilson(reached, total)
    return {"median": sorted(shares)[len(shares) // 2], "pooled": reached / total, "low": lo, "high": hi}


def test_a_kind_beats_the_baselines_only_above_the_better_one_and_apart_from_it():
    # wall_follow 600 of 1,000 (Wilson [57.0, 63.0]) is the better baseline; bug 500 of 1,000.
    refs = {("test", "wall_follow"): trials(600, 1000), ("test", "bug"): trials(500, 1000)}
    lo, hi = study.wilson(600, 1000)
    assert (round(100 * lo, 1), round(100 * hi, 1)) == (56.9, 63.0)
    # Median 70%, pooled 7,000 of 10,000 ([69.1, 70.9]): above and apart.
    ok, base = study.beats_baselines(kind_figures([0.7] * 10, 7000, 10000), refs, "test")
    assert ok and base.startswith("wall_follow 60.0")
    # Median above 60% but pooled 6,200 of 10,000 ([61.0, 63.0]): the intervals overlap.
    assert not study.beats_baselines(kind_figures([0.65] * 10, 6200, 10000), refs, "test")[0]
    # Pooled far above, but the median run at 55%: below the better baseline.
    assert not study.beats_baselines(kind_figures([0.55] * 6 + [1.0] * 4, 7500, 10000), refs, "test")[0]
    # Against bug alone (50%), the 55% median with a pooled reach apart from it beats it.
    assert study.beats_baselines(kind_figures([0.55] * 10, 5500, 10000), {("test", "bug"): trials(500, 1000)},
                                 "test")[0]
    assert study.beats_baselines(kind_figures([0.55] * 10, 5500, 10000), {}, "test")[0] is None


def test_the_four_pairs_are_tested_with_holm_over_four():
    shares = {"ffnc": [0.1] * 10, "elman": [0.1] * 10, "cpnc": [0.6] * 5 + [0.7] * 5,
              "cpnc-nolearn": [0.3] * 10}
    results = {"test": {("warm", k): {"shares": s, "median": sorted(s)[5]} for k, s in shares.items()}}
    rows = study.pair_rows(results, "warm", "test")
    assert [(a, b) for a, b, *_ in rows] == study.PAIRS
    ps = [r[4] for r in rows]
    # cpnc (all 10 above) against ffnc (all 10 equal): the most extreme of C(20, 10) splits, on both sides.
    assert ps[0] == pytest.approx(2 / 184756)
    # elman against ffnc: identical samples, p = 1.
    assert ps[2] == pytest.approx(1.0)
    assert [r[5] for r in rows] == pytest.approx(study.holm(ps))
    assert rows[0][6] == "cpnc generalises better than ffnc"
    assert rows[2][6] == "no practical difference"


def test_the_tiny_study_runs_end_to_end(tmp_path):
    d = str(tmp_path)
    s = os.path.join(d, "set.json")
    with open(s, "w") as f:
        json.dump({"name": "tiny-3", "parts": [
            {"family": "grid", "params": {"cell": 12},
             "splits": {"imitation": [0, 1], "validation": [10, 11], "test": [20, 22]}},
            {"family": "pillars", "splits": {"ood": [30, 31]}}]}, f)
    base = {"mode": "soop", "objectives": ["progress"], "algorithm": "cmaes", "controller": "ffnc", "population": 8,
            "groups": 2, "generations_phase1": 0, "generations_phase2": 100000, "max_steps": 60,
            "maze_schedule": "fresh", "mazes_per_evaluation": 2,
            "fresh_mazes": [{"family": "grid", "params": {"cell": 12}, "seeds": [100, 999],
                             "exclude": [s + ":test", s + ":ood", s + ":imitation"]}],
            "start_poses": "random", "validation_mazes": s + ":validation", "validation_every": 2,
            "champion": "validation"}
    with open(os.path.join(d, "base.json"), "w") as f:
        json.dump(base, f)
    env = dict(os.environ, SEEDS="2", BUDGET="400", KINDS="ffnc cpnc-nolearn", SET=s, BASE=os.path.join(d, "base.json"),
               FIT="--iterations 1 --steps 60 --epochs 2", CPNC_GENERATIONS="2")
    out = os.path.join(d, "out")
    r = subprocess.run(["bash", os.path.join(SRC, "tools", "study-3.sh"), BIN, out, "warm", "ipop-floor"], env=env,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    # The warm runs start from their students: each run's config names its kind's student.
    for kind in ("ffnc", "cpnc-nolearn"):
        student = os.path.join(out, "students", kind, "student.json")
        assert os.path.exists(student)
        with open(os.path.join(out, "runs", "warm", kind, "seed-1", "config.json")) as f:
            assert json.load(f)["initial_genome"]["from"] == student
    with open(os.path.join(out, "runs", "ipop-floor", "ffnc", "seed-1", "config.json")) as f:
        config = json.load(f)
    assert (config["restarts"], config["restart_patience"], config["restart_floor"]) == ("ipop", 5, 0.25)
    with open(os.path.join(out, "results", "runs.csv")) as f:
        runs = list(csv.DictReader(f))
    assert {(r["arm"], r["kind"], r["seed"]) for r in runs} == {
        (a, k, str(n)) for a in ("warm", "ipop-floor") for k in ("ffnc", "cpnc-nolearn") for n in (1, 2)}
    # Each run's test reach is its share of the 3 test mazes.
    with open(os.path.join(out, "test", "warm", "ffnc", "trials.csv")) as f:
        tested = [t for t in csv.DictReader(f) if t["genome"].endswith(os.path.join("seed-2", "best_progress.json"))]
    mine = next(r for r in runs if (r["arm"], r["kind"], r["seed"]) == ("warm", "ffnc", "2"))
    assert len(tested) == 3
    assert float(mine["test_reach"]) == pytest.approx(sum(t["end"] == "reached" for t in tested) / 3)
    arms_md = open(os.path.join(out, "results", "arms.md")).read()
    for row in ("| baseline | wall_follow |", "| baseline | bug |", "| student, before evolution | ffnc |",
                "| student, before evolution | cpnc-nolearn |"):
        assert arms_md.count(row) == 2, row  # once under test, once under ood
    verdicts = open(os.path.join(out, "results", "verdicts.md")).read()
    assert "cpnc-nolearn vs ffnc" in verdicts and "beats the baselines" in verdicts and "## The goals" in verdicts
    # Stopped and started again, it trains and tests nothing twice.
    before = open(os.path.join(out, "times.txt")).read()
    r = subprocess.run(["bash", os.path.join(SRC, "tools", "study-3.sh"), BIN, out, "warm", "ipop-floor"], env=env,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    after = open(os.path.join(out, "times.txt")).read()
    assert [l for l in after[len(before):].splitlines() if l.startswith(("start", "tested "))] == []


def test_an_unknown_arm_is_refused_by_name(tmp_path):
    r = subprocess.run(["bash", os.path.join(SRC, "tools", "study-3.sh"), BIN, str(tmp_path / "out"), "cold"],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "unknown arm 'cold'" in r.stderr and "ipop-floor" in r.stderr
