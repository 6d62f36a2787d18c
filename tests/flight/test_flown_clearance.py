"""Flown clearance (SPEC §13): the trajectory the vehicle flies — pass-through corners cut
inside the polyline — keeps SPEC §8 as judged by the independent checker `eaoa.check`, and the
exported missions carry the acceptance radii and stops that make it so (read back by pymavlink,
flown by the trajectory model, checked again)."""

from __future__ import annotations

import csv
import io
import zipfile

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from lxml import etree

from eaoa.check import check_plan
from eaoa.export import MissionOptions, render_mission
from eaoa.flight.clearance import (
    DEFAULT_CORNER_RADIUS_M,
    MIN_CORNER_RADIUS_M,
    STOP_HOLD_S,
    radius_ladder,
    safe_corner_radii,
)
from eaoa.flight.mission import Mission, mission_from_flight
from eaoa.flight.trajectory import build_route, corner_arcs, flown_path
from eaoa.flight.vehicle import load_vehicle
from eaoa.geo import LocalProjection

SCENARIOS = ("demo", "paper-1", "liechtenstein-farm")
METHODS = ("eaoa", "basic", "flyover")
TOL = 1e-3  #: the files' rounding: lat/lon 1e-9 deg (0.1 mm), altitudes 1 mm [m]


@pytest.fixture(scope="module")
def planned():
    from eaoa.pipeline import compare
    from eaoa.scenario.load import load_scenario

    out = {}
    for name in SCENARIOS:
        sc = load_scenario(name)
        out[name] = (sc, compare(sc, list(METHODS), with_coverage=False))
    return out


def _flown(route, home_xy) -> np.ndarray:
    return flown_path(route) + np.array([home_xy[0], home_xy[1], 0.0])


def _checker(sc):
    from eaoa.planners.context import PlanContext

    return PlanContext.build(sc).checker


# ------------------------------------------------------------------ the geometry, brute force

def _disc_ok(centre, r):
    """segments_ok for a vertical cylinder of radius r at centre (x, y): brute force."""
    c = np.asarray(centre, dtype=float)

    def ok(p0, p1):
        a, b = p0[:, :2], p1[:, :2]
        d = b - a
        t = np.clip(np.einsum("ij,ij->i", c - a, d) / np.maximum(np.einsum("ij,ij->i", d, d), 1e-300), 0, 1)
        return np.linalg.norm(a + t[:, None] * d - c, axis=1) >= r

    return ok


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.floats(-30, 30), st.floats(-30, 30)), min_size=3, max_size=7),
       st.tuples(st.floats(-30, 30), st.floats(-30, 30)), st.floats(0.2, 3.0))
def test_safe_radii_are_the_largest_clear_ones(xy, centre, r):
    pts = np.array([[x, y, 10.0] for x, y in xy])
    ok = _disc_ok(centre, r)
    got = safe_corner_radii(pts, ok)
    assert got[0] == got[-1] == DEFAULT_CORNER_RADIUS_M
    ladder = radius_ladder()
    for k in range(1, len(pts) - 1):  # oracle: each vertex, each radius, one by one
        a, b, c = pts[k - 1], pts[k], pts[k + 1]
        u, w = b - a, c - b
        lu, lw = np.linalg.norm(u), np.linalg.norm(w)
        if lu < 1e-9 or lw < 1e-9 or np.dot(u, w) / (lu * lw) >= 1 - 1e-9:
            assert got[k] == DEFAULT_CORNER_RADIUS_M  # not a corner
            continue
        want = 0.0
        for rad in ladder:
            arc = corner_arcs(pts[k - 1:k + 2], rad)[0][0]
            if ok(arc[:-1], arc[1:]).all():
                want = rad
                break
        assert got[k] == want


def test_ladder():
    assert radius_ladder() == [2.0, 1.0, 0.5, 0.25]
    assert min(radius_ladder()) >= MIN_CORNER_RADIUS_M


# ------------------------------------------------------------------ planned flights, flown

@pytest.mark.parametrize("name", SCENARIOS)
def test_flown_trajectory_of_the_planned_flight_keeps_clearance(planned, name):
    """The whole flight flown by the Iris+ (pass-through corners, 2 m radius): as planned the
    cut corners break SPEC §8 on these scenarios; with the safe radii and stops they do not."""
    sc, comparison = planned[name]
    v = load_vehicle("iris-plus")
    checker = _checker(sc)
    naive_problems = 0
    for m, outcome in comparison.outcomes.items():
        pts = outcome.flight.path.merged().points
        home = outcome.flight.home[:2]
        assert check_plan(sc, pts, ground_ends=True) == [], m  # the polyline itself is clear
        naive = _flown(build_route(mission_from_flight(pts, speed=sc.uav.speed), v), home)
        naive_problems += len(check_plan(sc, naive, ground_ends=True))
        radius = safe_corner_radii(pts, checker.segments_ok)
        stop = radius <= 0
        mission = mission_from_flight(pts, speed=sc.uav.speed, hold_s=np.where(stop, STOP_HOLD_S, 0.0),
                                      radius_m=np.where(stop, MIN_CORNER_RADIUS_M, radius))
        flown = _flown(build_route(mission, v), home)
        assert check_plan(sc, flown, ground_ends=True) == [], m
    assert naive_problems > 0  # the check can fail: corner cutting is the hazard here


def _wpl_mission(path, sc) -> tuple[Mission, tuple[float, float]]:
    """A QGC WPL 110 file read by pymavlink, in the scenario's local frame from home; and home
    (x, y) [m] in that frame."""
    from pymavlink import mavwp

    loader = mavwp.MAVWPLoader()
    loader.load(str(path))
    wps = [loader.wp(i) for i in range(loader.count())]
    home, items = wps[0], wps[1:]
    proj = LocalProjection(float(sc.projection_origin.lat), float(sc.projection_origin.lon))
    hx, hy = proj.to_local(home.y, home.x)
    rows = []
    for w in items:
        positioned = w.frame == 3
        x, y = proj.to_local(w.y, w.x) if positioned else (np.nan, np.nan)
        rows.append((w.seq, w.command, w.param1, w.param2, float(x) - float(hx),
                     float(y) - float(hy), w.z if positioned else np.nan))
    return Mission.of_items(rows, source="read back"), (float(hx), float(hy))


@pytest.mark.parametrize("firmware", ["px4", "ardupilot"])
@pytest.mark.parametrize("name", SCENARIOS)
def test_exported_wpl_flown_back_clears_every_obstacle(planned, name, firmware, tmp_path):
    sc, comparison = planned[name]
    v = load_vehicle("iris-plus")
    for m, outcome in comparison.outcomes.items():
        f = tmp_path / f"{m}.waypoints"
        f.write_text(render_mission(outcome.flight.airborne, sc, "waypoints",
                                    options=MissionOptions(firmware=firmware)))
        mission, home = _wpl_mission(f, sc)
        wps = mission.table[mission.commands == 16]
        assert (wps[:, 3] > 0).all()  # an acceptance radius at every waypoint
        flown = _flown(build_route(mission, v), home)
        assert check_plan(sc, flown, ground_ends=True, tol=TOL) == [], (m, firmware)
        if firmware == "ardupilot":  # its copters ignore p2: below the default radius, a stop
            small = wps[:, 3] < DEFAULT_CORNER_RADIUS_M - 1e-9
            assert (wps[small, 2] >= STOP_HOLD_S).all()


def test_cli_export_then_fly_it_back(tmp_path, capsys):
    """End to end: `eaoa export` writes the mission, `eaoa fly` flies it, and the flown path of
    the file read back is clear."""
    import json

    from eaoa.cli.main import main
    from eaoa.scenario.load import load_scenario

    out = tmp_path / "m.waypoints"
    with pytest.raises(SystemExit) as ex:
        main(["export", "demo", "--method", "flyover", "--format", "waypoints", "--out", str(out), "--quiet"])
    assert ex.value.code == 0
    sc = load_scenario("demo")
    mission, home = _wpl_mission(out, sc)
    flown = _flown(build_route(mission, load_vehicle("iris-plus")), home)
    assert check_plan(sc, flown, ground_ends=True, tol=TOL) == []
    capsys.readouterr()
    with pytest.raises(SystemExit) as ex:
        main(["fly", str(out), "--vehicle", "iris-plus", "--json"])
    assert ex.value.code == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["time_s"] > 0 and not [w for w in doc["warnings"] if "battery" in w]


# ------------------------------------------------------------------ DJI turns, Litchi stops

STOP = "toPointAndStopWithDiscontinuityCurvature"


def _wpml_flown(kmz: bytes, sc, damping=None) -> tuple[np.ndarray, np.ndarray]:
    """The waylines of a KMZ read back with lxml, flown as DJI describes its turns: the drone
    stops on the point where the turn mode says so and otherwise starts turning
    ``waypointTurnDampingDist`` before it (the corner cut of `corner_arcs` with that distance).
    ``damping`` replaces the file's distances at the pass-through points. Returns (flown path
    in the scenario's frame, the damping distances used)."""
    with zipfile.ZipFile(io.BytesIO(kmz)) as z:
        root = etree.fromstring(z.read("wpmz/waylines.wpml"))
    ns = {"k": "http://www.opengis.net/kml/2.2", "wpml": "http://www.dji.com/wpmz/1.0.6"}
    assert root.findtext(".//wpml:executeHeightMode", namespaces=ns) == "relativeToStartPoint"
    pms = root.findall(".//k:Placemark", ns)
    lonlat = np.array([[float(v) for v in pm.findtext("k:Point/k:coordinates", namespaces=ns)
                        .split(",")] for pm in pms])
    z = np.array([float(pm.findtext("wpml:executeHeight", namespaces=ns)) for pm in pms])
    mode = [pm.findtext("wpml:waypointTurnParam/wpml:waypointTurnMode", namespaces=ns)
            for pm in pms]
    stop = np.array([m == STOP for m in mode])
    dist = np.array([float(pm.findtext("wpml:waypointTurnParam/wpml:waypointTurnDampingDist",
                                       namespaces=ns)) for pm in pms])
    if damping is not None:
        dist = np.where(stop, 0.0, damping)
    proj = LocalProjection(float(sc.projection_origin.lat), float(sc.projection_origin.lon))
    x, y = proj.to_local(lonlat[:, 0], lonlat[:, 1])
    pts = np.column_stack([x, y, z])
    arcs, turning = corner_arcs(pts, dist, n_arc=8)
    pieces = [pts[:1]]
    for k in range(len(pts) - 2):
        cut = not stop[k + 1] and turning[k]
        pieces.append(arcs[k] if cut else pts[k + 1][None])
    pieces.append(pts[-1:])
    return np.vstack(pieces), dist


@pytest.mark.parametrize("name", SCENARIOS)
def test_wpml_turns_flown_back_clear_every_obstacle(planned, name):
    """DJI WPML missions fly through the gentle turns (``waypointTurnDampingDist`` before the
    point) and stop elsewhere; the trajectory so flown, from the file read back, keeps SPEC §8
    under the independent checker. With the same turns taken at the 2 m default (no safe
    radius) it would not on these scenarios: the check can fail."""
    sc, comparison = planned[name]
    naive_problems = 0
    passed = 0
    for m, outcome in comparison.outcomes.items():
        kmz = render_mission(outcome.flight.airborne, sc, "dji-wpml")
        home = np.array([*outcome.flight.home[:2], 0.0])
        flown, dist = _wpml_flown(kmz, sc)
        passed += int((dist > 0).sum())
        flown = np.vstack([home, flown, home])
        assert check_plan(sc, flown, ground_ends=True, tol=TOL) == [], m
        naive, _ = _wpml_flown(kmz, sc, damping=np.full(len(dist), DEFAULT_CORNER_RADIUS_M))
        naive_problems += len(check_plan(sc, np.vstack([home, naive, home]), ground_ends=True,
                                         tol=TOL))
    assert passed > 0  # the missions do fly through
    assert naive_problems > 0  # the check can fail: a 2 m cut breaks SPEC §8 here


def test_litchi_stops_at_every_waypoint(planned):
    """Litchi missions stop at every waypoint (curve size 0): the polyline is the flown path,
    and it is clear."""
    sc, comparison = planned["demo"]
    outcome = comparison.outcomes["flyover"]
    path = outcome.flight.airborne
    rows = list(csv.DictReader(io.StringIO(render_mission(path, sc, "litchi"))))
    assert rows and {float(r["curvesize(m)"]) for r in rows} == {0.0}
    proj = LocalProjection(float(sc.projection_origin.lat), float(sc.projection_origin.lon))
    x, y = proj.to_local(np.array([float(r["longitude"]) for r in rows]),
                         np.array([float(r["latitude"]) for r in rows]))
    z = np.array([float(r["altitude(m)"]) for r in rows])
    home = np.array([*outcome.flight.home[:2], 0.0])
    flown = np.vstack([home, np.column_stack([x, y, z]), home])
    assert check_plan(sc, flown, ground_ends=True, tol=TOL) == []


@pytest.mark.parametrize("name", SCENARIOS)
def test_fly_scenario_flies_the_clear_mission(planned, name):
    """What `eaoa fly SCENARIO` and `eaoa plan --vehicle` fly: the export's radii and stops."""
    from eaoa.flown.predict import planned_flight

    sc, comparison = planned[name]
    for m, outcome in comparison.outcomes.items():
        rep = planned_flight(sc, outcome, "iris-plus")
        flown = _flown(rep.trajectory.route, outcome.flight.home[:2])
        assert check_plan(sc, flown, ground_ends=True) == [], m
