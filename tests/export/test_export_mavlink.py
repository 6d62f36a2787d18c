"""The MAVLink missions (.plan and .waypoints): the speed flown, camera triggering, gimbal pitch per
firmware, the fences, yaw the same in both files, split missions — and the .plan read back by
MAVSDK's own QGroundControl plan importer (two MAVSDK instances on loopback: one the vehicle)."""

from __future__ import annotations

import itertools
import json
import math
import os
import socket

import numpy as np
import pytest
from export_fixtures import make_path, make_scenario
from pymavlink import mavutil, mavwp
from qgc_rules import plan_errors

from eaoa.errors import ExportError
from eaoa.export import MissionOptions, export_mission, mission_files, validate_options
from eaoa.export.survey import image_footprint, photo_plan
from eaoa.path import SegmentKind
from eaoa.scenario.types import GridSpec

MAV = mavutil.mavlink
DETOUR = int(SegmentKind.DETOUR)


def _plan(tmp_path, options, path=None, scenario=None, name="m.plan"):
    out = tmp_path / name
    export_mission(path or make_path(), scenario or make_scenario(), "plan", out, options=options)
    return json.loads(out.read_text())


def _wpl(tmp_path, options, name="m.waypoints"):
    out = tmp_path / name
    export_mission(make_path(), make_scenario(), "waypoints", out, options=options)
    loader = mavwp.MAVWPLoader()
    loader.load(str(out))
    return [loader.wp(i) for i in range(loader.count())]


def _speed_on_each_leg(items) -> list[float]:
    """Fly the item list: the DO_CHANGE_SPEED in effect on the leg leaving each waypoint."""
    speed, out = None, []
    for it in items:
        if it["command"] == MAV.MAV_CMD_DO_CHANGE_SPEED:
            speed = it["params"][1]
            if out:
                out[-1] = speed  # a change after waypoint i applies to the leg leaving it
        elif it["command"] == MAV.MAV_CMD_NAV_WAYPOINT:
            out.append(speed)
    return out


@pytest.mark.parametrize("merge", [False, True])
def test_do_change_speed_at_every_speed_change(tmp_path, merge):
    opts = MissionOptions(merge=merge, speeds={DETOUR: 3.0})
    doc = _plan(tmp_path, opts)
    assert plan_errors(doc) == []
    items = doc["mission"]["items"]
    flown = _speed_on_each_leg(items)
    from eaoa.export.merge import merge_straight_runs

    path = merge_straight_runs(make_path()) if merge else make_path()
    want = [3.0 if k == DETOUR else 8.0 for k in path.kinds]
    assert flown[:-1] == want
    changes = [it for it in items if it["command"] == MAV.MAV_CMD_DO_CHANGE_SPEED]
    assert len(changes) == 1 + int(np.count_nonzero(np.diff(want)))  # no redundant item
    assert all(c["params"][0] == 1 and c["params"][2] == -1 for c in changes)  # ground speed


def test_camera_trigger_distance_from_the_front_overlap(tmp_path):
    sc = make_scenario()
    doc = _plan(tmp_path, MissionOptions(front_overlap=0.75))
    trig = [it for it in doc["mission"]["items"] if it["command"] == 206]
    assert len(trig) == 2
    # the footprint by hand: r = H tan(31°), L = 2r/√(1+k²), d = L (1 − 0.75)
    r = 10.5 * math.tan(math.radians(31.0))
    length = 2 * r / math.sqrt(1 + 1.45**2)
    assert trig[0]["params"][0] == pytest.approx(length * 0.25, abs=1e-6)
    assert trig[0]["params"][2] == 1  # one photo at once
    assert trig[1]["params"][0] == 0  # off after the last waypoint
    cmds = [it["command"] for it in doc["mission"]["items"]]
    first_wp, last_wp = cmds.index(16), len(cmds) - 1 - cmds[::-1].index(16)
    assert cmds.index(206) == first_wp + 1 and cmds[last_wp + 1] == 206
    assert image_footprint(10.5, 62.0, 1.45)[1] == pytest.approx(length)
    plan = photo_plan(sc, 0.75)
    assert plan.side_overlap == pytest.approx(0.0, abs=0.01)  # the grid cell = the image


def test_side_overlap_the_grid_cannot_give_is_refused():
    sc = make_scenario()
    # the way to the overlap is the survey camera model (SPEC §17): lines (1 - S)·W apart
    with pytest.raises(ExportError, match=r"add survey: \{side_overlap: 0.6\} and a survey "
                       r"camera, camera: \{model: NAME\} \(zenmuse-p1-35, .*\d+\.\d\d m with"):
        photo_plan(sc, 0.7, 0.6)
    w, _ = image_footprint(10.5, 62.0, 1.45)
    dense = make_scenario(grid=GridSpec(cell_width=0.4 * w, cell_length=5.0))
    assert photo_plan(dense, 0.7, 0.6).side_overlap == pytest.approx(0.6)


@pytest.mark.parametrize(
    ("firmware", "autopilot", "command", "params"),
    [
        ("ardupilot", 3, 205, [-90, 0, 0, 0, 0, 0, 2]),
        ("px4", 12, 1000, [-90, 0, None, None, 0, 0, 0]),
    ],
)
def test_gimbal_pitch_as_each_firmware_supports_it(tmp_path, firmware, autopilot, command, params):
    doc = _plan(tmp_path, MissionOptions(firmware=firmware, gimbal_pitch_deg=-90))
    assert doc["mission"]["firmwareType"] == autopilot
    (g,) = [it for it in doc["mission"]["items"] if it["command"] in (205, 1000)]
    assert g["command"] == command and g["params"] == params
    assert plan_errors(doc) == []


def test_wpl_holds_the_plan_items_yaw_included(tmp_path):
    opts = MissionOptions(
        firmware="ardupilot", front_overlap=0.7, gimbal_pitch_deg=-80, hover_s=2.0,
        speeds={DETOUR: 4.0},
    )
    items = _plan(tmp_path, opts)["mission"]["items"]
    wps = _wpl(tmp_path, opts)
    assert len(wps) == len(items) + 1  # + home
    for it, w in zip(items, wps[1:], strict=True):
        assert w.command == it["command"] and w.frame == it["frame"]
        got = [w.param1, w.param2, w.param3, w.param4, w.x, w.y, w.z]
        want = [math.nan if v is None else v for v in it["params"]]
        np.testing.assert_allclose(got, want, atol=1e-6)
    yaws = [w.param4 for w in wps if w.command == 16]
    assert len(set(yaws)) > 2 and all(0 <= y < 360 for y in yaws)
    holds = [w.param1 for w in wps[1:] if w.command == 16]
    assert holds == [2.0] * len(holds)


def test_yaw_is_the_heading_of_the_next_leg(tmp_path):
    items = _plan(tmp_path, MissionOptions())["mission"]["items"]
    wps = [it["params"] for it in items if it["command"] == 16]
    from pyproj import Geod

    g = Geod(ellps="WGS84")
    for a, b in itertools.pairwise(wps):
        az, _, dist = g.inv(a[5], a[4], b[5], b[4])
        if dist > 1:
            assert abs((a[3] - az % 360 + 180) % 360 - 180) < 1e-3


def test_area_holes_become_exclusion_fences(tmp_path):
    from shapely.geometry import Polygon

    area = Polygon(
        [(-50, -57.5), (50, -57.5), (50, 57.5), (-50, 57.5)],
        [[(-20, -20), (-10, -20), (-10, -10), (-20, -10)]],
    )
    doc = _plan(tmp_path, MissionOptions(), scenario=make_scenario(area=area))
    flags = [p["inclusion"] for p in doc["geoFence"]["polygons"]]
    assert flags == [True, False, False]  # area, its hole, the no-fly zone


def test_split_mission_parts_share_their_resume_point(tmp_path):
    opts = MissionOptions(merge=False, max_waypoints=12)
    files = mission_files(make_path(), make_scenario(), "plan", tmp_path / "m.plan", options=opts)
    assert [f.name for f in files] == ["m-1.plan", "m-2.plan", "m-3.plan"]
    parts = []
    for text in files.values():
        doc = json.loads(text)
        assert plan_errors(doc) == []
        wp = [it["params"][4:7] for it in doc["mission"]["items"] if it["command"] == 16]
        assert len(wp) <= 12
        assert doc["mission"]["items"][0]["command"] == 22  # each takes off from home
        assert doc["mission"]["items"][-1]["command"] == 20  # and returns to launch
        parts.append(wp)
    for a, b in itertools.pairwise(parts):
        assert a[-1] == b[0]  # the resume point
    joined = parts[0] + [w for p in parts[1:] for w in p[1:]]
    assert len(joined) == len(make_path())


@pytest.mark.parametrize(
    ("options", "message"),
    [
        (MissionOptions(firmware="inav"), "choose one of ardupilot, px4"),
        (MissionOptions(max_waypoints=1), "cannot be met"),
        (MissionOptions(front_overlap=1.2), "fraction"),
        (MissionOptions(hover_s=-1), "--hover"),
    ],
)
def test_bad_options_are_refused_before_anything(tmp_path, options, message):
    with pytest.raises(ExportError, match=message):
        validate_options("plan", options)
    with pytest.raises(ExportError, match=message):
        export_mission(make_path(), make_scenario(), "plan", tmp_path / "m.plan", options=options)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    ("options", "message"),
    [
        (MissionOptions(hover_s=float("nan")), "--hover nan: must be a time >= 0 s"),
        (MissionOptions(speeds={int(SegmentKind.TRANSIT): 0.0}),
         "speed of transit legs 0.0: must be > 0 m/s"),
        (MissionOptions(altitude="agl"), "--altitude 'agl': choose one of relative, amsl, terrain"),
    ],
)
def test_a_value_no_format_writes_is_one_line_before_planning_and_in_the_writer(
        tmp_path, options, message):
    """`MissionOptions.check_values`: the same line before planning (`validate_options`) and
    from the writer a library caller reaches directly (`export_mission` → `geo_mission`)."""
    with pytest.raises(ExportError, match=message) as before:
        validate_options("plan", options)
    with pytest.raises(ExportError, match=message) as writer:
        export_mission(make_path(), make_scenario(), "plan", tmp_path / "m.plan", options=options)
    assert str(before.value) == str(writer.value)
    assert list(tmp_path.iterdir()) == []


# ------------------------------------------------------------------ MAVSDK's own importer


def _free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def mavsdk_mission_raw():
    """MAVSDK's MissionRaw plugin on a ground-station instance linked over UDP on loopback to a
    second instance that plays the vehicle (an autopilot component). Bounded waits."""
    mavsdk = pytest.importorskip("mavsdk")
    try:
        from mavsdk.component_type import ComponentType
        from mavsdk.mavsdk import Configuration, Mavsdk
        from mavsdk.plugins.mission_raw.mission_raw import MissionRaw
    except (ImportError, OSError) as exc:  # the native library cannot load here
        pytest.skip(f"mavsdk {getattr(mavsdk, '__version__', '?')} cannot run here: {exc}")
    port = _free_udp_port()
    vehicle = Mavsdk(Configuration.create_with_component_type(ComponentType.AUTOPILOT))
    gcs = Mavsdk(Configuration.create_with_component_type(ComponentType.GROUND_STATION))
    try:
        assert int(gcs.add_any_connection(f"udpin://127.0.0.1:{port}")) == 0
        assert int(vehicle.add_any_connection(f"udpout://127.0.0.1:{port}")) == 0
        vehicle.server_component()  # heartbeats as an autopilot
        system = gcs.first_autopilot(10.0)
        assert system is not None, "no vehicle heard on loopback within 10 s"
        yield MissionRaw(system)
    finally:
        gcs.destroy()
        vehicle.destroy()


@pytest.mark.parametrize("firmware", ["px4", "ardupilot"])
def test_mavsdk_imports_our_plan(tmp_path, mavsdk_mission_raw, firmware):
    opts = MissionOptions(firmware=firmware, front_overlap=0.7, gimbal_pitch_deg=-90,
                          hover_s=1.5, speeds={DETOUR: 4.0})
    out = tmp_path / "m.plan"
    export_mission(make_path(), make_scenario(), "plan", out, options=opts)
    doc = json.loads(out.read_text())
    data = mavsdk_mission_raw.import_qgroundcontrol_mission(os.fspath(out))
    items = doc["mission"]["items"]
    got = data.mission_items
    assert len(got) == len(items)
    for k, (it, m) in enumerate(zip(items, got, strict=True)):
        assert m.seq == k and m.command == it["command"] and m.frame == it["frame"]
        p = [math.nan if v is None else v for v in it["params"]]
        np.testing.assert_allclose([m.param1, m.param2, m.param3, m.param4], p[:4], atol=1e-5)
        if it["frame"] == 3:  # positional: lat/lon as degE7 integers, alt relative
            assert m.x == round(p[4] * 1e7) and m.y == round(p[5] * 1e7)
            assert m.z == pytest.approx(p[6], abs=1e-3)
    # the fence: area (inclusion) and the no-fly zone (exclusion), vertex by vertex
    fence = data.geofence_items
    polys = doc["geoFence"]["polygons"]
    assert len(fence) == sum(len(p["polygon"]) for p in polys)
    inc = [f for f in fence if f.command == MAV.MAV_CMD_NAV_FENCE_POLYGON_VERTEX_INCLUSION]
    exc = [f for f in fence if f.command == MAV.MAV_CMD_NAV_FENCE_POLYGON_VERTEX_EXCLUSION]
    assert len(inc) == len(polys[0]["polygon"]) and len(exc) == len(polys[1]["polygon"])
    assert all(f.param1 == len(polys[0]["polygon"]) for f in inc)
    lat, lon = polys[0]["polygon"][0]
    assert (inc[0].x, inc[0].y) == (round(lat * 1e7), round(lon * 1e7))


def test_a_mission_ending_over_home_lands_there(tmp_path):
    """The whole flight (SPEC §14) ends over home: NAV_LAND at home, not RTL (which would
    first climb to the RTL altitude); DJI lands on the spot."""
    from eaoa.path import Path

    pts = [[0, 0, 10.5], [30, 0, 10.5], [30, 40, 10.5], [0, 40, 10.5], [0, 0, 10.5]]
    flight = Path.from_points(pts, SegmentKind.TRANSITION)
    doc = _plan(tmp_path, MissionOptions(), path=flight)
    land = doc["mission"]["items"][-1]
    assert land["command"] == MAV.MAV_CMD_NAV_LAND and land["frame"] == 3
    assert land["params"][4:7] == pytest.approx([43.7160, 10.4613, 0.0], abs=1e-9)
    assert plan_errors(doc) == []
    out = tmp_path / "m.waypoints"
    export_mission(flight, make_scenario(), "waypoints", out)
    assert out.read_text().splitlines()[-1].split("\t")[3] == "21"
    from eaoa.export.common import geo_mission
    from eaoa.export.dji_wpml import wpml_documents

    docs = wpml_documents(geo_mission(flight, make_scenario()))
    assert b"<wpml:finishAction>autoLand</wpml:finishAction>" in docs["wpmz/waylines.wpml"]
    other = wpml_documents(geo_mission(make_path(), make_scenario()))
    assert b"<wpml:finishAction>goHome</wpml:finishAction>" in other["wpmz/waylines.wpml"]


def test_a_mission_over_the_autopilots_storage_is_split(tmp_path):
    """ArduPilot keeps about 700 items (eaoa.scenario.sanity.WAYPOINT_LIMITS): 900 waypoints
    go to two .plan files that each fit, the second resuming where the first stopped."""
    from eaoa.path import Path
    from eaoa.scenario.sanity import WAYPOINT_LIMITS

    pts = np.array([[i * 2.0 - 900, (i % 2) * 4.0, 10.5] for i in range(900)])  # all turns
    opts = MissionOptions(firmware="ardupilot", speeds={}, gimbal_pitch_deg=-90)
    files = mission_files(Path.from_points(pts), make_scenario(), "plan", tmp_path / "m.plan",
                          options=opts)
    assert [f.name for f in files] == ["m-1.plan", "m-2.plan"]
    cap = WAYPOINT_LIMITS["ardupilot"].max_items
    docs = [json.loads(t) for t in files.values()]
    assert all(len(d["mission"]["items"]) + 1 <= cap for d in docs)
    wps = [[it["params"][4:6] for it in d["mission"]["items"] if it["command"] == 16] for d in docs]
    assert wps[0][-1] == wps[1][0] and len(wps[0]) + len(wps[1]) - 1 == 900
    px4 = mission_files(Path.from_points(pts), make_scenario(), "plan", tmp_path / "p.plan")
    assert len(px4) == 1  # PX4 keeps 2000
