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
    """Scenario 1 against the paper's cell-edge basic approach with the 2-D detour beside it,
    Scenario 2 against [31] on [31]'s own grid (SPEC §10)."""
    assert doc["scenario-1"]["baseline"] == "basic-edge"
    assert doc["scenario-1"]["scenario"] == "paper-1"
    assert set(doc["scenario-1"]["ours"]) == {"basic-edge", "basic", "eaoa"}
    assert doc["scenario-2"]["baseline"] == "egcpp"
    assert doc["scenario-2"]["scenario"] == "paper-2-grid31"
    assert set(doc["scenario-2"]["ours"]) == {"egcpp", "eaoa"}
    for rep in doc.values():
        # the paper's baseline column under the baseline's name (scripts read both by it)
        assert rep["baseline"] in rep["paper"] and rep["baseline"] in rep["ours"]
        for row in (*rep["ours"].values(), *rep["paper"].values()):
            assert KEYS <= set(row)
    # Table 1's column keeps its printed label too: the keys scripts read before stay
    assert doc["scenario-1"]["paper"]["basic"] == doc["scenario-1"]["paper"]["basic-edge"]


def test_basic_edge_rebuilds_table_1s_baseline(doc):
    """Table 1's basic approach detours at the cell's edge: `basic-edge` on paper-1 is its
    507.003 m within 0.3 % (the 2-D detour `basic` is 3 % shorter)."""
    rep = doc["scenario-1"]
    edge, table = rep["ours"]["basic-edge"], PAPER["scenario-1"].rows["basic-edge"]
    assert edge["length_m"] == pytest.approx(table.length_m, rel=0.003)
    assert rep["ours"]["basic"]["length_m"] < 0.98 * table.length_m
    # and the gains come near the paper's 13.20 % / 10.37 % (within 1 point)
    assert rep["gain"]["time_pct"] == pytest.approx(rep["paper_gain"]["time_pct"], abs=1.0)
    assert rep["gain"]["energy_pct"] == pytest.approx(rep["paper_gain"]["energy_pct"], abs=1.0)
    d = rep["vs_paper_pct"]["basic-edge"]
    assert d["length_m"] == pytest.approx(100 * (edge["length_m"] / table.length_m - 1), rel=1e-12)
    assert abs(d["length_m"]) < 0.3


def test_scenario_2_on_ref_31s_grid(doc):
    """On [31]'s grid EAOA's path is 1 061.5 m (±0.1 %): 2.7 % over the paper's 1 033.7 m, where
    the text's grid (`paper-2`) gives 1 237 m; the turns are Table 2's 1 260° exactly."""
    eaoa = doc["scenario-2"]["ours"]["eaoa"]
    assert eaoa["length_m"] == pytest.approx(1061.5, rel=1e-3)
    assert eaoa["length_m"] == pytest.approx(PAPER["scenario-2"].rows["eaoa"].length_m, rel=0.03)
    assert eaoa["turn_deg"] == pytest.approx(1260.0, abs=1e-6)


def test_gains_beside_the_baseline(doc):
    rep = doc["scenario-1"]
    assert set(rep["gain_vs"]) == {"basic"}
    base, eaoa = rep["ours"]["basic"], rep["ours"]["eaoa"]
    assert rep["gain_vs"]["basic"]["energy_pct"] == pytest.approx(
        100 * (base["energy_kj"] - eaoa["energy_kj"]) / base["energy_kj"], rel=1e-12)
    assert rep["gain_vs"]["basic"]["time_pct"] == pytest.approx(
        100 * (base["time_s"] - eaoa["time_s"]) / base["time_s"], rel=1e-12)
    assert doc["scenario-2"]["gain_vs"] == {}


def test_decisions_say_they_were_tuned_to_the_text(doc, monkeypatch):
    from eaoa.cli import common

    assert "tuned to the text" in doc["scenario-1"]["decisions"]["note"]
    monkeypatch.setattr(common.console, "width", 110)
    res = CliRunner().invoke(app, ["reproduce", "--scenario", "1"])
    assert res.exit_code == 0, res.output
    text = " ".join(res.stdout.split())
    assert "the decisions: tuned to the text" in text and "gain (ours vs basic)" in text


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
