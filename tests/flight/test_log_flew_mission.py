"""`eaoa fly --log` and `eaoa calibrate` only compare a log with the mission it flew (a Pisa
mission against a 1 s ArduPlane SITL log near Canberra reported "measured flight: 0.8 s"), and
give the prediction's errors in % for the whole flight and per phase."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from eaoa.flight.fly import fly_mission, log_mismatch
from eaoa.flight.logs import FlightLog, read_log
from eaoa.flight.mission import read_mission

from .flight_data import CMU, DATA, SHARED, needs_shared, run

PISA = Path(__file__).resolve().parents[1] / "data" / "egcpp" / "2017-10-18_normal29.mission.txt"
SITL = DATA / "arduplane-sitl-test.BIN"


def test_a_log_of_another_flight_is_refused(capsys, tmp_path):
    pic = tmp_path / "f.png"
    code, out, err = run(capsys, "fly", str(PISA), "--vehicle", "iris-plus", "--log", str(SITL),
                         "--picture", str(pic))
    assert code == 2 and out == "" and not pic.exists()
    assert err.startswith("eaoa: error:") and err.count("\n") == 1
    assert "did not fly" in err and "km from the mission's home" in err


def test_the_log_of_the_mission_is_accepted_and_a_shifted_mission_is_not(tmp_path):
    log = read_log(CMU / "logs" / "98.csv")
    mission = read_mission(CMU / "missions" / "98.waypoints")
    assert log_mismatch(mission, log) is None
    # the same mission with one corner moved 100 m east: the log never passed there
    rows = (CMU / "missions" / "98.waypoints").read_text().splitlines()
    corner = next(i for i, r in enumerate(rows[2:], start=2) if r.split("\t")[3] == "16")
    cols = rows[corner].split("\t")
    cols[9] = f"{float(cols[9]) + 100 / (111_320 * np.cos(np.radians(float(cols[8])))):.8f}"
    rows[corner] = "\t".join(cols)
    shifted = tmp_path / "shifted.waypoints"
    shifted.write_text("\n".join(rows) + "\n")
    why = log_mismatch(read_mission(shifted), log)
    assert why is not None and "misses 1 of its" in why and f"item {cols[0]} by" in why


def test_without_positions_the_duration_must_fit():
    mission = read_mission(CMU / "missions" / "12.waypoints")
    rep = fly_mission(mission, "m100")
    t = np.linspace(0.0, 1.0, 11)
    short = FlightLog("short.log", "dataflash", t, np.full(11, 400.0), np.zeros(0), np.zeros(0),
                      np.zeros(0), np.zeros(0))
    why = log_mismatch(mission, short, rep)
    assert why is not None and "has no positions" in why
    t = np.linspace(0.0, rep.time_s, 200)  # a log as long as the flight predicted
    same = FlightLog("same.log", "dataflash", t, np.full(200, 400.0), np.zeros(0), np.zeros(0),
                     np.zeros(0), np.zeros(0))
    assert log_mismatch(mission, same, rep) is None


def test_errors_in_percent_whole_flight_and_per_phase(capsys):
    code, out, err = run(capsys, "fly", str(CMU / "missions" / "98.waypoints"), "--vehicle", "m100",
                         "--payload", "0.5", "--log", str(CMU / "logs" / "98.csv"), "--json")
    assert code == 0, err
    doc = json.loads(out)
    ms = doc["measured"]
    assert ms["energy_kj"] == pytest.approx(53.076, rel=1e-3)  # the data set's flight window
    assert ms["energy_error_pct"] == pytest.approx(100 * (doc["energy_kj"] - 53.076) / 53.076, abs=0.1)
    assert ms["time_error_pct"] == pytest.approx(100 * (doc["time_s"] - 91.3) / 91.3, abs=0.2)
    code, out, _ = run(capsys, "fly", str(CMU / "missions" / "98.waypoints"), "--vehicle", "m100",
                       "--payload", "0.5", "--log", str(CMU / "logs" / "98.csv"))
    assert f"energy {ms['energy_error_pct']:+.1f} %" in out


def test_calibrate_refuses_a_mission_the_log_did_not_fly(capsys, tmp_path):
    out = tmp_path / "v.yaml"
    code, stdout, err = run(capsys, "calibrate", str(CMU / "logs" / "12.csv"), "--mission", str(PISA),
                            "--vehicle", "m100", "--out", str(out))
    assert code == 2 and stdout == "" and err.count("\n") == 1 and "did not fly" in err
    assert not out.exists()


def test_calibrate_reports_the_phases_each_log_measures(capsys, tmp_path):
    code, stdout, err = run(capsys, "calibrate", str(CMU / "logs" / "12.csv"), str(CMU / "logs" / "98.csv"),
                            "--vehicle", "m100", "--out", str(tmp_path / "v.yaml"), "--json")
    assert code == 0, err
    doc = json.loads(stdout)
    for row in doc["fit"]:  # the CMU logs record no mission items: the whole flight only
        (ph,) = row["phases"].values()
        assert set(row["phases"]) == {"flight"}
        assert ph["energy_measured_kj"] == pytest.approx(row["energy_measured_kj"])
        assert ph["energy_error_pct"] == pytest.approx(row["energy_error_pct"])
    assert doc["fit_phases"]["flight"]["flights"] == 2


@needs_shared
def test_calibrate_per_phase_on_the_pisa_flights(capsys, tmp_path):
    logs = [str(SHARED / "egcpp-pisa" / f"2017-10-18_{n}.mat") for n in ("energy14", "normal29")]
    code, stdout, err = run(capsys, "calibrate", *logs, "--vehicle", "iris-plus",
                            "--out", str(tmp_path / "v.yaml"), "--json")
    assert code == 0, err
    doc = json.loads(stdout)
    for row in doc["fit"]:
        ph = row["phases"]
        assert set(ph) == {"takeoff", "mission", "return", "flight"}
        # the phases split the measured flight, lift-off to touch-down
        for key in ("time_measured_s", "energy_measured_kj", "time_s", "energy_kj"):
            parts = sum(ph[n][key] for n in ("takeoff", "mission", "return"))
            assert parts == pytest.approx(ph["flight"][key], rel=1e-6)
        assert ph["mission"]["energy_error_pct"] == pytest.approx(row["energy_error_pct"])
    s = doc["fit_phases"]["takeoff"]
    errs = [r["phases"]["takeoff"]["time_error_pct"] for r in doc["fit"]]
    assert (s["time_min_pct"], s["time_max_pct"]) == pytest.approx((min(errs), max(errs)))
