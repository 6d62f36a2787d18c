"""The walkthroughs in examples/ run headless and say what they claim."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def _load(name: str):
    spec = importlib.util.spec_from_file_location(name, EXAMPLES / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_frontal_decision_climbs_over_the_board(tmp_path, capsys):
    doc = _load("01_frontal_decision").main(str(tmp_path))
    assert doc["blocked"] and doc["found"]
    assert doc["drone_cell"] == [12, 12]
    assert doc["position"]["altitude"] - 0.375 / 2 >= 13.5  # the UAV cell clears the board
    assert (tmp_path / "signboard_frame.png").exists()
    assert "move to" in capsys.readouterr().out


def test_plan_compare_export(tmp_path):
    pytest.importorskip("pymavlink")
    from pymavlink import mavwp

    doc = _load("02_plan_compare_export").main(str(tmp_path))
    methods = doc["methods"]
    assert methods["eaoa"]["energy_kj"] < methods["basic"]["energy_kj"]
    assert methods["eaoa"]["coverage"] >= methods["discard"]["coverage"]
    loader = mavwp.MAVWPLoader()
    n = loader.load(str(tmp_path / "paper-1-eaoa.waypoints"))
    cmds = [loader.wp(i).command for i in range(n)]
    assert cmds[1] == 22 and cmds[-1] == 20  # home, takeoff, ..., RTL
    # straight runs merged: at most one waypoint per path vertex, at least the two ends
    assert 2 <= cmds[1:].count(16) <= methods["eaoa"]["waypoints"]
