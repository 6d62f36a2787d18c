"""Wind: the logs' estimate, the air speed in the power model, and `eaoa fly --wind`."""

from __future__ import annotations

import json

import numpy as np
import pytest

from eaoa.flight.fly import fly_mission
from eaoa.flight.logs import mean_wind
from eaoa.flight.mission import mission_from_path, read_mission
from eaoa.flight.vehicle import load_vehicle

from .flight_data import run

M100 = load_vehicle("m100")


def _out_and_back(tmp_path):
    """A WPL mission: take-off to 20 m, 300 m east at 10 m/s, back, land."""
    p = tmp_path / "east.waypoints"
    p.write_text("QGC WPL 110\n"
                 "0\t1\t0\t16\t0\t0\t0\t0\t40.0\t-80.0\t0\t1\n"
                 "1\t0\t3\t22\t0\t0\t0\t0\t40.0\t-80.0\t20\t1\n"
                 "2\t0\t3\t178\t0\t10\t0\t0\t0\t0\t0\t1\n"
                 "3\t0\t3\t16\t0\t0\t0\t0\t40.0\t-79.99648\t20\t1\n"
                 "4\t0\t3\t16\t0\t0\t0\t0\t40.0\t-80.0\t20\t1\n"
                 "5\t0\t3\t21\t0\t0\t0\t0\t40.0\t-80.0\t0\t1\n")
    return str(p)


def test_an_ekf_that_does_not_estimate_wind_logs_none():
    assert mean_wind(np.zeros(50), np.zeros(50)) is None
    assert mean_wind([], []) is None
    assert mean_wind([1.0, 3.0], [-2.0, -2.0]) == pytest.approx((-2.0, 2.0))  # (east, north)


def test_head_and_tail_wind_cost_more_than_calm_at_speed(tmp_path):
    """Out and back at 10 m/s: the upwind leg's drag grows as the cube of the air speed, more
    than the downwind leg saves; a wind along the legs costs more than calm air, and the leg
    into the wind more than the one with it."""
    m = mission_from_path(np.array([[0.0, 0.0, 20.0], [300.0, 0.0, 20.0], [0.0, 0.0, 20.0]]),
                          speed=10.0)
    calm = fly_mission(m, M100)
    windy = fly_mission(m, M100, wind=(6.0, 0.0))  # blowing towards the east
    assert windy.time_s == pytest.approx(calm.time_s)  # the autopilot holds its ground speeds
    assert windy.energy_kj > calm.energy_kj
    e = windy.trajectory.energy_j
    legs = windy.trajectory.length > 250
    out, back = e[legs]  # east (with the wind), then west (into it)
    assert back > out


def test_fly_wind_option_blows_from_its_direction(capsys, tmp_path):
    mission = _out_and_back(tmp_path)
    _, calm, _ = run(capsys, "fly", mission, "--vehicle", "m100", "--json")
    code, west, err = run(capsys, "fly", mission, "--vehicle", "m100", "--wind", "6,270", "--json")
    assert code == 0, err
    doc = json.loads(west)
    assert doc["wind"] == {"speed_mps": 6.0, "from_deg": 270.0, "source": "--wind"}
    assert doc["energy_kj"] > json.loads(calm)["energy_kj"]
    direct = fly_mission(read_mission(mission),
                         M100, wind=(6.0, 0.0))  # from the west = blowing east
    assert doc["energy_kj"] == pytest.approx(direct.energy_kj)
    assert "time_s" in doc and "phases" in doc and "legs" in doc  # the SPEC keys stay


@pytest.mark.parametrize("bad", ["abc", "5", "5,270,1", "-1,90", "5,400", "nan,90", "inf,0", "17,0"])
def test_fly_wind_bad_values_one_line_exit_2(capsys, tmp_path, bad):
    code, out, err = run(capsys, "fly", _out_and_back(tmp_path), "--vehicle", "m100", "--wind", bad)
    assert code == 2
    assert err.startswith("eaoa: error: --wind") and err.count("\n") == 1, err
    assert out == ""


def test_power_samples_use_the_air_speed_where_the_log_has_wind():
    """The fit's logged power samples take their features at the air speed (the track's ground
    velocity less the log's wind)."""
    from dataclasses import dataclass

    from eaoa.flight.fit_power import sample_rows
    from eaoa.flight.logs import FlightLog, Window

    t = np.arange(0.0, 60.0, 0.2)
    x = 8.0 * t
    log = FlightLog("synthetic", "cmu", t, np.full_like(t, 500.0), t, x, np.zeros_like(t),
                    np.full_like(t, 30.0), ground_speed=np.full_like(t, 8.0), wind=(-4.0, 0.0))

    @dataclass
    class Case:
        log: FlightLog
        measured: Window
        payload_kg: float = 0.0

    case = Case(log, Window(0.0, 60.0, 60.0, 30.0))
    F, _ = sample_rows(case, M100)
    mid = F[len(F) // 2]
    assert mid[2] == pytest.approx(0.5 * M100.air_density * 12.0**3, rel=1e-6)  # drag at 12 m/s
    calm, _ = sample_rows(Case(FlightLog(**{**log.__dict__, "wind": None}), case.measured), M100)
    assert calm[len(calm) // 2][2] == pytest.approx(0.5 * M100.air_density * 8.0**3, rel=1e-6)
    assert np.isfinite(F).all()
