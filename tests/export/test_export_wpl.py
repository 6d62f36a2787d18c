"""QGC WPL 110 .waypoints, read back by pymavlink's MAVWPLoader."""

from __future__ import annotations

import re

import pytest
from pymavlink import mavutil, mavwp

from eaoa.export import MissionOptions, export_mission, mission_geodetic

MAV = mavutil.mavlink


@pytest.fixture
def wpfile(tmp_path, path, scenario):
    out = tmp_path / "mission.waypoints"
    export_mission(path, scenario, "waypoints", out, options=MissionOptions(merge=False))
    return out


def test_pymavlink_reads_the_mission_back(wpfile, path, scenario):
    loader = mavwp.MAVWPLoader()
    n = len(path)
    assert loader.load(str(wpfile)) == n + 4
    wps = [loader.wp(i) for i in range(loader.count())]
    assert [w.seq for w in wps] == list(range(n + 4))
    assert [w.command for w in wps] == (
        [MAV.MAV_CMD_NAV_WAYPOINT, MAV.MAV_CMD_NAV_TAKEOFF, MAV.MAV_CMD_DO_CHANGE_SPEED]
        + [MAV.MAV_CMD_NAV_WAYPOINT] * n
        + [MAV.MAV_CMD_NAV_RETURN_TO_LAUNCH]
    )
    assert wps[2].param2 == pytest.approx(8.0)
    assert [w.current for w in wps] == [1] + [0] * (n + 3)
    assert all(w.autocontinue == 1 for w in wps)
    home = wps[0]
    assert home.frame == MAV.MAV_FRAME_GLOBAL
    assert (home.x, home.y) == pytest.approx((43.7160, 10.4613), abs=1e-8)
    assert home.z == pytest.approx(7.2, abs=1e-3)  # AMSL
    assert wps[1].frame == MAV.MAV_FRAME_GLOBAL_RELATIVE_ALT
    assert wps[1].z == pytest.approx(path.points[0, 2], abs=1e-3)
    lon, lat, alt_rel, _ = mission_geodetic(path, scenario)
    for w, lo, la, al in zip(wps[3:-1], lon, lat, alt_rel, strict=True):
        assert w.frame == MAV.MAV_FRAME_GLOBAL_RELATIVE_ALT
        assert w.x == pytest.approx(la, abs=1e-8)
        assert w.y == pytest.approx(lo, abs=1e-8)
        assert w.z == pytest.approx(al, abs=1e-3)


def test_wpl_layout(wpfile, path):
    lines = wpfile.read_text().split("\n")
    assert lines[0] == "QGC WPL 110"  # QGroundControl splits this line on spaces
    assert lines[-1] == ""  # one newline at the end, no blank lines inside
    body = lines[1:-1]
    assert len(body) == len(path) + 4
    for i, line in enumerate(body):
        fields = line.split("\t")
        assert len(fields) == 12  # QGroundControl needs exactly 12 tab-separated fields
        assert fields[0] == str(i)
        for f in fields[8:10]:
            assert re.fullmatch(r"-?\d+\.\d{8,}", f), f  # >= 8 decimals, no exponent
