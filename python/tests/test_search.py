"""evonav's search algorithms from Python: ask and tell with the caller's evaluation, the same genes as a run of the
same config asks, a state that carries the search, and whole runs with evolve()."""
import json
import os

import numpy as np
import pytest

import evonav

SRC = os.environ.get("EVONAV_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
TRAINING = os.path.join(SRC, "mazes", "training.json")


def run_config(algorithm, **extra):
    c = {"controller": "ffnc", "mode": "soop-f2", "algorithm": algorithm, "population": 12, "groups": 1,
         "generations_phase1": 0, "generations_phase2": 2, "max_steps": 40, "maze_file": TRAINING}
    c.update(extra)
    return c


@pytest.mark.parametrize("algorithm", ["openai_es", "cmaes", "xnes"])
def test_a_strategy_minimises_a_sphere_over_the_genes(algorithm):
    lo, hi = evonav.gene_bounds("ffnc").T
    target = lo + 0.3 * (hi - lo)
    s = evonav.Search(algorithm, "ffnc", {"population": 20, "es_learning_rate": 0.05})
    first = None
    for _ in range(60):
        x = s.ask()
        assert x.shape == (20, evonav.gene_count("ffnc"))
        assert np.all(x >= lo) and np.all(x <= hi)
        d = np.sum(((x - target) / (hi - lo)) ** 2, axis=1)
        first = d.mean() if first is None else first
        s.tell(-d)
    assert s.generation == 60
    assert d.mean() < 0.5 * first


@pytest.mark.parametrize("algorithm", ["openai_es", "cmaes", "xnes", "novelty", "map_elites"])
def test_search_asks_what_a_run_of_the_same_config_evaluates(tmp_path, algorithm):
    out = str(tmp_path / "run")
    assert evonav.evolve(out, run_config(algorithm, generations_phase2=1))
    with open(os.path.join(out, "population.json")) as f:
        members = [m["genes"] for m in json.load(f)["individuals"]]
    s = evonav.Search(algorithm, "ffnc", run_config(algorithm))
    np.testing.assert_array_equal(s.ask(), np.array(members))


def test_the_state_carries_the_search_and_bad_calls_raise_value_error():
    s = evonav.Search("novelty", "ffnc", {"population": 10})
    x = s.ask()
    s.tell(np.zeros(10), x[:, :2])
    t = evonav.Search("novelty", "ffnc", {"population": 10})
    t.restore(s.state())
    t.generation = s.generation
    np.testing.assert_array_equal(t.ask(), s.ask())
    with pytest.raises(ValueError, match="behaviour: novelty needs a descriptor"):
        t.tell(np.zeros(10))
    with pytest.raises(ValueError, match="fitness: expected 10 values"):
        t.tell(np.zeros(3), x[:3, :2])
    with pytest.raises(ValueError, match="unknown algorithm 'cmaes-x'"):
        evonav.Search("cmaes-x")
    with pytest.raises(ValueError, match="searches on one objective"):
        evonav.evolve("unused", run_config("cmaes", mode="moop"))


def test_evolve_resumes_a_finished_run_and_refuses_a_folder_in_use(tmp_path):
    out = str(tmp_path / "run")
    assert evonav.evolve(out, run_config("cmaes"))
    assert evonav.evolve(out, resume=True)  # verified against its manifest
    with pytest.raises(ValueError):
        evonav.evolve(out, run_config("cmaes"))
