"""`eaoa sweep` and the time-gain sweep behind it (the paper's Figures 19 and 23)."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest
from PIL import Image
from typer.testing import CliRunner

from eaoa.cli.main import app
from eaoa.paper.sensitivity import RATES, SPEEDS, time_gain_sweep


def _tau(T, phi, v, w):  # Eq. 11, written again here on purpose
    return T / v + phi / w


def test_grid_against_eq_11():
    s = time_gain_sweep("x", "basic", (486.514, 1107.0), (507.003, 1476.0))
    for i, v in enumerate(SPEEDS):
        for j, w in enumerate(RATES):
            tb, te = _tau(507.003, 1476.0, v, w), _tau(486.514, 1107.0, v, w)
            assert s.grid[i, j] == pytest.approx(100 * (tb - te) / tb, rel=1e-12)
    # the paper's own Table 1 point (8 m/s, 30 deg/s): 13.20 %
    i, j = int(np.flatnonzero(SPEEDS == 8)[0]), int(np.flatnonzero(RATES == 30)[0])
    assert s.grid[i, j] == pytest.approx(13.20, abs=0.01)


def test_panels_pair_speeds_and_rates_as_the_figures():
    s = time_gain_sweep("x", "basic", (100.0, 300.0), (120.0, 500.0))
    k = len(SPEEDS)
    assert np.allclose(s.gains_a, [s.grid[i, i] for i in range(k)])
    assert np.allclose(s.gains_b, [s.grid[i, k - 1 - i] for i in range(k)])
    assert [r[0] for r in s.rows()] == ["a"] * k + ["b"] * k


def test_cli_writes_png_and_csv(tmp_path):
    res = CliRunner().invoke(app, ["sweep", "paper-1", "--out", str(tmp_path), "--json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["baseline"] == "basic"
    png, csv_file = tmp_path / "sweep-paper-1.png", tmp_path / "sweep-paper-1.csv"
    with Image.open(png) as im:
        assert im.size[0] > 400
    rows = list(csv.DictReader(csv_file.open()))
    assert len(rows) == 2 * len(SPEEDS)
    gains = [float(r["time_gain_pct"]) for r in rows if r["panel"] == "a"]
    assert gains == pytest.approx(doc["gain_a_pct"], rel=1e-6)
    assert all(g > 0 for g in gains)  # EAOA faster than basic everywhere on paper-1
