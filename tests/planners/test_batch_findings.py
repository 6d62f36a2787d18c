"""Scenes the wide batch run found (tests/data/batch/README.md), each kept as a regression."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import shapely
from typer.testing import CliRunner

from eaoa.check import check_flight, check_plan
from eaoa.cli.main import app
from eaoa.errors import ScenarioError
from eaoa.metrics import footprint_region
from eaoa.path import Path as FlightPath
from eaoa.path import SegmentKind
from eaoa.pipeline import compare
from eaoa.planners.detour import level_footprint
from eaoa.scenario.load import load_scenario, parse_scenario
from eaoa.topview.plan import plan_coverage
from eaoa.topview.router import NFZ_MARGIN

DATA = Path(__file__).resolve().parents[1] / "data" / "batch"
CORNER_CASES = ["gen-0260-paper-2", "gen-1041-liechtenstein-farm", "gen-1098-demo"]
BYPASSING = ["eaoa", "eaoa-optimal", "basic", "flyover", "basic-edge"]


@pytest.mark.parametrize("name", CORNER_CASES)
def test_phase_1_never_turns_at_a_zone_corner_inside_an_obstacle(name):
    sc = load_scenario(DATA / f"{name}.yaml")
    cov = plan_coverage(sc)
    pts = cov.path.points
    turning = np.ones(len(pts), dtype=bool)  # the routes' turning points: no cell is visited there
    turning[np.asarray(cov.cell_vertex)] = False
    zones = shapely.union_all(list(sc.no_fly_zones))
    by_zone = shapely.distance(zones, shapely.points(pts[:, :2])) <= 3 * NFZ_MARGIN
    corners = pts[by_zone & turning]
    assert len(corners), "the scene routes round its zone"
    c = sc.uav.clearance
    for ob in sc.obstacles:  # oracle: each solid's own exact distance at every corner
        assert np.all(np.asarray(ob.distance(corners)) >= c - 1e-9), ob.name


@pytest.mark.parametrize("name", CORNER_CASES)
def test_every_bypassing_method_plans_and_keeps_spec_8(name):
    sc = load_scenario(DATA / f"{name}.yaml")
    outcomes = compare(sc, BYPASSING).outcomes
    for method, o in outcomes.items():
        assert o.flight is not None, method
        assert check_flight(sc, o.flight.path, o.flight.home[:2]) == [], method


def test_the_corner_case_through_the_cli():
    res = CliRunner().invoke(app, ["plan", str(DATA / "gen-0260-paper-2.yaml"), "-m", "all",
                                   "--json"])
    assert res.exit_code == 0, res.output
    methods = json.loads(res.stdout)["methods"]
    assert set(methods) >= {"eaoa", "basic", "flyover", "discard", "egcpp"}


def test_coverage_counts_every_swath_and_eaoa_covers_at_least_discard():
    sc = load_scenario(DATA / "gen-0248-paper-2.yaml")
    cmp = compare(sc, ["eaoa", "discard"])
    e, d = cmp.outcomes["eaoa"], cmp.outcomes["discard"]
    assert e.metrics.coverage >= d.metrics.coverage  # SPEC §8.5
    # oracle: the seen region as the pairwise union of its segments' swaths
    g = cmp.coverage.grid
    region = footprint_region(e.result.path, g.cell_width, g.cell_length, sc.uav.altitude)
    pts = e.result.path.merged().points
    mids = shapely.points(0.5 * (pts[:-1, :2] + pts[1:, :2]))
    assert np.all(shapely.contains(region.buffer(1e-6), mids))  # every leg's swath is counted


def test_a_single_waypoint_plan_claims_only_the_cell_it_sees():
    sc = load_scenario(DATA / "gen-0108-demo.yaml")
    cmp = compare(sc, ["discard", "eaoa"])
    d = cmp.outcomes["discard"]
    assert len(d.result.path.merged().points) == 1
    g = cmp.coverage.grid
    seen = footprint_region(d.result.path, g.cell_width, g.cell_length, sc.uav.altitude)
    # a hover sees one footprint: the coverage claimed is that footprint's share of the free area
    assert seen.area == pytest.approx(g.cell_width * g.cell_length, rel=1e-9)
    assert d.metrics.coverage * sc.area.area <= seen.area + 1e-6
    assert cmp.outcomes["eaoa"].metrics.coverage > d.metrics.coverage


def test_a_hover_over_the_one_cell_egcpp_keeps_is_checked_not_refused():
    sc = load_scenario(DATA / "gen-1691-autzen-stadium.yaml")
    o = compare(sc, ["egcpp"], options={"egcpp_node_budget": 20_000}).outcomes["egcpp"]
    pts = o.result.path.merged().points
    assert len(pts) == 1 and o.flight is None  # one waypoint, no home in this scene
    assert check_plan(sc, o.result.path) == []
    c = sc.uav.clearance  # oracle: the point's own distance to every solid
    assert all(float(ob.distance(pts)[0]) >= c for ob in sc.obstacles)


def test_a_crown_grazing_the_height_band_does_not_break_the_level_route():
    sc = load_scenario(DATA / "gen-0790-ahn-suburb.yaml")
    o = compare(sc, ["flyover"]).outcomes["flyover"]
    assert o.flight is not None
    assert check_flight(sc, o.flight.path, o.flight.home[:2]) == []


@pytest.mark.parametrize(("name", "methods"), [("gen-0216-demo", BYPASSING),
                                               ("gen-0067-paper-1", ["flyover"])])
def test_a_way_past_that_leaves_the_fence_is_flown_as_a_transit_leg(name, methods):
    sc = load_scenario(DATA / f"{name}.yaml")
    for method, o in compare(sc, methods).outcomes.items():
        # the checker holds every non-transit segment to the fence (SPEC §14)
        assert check_flight(sc, o.flight.path, o.flight.home[:2]) == [], method
        assert any("a transit leg" in w for w in o.result.warnings), method
        assert int(SegmentKind.TRANSIT) in set(o.result.path.kinds.tolist()), method


def test_home_inside_a_zone_under_auto_sweep_says_so_not_no_cell_kept():
    # the batch's generator drew a zone over home on paper-2 (seed 273): every candidate's whole
    # flight was infinite, and the error blamed the grid
    doc = {"area": {"polygon": [[-50, -50], [150, -50], [150, 100], [-50, 100]]},
           "no_fly_zones": [{"polygon": [[-10, -10], [10, -10], [10, 10], [-10, 10]]}],
           "origin": {"lat": 43.7, "lon": 10.4, "alt": 5.0},
           "grid": {"cell_width": 20, "cell_length": 15, "sweep_angle": "auto"}}
    sc = parse_scenario(doc, Path("home-in-zone.yaml"))
    with pytest.raises(ScenarioError, match=r"origin: home \(0\.0, 0\.0\) has no way"):
        plan_coverage(sc)


def test_mend_keeps_the_path_when_dropping_bad_vertices_was_enough():
    sc = load_scenario(DATA / "gen-1676-paper-2.yaml")
    for method, o in compare(sc, ["basic", "basic-edge"]).outcomes.items():
        assert check_flight(sc, o.flight.path, o.flight.home[:2]) == [], method


def test_a_union_that_loses_part_of_a_swath_with_its_vertices_kept():
    sc = load_scenario(DATA / "gen-0626-paper-2.yaml")
    cmp = compare(sc, ["eaoa", "discard"])
    e, d = cmp.outcomes["eaoa"], cmp.outcomes["discard"]
    assert e.metrics.coverage >= d.metrics.coverage  # SPEC §8.5
    g = cmp.coverage.grid
    seen = footprint_region(e.result.path, g.cell_width, g.cell_length, sc.uav.altitude)
    # oracle: the swaths united one at a time
    pts = e.result.path.merged().points
    ref = shapely.Polygon()
    for k in range(len(pts) - 1):
        ref = ref.union(footprint_region(FlightPath.from_points(pts[k:k + 2]), g.cell_width,
                                         g.cell_length, sc.uav.altitude))
    assert abs(seen.area - ref.area) < 1e-3 * ref.area


def _flown_keeps_spec_8(sc, methods):
    """Each method's outcome, once its whole flight passes `check_flight` and every vertex it
    flies keeps the clearance from each solid (oracle: the solid's own distance)."""
    c = sc.uav.clearance
    outcomes = compare(sc, methods).outcomes
    for method, o in outcomes.items():
        assert o.flight is not None, method
        assert check_flight(sc, o.flight.path, o.flight.home[:2]) == [], method
        flown = o.result.path.points
        for ob in sc.obstacles:
            assert np.all(np.asarray(ob.distance(flown)) >= c - 1e-9), (method, ob.name)
    return outcomes


@pytest.mark.parametrize("name", ["gen-2341-paper-1", "gen-3445-paper-1"])
def test_runs_with_only_bad_corners_between_them_are_chained(name):
    sc = load_scenario(DATA / f"{name}.yaml")
    cov = plan_coverage(sc)
    pts = cov.path.points
    turning = np.ones(len(pts), dtype=bool)
    turning[np.asarray(cov.cell_vertex)] = False
    c = sc.uav.clearance  # oracle: each solid's own distance at the phase-1 corners
    inside = [k for k in np.flatnonzero(turning)
              if min(float(ob.distance(pts[k:k + 1])[0]) for ob in sc.obstacles) < c]
    assert inside, "the scene still has a phase-1 corner inside an obstacle's clearance"
    _flown_keeps_spec_8(sc, BYPASSING)  # the bad corners are not flown


def test_a_chained_run_whose_virtual_end_is_in_an_obstacle_stops_above_it():
    sc = load_scenario(DATA / "gen-2532-demo.yaml")
    for method, o in _flown_keeps_spec_8(sc, ["basic", "flyover"]).items():
        assert any("left uncovered: no admissible bypass" in w for w in o.result.warnings), method


@pytest.mark.parametrize("name", ["gen-4665-liechtenstein-farm", "gen-4940-paper-2",
                                  "gen-5210-paper-2", "gen-6894-demo"])
def test_a_route_to_an_end_just_beyond_the_clearance_keeps_the_clearance(name):
    sc = load_scenario(DATA / f"{name}.yaml")
    c = sc.uav.clearance
    pts = plan_coverage(sc).path.points
    # oracle: each solid's own distance at the phase-1 vertices; a clear one inside a coarse outline
    dist = np.min([np.asarray(ob.distance(pts)) for ob in sc.obstacles], axis=0)
    held = [k for k in np.flatnonzero(dist >= c)
            if any(level_footprint(ob, pts[k, 2], c).covers(shapely.Point(pts[k, :2]))
                   for ob in sc.obstacles)]
    assert held, "no clear phase-1 vertex inside an obstacle's level outline"
    _flown_keeps_spec_8(sc, BYPASSING)


def test_a_chained_run_whose_straight_way_to_above_its_end_crosses_a_zone_routes_round_it():
    """gen-9885: ``basic``'s run ends at a virtual A″ inside a box and is chained to the next run;
    the straight way from A to above A″ crosses a no-fly zone. Both top-view methods had no plan
    while the others planned; a level route round the zone to above A″ is now taken."""
    sc = load_scenario(DATA / "gen-9885-liechtenstein-farm.yaml")
    for method, o in _flown_keeps_spec_8(sc, ["basic", "basic-edge"]).items():
        assert any("left uncovered" in w for w in o.result.warnings), method
