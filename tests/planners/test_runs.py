"""Blocked visits and blocked runs on the phase-1 path (eaoa.planners.runs, SPEC §4)."""

from __future__ import annotations

import numpy as np
import pytest
from planner_scenes import H, field, plan, rect

from eaoa.planners.runs import (
    blocked_runs,
    blocked_visits,
    cell_obstacle_mask,
    visit_directions,
    visit_points,
)
from eaoa.planners.types import BlockTest
from eaoa.scene.solids import Box, Cylinder

C = 0.5  #: the field's clearance [m]


def _runs(obstacles, mode=BlockTest.FRONTAL):
    ctx, cov = plan(field(obstacles))
    blocked = blocked_visits(cov, ctx.scene, H, C, mode=mode)
    return cov, blocked, blocked_runs(cov, blocked)


def test_visits_follow_the_boustrophedon():
    _, cov = plan(field())
    pts = visit_points(cov)
    dirs = visit_directions(cov)
    assert pts[:3] == pytest.approx(np.array([[35.0, 5.0], [35.0, 15.0], [35.0, 25.0]]))  # column 0, north
    assert np.allclose(dirs[:10], [0.0, 1.0]) and np.allclose(dirs[10:20], [0.0, -1.0])
    assert cov.cells[10].tolist() == [9, 1]  # column 1 flown south from the top row


def test_one_box_on_one_sweep_line_is_one_run_of_its_cell():
    cov, blocked, runs = _runs([Box(rect(33, 43, 37, 47), 0.0, 20.0, name="shed")])
    assert np.flatnonzero(blocked).tolist() == [4]
    (run,) = runs
    assert (run.line, run.first, run.last, run.n) == (0, 4, 4, 1)
    assert cov.cells[run.first].tolist() == [4, 0]
    assert not run.a_virtual and not run.a2_virtual
    assert run.a == pytest.approx([35.0, 35.0]) and run.a2 == pytest.approx([35.0, 55.0])  # cells 3 and 5
    assert np.allclose(run.u, [0.0, 1.0]) and np.allclose(run.r, [1.0, 0.0])  # right = east
    assert run.t_end == pytest.approx(20.0)
    assert run.point(10.0, 2.0) == pytest.approx([37.0, 45.0])


def test_a_long_box_makes_one_run_of_two_cells():
    _, _, runs = _runs([Box(rect(33, 43, 37, 57), 0.0, 20.0)])
    (run,) = runs
    assert (run.first, run.last, run.n) == (4, 5, 2)
    assert run.a2 == pytest.approx([35.0, 65.0]) and run.t_end == pytest.approx(30.0)


def test_runs_at_the_ends_of_a_line_have_virtual_anchors():
    _, _, runs = _runs([Cylinder(35.0, 5.0, 1.0, 0.0, 20.0), Cylinder(35.0, 95.0, 1.0, 0.0, 20.0)])
    first, last = runs
    assert first.a_virtual and not first.a2_virtual
    assert first.a == pytest.approx([35.0, -5.0])  # one cell before the line's start
    assert last.a2_virtual and not last.a_virtual
    assert last.a2 == pytest.approx([35.0, 105.0])


def test_two_separate_boxes_on_one_line_are_two_runs_in_path_order():
    _, _, runs = _runs([Box(rect(33, 63, 37, 67), 0.0, 20.0), Box(rect(33, 23, 37, 27), 0.0, 20.0)])
    assert [(r.first, r.last) for r in runs] == [(2, 2), (6, 6)]


def test_a_low_obstacle_blocks_the_top_view_only():
    low = [Box(rect(33, 43, 37, 47), 0.0, 4.0)]  # 6 m below the flight
    _, frontal, _ = _runs(low, BlockTest.FRONTAL)
    _, top, runs = _runs(low, BlockTest.TOP_VIEW)
    assert not frontal.any()
    assert np.flatnonzero(top).tolist() == [4] and len(runs) == 1
    _, by_value, _ = _runs(low, "2d")  # the enum's values are accepted too
    assert (by_value == top).all()


def test_clearance_decides_a_grazing_obstacle():
    # the box's side is 0.4 m from the track (x = 35): within the 0.5 m clearance
    _, blocked, _ = _runs([Box(rect(35.4, 43, 38, 47), 0.0, 20.0)])
    assert np.flatnonzero(blocked).tolist() == [4]
    _, blocked, _ = _runs([Box(rect(35.6, 43, 38, 47), 0.0, 20.0)])
    assert not blocked.any()


def test_unknown_mode_is_refused():
    ctx, cov = plan(field([Box(rect(33, 43, 37, 47), 0.0, 20.0)]))
    with pytest.raises(ValueError, match="mode"):
        blocked_visits(cov, ctx.scene, H, C, mode="4d")


def test_cell_obstacle_mask_marks_the_cells_an_inflated_footprint_meets():
    ctx, cov = plan(field([Box(rect(33, 43, 37, 47), 0.0, 4.0)]))
    mask = cell_obstacle_mask(cov.grid, ctx.scene, C)
    assert np.argwhere(mask).tolist() == [[4, 0]]
    # on a cell border it meets both neighbours
    ctx, cov = plan(field([Cylinder(35.0, 50.0, 1.0, 0.0, 4.0)]))
    assert np.argwhere(cell_obstacle_mask(cov.grid, ctx.scene, C)).tolist() == [[4, 0], [5, 0]]


def test_no_obstacle_no_run():
    _, blocked, runs = _runs([])
    assert not blocked.any() and runs == []
