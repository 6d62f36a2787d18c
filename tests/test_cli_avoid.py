"""`eaoa avoid` (SPEC §10): JSON document, .npy / PNG / depth frames, one-line errors, exit 2."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import typer
from PIL import Image
from typer.testing import CliRunner

from eaoa.cli import cmd_avoid
from eaoa.errors import FrameError, UserInputError

EAOA = Path(sys.executable).with_name("eaoa")
BASE = ["--width", "16.56", "--height", "15", "--cell", "0.69", "0.375", "--drone", "8.28", "10.5"]
KEYS = {"blocked", "grid", "drone_cell", "solution_cell", "position", "offset", "found"}


def _app() -> typer.Typer:
    app = typer.Typer()
    cmd_avoid.register(app)

    @app.callback()
    def _root() -> None:  # keeps "avoid" a subcommand, as in the real app
        pass

    return app


def _run(*args: str):
    return CliRunner().invoke(_app(), ["avoid", *args], env={"COLUMNS": "200"})


def _pixels(sub: np.ndarray) -> np.ndarray:
    """An image of the 80 × 48 sub-cell array at 6 × 10 pixels per sub-cell (480 × 480)."""
    return np.repeat(np.repeat(sub, 6, axis=0), 10, axis=1)


def _building() -> np.ndarray:  # the paper's Figure 16 layout (see tests/avoidance)
    sub = np.ones((80, 48))
    sub[:, :8] = 0.0
    sub[:, 8] = 0.4314
    return _pixels(sub)


def _signboard() -> np.ndarray:  # Figure 12: free rows above a board filling the rest
    sub = np.ones((80, 48))
    sub[:8] = 0.0
    sub[8] = 61 / 255  # 0.2392
    return _pixels(sub)


def test_npy_building_moves_sideways(tmp_path):
    f = tmp_path / "building.npy"
    np.save(f, _building())
    res = _run(str(f), *BASE, "--json")
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert set(doc) == KEYS
    assert doc["blocked"] is True and doc["found"] is True
    assert (
        doc["grid"] == [40, 24]
        and doc["drone_cell"] == [12, 12]
        and doc["solution_cell"] == [12, 3]
    )
    assert doc["position"]["lateral"] == pytest.approx(3.5 * 0.69)
    assert doc["position"]["altitude"] == pytest.approx(15 - 12.5 * 0.375)
    assert doc["offset"]["lateral"] == pytest.approx(3.5 * 0.69 - 8.28)
    assert doc["offset"]["vertical"] == pytest.approx(-0.1875)


def test_png_signboard_climbs_over_and_optimal_agrees(tmp_path):
    f = tmp_path / "board.png"
    Image.fromarray(np.round(_signboard() * 255).astype(np.uint8), mode="L").save(f)
    for strategy in ("paper", "optimal"):
        res = _run(str(f), *BASE, "--strategy", strategy, "--json")
        assert res.exit_code == 0, res.output
        doc = json.loads(res.stdout)
        assert doc["solution_cell"] == [3, 12]
        assert doc["position"]["altitude"] == pytest.approx(15 - 3.5 * 0.375)
        assert doc["offset"]["vertical"] > 3.0


def test_free_drone_cell_keeps_its_position(tmp_path):
    f = tmp_path / "free.npy"
    np.save(f, np.zeros((48, 64), dtype=bool))
    doc = json.loads(_run(str(f), *BASE, "--json").stdout)
    assert doc["blocked"] is False and doc["found"] is True
    assert doc["solution_cell"] == doc["drone_cell"] == [12, 12]
    assert doc["position"] == {"lateral": 8.28, "altitude": 10.5}
    assert doc["offset"] == {"lateral": 0.0, "vertical": 0.0}


def test_fully_blocked_frame_is_not_found(tmp_path):
    f = tmp_path / "wall.npy"
    np.save(f, np.ones((48, 64)))
    doc = json.loads(_run(str(f), *BASE, "--json").stdout)
    assert doc["blocked"] is True and doc["found"] is False
    assert doc["solution_cell"] is None and doc["position"] is None and doc["offset"] is None


def test_depth_image_threshold(tmp_path):
    # Depth 5 m (near: occupied) on the building's columns, 50 m elsewhere; threshold 20 m.
    depth = np.where(_building() > 0, 5.0, 50.0)
    f = tmp_path / "depth.npy"
    np.save(f, depth)
    doc = json.loads(_run(str(f), *BASE, "--depth-threshold", "20", "--json").stdout)
    assert doc["solution_cell"] == [12, 3]


def test_plain_summary_draws_m_and_s(tmp_path):
    f = tmp_path / "building.npy"
    np.save(f, _building())
    res = _run(str(f), *BASE)
    assert res.exit_code == 0
    assert "blocked: move to cell (12, 3)" in res.stdout
    grid = [
        line for line in res.stdout.splitlines() if len(line) == 24 and set(line) <= set(".:#MS")
    ]
    assert len(grid) == 40 and grid[12][12] == "M" and grid[12][3] == "S" and grid[0][:4] == "...."


@pytest.mark.parametrize(
    ("setup", "args", "error", "match"),
    [
        ("missing", BASE, FrameError, "not found"),
        ("garbage", BASE, FrameError, "cannot read"),
        ("cube", BASE, FrameError, "2-D"),
        ("range", BASE, FrameError, r"\[0, 1\]"),
        ("ok", ["--width", "0", *BASE[2:]], None, "Invalid value for '--width'"),
        ("ok", [*BASE[:4], "--cell", "-0.69", "0.375", *BASE[7:]], None,
         "Invalid value for '--cell'"),
        ("ok", [*BASE[:7], "--drone", "20", "10.5"], FrameError, "lateral"),
        ("ok", [*BASE[:7], "--drone", "8", "15.5"], FrameError, "altitude"),
        ("ok", [*BASE, "--strategy", "spiral"], UserInputError, "valid choices: paper, optimal"),
    ],
)
def test_bad_input_raises_a_user_error(tmp_path, setup, args, error, match):
    f = _bad_file(tmp_path, setup)
    res = _run(str(f), *args)
    assert res.exit_code != 0
    if error is None:  # a usage error of the option's callback: exit 2, the option named
        assert res.exit_code == 2 and match in res.output
        return
    assert isinstance(res.exception, error), res.output
    assert "\n" not in str(res.exception)
    with pytest.raises(error, match=match):
        raise res.exception


def _bad_file(tmp_path: Path, kind: str) -> Path:
    f = tmp_path / ("frame.png" if kind == "garbage" else "frame.npy")
    if kind == "garbage":
        f.write_bytes(b"not an image")
    elif kind == "cube":
        np.save(f, np.zeros((4, 4, 4)))
    elif kind == "range":
        np.save(f, np.full((8, 8), 2.0))
    elif kind == "ok":
        np.save(f, _building())
    return f


def _entry_point_works() -> bool:
    if not EAOA.exists():
        return False
    return subprocess.run([str(EAOA), "--help"], capture_output=True).returncode == 0


@pytest.mark.skipif(not _entry_point_works(), reason="the eaoa entry point does not start")
@pytest.mark.parametrize(
    ("setup", "args"),
    [
        ("missing", BASE),
        ("range", BASE),
        ("ok", [*BASE[:7], "--drone", "-1", "10.5"]),
        ("ok", [*BASE, "--strategy", "spiral"]),
        ("ok", ["--width", "16.56", "--height", "0", *BASE[4:]]),
    ],
)
def test_entry_point_exit_2_one_line(tmp_path, setup, args):
    f = _bad_file(tmp_path, setup)
    proc = subprocess.run([str(EAOA), "avoid", str(f), *args], capture_output=True, text=True)
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("eaoa: error:") and proc.stdout == ""


@pytest.mark.skipif(not _entry_point_works(), reason="the eaoa entry point does not start")
def test_entry_point_json(tmp_path):
    f = tmp_path / "building.npy"
    np.save(f, _building())
    proc = subprocess.run(
        [str(EAOA), "avoid", str(f), *BASE, "--json"], capture_output=True, text=True
    )
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["solution_cell"] == [12, 3]
