"""Generated mazes, the maze check and maze sets from Python, against the command line's bytes and numbers."""
import json
import os
import subprocess

import pytest

import evonav

SRC = os.environ.get("EVONAV_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BIN = os.environ.get("EVONAV_BINARY", os.path.join(SRC, "build", "tools", "evonav"))


def run(*args):
    r = subprocess.run([BIN, *args], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout


@pytest.mark.parametrize("family", ["grid", "rooms", "pillars", "corridors"])
def test_generate_maze_gives_the_cli_bytes(tmp_path, family):
    run("maze", "generate", "--family", family, "--seed", "41", "--count", "2", "--param", "targets=2",
        "--out", str(tmp_path), "--quiet")
    for seed in (41, 42):
        m = evonav.generate_maze(family, seed, targets=2)
        assert m.to_text() == (tmp_path / f"{family}-{seed}.json").read_text()
        assert m.generator["seed"] == seed and m.generator["family"] == family
        assert m.measures["reachable"] is True


def test_check_matches_maze_check_json():
    testing = os.path.join(SRC, "mazes", "testing.json")
    cli = json.loads(run("maze", "check", "--json", testing))
    py = evonav.Maze.load(testing).check()
    for key in ("reachable", "shortest_path_cm", "min_clearance_cm", "turns", "line_of_sight", "wall_count",
                "free_area_fraction"):
        assert py[key] == cli[key], key
    assert len(py["pairs"]) == 1
    # A bigger robot does not pass where the Khepera does: the 10 cm corridor stays open up to a 5 cm radius.
    assert evonav.Maze.load(testing).check(robot={"radius": 4.5})["reachable"]


def test_families_and_bad_params():
    fams = {f["name"]: f for f in evonav.maze_families()}
    assert list(fams) == ["grid", "rooms", "pillars", "corridors"]
    assert fams["grid"]["params"]["cell"]["low"] == 11
    with pytest.raises(ValueError, match="cell = 5: allowed 11 to 200"):
        evonav.generate_maze("grid", 1, cell=5)
    with pytest.raises(ValueError, match="unknown"):
        evonav.generate_maze("hexes", 1)


def test_maze_set_split_gives_the_cli_files(tmp_path):
    set_file = tmp_path / "set.json"
    set_file.write_text(json.dumps({"name": "s", "family": "rooms", "splits": {"train": [0, 4], "test": [50, 52]}}))
    run("maze", "set", str(set_file), "--split", "test", "--out", str(tmp_path / "test"))
    s = evonav.MazeSet.load(str(set_file))
    assert s.splits == ["train", "test"]
    assert s.labels("test") == ["rooms-50", "rooms-51", "rooms-52"]
    for m, label in zip(s.mazes("test"), s.labels("test")):
        assert m.to_text() == (tmp_path / "test" / f"{label}.json").read_text()
    # One layout in two splits is refused.
    same = tmp_path / "same.json"
    same.write_text(json.dumps({"name": "same", "family": "grid", "params": {"width": 30, "height": 60, "cell": 20},
                                "splits": {"train": [0, 0], "test": [1, 1]}}))
    with pytest.raises(ValueError, match="have the same walls"):
        evonav.MazeSet.load(str(same)).check_overlap()
