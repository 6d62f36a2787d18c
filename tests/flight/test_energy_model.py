"""The ``flight`` energy model in scenarios: schema entry, metrics and the comparison."""

from __future__ import annotations

from importlib import resources

import numpy as np
import pytest
import yaml

from eaoa.energy import MODELS, get_model
from eaoa.errors import UserInputError
from eaoa.path import Path


def _scenario(tmp_path, energy):
    text = resources.files("eaoa.scenario").joinpath("builtin/demo.yaml").read_text("utf-8")
    doc = yaml.safe_load(text)
    doc["energy"] = energy
    p = tmp_path / "s.yaml"
    p.write_text(yaml.safe_dump(doc))
    return str(p)


def test_registered_and_by_kind_sums():
    assert "flight" in MODELS
    m = get_model("flight", {"vehicle": "m100", "payload": 0.5})
    pts = np.array([[0, 0, 10.0], [100, 0, 10], [100, 10, 10], [0, 10, 10]])
    b = m.breakdown(Path(pts, np.array([0, 1, 0])), 8.0, 30.0)
    assert b.total_kj == pytest.approx(sum(b.by_kind.values()))
    assert b.by_kind["sweep"] > b.by_kind["transition"] > 0 and b.by_kind["turn"] == 0.0
    light = get_model("flight", {"vehicle": "m100"}).breakdown(Path(pts, np.array([0, 1, 0])), 8.0, 30.0)
    assert b.total_kj > light.total_kj


def test_bad_params():
    with pytest.raises(UserInputError, match="unknown vehicle"):
        get_model("flight", {"vehicle": "nope"})
    with pytest.raises(UserInputError, match="payload"):
        get_model("flight", {"vehicle": "m100", "payload": -1})


def test_scenario_with_flight_energy(tmp_path):
    from eaoa.pipeline import compare
    from eaoa.scenario.load import load_scenario

    sc = load_scenario(_scenario(tmp_path, {"model": "flight", "vehicle": "iris-plus", "payload": 0.2}))
    assert sc.energy.model == "flight" and sc.energy.params == {"vehicle": "iris-plus", "payload": 0.2}
    out = compare(sc, ["basic"], with_coverage=False).outcomes["basic"]
    assert out.metrics.energy_model == "flight" and out.metrics.energy_kj > 0


def test_scenario_schema_refuses_a_numeric_vehicle(tmp_path):
    from eaoa.scenario.load import load_scenario

    with pytest.raises(UserInputError, match="vehicle"):
        load_scenario(_scenario(tmp_path, {"model": "flight", "vehicle": 3}))
    with pytest.raises(UserInputError, match="payload"):
        load_scenario(_scenario(tmp_path, {"model": "flight", "vehicle": "m100", "payload": "x"}))


def test_scenario_flight_summary(tmp_path):
    from eaoa.flown.predict import scenario_flight
    from eaoa.pipeline import compare
    from eaoa.scenario.load import load_scenario

    sc = load_scenario(_scenario(tmp_path, {"model": "flight", "vehicle": "m100", "payload": 0.5}))
    path = compare(sc, ["basic"], with_coverage=False).outcomes["basic"].result.path
    rep = scenario_flight(sc, path)
    assert rep is not None and rep.vehicle.name == "m100" and rep.payload_kg == 0.5
    assert rep.trajectory.phases["mission"][0] > 0
    assert 0 < rep.battery_pct < 100
    assert scenario_flight(load_scenario("demo"), path) is None  # linear scenario, no vehicle
    assert scenario_flight(load_scenario("demo"), path, vehicle="iris-plus") is not None
