"""`eaoa fly` and `eaoa calibrate` through the CLI: the JSON contract of SPEC §13, and user
mistakes (one line on stderr, exit code 2, nothing written)."""

from __future__ import annotations

import json

import pytest
import yaml

from eaoa.flight.vehicle import dump_vehicle, load_vehicle

from .flight_data import CMU, WPL_COMMA, run

TOP = {"time_s", "energy_kj", "battery_pct", "phases", "legs", "vehicle", "warnings"}


def test_fly_json_contract(capsys, tmp_path):
    p = tmp_path / "m.txt"
    p.write_text(WPL_COMMA)
    code, out, err = run(capsys, "fly", str(p), "--vehicle", "iris-plus", "--json")
    assert code == 0, err
    doc = json.loads(out)
    assert set(doc) == TOP
    assert set(doc["phases"]) == {"takeoff", "mission", "return"}
    for ph in doc["phases"].values():
        assert set(ph) == {"time_s", "energy_kj"} and ph["time_s"] > 0
    assert doc["time_s"] == pytest.approx(sum(ph["time_s"] for ph in doc["phases"].values()))
    assert doc["energy_kj"] == pytest.approx(sum(leg["energy_kj"] for leg in doc["legs"]))
    for leg in doc["legs"]:
        assert set(leg) == {"length_m", "time_s", "energy_kj", "v_max"}
    assert doc["vehicle"] == "iris-plus"
    assert 0 < doc["battery_pct"] < 100


def test_fly_payload_costs_battery(capsys):
    m = str(CMU / "missions" / "12.waypoints")
    _, a, _ = run(capsys, "fly", m, "--vehicle", "m100", "--json")
    _, b, _ = run(capsys, "fly", m, "--vehicle", "m100", "--payload", "1", "--json")
    a, b = json.loads(a), json.loads(b)
    assert b["energy_kj"] > a["energy_kj"] and b["time_s"] == pytest.approx(a["time_s"])


def test_fly_with_log_measured_beside_predicted(capsys, tmp_path):
    pic = tmp_path / "f.png"
    code, out, err = run(capsys, "fly", str(CMU / "missions" / "98.waypoints"), "--vehicle", "m100",
                         "--payload", "0.5", "--log", str(CMU / "logs" / "98.csv"), "--json",
                         "--picture", str(pic))
    assert code == 0, err
    doc = json.loads(out)
    assert doc["measured"]["energy_kj"] == pytest.approx(53.076, rel=1e-3)
    assert all("measured" in ph for ph in doc["phases"].values())
    assert pic.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    from PIL import Image

    with Image.open(pic) as im:
        assert im.size[0] > 500


def test_fly_table_output(capsys):
    code, out, _ = run(capsys, "fly", str(CMU / "missions" / "12.waypoints"), "--vehicle", "m100",
                       "--log", str(CMU / "logs" / "12.csv"))
    assert code == 0
    assert "phases" in out and "legs" in out and "measured flight" in out


def test_fly_scenario(capsys):
    code, out, err = run(capsys, "fly", "paper-1", "--method", "basic", "--vehicle", "iris-plus", "--json")
    assert code == 0, err
    doc = json.loads(out)
    assert doc["phases"]["mission"]["time_s"] > 0 and len(doc["legs"]) > 5


def _bad_profile(tmp_path, mutate):
    doc = yaml.safe_load(dump_vehicle(load_vehicle("m100")))
    mutate(doc)
    p = tmp_path / "v.yaml"
    p.write_text(yaml.safe_dump(doc))
    return str(p)


@pytest.mark.parametrize("case", ["unknown", "missing", "negative", "no-waypoints", "no-battery", "payload"])
def test_fly_bad_input(capsys, tmp_path, case):
    mission = str(CMU / "missions" / "12.waypoints")
    vehicle, extra = "m100", []
    if case == "unknown":
        vehicle = "phantom-4"
    elif case == "missing":
        vehicle = _bad_profile(tmp_path, lambda d: d["parameters"].pop("jerk"))
    elif case == "negative":
        vehicle = _bad_profile(tmp_path, lambda d: d["parameters"]["mass"].update(value=-2))
    elif case == "no-waypoints":
        p = tmp_path / "m.txt"
        p.write_text("QGC WPL 110\n1\t0\t3\t22\t0\t0\t0\t0\t40\t-79\t10\t1\n")
        mission = str(p)
    elif case == "no-battery":
        log = tmp_path / "n.csv"
        log.write_text("time,position_x,position_y,position_z\n0,-79,40,0\n1,-79,40,1\n")
        extra = ["--log", str(log)]
    elif case == "payload":
        extra = ["--payload", "-1"]
    pic = tmp_path / "out.png"
    code, out, err = run(capsys, "fly", mission, "--vehicle", vehicle, "--picture", str(pic), *extra)
    assert code == 2
    assert err.startswith("eaoa: error:") and err.count("\n") == 1
    assert out == "" and not pic.exists()


def test_calibrate_writes_a_loadable_profile(capsys, tmp_path):
    out = tmp_path / "fitted.yaml"
    code, stdout, err = run(capsys, "calibrate", str(CMU / "logs" / "12.csv"), str(CMU / "logs" / "98.csv"),
                            "--vehicle", "m100", "--out", str(out), "--json", "--folds", "1")
    assert code == 0, err
    doc = json.loads(stdout)
    assert [r["flight"] for r in doc["fit"]] == ["12", "98"]
    assert [r["flight"] for r in doc["cross_validation"]] == ["12", "98"]
    assert doc["fit"][1]["payload_kg"] == 0.5
    v = load_vehicle(str(out))
    assert "fitted on 2 flight(s)" in v.sources["induced_factor"]
    for r in doc["fit"]:
        assert abs(r["energy_error_pct"]) < 5 and abs(r["time_error_pct"]) < 5


@pytest.mark.parametrize("case", ["no-battery", "unknown-vehicle", "mission-count"])
def test_calibrate_bad_input(capsys, tmp_path, case):
    out = tmp_path / "v.yaml"
    logs = [str(CMU / "logs" / "12.csv")]
    extra = []
    vehicle = "m100"
    if case == "no-battery":
        p = tmp_path / "n.csv"
        p.write_text("time,position_x,position_y,position_z\n0,-79,40,0\n1,-79,40,1\n")
        logs = [str(p)]
        extra = ["--mission", str(CMU / "missions" / "12.waypoints")]
    elif case == "unknown-vehicle":
        vehicle = "nope"
    else:
        extra = ["--mission", "a.txt", "--mission", "b.txt"]
    code, stdout, err = run(capsys, "calibrate", *logs, "--vehicle", vehicle, "--out", str(out), *extra)
    assert code == 2 and err.count("\n") == 1 and stdout == ""
    assert not out.exists()


def test_calibrate_cv_group_holds_out_whole_conditions(capsys, tmp_path):
    out = tmp_path / "fitted.yaml"
    code, stdout, err = run(capsys, "calibrate", str(CMU / "logs" / "12.csv"), str(CMU / "logs" / "98.csv"),
                            "--vehicle", "m100", "--out", str(out), "--json", "--cv", "group")
    assert code == 0, err
    doc = json.loads(stdout)
    held = {(g["condition"], g["value"]): [r["flight"] for r in g["flights"]] for g in doc["grouped_validation"]}
    assert held[("payload", "0 kg")] == ["12"] and held[("payload", "0.5 kg")] == ["98"]
    assert "day" in doc["grouped_not_held_out"]


def test_calibrate_bad_cv(capsys, tmp_path):
    out = tmp_path / "v.yaml"
    code, _, err = run(capsys, "calibrate", str(CMU / "logs" / "12.csv"), "--vehicle", "m100",
                            "--out", str(out), "--cv", "days")
    assert code == 2 and err.count("\n") == 1 and "--cv" in err and not out.exists()
