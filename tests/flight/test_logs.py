"""Log readers: CMU CSV, DataFlash (pymavlink), Mission Planner .mat, GPX, ULog; windows."""

from __future__ import annotations

import datetime as dt

import numpy as np
import pytest
import scipy.io

from eaoa.errors import UserInputError
from eaoa.flight.logs import read_log

from .flight_data import CMU, DATA, SHARED, needs_shared


@pytest.mark.parametrize(("flight", "kj", "s"), [("12", 46.396, 98.4), ("98", 53.076, 91.3)])
def test_cmu_flight_window_matches_the_data_set(flight, kj, s):
    log = read_log(CMU / "logs" / f"{flight}.csv")
    w = log.flight_window()
    assert w.time_s == pytest.approx(s, abs=0.01)
    assert w.energy_kj == pytest.approx(kj, rel=2e-4)
    assert len(log.x) == len(log.t_pos) > 100


def test_dataflash_bin_battery_gps_and_cmd():
    log = read_log(DATA / "arduplane-sitl-test.BIN")
    assert log.layout == "dataflash" and log.has_battery
    assert 10 < np.median(log.power / 1.0) < 30  # ~12.4 V · ~1.2 A
    assert len(log.events) == 12 and all(e[2] == 16 for e in log.events[:1])


def _mp_table(rows, labels):
    return np.asarray(rows, dtype=float), np.array(labels, dtype=object)


def test_mission_planner_mat_layout(tmp_path):
    t = np.arange(0, 100.0, 0.5)
    volt = np.full_like(t, 1200.0)  # centivolts, as these exports store them
    curr = np.where((t > 10) & (t < 90), 2000.0, 50.0)  # 20 A in flight, 0.5 A on the ground
    curr_rows = np.column_stack([np.arange(len(t)), t * 1000, volt, curr])
    gps_t = np.arange(0, 100.0, 1.0)
    lat = 43.7 + 1e-5 * gps_t
    gps_rows = np.column_stack([np.arange(len(gps_t)), np.full(len(gps_t), 3), gps_t * 1000, lat,
                                np.full(len(gps_t), 10.46), np.full(len(gps_t), 10.0), gps_t * 1000])
    cmd_rows = [[0, 11000, 4, 1, 22], [1, 20000, 4, 2, 16], [2, 30000, 4, 3, 16], [3, 70000, 4, 4, 20]]
    mat = {
        "CURR": curr_rows, "CURR_label": np.array(["LineNo", "TimeMS", "Volt", "Curr"], dtype=object),
        "GPS": gps_rows, "GPS_label": np.array(["LineNo", "Status", "TimeMS", "Lat", "Lng", "RelAlt", "T"], dtype=object),
        "CMD": np.asarray(cmd_rows, float), "CMD_label": np.array(["LineNo", "TimeMS", "CTot", "CNum", "CId"], dtype=object),
    }
    p = tmp_path / "f.mat"
    scipy.io.savemat(p, mat)
    log = read_log(p)
    assert log.layout == "mat"
    w = log.mission_window()  # first WP reached at 30 s (item 3 starts), last at 70 s
    assert (w.t0, w.t1) == (30.0, 70.0)
    assert w.energy_kj == pytest.approx(12.0 * 20.0 * 40.0 / 1000.0)
    fw = log.flight_window()
    assert fw.t0 == pytest.approx(10.5) and fw.t1 == pytest.approx(89.5)
    assert log.y[-1] == pytest.approx(99 * 1e-5 * 111195, rel=1e-3)


def test_gpx_has_no_battery(tmp_path):
    import gpxpy.gpx

    g = gpxpy.gpx.GPX()
    trk = gpxpy.gpx.GPXTrack()
    seg = gpxpy.gpx.GPXTrackSegment()
    t0 = dt.datetime(2017, 10, 18, 12, 0, tzinfo=dt.UTC)
    for k in range(20):
        seg.points.append(gpxpy.gpx.GPXTrackPoint(43.7 + k * 1e-5, 10.46, elevation=10,
                                                  time=t0 + dt.timedelta(seconds=k)))
    trk.segments.append(seg)
    g.tracks.append(trk)
    p = tmp_path / "t.gpx"
    p.write_text(g.to_xml())
    log = read_log(p)
    assert not log.has_battery and len(log.t_pos) == 20
    _, v = log.speed()
    assert np.median(v) == pytest.approx(1e-5 * 111195, rel=1e-2)
    with pytest.raises(UserInputError, match="no battery data"):
        log.flight_window()


def test_unknown_and_missing_logs(tmp_path):
    with pytest.raises(UserInputError, match="no such log"):
        read_log(tmp_path / "nope.bin")
    (tmp_path / "x.xyz").write_text("1")
    with pytest.raises(UserInputError, match="unknown log format"):
        read_log(tmp_path / "x.xyz")
    (tmp_path / "x.csv").write_text("a,b\n1,2\n")
    with pytest.raises(UserInputError, match="CMU CSV layout"):
        read_log(tmp_path / "x.csv")


@needs_shared
def test_ulog_sample():
    log = read_log(SHARED / "log-formats" / "px4-sample_log_small.ulg")
    assert log.layout == "ulog" and log.has_battery and len(log.t_pos) > 10
    assert np.all(log.power >= 0) and log.power.max() < 23.5 * 1.2  # ~23.4 V, 0–1 A on the bench


@needs_shared
def test_egcpp_mission_window_as_documented():
    log = read_log(SHARED / "egcpp-pisa" / "2017-10-18_energy14.mat")
    w = log.mission_window()
    assert w.time_s == pytest.approx(280, abs=2)  # README: about 280 s, about 63 kJ
    assert w.energy_kj == pytest.approx(63, abs=1.5)


@needs_shared
def test_arducopter_bin_centi_units():
    log = read_log(SHARED / "log-formats" / "arducopter-log171.bin")
    volts = log.power  # V·A: 14.9–16.5 V at 0.5–27 A per its README
    assert 0 < volts.min() and volts.max() < 16.6 * 27.5
