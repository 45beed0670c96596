"""evonav.imitate: a student fitted to a teacher by DAgger from Python, as `evonav imitate` fits it."""
import math
import os

import pytest

import evonav

SRC = os.environ.get("EVONAV_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SET = os.path.join(SRC, "mazes", "sets", "generalisation.json") + ":train"  # 20 mazes


def test_dagger_grows_the_data_and_returns_the_student():
    r = evonav.imitate("baseline:wall_follow", "ffnc", SET, params={"neurons": 4}, iterations=2, steps=120,
                       fitter="adam", epochs=3)
    rows = r["rows"]
    assert [row["iteration"] for row in rows] == [0, 1, 2]
    assert rows[0]["data"] < rows[1]["data"] < rows[2]["data"]
    for row in rows:
        assert 0.0 <= row["reach"] <= 1.0
        assert row["train_loss"] >= 0.0 and not math.isnan(row["held_out_loss"])  # mazes 4, 9, ... are held out
    assert 0.0 <= r["teacher_reach"] <= 1.0
    assert r["student"].kind == "ffnc"
    assert len(r["student"].genes) == evonav.gene_count("ffnc", {"params": {"neurons": 4}})


def test_a_fitter_that_does_not_suit_the_kind_is_a_value_error():
    with pytest.raises(ValueError, match="fits a cpnc only"):
        evonav.imitate("baseline:wall_follow", "ffnc", SET, fitter="rule")
    with pytest.raises(ValueError, match="unknown"):
        evonav.imitate("baseline:wall_follow", "nope", SET)
