"""The batch's ``sim:`` tasks (SPEC §19's noise study): obstacles drawn on each scene's path,
every (scene, method, noise level) flown closed-loop, and the summary per noise level."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely import LineString, Point

from eaoa.batch.simtasks import draw_obstacles
from eaoa.cli.main import main

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "online"))
from scenes import scenario_file

CAMERA = "160x120,87,20,15"


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 2**32 - 1), st.integers(0, 4), st.integers(0, 3),
       st.floats(1.0, 8.0), st.floats(2.0, 40.0))
def test_the_obstacles_stand_on_the_path_and_movers_cross_it(seed, pops, movers, cell, altitude):
    path = np.array([[0.0, 0.0], [60.0, 0.0], [60.0, 6.0], [0.0, 6.0]])
    line = LineString(path)
    unknown, moving = draw_obstacles(path, altitude, cell, seed, (pops, pops), (movers, movers))
    assert len(unknown) == pops and len(moving) == movers
    assert (unknown, moving) == draw_obstacles(path, altitude, cell, seed, (pops, pops),
                                               (movers, movers))  # the scene's seed decides
    for o in unknown:
        assert line.distance(Point(o["x"], o["y"])) <= 0.25 * cell + 1e-3
        assert 0.3 - 1e-3 <= o["radius"] <= 1.0 + 1e-3
        assert o["base"] == 0.0 and o["top"] >= altitude + 1.0 - 1e-3  # it blocks the flight
    for o in moving:
        start, v = np.array([o["x"], o["y"]]), np.array(o["velocity"])
        assert 0.5 - 2e-3 <= np.hypot(*v) <= 1.5 + 2e-3
        # it starts 8 to 15 m to the side of the path point it heads for, at right angles
        ahead = start + np.outer(np.arange(8.0, 15.0 + 1e-9, 0.005), v / np.hypot(*v))
        assert min(line.distance(Point(q)) for q in ahead) <= 0.25 * cell + 5e-3


def _cli(capsys, *args):
    with pytest.raises(SystemExit) as ex:
        main(list(args))
    cap = capsys.readouterr()
    return ex.value.code, cap.out, cap.err


def test_a_sim_batch_flies_every_scene_at_every_noise_level(tmp_path, capsys):
    scenario_file(tmp_path, (), 40.0)
    cfg = tmp_path / "noise.yaml"
    cfg.write_text(yaml.safe_dump({
        "scenarios": ["line.yaml"], "methods": ["eaoa"],
        "sim": {"noise": [0.0, 0.002], "unknown": [1, 1], "moving": [1, 1], "camera": CAMERA}}))
    code, out, err = _cli(capsys, "batch", str(cfg), "--out", str(tmp_path / "o"), "--workers", "1")
    assert code == 0, err
    assert "closed-loop flights per depth noise" in out
    rows = pq.read_table(tmp_path / "o" / "results.parquet").to_pylist()
    assert [(r["method"], r["noise"]) for r in rows] == [("eaoa", 0.0), ("eaoa", 0.002)]
    assert all(r["error"] == "" and r["popups"] == 1 and r["movers"] == 1 for r in rows)
    assert all(r["collisions"] == 0 and r["completed"] and r["replans"] >= 1 for r in rows)
    summary = json.loads((tmp_path / "o" / "summary.json").read_text())
    levels = summary["sim"]["eaoa"]
    assert set(levels) == {"0", "0.002"}
    assert all(c["flights"] == 1 and c["collision_rate"] == 0.0 for c in levels.values())
    assert levels["0"]["extra_energy_pct"]["median"] == pytest.approx(rows[0]["extra_energy_pct"])
    assert summary["paired"] == {}  # flights at noise levels are not paired plans


@pytest.mark.parametrize(("sim", "methods", "needle"), [
    ({"noise": [0.0]}, ["basic"], "no frontal decision to fly online"),
    ({"noise": [-0.1]}, ["eaoa"], "sim.noise"),
    ({"noise": [0.0], "camera": "640x480"}, ["eaoa"], "sim.camera"),
    ({"unknown": [3, 1]}, ["eaoa"], "not a range"),
    ({"noize": [0.0]}, ["eaoa"], "did you mean 'noise'"),
])
def test_a_bad_sim_block_is_one_line_exit_2(tmp_path, capsys, sim, methods, needle):
    scenario_file(tmp_path, (), 40.0)
    cfg = tmp_path / "noise.yaml"
    cfg.write_text(yaml.safe_dump({"scenarios": ["line.yaml"], "methods": methods, "sim": sim}))
    code, _, err = _cli(capsys, "batch", str(cfg), "--out", str(tmp_path / "o"), "--workers", "1")
    assert code == 2, err
    assert len(err.strip().splitlines()) == 1 and needle in err, err
    assert not (tmp_path / "o").exists()


def test_sim_all_means_the_eaoa_family():
    """With ``sim:``, ``all`` is every method with a frontal decision — eaoa-energy flying the
    window of least energy on each frame."""
    from eaoa.batch.tasks import _sim_methods
    from eaoa.online.run import ONLINE_METHODS

    assert _sim_methods(["all"]) == list(ONLINE_METHODS) == ["eaoa", "eaoa-optimal", "eaoa-energy"]
    assert ONLINE_METHODS["eaoa-energy"] == ("optimal", "energy")
