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


def test_a_restore_of_another_searchs_state_raises_and_leaves_the_search_usable():
    small = evonav.Search("novelty", "ffnc", {"population": 10, "params": {"neurons": 2}})
    x = small.ask()
    small.tell(np.zeros(10), x[:, :2] * 0 + 0.5)
    big = evonav.Search("novelty", "ffnc", {"population": 10})
    assert evonav.gene_count("ffnc", {"params": {"neurons": 2}}) != evonav.gene_count("ffnc")
    with pytest.raises(ValueError, match=r"search.genes\[0\]: expected \d+ numbers, got \d+"):
        big.restore(small.state())
    assert big.ask().shape == (10, evonav.gene_count("ffnc"))
    state = json.loads(small.state())
    before = small.state()
    state["genes"][0][0] = 0.123  # read before the missing archive is noticed
    del state["archive"]
    with pytest.raises(ValueError, match="search.archive: missing field"):
        small.restore(json.dumps(state))
    assert small.state() == before  # a refused state leaves the search as it was


def test_map_elites_takes_two_column_descriptors_and_puts_far_ones_in_the_edge_cell():
    s = evonav.Search("map_elites", "ffnc", {"population": 6, "groups": 1})
    x = s.ask()
    for columns in (1, 3):
        with pytest.raises(ValueError, match=f"map_elites needs descriptors of 2 numbers, got {columns}"):
            s.tell(np.zeros(6), np.full((6, columns), 0.5))
    b = np.full((6, 2), 0.5)
    b[0] = [1e9, 0.0]
    f = np.zeros(6)
    f[0] = 1.0
    s.tell(f, b)
    cells = {e["cell"]: e["fitness"] for e in json.loads(s.state())["archive"]}
    assert cells[19] == 1.0  # row 0, the last column of 20
    t = evonav.Search("map_elites", "ffnc", {"population": 6, "groups": 1})
    t.restore(s.state())


def test_evolve_refuses_to_resume_a_run_under_another_config(tmp_path):
    out = str(tmp_path / "run")
    assert evonav.evolve(out, run_config("cmaes"))
    with pytest.raises(ValueError, match=r"holds a run of other settings than the config given \(max_steps: 41 given, 40 in the folder\)"):
        evonav.evolve(out, run_config("cmaes", max_steps=41), resume=True)
    assert evonav.evolve(out, run_config("cmaes"), resume=True)  # its own config is no other
    assert evonav.evolve(out, resume=True)
