"""Phase-1 boustrophedon: invariants on random areas, no-fly routing, the start choice."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from _topview_helpers import check_plan, scenes
from hypothesis import HealthCheck, given, settings
from shapely import affinity
from shapely.geometry import Polygon, box

from eaoa.energy import get_model
from eaoa.errors import InfeasibleError, ScenarioError
from eaoa.metrics import turn_angles
from eaoa.path import SegmentKind
from eaoa.topview.grid import build_grid
from eaoa.topview.router import NFZ_MARGIN, NoFlyRouter
from eaoa.topview.sweep import plan_boustrophedon, sweep_candidates

H = 10.5


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scenes())
def test_invariants_on_random_areas(scene):
    area, nfz, cw, cl, angle = scene
    g = build_grid(area, nfz, cw, cl, angle, 0.1)
    if not g.kept.any():
        with pytest.raises(ScenarioError):
            plan_boustrophedon(g, H, no_fly_zones=nfz)
        return
    plan = plan_boustrophedon(g, H, no_fly_zones=nfz)
    check_plan(plan, H, nfz)
    # the chosen candidate is the least energy of the four
    model = get_model("linear")
    cands = sweep_candidates(g, H, no_fly_zones=nfz)
    energies = [model.breakdown(c.path, 8, 30).total_kj for c in cands]
    chosen = model.breakdown(plan.path, 8, 30).total_kj
    assert chosen <= min(energies) + 1e-9
    for c in cands:
        check_plan(c, H, nfz)


def test_paper_1_path():
    g = build_grid(box(0, 0, 100, 115), (), 16.667, 11.5, 90.0, 0.1)
    plan = plan_boustrophedon(g, H)
    assert len(plan.cells) == 60 and len(plan.path) == 60
    # 6 columns of 9 sweep segments, 5 column changes; 2 right-angle turns per change
    assert plan.path.length_m == pytest.approx(6 * 9 * 11.5 + 5 * 16.667, abs=1e-9)
    assert turn_angles(plan.path.points).sum() == pytest.approx(10 * 90, abs=1e-4)
    kinds = plan.path.kinds
    assert (kinds == SegmentKind.SWEEP).sum() == 54 and (kinds == SegmentKind.TRANSITION).sum() == 5
    check_plan(plan, H, ())


@pytest.mark.parametrize("corner, xy", [("sw", (8.3335, 5.75)), ("ne", (91.6665, 109.25)),
                                        ("se", (91.6665, 5.75)), ("nw", (8.3335, 109.25))])
def test_fixed_start_corner(corner, xy):
    g = build_grid(box(0, 0, 100, 115), (), 16.667, 11.5, 90.0, 0.1)
    plan = plan_boustrophedon(g, H, start=corner)
    assert plan.start_corner == corner
    # the first cell is the corner cell (the west column is 16.667 m wide from x = -0.002)
    assert np.allclose(plan.path.points[0, :2], xy, atol=2e-3)


def test_bad_start_corner():
    g = build_grid(box(0, 0, 10, 10), (), 5, 5, 0.0, 0.1)
    with pytest.raises(ScenarioError, match=r"grid\.start"):
        plan_boustrophedon(g, H, start="north")


def test_route_round_a_box_is_the_analytic_shortest_path():
    router = NoFlyRouter([box(4, -3, 6, 3)])
    a, b = np.array([0.0, 0.0]), np.array([10.0, 0.0])
    assert router.enters(a[None], b[None])[0]
    route = router.route(a, b)
    m = NFZ_MARGIN  # the route hugs the box grown by the margin (mitre corners)
    expected = 2 * math.hypot(4 - m, 3 + m) + (2 + 2 * m)
    length = np.linalg.norm(np.diff(route, axis=0), axis=1).sum()
    assert length == pytest.approx(expected, abs=1e-9)
    assert not shapely.LineString(route).relate_pattern(box(4, -3, 6, 3), "T********")
    assert np.allclose(router.route(b, a), route[::-1])


def test_route_inside_a_u_shaped_zone():
    # a U open to the north: from inside the U to below it, the route leaves through the top
    u = Polygon([(0, 0), (30, 0), (30, 30), (25, 30), (25, 5), (5, 5), (5, 30), (0, 30)])
    router = NoFlyRouter([u])
    a, b = np.array([15.0, 10.0]), np.array([15.0, -5.0])
    route = router.route(a, b)
    assert route[:, 1].max() > 30  # over the top of an arm
    line = shapely.LineString(route)
    assert not line.relate_pattern(u, "T********")


def test_enclosed_cell_is_infeasible():
    ring = Polygon([(0, 0), (50, 0), (50, 50), (0, 50)], [[(20, 20), (30, 20), (30, 30), (20, 30)]])
    router = NoFlyRouter([ring])
    with pytest.raises(InfeasibleError):
        router.route(np.array([25.0, 25.0]), np.array([60.0, 25.0]))


def test_no_fly_zone_splitting_a_column():
    # a wall across the middle column: its two pieces are one sweep line joined round the wall
    area = box(0, 0, 30, 100)
    wall = box(8, 45, 22, 55)
    g = build_grid(area, (wall,), 10, 10, 90.0, 0.1)
    plan = plan_boustrophedon(g, H, no_fly_zones=(wall,))
    check_plan(plan, H, (wall,))
    mid = plan.cells[:, 1] == 1
    assert len(set(plan.line[mid])) == 1  # one sweep line
    # half of rows 4 and 5 of the middle column is free: kept, their centres on the wall edge
    assert g.kept[4, 1] and g.kept[5, 1]
    assert len(plan.path) > len(plan.cells)  # routing waypoints were added


def test_centre_inside_no_fly_zone_is_visited_at_a_free_point():
    area = box(0, 0, 10, 30)
    nfz = box(-1, 12, 8, 18)  # covers the centre (5, 15) of the middle cell, leaves 20 % free
    g = build_grid(area, (nfz,), 10, 10, 90.0, 0.1)
    assert g.kept[1, 0]
    plan = plan_boustrophedon(g, H, no_fly_zones=(nfz,))
    check_plan(plan, H, (nfz,))
    k = int(np.flatnonzero(plan.cells[:, 0] == 1)[0])
    p = plan.path.points[plan.cell_vertex[k], :2]
    assert p[0] == pytest.approx(8 + NFZ_MARGIN) and p[1] == pytest.approx(15)


def test_no_kept_cell():
    g = build_grid(box(0, 0, 10, 10), (box(-1, -1, 11, 11),), 5, 5, 0.0, 0.1)
    with pytest.raises(ScenarioError, match="no cell is kept"):
        plan_boustrophedon(g, H, no_fly_zones=(box(-1, -1, 11, 11),))


def _relate_enters(zones, a, b):
    """The reference of `NoFlyRouter.enters` without a fence: relate "T********" per segment."""
    blocked = shapely.union_all(zones)
    geoms = [shapely.Point(p) if np.allclose(p, q, atol=1e-12, rtol=0) else
             shapely.LineString([p, q]) for p, q in zip(a, b, strict=True)]
    return np.array([shapely.relate_pattern(g, blocked, "T********") for g in geoms])


def test_enters_is_relate_interior_on_grazing_and_crossing_segments():
    # LiDAR-like cells (2 m squares, some touching at a corner only) and a rotated block: the
    # segments join their corners, their buffered corners, points on their edges and inside,
    # so that many run along an edge, touch a corner, pass through two corners or end inside
    rng = np.random.default_rng(7)
    cells = [box(2 * i, 2 * j, 2 * i + 2, 2 * j + 2) for i, j in
             [(0, 0), (1, 0), (1, 1), (3, 3), (4, 4), (6, 1), (6, 2)]]
    zones = [*cells, affinity.rotate(box(20, 0, 26, 3), 30, origin=(20, 0))]
    blocked = shapely.union_all(zones)
    corners = shapely.get_coordinates(shapely.get_parts(blocked).tolist())
    grown = shapely.get_coordinates(shapely.buffer(blocked, NFZ_MARGIN, join_style="mitre"))
    edge = shapely.get_coordinates(shapely.line_interpolate_point(
        shapely.get_exterior_ring(shapely.get_parts(blocked)[0]), [0.25, 1.5, 3.0, 7.0]))
    inner = np.array([[1.0, 1.0], [3.0, 3.0], [9.0, 9.0], [22.0, 1.5], [13.0, 4.0]])
    pts = np.unique(np.vstack([corners, grown, edge, inner]), axis=0)
    i, j = np.triu_indices(len(pts), 1)
    a, b = pts[i], pts[j]
    a = np.vstack([a, pts, rng.uniform(-2, 28, (300, 2))])  # + points, + random segments
    b = np.vstack([b, pts, rng.uniform(-2, 28, (300, 2))])
    got = NoFlyRouter(zones).enters(a, b)
    want = _relate_enters(zones, a, b)
    assert want.any() and not want.all()
    np.testing.assert_array_equal(got, want)
