"""`eaoa sweep` and the time-gain sweep behind it (the paper's Figures 19 and 23)."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest
from PIL import Image
from typer.testing import CliRunner

from eaoa.cli.main import app
from eaoa.paper.reproduce import PAPER
from eaoa.paper.sensitivity import FIGURES, RATES, SPEEDS, figure_points, time_gain_sweep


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


def test_the_papers_sampling_gives_its_figure_23_mean():
    """The text gives only the ranges; on v = 4, 6 … 14 m/s and ω = 10, 20 … 60 deg/s the
    paper's own Table 2 paths give the 15.95 % mean it quotes for Figure 23 (eleven steps a
    range would give 15.79 %)."""
    assert SPEEDS.tolist() == [4, 6, 8, 10, 12, 14] and RATES.tolist() == [10, 20, 30, 40, 50, 60]
    s = time_gain_sweep("x", "egcpp", (1033.702, 1260.0), (1075.5555, 2025.0))
    assert np.concatenate([s.gains_a, s.gains_b]).mean() == pytest.approx(15.95, abs=0.005)


@pytest.mark.parametrize("config", list(FIGURES))
def test_sweep_and_batch_sample_the_figures_alike(config):
    """`eaoa sweep` and the shipped batch configs draw the same figure: the same (v, ω) points
    in the same order, the same scene, the same baseline (the paper's, as `eaoa reproduce`)."""
    pytest.importorskip("distributed")
    from eaoa.batch.config import load_config
    from eaoa.paper.sensitivity import default_baseline

    cfg = load_config(config)
    s = time_gain_sweep("x", "b", (100.0, 300.0), (120.0, 500.0))
    assert cfg.parameters == figure_points()
    assert [(p["uav.speed"], p["uav.rotation_rate"]) for p in cfg.parameters] == [
        (v, w) for _, v, w, _ in s.rows()]
    spec = PAPER[FIGURES[config]]
    assert cfg.scenarios == [spec.builtin]
    assert default_baseline(spec.builtin) == spec.baseline
    assert set(cfg.methods) == set(spec.methods)


def test_default_baselines_are_the_papers():
    from eaoa.paper.sensitivity import default_baseline

    assert default_baseline("paper-1") == "basic-edge"
    assert default_baseline("paper-2") == default_baseline("paper-2-grid31") == "egcpp"
    assert default_baseline("demo") == "basic"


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
    assert doc["baseline"] == "basic-edge"  # Table 1's basic approach
    png, csv_file = tmp_path / "sweep-paper-1.png", tmp_path / "sweep-paper-1.csv"
    with Image.open(png) as im:
        assert im.size[0] > 400
    rows = list(csv.DictReader(csv_file.open()))
    assert len(rows) == 2 * len(SPEEDS)
    gains = [float(r["time_gain_pct"]) for r in rows if r["panel"] == "a"]
    assert gains == pytest.approx(doc["gain_a_pct"], rel=1e-6)
    assert all(g > 0 for g in gains)  # EAOA faster than basic-edge everywhere on paper-1
