"""What is priced is what is flown (SPEC §13, §14, §17): the figures ``eaoa plan`` prints for a
vehicle, those of ``eaoa fly SCENARIO``, the sorties JSON of ``eaoa export --vehicle`` and those
``eaoa fly`` reads back from every exported mission file it can read (``.waypoints``, ``.plan``)
agree within 1 %. The oracle is ``eaoa fly`` on the written file: it knows nothing of the plan,
only the file's items.

liechtenstein-farm: its eaoa flight has 444 path vertices; the M100 stops at every waypoint, so a
price of every vertex (0.2 kg: 910.5 kJ, 229 %, "at least 3 sorties") was more than twice what the
exported mission of 83 merged waypoints flies (375.4 kJ, 94 %, one battery). The iris-plus sorties
JSON said 162.2 and 76.4 kJ for files that fly 155.9 and 70.4 kJ."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from eaoa.cli.main import app

SCENARIO = "liechtenstein-farm"
FORMATS = ("waypoints", "plan")  # every export format `eaoa fly` reads


def cli(*args: str) -> str:
    res = CliRunner().invoke(app, list(args))
    assert res.exit_code == 0, res.output
    return res.stdout


def fly_json(target: str, vehicle: str, payload: float) -> dict:
    return json.loads(cli("fly", target, "--vehicle", vehicle, "--payload", f"{payload}",
                          "--json"))


def planned(vehicle: str, payload: float) -> dict:
    doc = json.loads(cli("plan", SCENARIO, "--method", "eaoa", "--vehicle", vehicle,
                         "--payload", f"{payload}", "--json"))
    return doc["methods"]["eaoa"]


def close(a: float, b: float) -> bool:
    return a == pytest.approx(b, rel=0.01)


def test_plan_fly_and_every_exported_file_price_the_same_flight(tmp_path):
    """M100 with 0.2 kg: the flight fits one battery; plan, fly SCENARIO and each file flown."""
    entry = planned("m100", 0.2)
    pf = entry["predicted_flight"]
    assert pf["sorties"] is None and pf["battery_pct"] < 100
    assert not any(w.startswith("battery:") for w in entry["warnings"])
    scen = fly_json(SCENARIO, "m100", 0.2)
    assert scen["energy_kj"] == pytest.approx(pf["energy_kj"], rel=1e-9)
    assert scen["time_s"] == pytest.approx(pf["time_s"], rel=1e-9)
    for fmt in FORMATS:
        out = tmp_path / f"m.{fmt}"
        cli("export", SCENARIO, "--format", fmt, "--out", str(out), "--quiet")
        flown = fly_json(str(out), "m100", 0.2)
        assert close(flown["energy_kj"], pf["energy_kj"]), (fmt, flown["energy_kj"], pf["energy_kj"])
        assert close(flown["time_s"], pf["time_s"]), (fmt, flown["time_s"], pf["time_s"])
        assert close(flown["battery_pct"], pf["battery_pct"])
        for name, ph in pf["phases"].items():
            assert flown["phases"][name]["energy_kj"] == pytest.approx(ph["energy_kj"], rel=0.01)
        # and the same mission in sorties: one, the same flight
        cli("export", SCENARIO, "--format", fmt, "--vehicle", "m100", "--payload-kg", "0.2",
            "--out", str(tmp_path / f"s.{fmt}"), "--quiet")
        summary = json.loads((tmp_path / "s-sorties.json").read_text())
        assert summary["vehicle"] == "m100" and summary["payload_kg"] == 0.2
        (only,) = summary["sorties"]
        assert close(only["energy_kj"], pf["energy_kj"]) and close(only["time_s"], pf["time_s"])


def test_a_flight_beyond_the_battery_is_split_as_plan_says(tmp_path):
    """An iris-plus with 60 % of its battery: the flight is beyond it (less the reserve). plan
    names the sorties export writes; each sortie file flown by `eaoa fly` needs what the sorties
    JSON and plan said, within the budget."""
    import yaml

    from eaoa.flight.vehicle import dump_vehicle, load_vehicle

    doc = yaml.safe_load(dump_vehicle(load_vehicle("iris-plus")))
    doc["parameters"]["battery_capacity"]["value"] *= 0.6
    small = tmp_path / "small-iris.yaml"
    small.write_text(yaml.safe_dump(doc))
    vehicle = str(small)
    v = load_vehicle(vehicle)
    entry = planned(vehicle, 0.0)
    pf = entry["predicted_flight"]
    assert pf["energy_kj"] > v.usable_energy_kj * (1.0 - v.reserve_fraction)
    assert len(pf["sorties"]) >= 2
    (warning,) = [w for w in entry["warnings"] if w.startswith("battery:")]
    assert f"flies it in {len(pf['sorties'])} sorties" in warning
    for fmt in FORMATS:
        out = tmp_path / f"m.{fmt}"
        cli("export", SCENARIO, "--format", fmt, "--vehicle", vehicle, "--out", str(out),
            "--quiet")
        summary = json.loads((tmp_path / "m-sorties.json").read_text())
        assert summary["vehicle"] == vehicle and summary["payload_kg"] == 0.0
        assert len(summary["sorties"]) == len(pf["sorties"])
        for s, p in zip(summary["sorties"], pf["sorties"], strict=True):
            assert s["coverage_vertices"] == p["coverage_vertices"]
            assert close(s["energy_kj"], p["energy_kj"]) and close(s["time_s"], p["time_s"])
            (name,) = s["files"]
            flown = fly_json(str(tmp_path / name), vehicle, 0.0)
            assert close(flown["energy_kj"], s["energy_kj"]), (fmt, name, flown["energy_kj"])
            assert close(flown["time_s"], s["time_s"]), (fmt, name, flown["time_s"])
            assert flown["energy_kj"] <= summary["budget_kj"] * 1.01
