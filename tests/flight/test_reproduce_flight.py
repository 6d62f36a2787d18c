"""`eaoa reproduce` beside the paper's linear figures: the same coverage paths under the
real-flight model (SPEC §13), per vehicle, and which method wins there."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from eaoa.cli.main import app
from eaoa.energy import get_model
from eaoa.flight.fly import fly_path
from eaoa.flight.vehicle import load_vehicle
from eaoa.paper.reproduce import FLIGHT_VEHICLES, flight_model_report

#: the keys of one scenario in `eaoa reproduce --json` before the flight model was added
SPEC_KEYS = {"scenario", "table", "baseline", "paper", "ours", "gain", "paper_gain", "decisions"}


@pytest.fixture(scope="module")
def paper1():
    from eaoa.pipeline import compare
    from eaoa.scenario.load import load_scenario

    return compare(load_scenario("paper-1"), ["basic", "eaoa"])


def test_flight_model_prices_the_same_paths(paper1):
    rep = flight_model_report(paper1, "basic")
    assert set(rep["vehicles"]) == set(FLIGHT_VEHICLES)
    speed = paper1.scenario.uav.speed
    for name, block in rep["vehicles"].items():
        v = load_vehicle(name)
        for m, row in block["ours"].items():
            path = paper1.outcomes[m].result.path
            tr = fly_path(path.merged().points, v, speed)
            assert row["time_s"] == pytest.approx(tr.time_s)
            assert row["energy_kj"] == pytest.approx(tr.energy_kj)
            # the scenario energy model `flight` charges the same path the same energy
            model = get_model("flight", {"vehicle": name})
            assert model.breakdown(path, speed, 30.0).total_kj == pytest.approx(row["energy_kj"])
            assert row["battery_pct"] == pytest.approx(100 * row["energy_kj"] / v.usable_energy_kj)
        ours = block["ours"]
        assert block["gain"]["energy_pct"] == pytest.approx(
            100 * (ours["basic"]["energy_kj"] - ours["eaoa"]["energy_kj"]) / ours["basic"]["energy_kj"])
        assert block["winner"]["energy"] == min(ours, key=lambda m: ours[m]["energy_kj"])
        assert block["winner"]["time"] == min(ours, key=lambda m: ours[m]["time_s"])
        assert rep["winner"][name] == block["winner"]
    linear = {m: o.metrics.energy_kj for m, o in paper1.outcomes.items()}
    assert rep["winner"]["scenario_model"]["energy"] == min(linear, key=linear.get)


def test_real_flight_is_not_the_linear_figure(paper1):
    """The vehicle caps the speed and brakes at corners: a real Iris+ flight of the path takes
    longer than τ at 8 m/s, and the linear model's energy is far from the flight model's."""
    rep = flight_model_report(paper1, "basic")
    for m, o in paper1.outcomes.items():
        iris = rep["vehicles"]["iris-plus"]["ours"][m]
        assert iris["time_s"] > o.metrics.time_s
        assert abs(iris["energy_kj"] - o.metrics.energy_kj) > 0.2 * o.metrics.energy_kj


def test_cli_json_keeps_its_keys_and_adds_the_flight_model():
    res = CliRunner().invoke(app, ["reproduce", "--scenario", "1", "--json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    rep = doc["scenario-1"]
    # every key kept; added since: the gains beside the baseline and the rows against the paper's
    assert set(rep) - {"baseline_proven_optimal"} == SPEC_KEYS | {"flight_model", "gain_vs",
                                                                  "vs_paper_pct"}
    fm = rep["flight_model"]
    assert set(fm) == {"path", "speed_m_s", "vehicles", "winner"}
    for block in fm["vehicles"].values():
        assert set(block) == {"ours", "gain", "winner"}
        assert set(block["ours"]) == {"basic-edge", "basic", "eaoa"}
        for row in block["ours"].values():
            assert set(row) == {"time_s", "energy_kj", "battery_pct"}


def test_cli_table_shows_the_flight_model():
    res = CliRunner().invoke(app, ["reproduce", "--scenario", "1"])
    assert res.exit_code == 0, res.output
    assert "under the flight model" in res.stdout and "iris-plus" in res.stdout
    assert "winner under the paper's model" in res.stdout
