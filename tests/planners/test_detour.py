"""Bypass shapes, the flown polyline, 2-D routes and the splice (eaoa.planners.detour, SPEC §6).

Every polyline a test accepts is also put through the independent SPEC §8 checker of
tests/checkers.py (brute force over the solids, no `Scene`, no `PathChecker`).
"""

from __future__ import annotations

import numpy as np
import pytest
from planner_scenes import H, check_plan, field, plan, rect

from eaoa.path import SegmentKind
from eaoa.planners.detour import (
    MARGIN,
    Bypass,
    Target,
    bypass_run,
    first_candidate,
    level_footprint,
    level_route,
    route_2d,
    run_vertices,
    splice,
)
from eaoa.planners.runs import blocked_runs, blocked_visits
from eaoa.planners.types import BypassShape
from eaoa.scene.solids import Box, Cylinder, Tree

SHED = Box(rect(33, 43, 37, 47), 0.0, 20.0, name="shed")  #: on column 0, row 4
DEEP = Box(rect(33, 41, 37, 49), 0.0, 15.0, name="hall")  #: 8 m deep along the track


def _setup(*obstacles):
    sc = field(obstacles)
    ctx, cov = plan(sc)
    runs = blocked_runs(cov, blocked_visits(cov, ctx.scene, H, sc.uav.clearance))
    return sc, ctx, cov, runs


def test_bypass_shape_values_are_those_reports_print():
    assert [s.value for s in BypassShape] == ["direct", "held", "boxed", "route-2d", "ceiling",
                                             "none"]
    assert [s for s in BypassShape if not s.covers] == [BypassShape.CEILING, BypassShape.NONE]
    assert BypassShape("route-2d") is BypassShape.ROUTE_2D and BypassShape.HELD == "held"


def test_polyline_joins_before_anchors_points_and_after():
    _, _, _, (run,) = _setup(SHED)
    pts = np.array([[38.0, 45.0, 12.0]])
    bp = Bypass(run, BypassShape.DIRECT, Target("t", 3.0, 12.0), pts)
    full = bp.polyline(H, before=[35.0, 25.0, H], after=[35.0, 65.0, H])
    assert full == pytest.approx(np.array(
        [[35, 25, H], [35, 35, H], [38, 45, 12], [35, 55, H], [35, 65, H]], dtype=float))
    bare = Bypass(run, BypassShape.DIRECT, None, pts, use_a=False, use_a2=False).polyline(H)
    assert bare == pytest.approx(pts)
    assert not bp.uncovered and Bypass(run, BypassShape.CEILING, None, pts).uncovered


def test_a_target_well_aside_is_flown_direct_and_passes_the_checker():
    sc, ctx, _, (run,) = _setup(SHED)
    bp = bypass_run(run, [Target("aside", 5.0, H)], ctx.checker, H, (0,))
    assert bp.shape is BypassShape.DIRECT and bp.use_a and bp.use_a2
    assert bp.points == pytest.approx(np.array([[40.0, 45.0, H]]))  # S at t = l, s = 5 (east)
    assert check_plan(sc, bp.polyline(H)) == []


def test_a_known_answer_is_used_for_its_own_polyline_only():
    """`bypass_run(known=(polyline, answers))` takes the answers for the candidate that is that
    polyline (the walk's batched first-choice query), and asks for any other one."""
    sc, ctx, _, (run,) = _setup(SHED)
    aside = Target("aside", 5.0, H)
    _, poly = first_candidate(run, aside, ctx.checker, H, (0,))
    plain = bypass_run(run, [aside], ctx.checker, H, (0,))
    assert plain.shape is BypassShape.DIRECT  # its first candidate passes
    told_bad = np.zeros(len(poly) - 1, dtype=bool)
    trusted = bypass_run(run, [aside], ctx.checker, H, (0,), known=(poly, told_bad))
    assert trusted is not None and trusted.shape is not BypassShape.DIRECT
    other = bypass_run(run, [aside], ctx.checker, H, (0,), known=(poly + 1.0, told_bad))
    assert other.shape is BypassShape.DIRECT
    assert check_plan(sc, trusted.polyline(H)) == []


def test_direct_legs_that_graze_the_corner_hold_s_along_the_obstacle():
    sc, ctx, _, (run,) = _setup(SHED)
    target = Target("beside", 3.0, H)
    direct, poly = first_candidate(run, target, ctx.checker, H, (0,))
    assert direct.shape is BypassShape.DIRECT
    assert check_plan(sc, poly) != []  # the leg A → S passes 0.38 m from the corner (37, 43)
    bp = bypass_run(run, [target], ctx.checker, H, (0,))
    assert bp.shape is BypassShape.HELD
    c = sc.uav.clearance
    assert bp.points[:, 1] == pytest.approx([43 - c - MARGIN, 47 + c + MARGIN])  # t_in, t_out
    assert check_plan(sc, bp.polyline(H)) == []


def test_held_over_a_deep_box_climbs_before_it_and_descends_after():
    sc, ctx, _, (run,) = _setup(DEEP)
    z = 15.0 + 1.0
    bp = bypass_run(run, [Target("over", 0.0, z)], ctx.checker, H, (0,))
    assert bp.shape is BypassShape.HELD
    assert bp.points[:, 2] == pytest.approx([z, z])
    c = sc.uav.clearance
    assert bp.points[:, 1] == pytest.approx([41 - c - MARGIN, 49 + c + MARGIN])
    assert check_plan(sc, bp.polyline(H)) == []


def test_targets_are_tried_in_order_and_none_fits_inside_the_obstacle():
    sc, ctx, _, (run,) = _setup(SHED)
    inside = Target("inside", 0.0, H)
    assert bypass_run(run, [inside], ctx.checker, H, (0,)) is None
    bp = bypass_run(run, [inside, Target("aside", -5.0, H)], ctx.checker, H, (0,))
    assert bp.target.label == "aside" and bp.shape is BypassShape.DIRECT
    assert check_plan(sc, bp.polyline(H)) == []


def test_route_2d_goes_round_the_footprint_at_the_flight_level():
    sc, ctx, _, (run,) = _setup(SHED)
    bp = route_2d(run, ctx.checker, H)
    assert bp.shape is BypassShape.ROUTE_2D and bp.target is None
    poly = bp.polyline(H)
    assert poly[:, 2] == pytest.approx(np.full(len(poly), H))
    assert poly[0] == pytest.approx([35, 35, H]) and poly[-1] == pytest.approx([35, 55, H])
    assert check_plan(sc, poly) == []
    # round, not through: some vertex stands beside the shed
    assert np.abs(poly[:, 0] - 35.0).max() > 2.0 + sc.uav.clearance


def test_level_route_round_a_pole_and_a_tree_trunk_below_its_crown():
    sc, ctx, _, _ = _setup(Cylinder(20.0, 50.0, 2.0, 0.0, 30.0, name="mast"))
    route = level_route(ctx.checker, np.array([20.0, 40.0]), np.array([20.0, 60.0]), H, 40.0)
    assert route is not None and route[0, :2] == pytest.approx([20, 40])
    assert route[-1, :2] == pytest.approx([20, 60]) and len(route) > 2
    assert check_plan(sc, route) == []
    oak = Tree(0.0, 0.0, 12.0, 0.3, 3.0, 8.0)
    trunk = level_footprint(oak, 4.0, 0.5)  # below the crown: the trunk only
    crown = level_footprint(oak, 10.0, 0.5)
    assert trunk.area < 3.0 < 28.0 < crown.area  # trunk 0.3 + 0.55 m; crown ≥ π·3² at its widest


def test_splice_replaces_the_run_and_marks_the_detour():
    sc, ctx, cov, (run,) = _setup(SHED)
    bp = bypass_run(run, [Target("aside", 5.0, H)], ctx.checker, H, (0,))
    path = splice(cov.path, cov.cell_vertex, [bp], H)
    i0, i1 = run_vertices(run, cov.cell_vertex, len(cov.path.points))
    assert (i0, i1) == (3, 5)
    assert path.points[:5] == pytest.approx(np.vstack([cov.path.points[:4], bp.points]))
    assert path.points[5] == pytest.approx(cov.path.points[5])
    assert len(path.points) == len(cov.path.points)
    assert path.kinds[3:5].tolist() == [SegmentKind.DETOUR, SegmentKind.DETOUR]
    assert path.kinds[:3].tolist() == cov.path.kinds[:3].tolist()
    assert check_plan(sc, path) == []
