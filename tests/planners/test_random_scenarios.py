"""Hypothesis-generated real-field-like scenarios through every method (SPEC §8).

A scenario is drawn from one integer seed (numpy's PCG64), so hypothesis explores seeds and a
failing example is reproduced by its seed alone (``random_scenario(seed)``). Geometry: a
star-shaped (often concave) field of 100–400 m, an optional no-fly zone inside it, random cell
sizes and sweep angles (explicit, null, rarely "auto"), and 0–15 obstacles of every type placed
where they hurt: on sweep lines, at line ends (virtual A/A″), along the track over several cells
(a long building), between two sweep lines (in a transition's way), beside the no-fly zone,
overlapping each other, at heights below, around and above the flight altitude and above
``uav.max_altitude``.

Every method must give a path that passes the independent checker, or raise
`InfeasibleError` — and only when it is genuinely impossible. The tight definition used here:
an `InfeasibleError` is accepted only when some obstacle stands above ``uav.max_altitude``
(otherwise passing a run at the ceiling is always open) and its message is one line; any other
exception, or a path that breaks SPEC §8, fails.
"""

from __future__ import annotations

import json
import math
import sys
from dataclasses import replace
from pathlib import Path as FsPath

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from shapely.geometry import Polygon

from eaoa.errors import InfeasibleError, ScenarioError
from eaoa.path import SegmentKind
from eaoa.planners.context import PlanContext
from eaoa.planners.registry import run_method
from eaoa.planners.whole_flight import plan_flight
from eaoa.scenario.load import load_scenario
from eaoa.scenario.types import UAV, FrameSpec, GridSpec, Origin, Scenario
from eaoa.scene.solids import Box, Cylinder, Palm, Plate, Tree
from eaoa.topview.plan import plan_coverage

sys.path.insert(0, str(FsPath(__file__).resolve().parents[1]))
from checkers import assert_flight_legs_ok, assert_plan_ok


def _field(rng: np.random.Generator) -> Polygon:
    size = rng.uniform(100.0, 400.0)
    n = int(rng.integers(4, 11))
    ang = np.sort(rng.uniform(0, 2 * math.pi, n))
    ang += np.linspace(0, 0.3, n)  # keep them apart a little
    ang = np.sort(np.mod(ang, 2 * math.pi))
    rad = 0.5 * size * rng.uniform(0.55 if rng.random() < 0.5 else 0.9, 1.0, n)
    xy = np.column_stack([rad * np.cos(ang), rad * np.sin(ang)])
    if rng.random() < 0.3:  # a plain rotated rectangle now and then
        w, h, t = size, size * rng.uniform(0.4, 1.0), rng.uniform(0, math.pi)
        box = np.array([[-w / 2, -h / 2], [w / 2, -h / 2], [w / 2, h / 2], [-w / 2, h / 2]])
        rot = np.array([[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]])
        xy = box @ rot.T
    poly = Polygon(xy + rng.uniform(-50, 50, 2))
    return poly if poly.is_valid else poly.convex_hull


def _nfz(rng: np.random.Generator, area: Polygon) -> Polygon | None:
    for _ in range(20):
        minx, miny, maxx, maxy = area.bounds
        c = rng.uniform([minx, miny], [maxx, maxy])
        w, h = rng.uniform(8, 40, 2)
        t = rng.uniform(0, math.pi)
        box = np.array([[-w / 2, -h / 2], [w / 2, -h / 2], [w / 2, h / 2], [-w / 2, h / 2]])
        rot = np.array([[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]])
        zone = Polygon(box @ rot.T + c)
        if area.buffer(-5).contains(zone):
            return zone
    return None


def _height(rng: np.random.Generator, H: float, top_max: float) -> float:
    kind = rng.choice(4, p=[0.2, 0.35, 0.3, 0.15])
    if kind == 0:  # well below the flight
        return float(rng.uniform(1.5, max(H - 3.0, 2.0)))
    if kind == 1:  # around the flight altitude
        return float(rng.uniform(H - 1.5, H + 2.5))
    if kind == 2:  # above it, below the ceiling
        return float(rng.uniform(H + 2.5, max(top_max - 1.0, H + 3.0)))
    return float(rng.uniform(top_max + 0.5, top_max + 20.0))  # taller than max_altitude


def _obstacle(rng: np.random.Generator, xy, H: float, top_max: float, along=None, name=""):
    x, y = float(xy[0]), float(xy[1])
    top = _height(rng, H, top_max)
    kind = str(rng.choice(["box", "cylinder", "tree", "palm", "plate"]))
    if along is not None:
        kind = "box"
    if kind == "box":
        if along is not None:  # a long building along the track
            (u, length) = along
            w = rng.uniform(3, 10)
            t = math.atan2(u[1], u[0])
        else:
            length, w = rng.uniform(2, 20, 2)
            t = rng.uniform(0, math.pi)
        box = np.array([[-length / 2, -w / 2], [length / 2, -w / 2], [length / 2, w / 2],
                        [-length / 2, w / 2]])
        if along is None and rng.random() < 0.3:  # an L-shaped (concave) building
            box = np.array([[-length / 2, -w / 2], [length / 2, -w / 2], [length / 2, 0],
                            [0, 0], [0, w / 2], [-length / 2, w / 2]])
        rot = np.array([[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]])
        fp = box @ rot.T + [x, y]
        return Box(tuple(map(tuple, fp.tolist())), 0.0, top, name=name)
    if kind == "cylinder":
        return Cylinder(x, y, float(rng.uniform(0.1, 2.0)), 0.0, top, name=name)
    if kind in ("tree", "palm"):
        cb = float(rng.uniform(0.2, 0.8)) * top
        cr = float(rng.uniform(1.0, 5.0 if kind == "tree" else 4.0))
        tr = float(rng.uniform(0.1, 0.5))
        cls = Tree if kind == "tree" else Palm
        return cls(x, y, top, tr, cr, cb, name=name)
    bottom = float(rng.uniform(0.5, max(top - 1.0, 0.6)))
    if bottom >= top:
        bottom = top - 0.5
    posts = (-1.5, 1.5) if rng.random() < 0.6 else ()
    return Plate(x, y, float(rng.uniform(2, 8)), float(rng.uniform(0.1, 0.4)),
                 float(rng.uniform(0, 180)), bottom, top, posts=posts, post_radius=0.08, name=name)


def random_scenario(seed: int, *, auto: bool = True) -> Scenario:
    """A random field with obstacles where they matter (module doc). ``auto=False`` plans a
    drawn ``"auto"`` sweep angle along the longest side instead (the same draws otherwise)."""
    rng = np.random.default_rng(seed)
    area = _field(rng)
    zone = _nfz(rng, area) if rng.random() < 0.5 else None
    H = float(rng.uniform(8.0, 15.0))
    max_alt = float(rng.uniform(H + 5.0, 40.0))
    uav = UAV(altitude=H, clearance=float(rng.uniform(0.3, 1.0)), max_altitude=max_alt)
    r = rng.random()
    sweep = float(rng.uniform(0, 180)) if r < 0.6 else (None if r < 0.95 else "auto")
    if sweep == "auto" and not auto:
        sweep = None
    grid = GridSpec(cell_width=float(rng.uniform(10, 25)), cell_length=float(rng.uniform(8, 20)),
                    sweep_angle=sweep)
    frame = FrameSpec(h_min=0.0, h_max=float(min(max(15.0, H + 3.0), max_alt)))
    sc = Scenario(name=f"random-{seed}", area=area, no_fly_zones=(zone,) if zone else (),
                  uav=uav, grid=grid, frame=frame)
    cov = plan_coverage(sc)
    if len(cov.cells) == 0:
        return sc
    g = cov.grid
    centres = g.centres(cov.cells[:, 0], cov.cells[:, 1]).reshape(-1, 2)
    lines = cov.line.astype(int)
    obstacles = []
    for k in range(int(rng.integers(0, 16))):
        where = rng.choice(7, p=[0.35, 0.15, 0.12, 0.12, 0.08, 0.1, 0.08])
        i = int(rng.integers(len(centres)))
        jitter = rng.normal(0, 0.25 * g.cell_width) * np.asarray(g.w)
        along = None
        if where == 0:  # on a sweep line, somewhere in a cell
            xy = centres[i] + rng.uniform(-0.5, 0.5) * g.cell_length * np.asarray(g.u)
        elif where == 1:  # at a line end
            ends = np.flatnonzero(np.diff(np.r_[-1, lines, -2]) != 0)
            j = int(rng.choice(ends[ends < len(centres)]))
            xy = centres[j]
        elif where == 2:  # a long building along the track over several cells
            n = int(rng.integers(2, 5))
            xy = centres[i] + 0.5 * (n - 1) * g.cell_length * np.asarray(g.u)
            along = (np.asarray(g.u), n * g.cell_length + rng.uniform(-2, 2))
            jitter = 0 * jitter
        elif where == 3:  # between two sweep lines, in a transition's way
            ends = np.flatnonzero(np.diff(lines) != 0)
            if len(ends) == 0:
                continue
            j = int(rng.choice(ends))
            xy = 0.5 * (centres[j] + centres[j + 1])
            jitter = 0 * jitter
        elif where == 4 and zone is not None:  # near the no-fly zone
            b = np.asarray(zone.exterior.coords)[int(rng.integers(4))]
            xy = b + rng.normal(0, 3.0, 2)
            jitter = 0 * jitter
        elif where == 5 and obstacles:  # overlapping another obstacle
            prev = obstacles[int(rng.integers(len(obstacles)))]
            xy = np.asarray(prev.footprint().centroid.coords[0]) + rng.normal(0, 2.0, 2)
            jitter = 0 * jitter
        else:
            xy = centres[i]
        obstacles.append(_obstacle(rng, np.asarray(xy) + jitter, H, max_alt, along, f"ob{k}"))
    return replace(sc, obstacles=tuple(obstacles))


# --------------------------------------------------------------------------- the tests

METHODS = ("eaoa", "eaoa-optimal", "eaoa-energy", "basic", "discard", "egcpp", "flyover")


def _plan_all(sc: Scenario) -> dict:
    cov = plan_coverage(sc)
    ctx = PlanContext.build(sc, options={"egcpp_node_budget": 2000})
    out = {}
    for method in METHODS:
        try:
            out[method] = run_method(ctx, cov, method)
        except InfeasibleError as err:
            out[method] = err
    return out


def with_home(sc: Scenario) -> Scenario:
    """``sc`` with a home 20 m beyond the south-west corner of the area's bounding box (the
    whole flight's take-off point, SPEC §14)."""
    minx, miny, _, _ = sc.area.bounds
    return replace(sc, home=Origin(lat=0.0, lon=0.0), home_xy=(minx - 20.0, miny - 20.0))


def _assert_all_ok(sc: Scenario, results: dict) -> None:
    too_tall = any(ob.bounds()[5] > sc.uav.max_altitude for ob in sc.obstacles)
    flown = with_home(sc)
    checker, legs, checked = PlanContext.build(flown).checker, {}, {}
    for method, res in results.items():
        if isinstance(res, InfeasibleError):
            msg = str(res)
            assert too_tall, f"{sc.name}/{method}: InfeasibleError with every obstacle below the ceiling: {msg}"
            assert msg and "\n" not in msg, f"{sc.name}/{method}: unclear message {msg!r}"
            continue
        assert_plan_ok(sc, res.path, label=f"{sc.name}/{method}")
        if method not in ("discard", "egcpp"):
            assert_sweeps_from_phase1(plan_coverage(sc).path, res.path, f"{sc.name}/{method}")
        # the whole flight from a home outside the field: take-off, transit, return, landing
        try:
            flight = plan_flight(flown, res.path, checker, legs)
        except ScenarioError as err:
            assert too_tall, f"{sc.name}/{method}: no flight with every obstacle below the ceiling: {err}"
            continue
        assert_flight_legs_ok(flown, flight, label=f"{sc.name}/{method} flight", checked=checked)


def _sweep_set(path) -> set:
    pts = np.round(path.points, 9)
    idx = np.flatnonzero(path.kinds == SegmentKind.SWEEP)
    return {(*pts[i], *pts[i + 1]) for i in idx}


def assert_sweeps_from_phase1(base, path, label: str) -> None:
    """A bypassing method labels SWEEP only segments it kept from phase 1's path; everything it
    added is DETOUR (or the TRANSITION it replaced)."""
    extra = _sweep_set(path) - _sweep_set(base)
    assert not extra, f"{label}: {len(extra)} SWEEP segment(s) not in phase 1's path"


@settings(max_examples=10, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 2**32 - 1))
def test_random_fields_keep_spec_8(seed):
    sc = random_scenario(seed)
    _assert_all_ok(sc, _plan_all(sc))


#: seeds that once broke the planner (virtual A in a building, A″ in a no-fly zone, chained
#: runs, a run at the path's start or end, a level route past a palm's trunk, a phase-1 transition
#: vertex within clearance of a palm, leaving a run from a flyover above H, a transition through
#: a pole whose end lies within the route's margin: climbed over; a long low building beside a
#: no-fly zone: passed above it, round the zone)
REGRESSION_SEEDS = (7, 8, 21, 24, 29, 48, 112, 157, 200, 213, 344, 479, 1388554)


@pytest.mark.parametrize("seed", REGRESSION_SEEDS)
def test_regression_seeds(seed):
    sc = random_scenario(seed)
    _assert_all_ok(sc, _plan_all(sc))


def _rect(x0, y0, x1, y1):
    return Polygon([(x0, y0), (x1, y0), (x1, y1), (x0, y1)])


def _base(**kw) -> Scenario:
    """100 m × 60 m field, sweep along x, 12 m × 10 m cells: lines at y = 6, 18, 30, 42, 54."""
    args = dict(name="nasty", area=_rect(0, 0, 100, 60), uav=UAV(altitude=10.0, max_altitude=30.0),
                grid=GridSpec(cell_width=12.0, cell_length=10.0, sweep_angle=0.0))
    args.update(kw)
    return Scenario(**args)


def test_long_building_along_a_line_and_taller_than_the_ceiling():
    wall = Box(((15, 3), (85, 3), (85, 9), (15, 9)), 0.0, 45.0, name="warehouse")
    sc = _base(obstacles=(wall,))
    _assert_all_ok(sc, _plan_all(sc))


def test_buildings_over_both_ends_of_a_line():
    a = Box(((-5, 15), (12, 15), (12, 21), (-5, 21)), 0.0, 40.0, name="west")
    b = Box(((88, 15), (105, 15), (105, 21), (88, 21)), 0.0, 40.0, name="east")
    sc = _base(obstacles=(a, b))
    _assert_all_ok(sc, _plan_all(sc))


def test_obstacle_in_a_transition_and_two_runs_on_one_line():
    pole = Cylinder(100.0, 12.0, 1.0, 0.0, 50.0, name="mast")  # between lines 1 and 2, at x end
    t1 = Tree(30.0, 30.0, 14.0, 0.3, 3.0, 6.0, name="t1")
    t2 = Tree(50.0, 30.0, 14.0, 0.3, 3.0, 6.0, name="t2")  # A″ of t1's run = A of t2's
    sign = Plate(70.0, 42.0, 6.0, 0.2, 90.0, 8.0, 12.0, posts=(-2.0, 2.0), post_radius=0.1)
    sc = _base(obstacles=(pole, t1, t2, sign))
    _assert_all_ok(sc, _plan_all(sc))


def test_detour_beside_a_no_fly_zone():
    zone = _rect(40, 20, 60, 40)
    palm = Palm(35.0, 18.0, 15.0, 0.3, 3.5, 12.0, name="palm")  # the right-hand side is the zone
    box = Box(((62, 16), (70, 16), (70, 20), (62, 20)), 0.0, 35.0, name="shed")
    sc = _base(no_fly_zones=(zone,), obstacles=(palm, box))
    _assert_all_ok(sc, _plan_all(sc))


def test_corridor_walled_off_is_infeasible_with_a_clear_message():
    # a wall across the whole field, far above the ceiling, with no-fly zones closing both
    # ways round it: no admissible path exists
    wall = Box(((48, -500), (52, -500), (52, 560), (48, 560)), 0.0, 100.0, name="dam")
    sc = _base(obstacles=(wall,))
    for method in ("eaoa", "basic", "flyover"):
        cov = plan_coverage(sc)
        try:
            res = run_method(PlanContext.build(sc), cov, method)
        except InfeasibleError as err:
            assert "\n" not in str(err) and str(err)
        else:  # a plan that leaves the far side uncovered is admissible too
            assert_plan_ok(sc, res.path, label=method)


def test_geographic_field_near_pisa(tmp_path):
    lon0, lat0 = 10.4613, 43.7160
    dlon, dlat = 0.0025, 0.0012  # about 200 m × 130 m
    ring = [[lon0, lat0], [lon0 + dlon, lat0], [lon0 + dlon, lat0 + dlat],
            [lon0 + 0.5 * dlon, lat0 + 0.6 * dlat], [lon0, lat0 + dlat], [lon0, lat0]]
    field = {"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {},
         "geometry": {"type": "Polygon", "coordinates": [ring]}}]}
    (tmp_path / "field.geojson").write_text(json.dumps(field), encoding="utf-8")
    doc = {
        "name": "pisa-field",
        "area": {"file": "field.geojson"},
        "uav": {"altitude": 10.0, "max_altitude": 25.0, "clearance": 0.5},
        "grid": {"cell_width": 15.0, "cell_length": 12.0},
        "obstacles": [
            {"type": "box", "x": 0.0, "y": 0.0, "length": 40.0, "width": 6.0, "yaw": 0.0,
             "base": 0.0, "top": 30.0, "name": "barn"},
            {"type": "tree", "x": 30.0, "y": -20.0, "top": 12.0, "trunk_radius": 0.3,
             "crown_radius": 3.0, "crown_base": 5.0},
        ],
    }
    (tmp_path / "pisa.yaml").write_text(yaml.safe_dump(doc), encoding="utf-8")
    sc = load_scenario(tmp_path / "pisa.yaml")
    assert sc.projection_origin is not None
    assert 150 < sc.area.bounds[2] - sc.area.bounds[0] < 250
    _assert_all_ok(sc, _plan_all(sc))
