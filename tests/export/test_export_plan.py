"""QGroundControl .plan: QGroundControl's loading rules, field by field."""

from __future__ import annotations

import json
import math
import re

import numpy as np
import pytest
from qgc_rules import plan_errors
from shapely.geometry import Polygon

from eaoa.export import MissionOptions, export_mission, mission_geodetic
from eaoa.geo import LocalProjection

VERTEX = MissionOptions(merge=False)


def _no_nan(token):
    raise AssertionError(f"non-JSON constant {token} in the .plan")


@pytest.fixture
def plan(tmp_path, path, scenario):
    out = tmp_path / "mission.plan"
    export_mission(path, scenario, "plan", out, options=VERTEX)
    return json.loads(out.read_text(encoding="utf-8"), parse_constant=_no_nan)


def test_plan_obeys_qgroundcontrol_loader_rules(plan):
    assert plan_errors(plan) == []


def test_rule_checker_catches_broken_plans(plan):
    bad = json.loads(json.dumps(plan))
    bad["mission"]["items"][1]["params"] = bad["mission"]["items"][1]["params"][:6]
    bad["mission"]["items"][2]["Altitude"] = "10"
    del bad["mission"]["firmwareType"]
    bad["geoFence"]["polygons"][0]["inclusion"] = 0
    errs = plan_errors(bad)
    assert any("params must hold 7" in e for e in errs)
    assert any("'Altitude'" in e for e in errs)
    assert any("firmwareType" in e for e in errs)
    assert any("'inclusion'" in e for e in errs)


def test_plan_header(plan, scenario):
    assert plan["fileType"] == "Plan" and plan["version"] == 1
    m = plan["mission"]
    assert m["version"] == 2
    assert m["firmwareType"] == 12 and m["vehicleType"] == 2
    assert m["cruiseSpeed"] == scenario.uav.speed == m["hoverSpeed"]
    assert m["plannedHomePosition"] == pytest.approx([43.7160, 10.4613, 7.2], abs=1e-9)
    assert plan["rallyPoints"] == {"points": [], "version": 2}


def test_plan_items_takeoff_waypoints_rtl(plan, path, scenario):
    items = plan["mission"]["items"]
    n = len(path)
    # takeoff, the speed flown, one waypoint per vertex (one speed: no other change), RTL
    assert len(items) == n + 3
    assert [it["command"] for it in items] == [22, 178] + [16] * n + [20]
    assert items[1]["params"][:3] == [1, scenario.uav.speed, -1]
    assert [it["doJumpId"] for it in items] == list(range(1, n + 4))
    assert all(it["type"] == "SimpleItem" and it["autoContinue"] is True for it in items)
    assert all(len(it["params"]) == 7 for it in items)
    lon, lat, alt_rel, _ = mission_geodetic(path, scenario)
    for it, la, lo, al in zip(items[2:-1], lat, lon, alt_rel, strict=True):
        assert it["frame"] == 3 and it["AltitudeMode"] == 1
        assert it["AMSLAltAboveTerrain"] is None
        p = it["params"]
        # p1 hold: 0, or a 1 s stop where no corner cut keeps the clearance; p2: the safe
        # acceptance radius (eaoa.export.corners); yaw: the heading of the next leg
        assert p[0] in (0, 1.0) and 0 < p[1] <= 2.0 and p[2] == 0 and 0 <= p[3] < 360
        assert p[4] == pytest.approx(la, abs=1e-9) and p[5] == pytest.approx(lo, abs=1e-9)
        assert p[6] == pytest.approx(al, abs=1e-3) == it["Altitude"]
    takeoff = items[0]
    assert takeoff["frame"] == 3
    assert takeoff["params"][4:6] == pytest.approx([43.7160, 10.4613], abs=1e-9)
    assert takeoff["Altitude"] == pytest.approx(path.points[0, 2], abs=1e-3)
    rtl = items[-1]
    assert rtl["params"] == [0] * 7 and "Altitude" not in rtl


def test_plan_geofence_is_the_area_and_the_no_fly_zone(plan, scenario):
    polys = plan["geoFence"]["polygons"]
    assert plan["geoFence"]["version"] == 2 and plan["geoFence"]["circles"] == []
    assert len(polys) == 1 + len(scenario.no_fly_zones) == 2
    proj = LocalProjection(scenario.projection_origin.lat, scenario.projection_origin.lon)
    area = polys[0]
    assert area["inclusion"] is True and area["version"] == 1
    latlon = np.array(area["polygon"])
    x, y = proj.to_local(latlon[:, 1], latlon[:, 0])
    assert Polygon(np.column_stack([x, y])).symmetric_difference(scenario.area).area < 1e-3 * (
        scenario.area.area
    )
    fence = polys[1]
    assert fence["inclusion"] is False and fence["version"] == 1
    latlon = np.array(fence["polygon"])
    assert not np.array_equal(latlon[0], latlon[-1])  # QGroundControl rings are open
    x, y = proj.to_local(latlon[:, 1], latlon[:, 0])
    back = Polygon(np.column_stack([x, y]))
    nfz = scenario.no_fly_zones[0]
    assert back.symmetric_difference(nfz).area < 1e-3 * nfz.area


def test_plan_has_no_nan_even_for_odd_values(tmp_path, scenario):
    from eaoa.path import Path

    p = Path.from_points([[0, 0, 0.0], [1e-7, -1e-7, 5e-5]])
    out = tmp_path / "tiny.plan"
    export_mission(p, scenario, "plan", out, options=MissionOptions(gimbal_pitch_deg=-90))
    text = out.read_text()
    assert "NaN" not in text and "Infinity" not in text
    assert "null" in text  # the PX4 gimbal's unset rates
    assert not re.search(r"\d[eE][+-]?\d", text)  # fixed notation, no exponents
    doc = json.loads(text, parse_constant=_no_nan)
    assert plan_errors(doc) == []
    assert all(
        math.isfinite(v) for it in doc["mission"]["items"] for v in it["params"] if v is not None
    )
