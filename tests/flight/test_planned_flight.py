"""The flight model on planned scenarios: `eaoa fly SCENARIO` flies the whole flight of SPEC §14,
`eaoa plan` shows its predicted time, energy and battery share, and a flight beyond the battery
is warned about (SPEC §13, §14)."""

from __future__ import annotations

import json
from importlib import resources

import numpy as np
import pytest
import yaml

from eaoa.flight.fly import fly_mission
from eaoa.flight.merge import merge_straight_runs
from eaoa.flight.mission import NAV_LAND, NAV_TAKEOFF, NAV_WAYPOINT, mission_from_flight
from eaoa.flight.trajectory import build_route
from eaoa.flight.vehicle import dump_vehicle, load_vehicle
from eaoa.flown.predict import planned_flight

from .flight_data import run

PREDICTED = {"vehicle", "payload_kg", "time_s", "energy_kj", "battery_pct", "phases", "sorties"}


def _scenario(tmp_path, **changes):
    text = resources.files("eaoa.scenario").joinpath("builtin/demo.yaml").read_text("utf-8")
    doc = yaml.safe_load(text)
    doc.update(changes)
    p = tmp_path / "s.yaml"
    p.write_text(yaml.safe_dump(doc))
    return str(p)


@pytest.fixture(scope="module")
def demo():
    from eaoa.pipeline import compare
    from eaoa.scenario.load import load_scenario

    sc = load_scenario("demo")
    return sc, compare(sc, ["eaoa"], with_coverage=False).outcomes["eaoa"]


def test_mission_of_the_whole_flight(demo):
    sc, outcome = demo
    pts = outcome.flight.path.merged().points
    m = mission_from_flight(pts, speed=sc.uav.speed)
    cmds = m.commands.tolist()
    assert cmds[0] == NAV_TAKEOFF and cmds[-1] == NAV_LAND
    wps = m.table[m.commands == NAV_WAYPOINT]
    home = pts[0]
    # every airborne vertex after the take-off's top, in order, relative to home
    np.testing.assert_allclose(wps[:, 4:7], pts[2:-1] - np.array([home[0], home[1], 0.0]), atol=1e-9)
    route = build_route(m, load_vehicle("iris-plus"))
    # the route flies exactly the planned polyline: the same vertices (the landing split in two)
    flown = route.points + np.array([home[0], home[1], 0.0])
    assert len(flown) >= len(pts)
    np.testing.assert_allclose(flown[: len(pts) - 1], pts[:-1], atol=1e-9)
    np.testing.assert_allclose(flown[-1], pts[-1], atol=1e-9)
    length = np.linalg.norm(np.diff(flown, axis=0), axis=1).sum()
    assert length == pytest.approx(outcome.flight.path.length_m, rel=1e-9)


def test_fly_scenario_is_the_whole_flight(capsys, demo):
    sc, outcome = demo
    code, out, err = run(capsys, "fly", "demo", "--method", "eaoa", "--vehicle", "iris-plus", "--json")
    assert code == 0, err
    doc = json.loads(out)
    flown = sum(leg["length_m"] for leg in doc["legs"])
    assert flown == pytest.approx(outcome.flight.path.length_m, rel=1e-9)
    # the same figures as the library's prediction of the planned flight
    rep = planned_flight(sc, outcome, "iris-plus")
    assert doc["time_s"] == pytest.approx(rep.time_s) and doc["energy_kj"] == pytest.approx(rep.energy_kj)
    # leg by leg the route of the planned flight (not the coverage path with an RTL, which
    # would climb to the vehicle's RTL altitude on a way nobody checked)
    route = rep.trajectory.route
    assert len(doc["legs"]) == len(route.points) - 1
    assert route.points[:, 2].max() == pytest.approx(outcome.flight.path.points[:, 2].max())


def test_plan_shows_the_vehicle_flight(capsys, tmp_path):
    code, out, err = run(capsys, "plan", "demo", "--method", "eaoa", "--method", "basic",
                         "--vehicle", "m100", "--payload", "0.5", "--json")
    assert code == 0, err
    doc = json.loads(out)
    v = load_vehicle("m100")
    for name, entry in doc["methods"].items():
        pf = entry["predicted_flight"]
        assert set(pf) == PREDICTED and pf["vehicle"] == "m100" and pf["payload_kg"] == 0.5
        assert pf["battery_pct"] == pytest.approx(100 * pf["energy_kj"] / v.usable_energy_kj)
        assert pf["time_s"] == pytest.approx(sum(p["time_s"] for p in pf["phases"].values()))
        # the SPEC §10/§14 keys keep their meaning beside it
        assert {"length_m", "time_s", "energy_kj", "flight"} <= set(entry)
        code, fly_out, _ = run(capsys, "fly", "demo", "--method", name, "--vehicle", "m100",
                               "--payload", "0.5", "--json")
        assert json.loads(fly_out)["energy_kj"] == pytest.approx(pf["energy_kj"])
    # --vehicle none: the key is there, empty
    code, out, _ = run(capsys, "plan", "demo", "--vehicle", "none", "--json")
    assert json.loads(out)["methods"]["eaoa"]["predicted_flight"] is None


def test_plan_uses_the_scenarios_vehicle(capsys, tmp_path):
    path = _scenario(tmp_path, energy={"model": "flight", "vehicle": "iris-plus", "payload": 0.2})
    code, out, err = run(capsys, "plan", path, "--json")
    assert code == 0, err
    pf = json.loads(out)["methods"]["eaoa"]["predicted_flight"]
    assert pf["vehicle"] == "iris-plus" and pf["payload_kg"] == 0.2
    code, out, _ = run(capsys, "plan", path, "--vehicle", "m100", "--json")  # the option wins
    assert json.loads(out)["methods"]["eaoa"]["predicted_flight"]["vehicle"] == "m100"


def test_plan_table_has_the_flight_columns(capsys):
    code, out, _ = run(capsys, "plan", "demo", "--vehicle", "m100")
    assert code == 0
    assert "fly [s]" in out and "batt" in out and "flown by m100" in out
    code, out, _ = run(capsys, "plan", "demo", "--vehicle", "none")
    assert "fly [s]" not in out


def test_plan_shows_the_flight_by_default(capsys):
    """Without --vehicle nor a flight energy model the table and the JSON show the default
    vehicle's whole flight (what the battery sees), the same as --vehicle iris-plus."""
    from eaoa.cli.cmd_plan import DEFAULT_VEHICLE

    code, out, _ = run(capsys, "plan", "demo")
    assert code == 0
    assert "fly [s]" in out and "fly [kJ]" in out and "batt" in out
    assert f"flown by {DEFAULT_VEHICLE}" in out
    code, out, _ = run(capsys, "plan", "demo", "--json")
    pf = json.loads(out)["methods"]["eaoa"]["predicted_flight"]
    code, out, _ = run(capsys, "plan", "demo", "--vehicle", DEFAULT_VEHICLE, "--json")
    assert pf == json.loads(out)["methods"]["eaoa"]["predicted_flight"]
    assert pf["vehicle"] == DEFAULT_VEHICLE and pf["energy_kj"] > 0


@pytest.mark.parametrize("case", ["unknown", "payload", "payload-without-vehicle"])
def test_plan_bad_vehicle_input(capsys, tmp_path, case):
    args = {"unknown": ["--vehicle", "phantom-4"], "payload": ["--vehicle", "m100", "--payload", "-1"],
            "payload-without-vehicle": ["--vehicle", "none", "--payload", "1"]}[case]
    out_dir = tmp_path / "out"
    code, out, err = run(capsys, "plan", "demo", "--out", str(out_dir), *args)
    assert code == 2
    assert err.startswith("eaoa: error:") and err.count("\n") == 1
    assert out == "" and not out_dir.exists()


def _long_hold_mission(tmp_path, hours: float) -> str:
    p = tmp_path / "long.waypoints"
    p.write_text(
        "QGC WPL 110\n"
        "0\t1\t0\t16\t0\t0\t0\t0\t43.7160\t10.4613\t7.2\t1\n"
        "1\t0\t3\t22\t0\t0\t0\t0\t43.7160\t10.4613\t10\t1\n"
        f"2\t0\t3\t16\t{hours * 3600:.0f}\t0\t0\t0\t43.7161\t10.4614\t10\t1\n"
        "3\t0\t3\t20\t0\t0\t0\t0\t0\t0\t0\t1\n"
    )
    return str(p)


def test_fly_warns_of_a_mission_beyond_the_battery(capsys, tmp_path):
    mission = _long_hold_mission(tmp_path, 84.0)
    code, out, err = run(capsys, "fly", mission, "--vehicle", "iris-plus", "--json")
    assert code == 0, err
    doc = json.loads(out)
    assert doc["time_s"] > 84 * 3600 and doc["battery_pct"] > 100
    battery = [w for w in doc["warnings"] if w.startswith("battery:")]
    assert len(battery) == 1 and "cannot be flown on one battery" in battery[0]
    code, out, _ = run(capsys, "fly", mission, "--vehicle", "iris-plus")
    assert code == 0 and "(84 h 00 min)" in out  # + take-off and RTL: 53 s with the refitted Iris+ limits
    (line,) = [ln for ln in out.splitlines() if "battery:" in ln]  # one line, not wrapped
    assert line.startswith("warning: battery:") and line.endswith("splits it)")
    # a short one is not warned about
    code, out, _ = run(capsys, "fly", _long_hold_mission(tmp_path, 0.0), "--vehicle", "iris-plus", "--json")
    assert not [w for w in json.loads(out)["warnings"] if w.startswith("battery:")]


def test_battery_reserve_warning():
    from eaoa.flight.fly import battery_warnings

    v = load_vehicle("iris-plus")
    usable = v.usable_energy_kj
    assert battery_warnings(0.5 * usable, v) == []
    if v.reserve_fraction > 0:
        (w,) = battery_warnings(usable * (1 - v.reserve_fraction / 2), v)
        assert "reserve" in w
    (w,) = battery_warnings(2 * usable, v)
    assert "cannot be flown on one battery" in w and "200 %" in w
    n = int(np.ceil(2 / (1 - v.reserve_fraction)))
    assert f"at least {n} sorties" in w


def test_plan_warns_of_a_flight_beyond_the_battery(capsys, tmp_path):
    doc = yaml.safe_load(dump_vehicle(load_vehicle("iris-plus")))
    doc["name"] = "tiny-battery"
    doc["parameters"]["battery_capacity"]["value"] = 2.0  # Wh: 7.2 kJ, less than the demo's flight
    prof = tmp_path / "tiny.yaml"
    prof.write_text(yaml.safe_dump(doc))
    code, out, err = run(capsys, "plan", "demo", "--vehicle", str(prof), "--json")
    assert code == 0, err
    entry = json.loads(out)["methods"]["eaoa"]
    assert entry["predicted_flight"]["battery_pct"] > 100
    assert any(w.startswith("battery:") for w in entry["warnings"])
    code, out, _ = run(capsys, "plan", "demo", "--vehicle", str(prof))
    assert code == 0 and "eaoa: battery: the flight needs" in out


def test_fly_mission_warning_is_one_line():
    from eaoa.flight.mission import mission_from_path

    pts = np.array([[0, 0, 10.0], [5000, 0, 10], [5000, 5000, 10], [0, 5000, 10]])
    rep = fly_mission(mission_from_path(np.vstack([pts] * 6)), "iris-plus")
    assert rep.battery_pct > 100
    assert all("\n" not in w for w in rep.warnings)


def test_scenario_without_origin_flies_its_coverage_path_and_says_so(capsys, tmp_path):
    text = resources.files("eaoa.scenario").joinpath("builtin/demo.yaml").read_text("utf-8")
    doc = yaml.safe_load(text)
    doc.pop("origin")
    p = tmp_path / "local.yaml"
    p.write_text(yaml.safe_dump(doc))
    code, out, err = run(capsys, "fly", str(p), "--vehicle", "iris-plus", "--json")
    assert code == 0, err
    fly = json.loads(out)
    assert any("no whole flight planned" in w for w in fly["warnings"])
    code, out, err = run(capsys, "plan", str(p), "--vehicle", "iris-plus", "--json")
    assert code == 0, err
    entry = json.loads(out)["methods"]["eaoa"]
    assert entry["flight"] is None and entry["predicted_flight"]["time_s"] > 0
    assert any("no whole flight planned" in w for w in entry["warnings"])


def test_over_real_ground_the_flight_follows_the_ground(capsys):
    """autzen-slope (terrain: a DTM): the vehicle flies the heights above the real ground, so
    its climbs are in the route and priced."""
    from eaoa.pipeline import compare
    from eaoa.scenario.load import load_scenario
    from eaoa.terrain.ground import follow_ground

    sc = load_scenario("autzen-slope")
    outcome = compare(sc, ["eaoa"], with_coverage=False).outcomes["eaoa"]
    rep = planned_flight(sc, outcome, "m100")
    merged = merge_straight_runs(outcome.flight.airborne)
    air = sc.ground.flown(merged)  # the waypoints flown
    route = rep.trajectory.route.points + np.array([*outcome.flight.home[:2], 0.0])
    assert route[:, 2].max() == pytest.approx(air.points[:, 2].max())
    planned, _ = follow_ground(merged.points, merged.kinds, sc.terrain)  # the plan's own heights
    assert np.max(air.points[:, 2] - planned[:, 2]) > 1.0  # climbs the slope above them
    flat = fly_mission(mission_from_flight(outcome.flight.path.merged().points, speed=sc.uav.speed), "m100")
    assert rep.energy_kj > flat.energy_kj
