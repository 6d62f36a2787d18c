"""SPEC §14 sanity rules in the library: swapped coordinates over random fields worldwide, local
positions measured from home, waypoint limits."""

from __future__ import annotations

import json
import math
import tempfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from eaoa.errors import ScenarioError
from eaoa.geo import LocalProjection
from eaoa.scenario import parse_scenario
from eaoa.scenario.sanity import (
    MAX_ORIGIN_DISTANCE_M,
    WAYPOINT_LIMITS,
    far_or_swapped,
    farthest_distance_m,
    waypoint_warnings,
)

SETTINGS = settings(max_examples=40, deadline=None,
                    suppress_health_check=[HealthCheck.function_scoped_fixture])


def _field(lat: float, lon: float, w: float, h: float, turn: float) -> np.ndarray:
    """(5, 2) closed ring [lon, lat] of a w × h [m] rectangle turned by ``turn`` [deg], its
    first corner at (lon, lat)."""
    a = math.radians(turn)
    xy = np.array([[0, 0], [w, 0], [w, h], [0, h], [0, 0]], dtype=float)
    rot = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
    xy = xy @ rot.T
    lo, la = LocalProjection(lat, lon).to_lonlat(xy[:, 0], xy[:, 1])
    return np.column_stack([lo, la])


def _load(ring: np.ndarray, origin: dict | None, extra: dict | None = None):
    with tempfile.TemporaryDirectory() as d:
        (Path(d) / "field.geojson").write_text(json.dumps(
            {"type": "Polygon", "coordinates": [ring.tolist()]}))
        doc = {"area": {"file": "field.geojson"}, **(extra or {})}
        if origin is not None:
            doc["origin"] = origin
        return parse_scenario(doc, Path(d) / "s.yaml")


fields = st.tuples(
    st.floats(-80, 80),  # lat [deg]
    st.floats(-179, 179),  # lon [deg]
    st.floats(40, 2000),  # w [m]
    st.floats(40, 2000),  # h [m]
    st.floats(0, 180),  # turn [deg]
    st.floats(0, 5000),  # home distance from the first corner [m]
    st.floats(0, 360),  # home bearing [deg]
)


def _home(lat, lon, dist, bearing) -> dict:
    b = math.radians(bearing)
    hl, ha = LocalProjection(lat, lon).to_lonlat(dist * math.sin(b), dist * math.cos(b))
    return {"lat": float(ha), "lon": float(hl), "alt": 0.0}


@SETTINGS
@given(fields)
def test_a_field_in_the_right_order_loads_wherever_it_is(f):
    lat, lon, w, h, turn, dist, bearing = f
    sc = _load(_field(lat, lon, w, h, turn), _home(lat, lon, dist, bearing))
    assert sc.area.area == pytest.approx(w * h, rel=1e-3)
    assert sc.warnings == ()


@SETTINGS
@given(fields)
def test_a_swapped_field_is_refused_as_swapped_wherever_it_is(f):
    lat, lon, w, h, turn, dist, bearing = f
    # the two readings lie at least |lat - lon| degrees of latitude (111 km each) apart; closer
    # to the diagonal lat = lon the distance test cannot tell them apart (sanity's docstring)
    assume(abs(lat - lon) >= 1.0)
    ring = _field(lat, lon, w, h, turn)[:, ::-1]  # written [lat, lon]
    with pytest.raises(ScenarioError) as ei:
        _load(ring, _home(lat, lon, dist, bearing))
    msg = str(ei.value)
    assert "look swapped" in msg, msg
    if np.abs(ring[:, 1]).max() > 90:  # read as given, a "latitude" (a longitude) is impossible
        assert "is outside [-90, 90]; the coordinates look swapped" in msg
    else:
        # the origin could as well be the swapped one: both are named, both fixes given
        assert "origin or area.file: the coordinates of one look swapped: read as [lon, lat]" in msg


@SETTINGS
@given(fields)
def test_without_origin_only_impossible_latitudes_reveal_a_swap(f):
    lat, lon, w, h, turn, _, _ = f
    ring = _field(lat, lon, w, h, turn)[:, ::-1]
    if abs(lon) > 90:
        with pytest.raises(ScenarioError, match="look swapped"):
            _load(ring, None)
    else:  # both readings are real places: planned as given (documented)
        assert _load(ring, None).home is None


@SETTINGS
@given(fields, st.floats(60_000, 500_000))
def test_an_origin_far_from_the_field_is_refused_as_far(f, far):
    lat, lon, w, h, turn, _, bearing = f
    assume(abs(lat - lon) >= 6.0)  # the swapped reading is then far from both
    with pytest.raises(ScenarioError) as ei:
        _load(_field(lat, lon, w, h, turn), _home(lat, lon, far, bearing))
    assert "from origin, more than 50 km" in str(ei.value)
    assert "swapped" not in str(ei.value)


def test_far_or_swapped_brute_force_distances():
    lon, lat = np.array([10.0, 10.01, 10.01]), np.array([43.0, 43.0, 43.01])
    assert far_or_swapped(lon, lat, (10.0, 43.0), what="a", ref_name="o", order="[x]") is None
    kind, msg = far_or_swapped(lat, lon, (10.0, 43.0), what="a", ref_name="o", order="[x]")
    assert kind == "swapped" and "read the other way round 1.4 km" in msg
    kind, _ = far_or_swapped(lon, lat, (11.0, 43.0), what="a", ref_name="o", order="[x]")
    assert kind == "far"
    # the geodesic distance against a haversine oracle (0.5 % for the ellipsoid)
    d = farthest_distance_m(10.0, 43.0, lon, lat)
    p1, p2 = math.radians(43.0), math.radians(43.01)
    hav = 2 * 6_371_000 * math.asin(math.sqrt(
        math.sin((p2 - p1) / 2) ** 2
        + math.cos(p1) * math.cos(p2) * math.sin(math.radians(0.01) / 2) ** 2))
    assert d == pytest.approx(hav, rel=5e-3)
    assert MAX_ORIGIN_DISTANCE_M == 50_000


# --------------------------------------------------------------------------- from home


@settings(max_examples=30, deadline=None)
@given(st.floats(-3000, 3000), st.floats(-3000, 3000), st.floats(-180, 180),
       st.floats(-60, 60), st.floats(-170, 170))
def test_local_positions_are_measured_from_home_exactly(hx, hy, yaw, lat, lon):
    ring = _field(lat, lon, 400, 300, 0)
    c = LocalProjection(lat, lon)
    hlon, hlat = c.to_lonlat(200 + hx, 150 + hy)
    home = {"lat": float(hlat), "lon": float(hlon), "alt": 3.0}
    obstacles = [
        {"type": "box", "x": 20, "y": -30, "length": 12, "width": 6, "yaw": yaw, "top": 9},
        {"type": "plate", "x": -40, "y": 10, "width": 5, "yaw": yaw, "bottom": 3, "top": 6},
        {"type": "cylinder", "x": 100, "y": 50, "radius": 0.5, "top": 9},
    ]
    zone = [[0, 0], [10, 0], [10, 10]]
    sc = _load(ring, home, {"obstacles": obstacles, "no_fly_zones": [{"polygon": zone}]})
    frame = LocalProjection(sc.projection_origin.lat, sc.projection_origin.lon)
    at_home = LocalProjection(home["lat"], home["lon"])

    def from_home(xy):  # brute force: through lon/lat, point by point
        out = []
        for x, y in xy:
            lo, la = at_home.to_lonlat(x, y)
            out.append([float(v) for v in frame.to_local(lo, la)])
        return np.array(out)

    box, plate, cyl = sc.obstacles
    a = math.radians(yaw)
    u, v = np.array([math.cos(a), math.sin(a)]), np.array([-math.sin(a), math.cos(a)])
    corners = [np.array([20, -30]) + su * 6 * u + sv * 3 * v
               for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    np.testing.assert_allclose(np.array(box.footprint_xy), from_home(corners), atol=1e-6)
    np.testing.assert_allclose([cyl.x, cyl.y], from_home([[100, 50]])[0], atol=1e-6)
    np.testing.assert_allclose([plate.x, plate.y], from_home([[-40, 10]])[0], atol=1e-6)
    ahead = from_home([[-40, 10], [-40 + u[0], 10 + u[1]]])
    turned = math.degrees(math.atan2(*(ahead[1] - ahead[0])[::-1]))
    assert (plate.yaw - turned + 180) % 360 - 180 == pytest.approx(0, abs=1e-6)
    zone_xy = np.asarray(sc.no_fly_zones[0].exterior.coords)[:-1]
    for p in from_home(zone):
        assert np.min(np.hypot(*(zone_xy - p).T)) < 1e-6


def test_without_home_local_positions_are_from_the_centre_with_a_warning():
    sc = _load(_field(43.7, 10.4, 200, 100, 0), None,
               {"obstacles": [{"type": "cylinder", "x": 0, "y": 0, "radius": 1, "top": 5}]})
    assert (sc.obstacles[0].x, sc.obstacles[0].y) == (0, 0)
    (w,) = sc.warnings
    assert w.startswith("obstacles[0]: local x, y [m] in a lon/lat scenario without origin are "
                        "measured from the area's centre")


# --------------------------------------------------------------------------- waypoints


@pytest.mark.parametrize(("n", "named"), [
    (700, []), (701, ["ArduPilot"]), (2000, ["ArduPilot"]), (2001, ["ArduPilot", "PX4"]),
    (65535, ["ArduPilot", "PX4"]), (65536, ["ArduPilot", "PX4", "MAVLink"]),
    (336_000, ["ArduPilot", "PX4", "MAVLink"]),
])
def test_waypoint_warnings_name_each_limit_passed(n, named):
    ws = waypoint_warnings(n)
    if not named:
        assert ws == ()
        return
    (w,) = ws
    assert w.startswith(f"{n:,}".replace(",", " ") + " waypoints are more than")
    for target in ("ArduPilot", "PX4", "MAVLink"):
        assert (target in w) == (target in named), (target, w)


def test_waypoint_limits_per_target_and_their_sources():
    assert waypoint_warnings(99, ["litchi"]) == ()
    assert "Litchi" in waypoint_warnings(100, ["litchi"])[0]
    assert waypoint_warnings(65536, ["dji-wpml"]) == ()
    for lim in WAYPOINT_LIMITS.values():
        assert lim.max_items > 0 and len(lim.source) > 20


def test_a_local_grid_anchor_is_measured_from_home_too():
    lat, lon = 43.7, 10.4
    c = LocalProjection(lat, lon)
    hlon, hlat = c.to_lonlat(150, 40)
    home = {"lat": float(hlat), "lon": float(hlon), "alt": 0.0}
    sc = _load(_field(lat, lon, 300, 200, 0), home,
               {"grid": {"cell_width": 15, "cell_length": 12, "anchor": [0, 0]}})
    assert sc.grid.anchor == pytest.approx(sc.home_xy, abs=1e-6)
