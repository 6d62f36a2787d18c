"""`eaoa reproduce` (SPEC §10): the paper's rows exact, ours beside them, gains consistent."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from eaoa.cli.main import app
from eaoa.paper.reproduce import PAPER, paper_row_check, reproduce

KEYS = {"length_m", "turn_deg", "time_s", "energy_kj"}


@pytest.fixture(scope="module")
def doc():
    return reproduce("all")


@pytest.mark.parametrize("key", list(PAPER))
def test_paper_rows_are_quoted_exactly(doc, key):
    for method, row in PAPER[key].rows.items():
        assert doc[key]["paper"][method] == row.as_json()


@pytest.mark.parametrize("key", list(PAPER))
def test_paper_rows_obey_eq_11_and_12(key):
    """The printed τ and E follow from the printed T and ΣΦ (SPEC §7 tolerances)."""
    for row in PAPER[key].rows.values():
        tau, energy = paper_row_check(row)
        assert tau == pytest.approx(row.time_s, abs=1e-3)
        assert energy == pytest.approx(row.energy_kj, abs=5e-3)


@pytest.mark.parametrize("key", list(PAPER))
def test_eaoa_ahead_of_the_baseline(doc, key):
    rep = doc[key]
    base, eaoa = rep["ours"][rep["baseline"]], rep["ours"]["eaoa"]
    assert eaoa["energy_kj"] < base["energy_kj"]
    assert eaoa["time_s"] < base["time_s"]
    assert eaoa["coverage"] >= base["coverage"]
    assert rep["gain"]["energy_pct"] > 0 and rep["gain"]["time_pct"] > 0


@pytest.mark.parametrize("key", list(PAPER))
def test_gains_are_consistent_with_the_rows(doc, key):
    rep = doc[key]
    for who, gain in (("ours", "gain"), ("paper", "paper_gain")):
        base, eaoa = rep[who][rep["baseline"]], rep[who]["eaoa"]
        assert rep[gain]["energy_pct"] == pytest.approx(
            100 * (base["energy_kj"] - eaoa["energy_kj"]) / base["energy_kj"], rel=1e-12)
        assert rep[gain]["time_pct"] == pytest.approx(
            100 * (base["time_s"] - eaoa["time_s"]) / base["time_s"], rel=1e-12)
    # the paper's own gains as its text states them (Table 1: 13.20 % / 10.37 %; Table 2:
    # 15.22 % / 11.30 %)
    expected = {"scenario-1": (13.20, 10.37), "scenario-2": (15.22, 11.30)}[key]
    assert rep["paper_gain"]["time_pct"] == pytest.approx(expected[0], abs=0.01)
    assert rep["paper_gain"]["energy_pct"] == pytest.approx(expected[1], abs=0.01)


def test_scenario_comparisons_are_the_papers(doc):
    assert doc["scenario-1"]["baseline"] == "basic"
    assert doc["scenario-2"]["baseline"] == "egcpp"
    for rep in doc.values():
        assert set(rep["ours"]) == {rep["baseline"], "eaoa"}
        for row in (*rep["ours"].values(), *rep["paper"].values()):
            assert KEYS <= set(row)


def test_scenario_2_eaoa_covers_the_obstacle_cell(doc):
    rep = doc["scenario-2"]
    assert rep["ours"]["eaoa"]["uncovered_cells"] == 0
    assert rep["ours"]["egcpp"]["uncovered_cells"] > 0


def test_cli_json_matches_the_library(doc):
    res = CliRunner().invoke(app, ["reproduce", "--scenario", "1", "--json"])
    assert res.exit_code == 0, res.output
    out = json.loads(res.stdout)
    assert list(out) == ["scenario-1"]
    for method, row in doc["scenario-1"]["ours"].items():
        assert out["scenario-1"]["ours"][method] == pytest.approx(row)
    assert out["scenario-1"]["gain"] == pytest.approx(doc["scenario-1"]["gain"])


def test_cli_rejects_a_bad_scenario_number():
    res = CliRunner().invoke(app, ["reproduce", "--scenario", "3"])
    assert res.exit_code != 0
