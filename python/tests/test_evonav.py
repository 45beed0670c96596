"""The Python module against the command line and the C++ library (run by ctest with Debian's python3 -m pytest)."""
import gc
import json
import os
import subprocess
import threading

import numpy as np
import pytest

import evonav

SRC = os.environ.get("EVONAV_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BIN = os.environ.get("EVONAV_BINARY", os.path.join(SRC, "build", "tools", "evonav"))
TRAINING = os.path.join(SRC, "mazes", "training.json")
TESTING = os.path.join(SRC, "mazes", "testing.json")


def cli(*args):
    r = subprocess.run([BIN, *args], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_maze_arrays():
    m = evonav.Maze.load(TRAINING)
    assert m.name == "training"
    assert m.targets.shape == (13, 2)
    assert tuple(m.targets[0]) == (90.0, 6.0)
    assert m.starts.shape == (4, 3)
    assert tuple(m.starts[1]) == (95.0, 45.0, 180.0)
    assert m.segments.shape[1] == 4
    t = evonav.Maze.load(TESTING)
    assert t.boxes.shape == (1, 4) and tuple(t.boxes[0]) == (55.0, 25.0, 80.0, 50.0)
    assert t.circles.shape == (1, 3) and tuple(t.circles[0]) == (45.0, 22.0, 7.0)
    again = evonav.Maze.from_json(m.to_json())
    assert np.array_equal(again.segments, m.segments)


def test_sense_equals_the_cli_bit_for_bit():
    m = evonav.Maze.load(TRAINING)
    got = evonav.Robot().sense(m, (60, 30, -90), consumed=(2, 6))
    want = json.loads(cli("sense", "--maze", TRAINING, "--pose", "60,30,-90", "--consumed", "2,6"))
    assert got["ir"].tolist() == want["ir"]
    assert got["target"].tolist() == want["target"]


def test_run_episode_equals_drive_bit_for_bit(tmp_path):
    path = str(tmp_path / "g.json")
    cli("genome", "random", "--kind", "cpnc", "--seed", "5", "--out", path)
    g = evonav.Genome.load(path)
    for learn in (False, True):
        e = evonav.run_episode(TRAINING, g, start=1, steps=200, learn=learn)
        args = ["drive", "--maze", TRAINING, "--start", "1", "--genome", path] + (["--learn"] if learn else [])
        lines = [l for l in cli(*args).splitlines() if l]
        rows = [l.split(",") for l in lines[1:-1]]
        t = e.trajectory
        assert len(t) == len(rows)
        for r, row in zip(t, rows):
            assert int(row[0]) == r["step"]
            assert float(row[1]) == r["x"] and float(row[2]) == r["y"] and float(row[3]) == r["heading"]
            assert float(row[6]) == r["f1_term"] and float(row[7]) == r["f2_term"]
            assert row[8] == r["event"] and int(row[9]) == r["class"]
        summary = dict(kv.split("=") for kv in lines[-1][2:].split())
        assert float(summary["F1"]) == e.f1 and float(summary["F2"]) == e.f2
        assert int(summary["steps"]) == e.steps and summary["end"] == e.end


def test_genome_round_trip_and_controller(tmp_path):
    g = evonav.Genome.random("cpnc", 3)
    assert g.kind == "cpnc" and g.genes.shape == (163,) and g.params["winner"] == "euclidean"
    p = str(tmp_path / "g.json")
    g.save(p)
    assert np.array_equal(evonav.Genome.load(p).genes, g.genes)
    x = np.zeros(16)
    out = g.controller().act(x)
    want = json.loads(cli("genome", "eval", "--genome", p, "--input", ",".join(["0"] * 16)))
    assert out["wheels"].tolist() == want["wheels"] and out["winner"] == want["winner"]
    f = evonav.Genome.random("ffnc", 3)
    assert f.controller().act(x)["winner"] is None


def test_evaluate_equals_episodes_and_is_the_same_at_any_thread_count():
    m = evonav.Maze.load(TRAINING)
    genomes = [evonav.Genome.random(k, s) for k in ("cpnc", "ffnc") for s in range(6)]
    one = evonav.evaluate(genomes, m, starts=[0, 2], steps=120, learn=True, threads=1)
    two = evonav.evaluate(genomes, m, starts=[0, 2], steps=120, learn=True, threads=2)
    assert one.shape == (12, 2)
    assert one.tobytes() == two.tobytes()
    frozen = evonav.evaluate(genomes, m, starts=[3], steps=120, learn=False, threads=2)
    for g, (f1, f2) in zip(genomes, frozen):
        e = evonav.run_episode(m, g, start=3, steps=120)
        assert (f1, f2) == (e.f1, e.f2)
        assert e.objectives == {"f1": e.f1, "f2": e.f2}  # a genome of the paper's objectives has no others
    # learn=True for a CPNC is Interact #a then #b (the frozen episode after a learning one): it changes some
    # CPNC scores; an FFNC does not learn, so its scores stay.
    learnt = evonav.evaluate(genomes, m, starts=[3], steps=120, learn=True)
    assert any(tuple(learnt[i]) != tuple(frozen[i]) for i in range(6))
    assert learnt[6:].tobytes() == frozen[6:].tobytes()


def test_bad_input_raises_value_error_naming_the_field(tmp_path):
    bad = json.loads(open(TRAINING).read())
    bad["targets"][0] = [45, 20]  # on the wall (45, 11)-(45, 33)
    with pytest.raises(ValueError, match=r"targets\[0\]"):
        evonav.Maze.from_json(json.dumps(bad))
    with pytest.raises(ValueError, match="cannot open"):
        evonav.Maze.load(str(tmp_path / "none.json"))
    with pytest.raises(ValueError, match="unknown controller kind 'som'"):
        evonav.Genome.random("som", 1)
    with pytest.raises(ValueError, match="starts 0..3"):
        evonav.run_episode(TRAINING, evonav.Genome.random("cpnc", 1), start=7)
    with pytest.raises(ValueError, match="radius: -1 is out of range"):
        evonav.Robot({"radius": -1})
    g = evonav.Genome.random("cpnc", 1)
    with pytest.raises(ValueError, match=r"genes\[0\]: 2 is outside the bounds"):
        genes = g.genes.copy()  # g.genes is read-only: genes are set whole, and checked
        genes[0] = 2.0
        g.genes = genes
    with pytest.raises(ValueError, match="reward 'f3'"):
        evonav.MazeEnv(TRAINING, reward="f3")


def test_evaluate_releases_the_gil():
    # While one thread is inside evaluate(), another Python thread must run: it bumps a counter, and the evaluating
    # thread reads the counter before and after its call. With the GIL held, no increment could happen in between.
    m = evonav.Maze.load(TRAINING)
    genomes = [evonav.Genome.random("cpnc", s) for s in range(300)]
    counter = [0]
    done = threading.Event()
    seen = {}

    def bump():
        while not done.is_set():
            counter[0] += 1

    def work():
        seen["before"] = counter[0]
        evonav.evaluate(genomes, m, starts=[0, 1, 2, 3], steps=200, learn=True, threads=1)
        seen["after"] = counter[0]

    t = threading.Thread(target=bump)
    t.start()
    w = threading.Thread(target=work)
    w.start()
    w.join()
    done.set()
    t.join()
    assert seen["after"] - seen["before"] > 1000


def test_trajectory_outlives_its_episode():
    e = evonav.run_episode(TRAINING, evonav.Genome.random("cpnc", 2), start=0, steps=50)
    t = e.trajectory
    x = t["x"].copy()
    del e
    gc.collect()
    assert np.array_equal(t["x"], x)
    assert t.dtype.names == ("step", "x", "y", "heading", "wl", "wr", "f1_term", "f2_term", "event", "class")


def test_maze_env_rewards_sum_to_the_episode_score():
    env = evonav.MazeEnv(TRAINING, start=2, max_steps=60, reward="f2")
    assert env.observation_space["shape"] == (16,)
    assert env.action_space["low"] == -0.5 and env.action_space["high"] == 0.5
    obs, info = env.reset()
    assert obs.shape == (16,) and info["pose"] == (15.0, 5.0, 0.0)
    total, steps, terminated, truncated = 0.0, 0, False, False
    while not (terminated or truncated):
        obs, reward, terminated, truncated, info = env.step(np.array([0.5, 0.45]))
        total += reward
        steps += 1
    lines = [l for l in cli("drive", "--maze", TRAINING, "--start", "2", "--wheels", "0.5,0.45", "--steps", "60").splitlines() if l]
    summary = dict(kv.split("=") for kv in lines[-1][2:].split())
    assert steps == int(summary["steps"])
    assert total == pytest.approx(float(summary["F2"]), rel=1e-12)
    assert terminated == (summary["end"] == "collision")
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.array([0.0, 0.0]))


# ---- bad numbers at the boundary: ValueError naming the argument, never a crash ----

@pytest.mark.parametrize("pose", [(60, 30, float("nan")), (float("inf"), 30, 0), (60, float("nan"), 0), (60, 30, -float("inf"))])
def test_non_finite_poses_raise_value_error(pose):
    m = evonav.Maze.load(TRAINING)
    g = evonav.Genome.random("cpnc", 1)
    with pytest.raises(ValueError, match="pose"):
        evonav.Robot().sense(m, pose)
    with pytest.raises(ValueError, match="pose"):
        evonav.run_episode(m, g, pose=pose, steps=5)
    env = evonav.MazeEnv(m)
    with pytest.raises(ValueError, match="pose"):
        env.reset(options={"pose": pose})


def test_non_finite_numbers_in_spec_dicts_raise_value_error():
    with pytest.raises(ValueError, match="not JSON compliant"):
        evonav.Robot({"radius": float("nan")})
    with pytest.raises(ValueError, match="not JSON compliant"):
        evonav.run_episode(TRAINING, evonav.Genome.random("ffnc", 1), options={"target_score": float("inf")})


def test_a_huge_heading_is_wrapped_and_a_pose_outside_the_maze_is_refused():
    m = evonav.Maze.load(TRAINING)
    got = evonav.Robot().sense(m, (60, 30, 1e41))  # wrapped in double: no abort in Box2D
    assert np.all(np.isfinite(got["ir"])) and np.all(np.isfinite(got["target"]))
    with pytest.raises(ValueError, match="outside the maze"):
        evonav.Robot().sense(m, (1e41, 30, 0))


def test_maze_env_rules():
    env = evonav.MazeEnv(TRAINING)
    with pytest.raises(RuntimeError, match="before reset"):
        env.step(np.array([0.5, 0.5]))
    for seed in ("abc", 1.5, -1, [1], True):
        with pytest.raises(ValueError, match="seed"):
            env.reset(seed=seed)
    with pytest.raises(ValueError, match="unknown key 'begin'"):
        env.reset(options={"begin": 1})
    obs, info = env.reset(seed=3, options={"start": 1})
    assert info["pose"] == (95.0, 45.0, 180.0) and info["step"] == 0
    for action in ([float("nan"), 0.0], [0.0, float("inf")], [100.0, 0.0]):
        with pytest.raises(ValueError, match=r"action\[\d\].*out of range"):
            env.step(np.array(action))
    obs, reward, terminated, truncated, info = env.step(np.array([0.5, 0.5]))
    assert set(info) == {"pose", "step", "collided", "touched", "f1_term", "f2_term"}
    assert info["step"] == 1


def test_controller_refuses_non_finite_inputs_and_bad_learning_steps():
    c = evonav.Genome.random("cpnc", 1).controller()
    x = np.full(16, 0.5)
    with pytest.raises(ValueError, match=r"inputs\[3\]: nan"):
        bad = x.copy()
        bad[3] = np.nan
        c.act(bad)
    with pytest.raises(ValueError, match="step = -1000000000: allowed 0..1000000000"):
        c.learn(x, -10**9)
    with pytest.raises(ValueError, match=r"inputs\[0\]"):
        c.learn(np.full(16, np.nan), 0)


def test_episode_budget_is_bounded_as_the_cli_bounds_it():
    g = evonav.Genome.random("ffnc", 1)
    with pytest.raises(ValueError, match="steps = 100000000: allowed 1..10000000"):
        evonav.run_episode(TRAINING, g, steps=10**8)
    with pytest.raises(ValueError, match="steps = 0"):
        evonav.evaluate([g], TRAINING, steps=0)
    with pytest.raises(ValueError, match="steps"):
        evonav.MazeEnv(TRAINING, max_steps=-5)


def test_genes_are_set_whole_not_through_the_copy():
    g = evonav.Genome.random("cpnc", 1)
    with pytest.raises(ValueError, match="read-only"):
        g.genes[0] = 0.5
    genes = g.genes.copy()
    genes[0] = 0.25
    g.genes = genes
    assert g.genes[0] == 0.25


# ---- a genome runs under the environment it records, as drive and test run it ----

def genome_with_environment(tmp_path):
    path = str(tmp_path / "env.json")
    cli("genome", "random", "--kind", "ffnc", "--seed", "3", "--out", path)
    j = json.load(open(path))
    j["environment"] = {"robot": {"radius": 2.5, "max_wheel": 6.0}, "on_contact": "stop", "f1_speed": "forward",
                        "max_steps": 150, "target_score": 20.0, "training_maze": TRAINING, "config_hash": "0" * 16}
    json.dump(j, open(path, "w"))
    return path


def drive_result(*args):
    last = [l for l in cli("drive", *args).splitlines() if l.startswith("# F1=")][0]
    fields = dict(kv.split("=") for kv in last[2:].split())
    return float(fields["F1"]), float(fields["F2"]), int(fields["steps"])


def test_run_episode_uses_the_genomes_recorded_environment(tmp_path):
    path = genome_with_environment(tmp_path)
    g = evonav.Genome.load(path)
    f1, f2, steps = drive_result("--maze", TRAINING, "--start", "2", "--genome", path, "--steps", "150")
    e = evonav.run_episode(TRAINING, g, start=2)  # steps=None: the recorded 150
    assert (e.f1, e.f2, e.steps) == (f1, f2, steps)
    standard = evonav.run_episode(TRAINING, g, start=2, steps=150, robot=evonav.Robot())  # an evonav.Robot is a robot
    assert (standard.f1, standard.f2) != (e.f1, e.f2)  # the environment matters for this genome
    F = evonav.evaluate([g], TRAINING, starts=[2], learn=False)
    assert tuple(F[0]) == (e.f1, e.f2)
    env = evonav.MazeEnv(TRAINING, genome=g, start=2)
    assert env.max_steps == 150
    assert env.action_space["high"] == 6.0


def test_evaluate_refuses_genomes_of_different_environments(tmp_path):
    g = evonav.Genome.load(genome_with_environment(tmp_path))
    plain = evonav.Genome.random("ffnc", 3)
    with pytest.raises(ValueError, match=r"genomes\[1\] records another robot"):
        evonav.evaluate([g, plain], TRAINING)
    with pytest.raises(ValueError, match=r"genomes\[1\] records another robot"):
        evonav.evaluate([g, plain], TRAINING, robot=evonav.Robot())  # the readings still differ
    F = evonav.evaluate([plain, plain], TRAINING, steps=100, learn=False)
    assert F.shape == (2, 2)


def test_evaluate_over_several_mazes_aggregates_each_mazes_mean():
    a, b = evonav.Maze.load(TRAINING), evonav.Maze.load(TESTING)
    genomes = [evonav.Genome.random("ffnc", s) for s in range(5)]
    fa = evonav.evaluate(genomes, a, starts=[0], steps=100)
    fb = evonav.evaluate(genomes, b, starts=[0], steps=100)
    mean = evonav.evaluate(genomes, [a, b], starts=[0], steps=100)
    low = evonav.evaluate(genomes, [a, TESTING], starts=[0], steps=100, aggregate="min")
    assert mean.tobytes() == ((fa + fb) / 2).tobytes()
    assert low.tobytes() == np.minimum(fa, fb).tobytes()
    with pytest.raises(ValueError, match=r"aggregate 'max' is unknown \(allowed: mean, min\)"):
        evonav.evaluate(genomes, [a, b], aggregate="max")
    with pytest.raises(ValueError, match="non-empty list"):
        evonav.evaluate(genomes, [])


def test_evaluate_under_noise_is_a_function_of_its_seed():
    m = evonav.Maze.load(TRAINING)
    genomes = [evonav.Genome.random("ffnc", s) for s in range(4)]
    loud = evonav.Robot({"ir_noise_sd": 0.05, "wheel_noise_sd": 0.1})
    assert loud.spec["ir_noise_sd"] == 0.05
    one = evonav.evaluate(genomes, m, steps=100, robot=loud, seed=3, threads=1)
    two = evonav.evaluate(genomes, m, steps=100, robot=loud, seed=3, threads=2)
    assert one.tobytes() == two.tobytes()
    assert evonav.evaluate(genomes, m, steps=100, robot=loud, seed=4).tobytes() != one.tobytes()
    quiet = evonav.evaluate(genomes, m, steps=100)
    assert evonav.evaluate(genomes, m, steps=100, robot=evonav.Robot(), seed=9).tobytes() == quiet.tobytes()


def test_maze_env_reset_seed_picks_the_noise_stream_of_evaluate():
    loud = evonav.Robot({"ir_noise_sd": 0.05, "wheel_noise_sd": 0.05, "target_noise_sd": 0.05})
    g = evonav.Genome.random("ffnc", 11)
    env = evonav.MazeEnv(TRAINING, robot=loud, start=1, max_steps=120, reward="f2", genome=g)

    def episode(**reset):
        c = g.controller()
        obs, _ = env.reset(**reset)
        total, done, seen = 0.0, False, [obs.copy()]
        while not done:
            obs, reward, terminated, truncated, _ = env.step(c.act(obs)["wheels"])
            total += reward
            seen.append(obs.copy())
            done = terminated or truncated
        return total, np.array(seen)

    f2, first = episode(seed=5)
    scored = evonav.evaluate([g], TRAINING, starts=[1], steps=120, robot=loud, seed=5)
    assert f2 == pytest.approx(scored[0][1], rel=1e-12)
    again, same = episode(seed=5)  # the same seed, the same stream
    assert again == f2 and np.array_equal(first, same)
    _, later = episode()  # no seed: the next stream, not the same one
    assert not np.array_equal(later[:5], first[:5])
    other = evonav.evaluate([g], TRAINING, starts=[1], steps=120, robot=loud, seed=6)
    assert episode(seed=6)[0] == pytest.approx(other[0][1], rel=1e-12)
