"""The whole flight (SPEC §14): home → take-off → transit → coverage → return → landing.

The silo case (issue #10): home at the north-east corner of a field, a 25 m silo between home
and the south-west start corner. The old export flew the 348 m take-off → first-waypoint leg at
12 m straight through the silo. Here the mission is exported through the CLI, read back with
pymavlink's MAVWPLoader, projected back with pyproj (not the package's projection), and every
leg flown — take-off, waypoints, landing at home (or return to launch) — is checked against the silo's own geometry
(a vertical cylinder: horizontal distance from the axis, sampled every 0.25 m).
"""

from __future__ import annotations

import io
import json
import math
import sys
from dataclasses import replace
from pathlib import Path as FsPath

import numpy as np
import pytest
import shapely
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from pymavlink import mavutil, mavwp
from pyproj import Transformer

from eaoa.cli.main import main
from eaoa.errors import InfeasibleError, ScenarioError
from eaoa.export.pathio import read_path_csv
from eaoa.path import SegmentKind
from eaoa.pipeline import compare
from eaoa.planners.context import PlanContext
from eaoa.planners.registry import run_method
from eaoa.planners.whole_flight import plan_flight
from eaoa.scenario.load import load_scenario
from eaoa.scenario.types import Origin
from eaoa.scene.solids import Box, Cylinder
from eaoa.topview.plan import plan_coverage

sys.path.insert(0, str(FsPath(__file__).resolve().parents[1]))
sys.path.insert(0, str(FsPath(__file__).resolve().parent))
import itertools

from test_random_scenarios import random_scenario

from checkers import assert_flight_legs_ok, assert_flight_ok, check_plan

MAV = mavutil.mavlink
SILO = {"x": -135.0, "y": -96.25, "radius": 4.0, "top": 25.0}
CLEARANCE = 0.5


def _silo_doc(start: str | None = "sw") -> dict:
    grid = {"cell_width": 20, "cell_length": 15, "sweep_angle": 90}
    if start:
        grid["start"] = start
    return {
        "name": "silo",
        # local metres centred on the origin: home (0, 0) is the field's north-east corner
        "area": {"polygon": [[-280, -200], [0, -200], [0, 0], [-280, 0]]},
        "origin": {"lat": 43.7160, "lon": 10.4613, "alt": 7.2},
        "uav": {"altitude": 12, "max_altitude": 30, "clearance": CLEARANCE},
        "grid": grid,
        "obstacles": [{"type": "cylinder", "name": "silo", "x": SILO["x"], "y": SILO["y"],
                       "radius": SILO["radius"], "base": 0, "top": SILO["top"]}],
    }


def _write(tmp_path: FsPath, doc: dict, name: str = "silo.yaml") -> FsPath:
    f = tmp_path / name
    f.write_text(yaml.safe_dump(doc), encoding="utf-8")
    return f


def _silo_violations(pts: np.ndarray) -> list[str]:
    """Samples every 0.25 m of the polyline within clearance of the silo (a vertical cylinder
    from the ground to its top), by the silo's own geometry."""
    out = []
    for a, b in itertools.pairwise(pts):
        n = max(math.ceil(np.linalg.norm(b - a) / 0.25), 1)
        s = a + np.linspace(0, 1, n + 1)[:, None] * (b - a)
        radial = np.hypot(s[:, 0] - SILO["x"], s[:, 1] - SILO["y"]) - SILO["radius"]
        above = s[:, 2] - SILO["top"]
        # distance to the solid cylinder
        d = np.where(above > 0, np.hypot(np.maximum(radial, 0), above), np.maximum(radial, 0))
        bad = np.flatnonzero(d < CLEARANCE - 1e-6)
        if len(bad):
            out.append(f"leg {a.round(1).tolist()}→{b.round(1).tolist()}: "
                       f"{d[bad].min():.2f} m from the silo")
    return out


def _read_back(file: FsPath, origin: Origin) -> np.ndarray:
    """The mission as flown, local metres: home on the ground, the take-off climb, every
    waypoint, and the return to launch (to home at the last altitude, then down)."""
    loader = mavwp.MAVWPLoader()
    loader.load(str(file))
    wps = [loader.wp(i) for i in range(loader.count())]
    to_local = Transformer.from_crs(
        "EPSG:4326", f"+proj=aeqd +lat_0={origin.lat} +lon_0={origin.lon} +datum=WGS84 +units=m",
        always_xy=True)
    home = wps[0]
    hx, hy = to_local.transform(home.y, home.x)
    assert wps[1].command == MAV.MAV_CMD_NAV_TAKEOFF
    end = wps[-1]
    assert end.command in (MAV.MAV_CMD_NAV_RETURN_TO_LAUNCH, MAV.MAV_CMD_NAV_LAND)
    pts = [[hx, hy, 0.0], [hx, hy, wps[1].z]]
    for w in wps[2:-1]:
        if w.command >= MAV.MAV_CMD_DO_SET_MODE:  # DO_* items (speed, camera...): no position
            continue
        assert w.command == MAV.MAV_CMD_NAV_WAYPOINT
        assert w.frame == MAV.MAV_FRAME_GLOBAL_RELATIVE_ALT
        x, y = to_local.transform(w.y, w.x)
        pts.append([x, y, w.z])
    if end.command == MAV.MAV_CMD_NAV_LAND:  # straight down where it stands, at home
        lx, ly = to_local.transform(end.y, end.x)
        assert np.hypot(lx - hx, ly - hy) < 0.05
        pts.append([lx, ly, pts[-1][2]])
    else:  # return to launch: home at the last altitude, then down
        pts.append([hx, hy, pts[-1][2]])
    pts.append([pts[-1][0], pts[-1][1], 0.0])
    return np.array(pts)


def test_the_straight_take_off_leg_would_hit_the_silo():
    """The scene is the issue's: the straight leg above home → first waypoint meets the silo."""
    first = np.array([-270.0, -192.5, 12.0])
    assert _silo_violations(np.array([[0.0, 0.0, 12.0], first]))


@pytest.mark.parametrize("method", ["eaoa", "basic", "flyover", "discard"])
def test_silo_mission_read_back_by_pymavlink_flies_round_the_silo(tmp_path, method, capsys):
    scenario = _write(tmp_path, _silo_doc())
    out = tmp_path / "silo.waypoints"
    with pytest.raises(SystemExit) as ex:
        main(["export", str(scenario), "--method", method, "--format", "waypoints",
              "--out", str(out), "--quiet"])
    assert ex.value.code == 0, capsys.readouterr().err
    sc = load_scenario(scenario)
    flown = _read_back(out, sc.home)
    assert np.allclose(flown[0], [0, 0, 0], atol=1e-3)  # home is the north-east corner
    assert np.linalg.norm(flown[2, :2] - flown[1, :2]) < 1e-3  # first waypoint: above home
    assert _silo_violations(flown) == []
    # and the independent SPEC §8 checker on the whole flight as read back (millimetre file)
    assert check_plan(sc, flown, tol=2e-3, ground_ends=True) == []


def test_silo_plan_out_writes_the_flight_and_json_figures(tmp_path, capsys):
    scenario = _write(tmp_path, _silo_doc())
    out = tmp_path / "out"
    with pytest.raises(SystemExit) as ex:
        main(["plan", str(scenario), "-m", "eaoa", "-m", "basic", "--json", "--out", str(out),
              "--no-pictures"])
    assert ex.value.code == 0
    doc = json.loads(capsys.readouterr().out)
    sc = load_scenario(scenario)
    for method in ("eaoa", "basic"):
        flight = doc["methods"][method]["flight"]
        assert set(flight) == {"length_m", "time_s", "energy_kj", "min_clearance_m"}
        text = (out / f"{method}-flight.csv").read_text(encoding="utf-8")
        assert text.splitlines()[0] == "x,y,z,kind"
        path = read_path_csv(io.StringIO(text))
        assert_flight_ok(sc, path, (0.0, 0.0), tol=1e-5, label=method)
        assert _silo_violations(path.points) == []
        kinds = path.kinds
        assert kinds[0] == SegmentKind.TAKEOFF and kinds[-1] == SegmentKind.LANDING
        assert (kinds == SegmentKind.TRANSIT).sum() >= 2  # routed round the silo
        assert (kinds == SegmentKind.RETURN).any()
        length = float(np.linalg.norm(np.diff(path.points, axis=0), axis=1).sum())
        assert length == pytest.approx(flight["length_m"], abs=1e-3)
        assert flight["length_m"] > doc["methods"][method]["length_m"]
        assert flight["min_clearance_m"] >= CLEARANCE - 1e-6
        # the coverage path of SPEC §10 is unchanged, and it is inside the flight as flown
        cov = read_path_csv(out / f"{method}.csv").points
        pts = path.points
        i0 = int(np.flatnonzero(np.all(np.abs(pts - cov[0]) < 1e-6, axis=1))[0])
        np.testing.assert_allclose(pts[i0: i0 + len(cov)], cov, atol=1e-6)


def _flight_energy(doc: dict, tmp_path: FsPath, start: str | None) -> float:
    sc = load_scenario(_write(tmp_path, {**doc, "grid": {
        **doc["grid"], **({"start": start} if start else {})}}, f"c-{start}.yaml"))
    return compare(sc, ["eaoa"]).outcomes["eaoa"].flight_figures.energy_kj


def test_start_corner_chosen_with_the_transit_legs(tmp_path):
    """Without a fixed start the corner is chosen by the whole flight's energy: no fixed corner
    gives a cheaper flight (brute force over the four), and the chosen one starts near home."""
    doc = _silo_doc(start=None)
    chosen = _flight_energy(doc, tmp_path, None)
    fixed = {c: _flight_energy(doc, tmp_path, c) for c in ("sw", "se", "nw", "ne")}
    assert chosen <= min(fixed.values()) + 1e-6
    assert chosen < fixed["sw"] - 1.0  # the far corner costs the transit there and back
    sc = load_scenario(_write(tmp_path, doc))
    first = plan_coverage(sc).path.points[0]
    assert np.hypot(*first[:2]) < 30.0  # next to home at the north-east corner


def _assert_refused(capsys, argv, needle: str, written=None):
    """The command refuses the scenario: exit 2, one line on stderr naming the problem (and
    that the origin has to move; the scenario's own warnings may precede it), nothing on
    stdout, nothing written under ``written``."""
    with pytest.raises(SystemExit) as ex:
        main(argv)
    captured = capsys.readouterr()
    assert ex.value.code == 2, captured.err
    errors = [ln for ln in captured.err.strip().splitlines() if not ln.startswith("warning:")]
    assert len(errors) == 1 and needle in errors[0] and "origin" in errors[0], captured.err
    assert captured.out == ""
    if written is not None:
        assert not written.exists() or not any(written.iterdir())


def _refused_everywhere(tmp_path, capsys, doc, needle: str):
    """`plan --json`, `plan --out` and `export` all refuse a home no take-off can leave (SPEC
    §14: the take-off and return legs pass the checks of every segment, or there is no plan)."""
    f = _write(tmp_path, doc)
    _assert_refused(capsys, ["plan", str(f), "--json"], needle)
    out = tmp_path / "out"
    _assert_refused(capsys, ["plan", str(f), "--out", str(out)], needle, out)
    mission = tmp_path / "m" / "mission.waypoints"
    mission.parent.mkdir()
    _assert_refused(capsys, ["export", str(f), "--format", "waypoints", "--out", str(mission)],
                    needle, mission.parent)


def test_home_inside_a_building_is_refused_with_one_line(tmp_path, capsys):
    doc = _silo_doc()
    doc["obstacles"].append({"type": "box", "name": "farmhouse", "base": 0, "top": 8,
                             "footprint": [[-5, -5], [5, -5], [5, 5], [-5, 5]]})
    _refused_everywhere(tmp_path, capsys, doc, "farmhouse")


def test_home_in_a_no_fly_zone_is_refused_with_one_line(tmp_path, capsys):
    doc = _silo_doc()
    doc["no_fly_zones"] = [{"polygon": [[-20, -20], [20, -20], [20, 20], [-20, 20]]}]
    _refused_everywhere(tmp_path, capsys, doc, "no-fly zone")


def test_transit_climbs_over_a_wall_no_level_route_passes(tmp_path):
    """A wall round home's side of the field, too long to go round: the transit and return
    legs climb over it (under the ceiling) and the whole flight keeps SPEC §8."""
    doc = _silo_doc()
    doc["obstacles"].append({"type": "box", "name": "wall", "base": 0, "top": 18,
                             "footprint": [[-2000, 20], [2000, 20], [2000, 22], [-2000, 22]]})
    doc["area"] = {"polygon": [[-280, 30], [0, 30], [0, 230], [-280, 230]]}
    sc = load_scenario(_write(tmp_path, doc))
    o = compare(sc, ["eaoa"]).outcomes["eaoa"]
    assert_flight_ok(sc, o.flight.path, (0.0, 0.0), label="wall")
    assert o.flight.path.points[:, 2].max() > 18.0 + CLEARANCE


def test_home_shut_in_is_refused_with_one_line(tmp_path, capsys):
    """Four walls round home, taller than the ceiling: no way out."""
    doc = _silo_doc()
    doc["area"] = {"polygon": [[-280, -300], [-100, -300], [-100, -100], [-280, -100]]}
    doc["uav"]["max_altitude"] = 20
    for name, (x0, y0, x1, y1) in {"north": (-32, 30, 32, 32), "south": (-32, -32, 32, -30),
                                   "east": (30, -32, 32, 32), "west": (-32, -32, -30, 32)}.items():
        doc["obstacles"].append({"type": "box", "name": name, "base": 0, "top": 25,
                                 "footprint": [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]})
    _refused_everywhere(tmp_path, capsys, doc, "shut in")


# ----------------------------------------------------------------------- random fields and homes

METHODS = ("eaoa", "basic", "flyover", "discard")


def _home_scenario(seed: int, home_xy: tuple[float, float], wall_top: float):
    """``random_scenario(seed)`` with home at ``home_xy`` and a wall across the straight way from
    home to the field's centre (so the transit and return legs have something in between)."""
    sc = random_scenario(seed, auto=False)
    c = np.asarray(sc.area.centroid.coords[0])
    h = np.asarray(home_xy)
    d = c - h
    extra = ()
    if np.linalg.norm(d) > 40:
        u = d / np.linalg.norm(d)
        m = h + 15.0 * u  # 15 m from home towards the field
        w = np.array([-u[1], u[0]])
        fp = [m - 20 * w - 1.5 * u, m + 20 * w - 1.5 * u, m + 20 * w + 1.5 * u, m - 20 * w + 1.5 * u]
        extra = (Box(tuple(map(tuple, np.round(fp, 6).tolist())), 0.0, wall_top, name="wall"),
                 Cylinder(*(h + 0.5 * d), 3.0, 0.0, wall_top + 5.0, name="silo"))
    home = Origin(lat=0.0, lon=0.0, alt=0.0)  # only its presence matters to the planner
    return replace(sc, obstacles=(*sc.obstacles, *extra), home=home,
                   home_xy=(float(h[0]), float(h[1])))


def _home_is_bad(sc) -> bool:
    """Whether home is no take-off site, judged independently: in a no-fly zone, or the
    vertical column from the ground to H within clearance of an obstacle."""
    h = np.array([*sc.home_xy, 0.0])
    top = np.array([*sc.home_xy, sc.uav.altitude])
    if any(z.contains(shapely.Point(*sc.home_xy)) for z in sc.no_fly_zones):
        return True
    return any(float(np.asarray(ob.segment_distance(h[None], top[None]))[0]) < sc.uav.clearance
               for ob in sc.obstacles)


@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2**32 - 1), bearing=st.floats(0, 360), reach=st.floats(0.0, 1.6),
       wall_top=st.floats(5.0, 45.0))
def test_homes_anywhere_round_random_fields_fly_safely(seed, bearing, reach, wall_top):
    base = random_scenario(seed, auto=False)
    minx, miny, maxx, maxy = base.area.bounds
    c = np.array([(minx + maxx) / 2, (miny + maxy) / 2])
    r = 0.5 * math.hypot(maxx - minx, maxy - miny) * reach
    t = math.radians(bearing)
    sc = _home_scenario(seed, tuple(c + r * np.array([math.cos(t), math.sin(t)])), wall_top)
    cov = plan_coverage(sc)
    ctx = PlanContext.build(sc)
    checker = ctx.checker
    legs: dict = {}
    checked: dict = {}
    too_tall = any(ob.bounds()[5] > sc.uav.max_altitude for ob in sc.obstacles)
    for method in METHODS:
        try:
            result = run_method(ctx, cov, method)
        except InfeasibleError as err:
            # a method fails only where walls above the ceiling close the way, or — discard —
            # where every cell holds an obstacle and nothing is left to fly (a tiny field)
            assert too_tall or (method == "discard" and "every cell" in str(err)), str(err)
            continue
        try:
            flight = plan_flight(sc, result.path, checker, legs)
        except ScenarioError as err:
            msg = str(err)
            assert msg and "\n" not in msg
            # refused only when home is no take-off site, or walls above the ceiling shut it in
            assert _home_is_bad(sc) or too_tall, f"{sc.name}/{method}: {msg}"
            continue
        # the coverage part is the method's path, checked by the other planner tests; here the
        # legs round it and the flight's shape
        np.testing.assert_array_equal(flight.coverage.points, result.path.merged().points)
        assert_flight_legs_ok(sc, flight, label=f"{sc.name}/{method} home {sc.home_xy}",
                              checked=checked)


@pytest.mark.parametrize("name", ["demo", "paper-1", "gen-0016-ahn-suburb"])
def test_the_flights_least_clearance_is_the_brute_force_least(name):
    """The whole flight's least clearance reuses the coverage path's and measures only the
    legs to and from home: it is still the least over every segment of the flight, each
    obstacle's own distance (brute force)."""
    from eaoa.pipeline import compare
    from eaoa.scenario import load_scenario

    src = name if "gen-" not in name else str(FsPath(__file__).parents[1] / "data" / "batch" / f"{name}.yaml")
    sc = load_scenario(src)
    for method, out in compare(sc, ["eaoa", "basic"], with_coverage=False).outcomes.items():
        pts = out.flight.path.merged().points
        ref = min(float(np.min(ob.segment_distance(pts[:-1], pts[1:]))) for ob in sc.obstacles)
        assert out.flight_figures.min_clearance_m == pytest.approx(ref, abs=1e-7), method
        assert out.flight_figures.min_clearance_m <= out.min_clearance_m
