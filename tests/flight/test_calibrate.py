"""Calibration: recovers known parameters from flights the model itself flew (an oracle), and
meets SPEC §13's targets on the real flights (when ../shared is present)."""

from __future__ import annotations

import csv
import math

import numpy as np
import pytest

from eaoa.errors import UserInputError
from eaoa.flight.calibrate import cross_validate, fit, load_case, residuals, summary
from eaoa.flight.fly import fly_mission
from eaoa.flight.mission import read_mission
from eaoa.flight.vehicle import load_vehicle

from .flight_data import CMU, SHARED, needs_shared


def _synthetic_log(path, mission_path, vehicle, payload, lat0, lon0):
    """A CMU-layout log of the flight the model predicts (22 V, 60 W on the ground 5 s each side)."""
    rep = fly_mission(read_mission(mission_path), vehicle, payload)
    s = rep.trajectory.samples(0.2)
    t = np.concatenate([[-5.0, -0.2], s["t"], s["t"][-1] + [0.2, 5.0]])
    p = np.concatenate([[60.0, 60.0], s["power"], [60.0, 60.0]])
    x = np.concatenate([[0, 0], s["x"], [s["x"][-1]] * 2])
    y = np.concatenate([[0, 0], s["y"], [s["y"][-1]] * 2])
    z = np.concatenate([[0, 0], s["z"], [0, 0]])
    r = 6_371_008.8
    lat = lat0 + np.degrees(y / r)
    lon = lon0 + np.degrees(x / (r * math.cos(math.radians(lat0))))
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["time", "battery_voltage", "battery_current", "position_x", "position_y", "position_z"])
        for row in zip(t + 10, np.full_like(t, 22.0), p / 22.0, lon, lat, z + 268.0, strict=True):
            w.writerow([f"{v:.9f}" for v in row])
    return rep


def test_fit_recovers_known_parameters(tmp_path):
    truth = load_vehicle("m100").with_params(accel=1.6, climb_speed=2.5, induced_factor=2.3)
    cases = []
    for k, (flight, payload) in enumerate((("12", 0.0), ("98", 0.5))):
        mpath = CMU / "missions" / f"{flight}.waypoints"
        m = read_mission(mpath)
        log = tmp_path / f"s{k}.csv"
        _synthetic_log(log, mpath, truth, payload, m.home_lat, m.home_lon)
        cases.append(load_case(str(log), str(mpath), payload))
    start = truth.with_params(accel=2.5, climb_speed=3.5, induced_factor=1.5)
    got = fit(cases, start, kinematics=("accel", "climb_speed"), power=("induced_factor",))
    assert got.accel == pytest.approx(1.6, rel=0.03)
    assert got.climb_speed == pytest.approx(2.5, rel=0.03)
    assert got.induced_factor == pytest.approx(2.3, rel=0.01)
    for r in residuals(cases, got):
        assert abs(r.energy_err) < 0.01 and abs(r.time_err) < 0.01
    assert "fitted on 2 flight(s)" in got.sources["induced_factor"]


def test_load_case_finds_mission_and_payload():
    c = load_case(str(CMU / "logs" / "98.csv"))
    assert c.payload_kg == 0.5 and c.window == "flight"
    assert c.measured.energy_kj == pytest.approx(53.076, rel=2e-4)
    assert 5 < c.climb_s < 15 and 10 < c.descent_s < 25


def test_builtin_m100_on_the_copied_flights():
    v = load_vehicle("m100")
    for r in residuals([load_case(str(CMU / "logs" / f"{n}.csv")) for n in ("12", "98")], v):
        # 98 is the worst time of the 56 flights (+5.1 %) since the kinematics follow the speed
        # series, not only the totals
        assert abs(r.energy_err) < 0.06 and abs(r.time_err) < 0.055


def test_log_without_battery(tmp_path):
    p = tmp_path / "n.csv"
    p.write_text("time,position_x,position_y,position_z\n0,-79,40,0\n1,-79,40,1\n")
    with pytest.raises(UserInputError, match="no battery data"):
        load_case(str(p), str(CMU / "missions" / "12.waypoints"))


def test_cross_validation_needs_two():
    with pytest.raises(UserInputError, match="at least 2"):
        cross_validate([load_case(str(CMU / "logs" / "12.csv"))], load_vehicle("m100"))


# ---------------------------------------------------------------- full data sets (SPEC §13)


def _iris_cases():
    return [load_case(str(SHARED / "egcpp-pisa" / f"2017-10-18_{n}.mat")) for n in ("energy14", "normal29")]


def _m100_cases():
    with (SHARED / "cmu-m100" / "flights.csv").open(newline="") as fh:
        ids = [r["flight"] for r in csv.DictReader(fh)]
    return [load_case(str(SHARED / "cmu-m100" / "logs" / f"{i}.csv")) for i in ids]


@needs_shared
def test_iris_mission_phase_within_5_percent():
    for r in residuals(_iris_cases(), load_vehicle("iris-plus")):
        assert r.window == "mission"
        assert abs(r.energy_err) <= 0.05 and abs(r.time_err) <= 0.05, r


@needs_shared
def test_iris_leave_one_out_within_5_percent():
    for r in cross_validate(_iris_cases(), load_vehicle("iris-plus")):
        assert abs(r.energy_err) <= 0.05 and abs(r.time_err) <= 0.05, r


@needs_shared
def test_m100_flight_window_targets():
    s = summary(residuals(_m100_cases(), load_vehicle("m100")))
    assert s["energy_median_pct"] <= 2.5 and s["energy_p90_pct"] <= 5.0, s
    assert s["time_median_pct"] <= 2.5 and s["time_p90_pct"] <= 5.0, s


@needs_shared
def test_m100_measured_windows_match_the_table():
    with (SHARED / "cmu-m100" / "flights.csv").open(newline="") as fh:
        table = {r["flight"]: r for r in csv.DictReader(fh)}
    for c in _m100_cases()[:12]:
        assert c.measured.energy_kj == pytest.approx(float(table[c.name]["energy_kj"]), rel=1e-3)
        assert c.measured.time_s == pytest.approx(float(table[c.name]["time_s"]), abs=0.05)
        assert c.payload_kg == pytest.approx(float(table[c.name]["payload_kg"]))


def test_one_payload_power_fit_reports_what_it_cannot_split(tmp_path):
    """One payload at three speeds: the logged power samples and energies pin the power where it
    was flown, but κ and P0 trade off against each other (both scale the hover power of one
    mass): the fit says P0 is not identified, and every 95 % interval covers the truth."""
    truth = load_vehicle("m100").with_params(induced_factor=1.7, profile_power=60.0, drag_area=0.15)
    cases = []
    for k, speed in enumerate((3.0, 5.0, 8.0)):
        text = (CMU / "missions" / "12.waypoints").read_text().replace("\t10.000000\t", f"\t{speed:.6f}\t")
        mpath = tmp_path / f"m{k}.waypoints"
        mpath.write_text(text)
        m = read_mission(mpath)
        log = tmp_path / f"s{k}.csv"
        _synthetic_log(log, mpath, truth, 0.0, m.home_lat, m.home_lon)
        cases.append(load_case(str(log), str(mpath), 0.0))
    from eaoa.flight.fit_power import sample_rows

    _, P = sample_rows(cases[1], truth)
    assert len(P) > 100 and np.all(P > 0)
    start = truth.with_params(induced_factor=2.5, profile_power=5.0, drag_area=0.05)
    names = ("induced_factor", "profile_power", "drag_area")
    got = fit(cases, start, kinematics=(), power=names)
    assert got.identified["induced_factor"] and got.identified["drag_area"]
    assert not got.identified["profile_power"]
    for k in names:
        lo, hi = got.intervals[k]
        assert lo <= getattr(truth, k) <= hi, (k, lo, hi)
    for r in residuals(cases, got):
        assert abs(r.energy_err) < 0.01


@needs_shared
def test_iris_same_path_at_10_mps_with_1_s_holds_takes_the_october_time():
    """Issue 20: a real mission over energy14's path at 10 m/s with a 1 s hold at every waypoint
    took within about 2 % of the October flight's time (the model of the time predicted +40 %,
    its commanded speeds capped at a fitted 4.7 m/s). Flown as commanded, with stops, waits and
    re-accelerations, the prediction stays within 5 %."""
    import dataclasses

    from eaoa.flight.calibrate import predict_case
    from eaoa.flight.mission import DO_CHANGE_SPEED, NAV_WAYPOINT

    case = _iris_cases()[0]
    t = case.mission.table.copy()
    t[t[:, 1] == DO_CHANGE_SPEED, 3] = 10.0
    t[t[:, 1] == NAV_WAYPOINT, 2] = 1.0
    held = dataclasses.replace(case, mission=dataclasses.replace(case.mission, table=t))
    r = predict_case(held, load_vehicle("iris-plus"))
    assert abs(r.time_s / case.measured.time_s - 1) <= 0.05, r


@needs_shared
@pytest.mark.parametrize("held", [0.0, 0.5])
def test_m100_held_out_payload_energy(held):
    """A whole payload held out: the power refitted on (every other of) the flights of the other
    payload — wake share β at its prior, the built-in kinematics — predicts the held-out
    payload's flight-window energies with |error| median ≤ 2.5 % and a mean bias within ±1.5 %
    (an isolated rotor's induced power, β = 0, is biased by ±2.4 %: it falls with air speed
    where the M100's hardly does)."""
    cases = _m100_cases()
    v = load_vehicle("m100")
    v = v.with_params(wake_share=v.priors["wake_share"])
    power = ("induced_factor", "profile_power", "drag_area", "climb_efficiency", "accel_factor",
             "descent_factor")
    train = [c for c in cases if c.payload_kg != held][::2]
    fitted = fit(train, v, kinematics=(), power=power)
    err = np.array([r.energy_err for r in residuals([c for c in cases if c.payload_kg == held], fitted)])
    assert np.median(np.abs(err)) <= 0.025, err
    assert abs(err.mean()) <= 0.015, err.mean()
