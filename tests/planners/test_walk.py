"""Phase 2's walk (eaoa.planners.walk): one RunOutcome per run, the fallback order, mending.

Policies here are hand-made (`Fixed`), so each test decides what the method proposes and checks
what the walk makes of it: the first admissible shape of the first admissible target, then the
2-D detour with a warning, then the run left uncovered with a warning (SPEC §5–6).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import pytest
from planner_scenes import H, check_plan, field, plan, rect
from shapely.geometry import Polygon

from eaoa.path import Path, SegmentKind
from eaoa.planners.eaoa import EaoaPolicy
from eaoa.planners.mend import mend
from eaoa.planners.types import BlockTest, BypassShape, ObstacleRef, Target
from eaoa.planners.walk import CHEAPER_2D_NOTE, Proposal, RunContext, walk
from eaoa.scene.solids import Box

SHED = Box(rect(33, 43, 37, 47), 0.0, 20.0, name="shed")  #: on column 0, row 4
DEEP = Box(rect(33, 41, 37, 49), 0.0, 15.0, name="hall")  #: 8 m deep along the track


@dataclass(frozen=True)
class Fixed:
    """A policy proposing the same targets (and fallback targets) for every run."""

    targets: tuple[Target, ...] = ()
    later: tuple[Target, ...] | None = None
    name: str = "fixed"
    mode: BlockTest = BlockTest.FRONTAL
    seen: list | None = None

    def propose(self, ctx: RunContext) -> Proposal:
        if self.seen is not None:
            self.seen.append(ctx)
        fallback: Callable[[], Sequence[Target]] | None = None
        if self.later is not None:
            later = self.later
            fallback = lambda: list(later)  # noqa: E731
        return Proposal(self.targets, notes=("fixed targets",), fallback=fallback)


def _walk(obstacles, policy, no_fly_zones=()):
    sc = field(obstacles, no_fly_zones)
    ctx, cov = plan(sc)
    result = walk(ctx, cov, policy)
    assert check_plan(sc, result.path) == [], policy.name
    return sc, result


def test_eaoa_on_one_box_gives_one_run_outcome_naming_it():
    _, result = _walk([SHED], EaoaPolicy())
    assert result.blocked_cells == 1 and result.uncovered_cells == () and result.warnings == ()
    (run,) = result.runs
    assert run.cells == ((4, 0),)
    assert run.obstacles == (ObstacleRef(0, "box", "shed"),) and run.label == "shed"
    assert run.description == "box 'shed'"
    assert run.decision is not None and run.decision.blocked and run.decision.found
    assert result.decisions == (run.decision,) and result.decision_runs == (run,)
    assert run.shape.covers and run.target.label == "eaoa"
    assert run.altitude_m == pytest.approx(run.target.z)
    assert (SegmentKind.DETOUR == result.path.kinds).any()


def test_the_walk_is_deterministic():
    _, a = _walk([SHED, Box(rect(23, 63, 27, 69), 0.0, 12.0)], EaoaPolicy())
    _, b = _walk([SHED, Box(rect(23, 63, 27, 69), 0.0, 12.0)], EaoaPolicy())
    assert np.array_equal(a.path.points, b.path.points)
    assert [(r.cells, r.shape, r.target) for r in a.runs] == [(r.cells, r.shape, r.target)
                                                              for r in b.runs]


def test_a_clear_target_is_flown_direct():
    seen = []
    _, result = _walk([SHED], Fixed((Target("aside", 5.0, H),), seen=seen))
    (run,) = result.runs
    assert run.shape is BypassShape.DIRECT and run.lateral_m == 5.0 and run.notes == ("fixed targets",)
    assert result.warnings == ()
    (ctx,) = seen  # the policy saw the run, its altitude and the obstacle in its corridor
    assert ctx.altitude == H and ctx.in_way == (0,) and ctx.scene is not None


def test_grazing_legs_hold_s_over_the_obstacle():
    _, result = _walk([SHED], Fixed((Target("beside", 3.0, H),)))
    assert result.runs[0].shape is BypassShape.HELD and result.warnings == ()


def test_later_targets_are_tried_when_the_first_fails():
    _, result = _walk([SHED], Fixed((Target("inside", 0.0, H),), later=(Target("aside", -5.0, H),)))
    (run,) = result.runs
    assert run.target.label == "aside" and run.shape is BypassShape.DIRECT


def test_no_3d_bypass_falls_back_to_the_2d_detour_with_a_warning():
    _, result = _walk([SHED], Fixed((Target("inside", 0.0, H),)))
    (run,) = result.runs
    assert run.shape is BypassShape.ROUTE_2D and run.target is None and run.covered
    assert result.uncovered_cells == ()
    assert result.warnings == ("run at cells [(4, 0)]: 2-D detour (no 3-D bypass fits)",)


def test_no_bypass_at_all_leaves_the_cells_uncovered_with_a_warning():
    # a wall across the field below the 30 m ceiling, inside a no-fly ring that closes the
    # ways round its ends
    wall = Box(rect(-3, 43, 43, 47), 0.0, 20.0, name="wall")
    ring = Polygon(rect(-1000, -1000, 1000, 1000), holes=[rect(-2, -20, 42, 120)])
    _, result = _walk([wall], Fixed(), no_fly_zones=[ring])
    assert len(result.runs) == 4  # every sweep line crosses it
    assert {r.shape for r in result.runs} == {BypassShape.CEILING}
    assert not any(r.covered for r in result.runs)
    assert sorted(result.uncovered_cells) == [(4, 0), (4, 1), (4, 2), (4, 3)]
    assert sum("left uncovered" in w for w in result.warnings) == 4
    assert result.path.points[:, 2].max() > wall.bounds()[5]


def test_a_cheaper_2d_detour_replaces_a_held_bypass_and_says_so():
    aside = Target("fallback", 5.0, H)
    _, deep = _walk([DEEP], Fixed((Target("beside", 3.0, H),), later=(aside,)))
    (run,) = deep.runs
    assert run.shape is BypassShape.DIRECT and run.target == aside
    assert run.notes == ("fixed targets", CHEAPER_2D_NOTE)
    # over a shallow box, holding S beside it stays the cheaper one
    _, shallow = _walk([SHED], Fixed((Target("beside", 3.0, H),), later=(aside,)))
    assert shallow.runs[0].shape is BypassShape.HELD
    assert CHEAPER_2D_NOTE not in shallow.runs[0].notes


def test_mend_reroutes_a_segment_through_an_obstacle():
    sc = field([SHED])
    ctx, _ = plan(sc)
    straight = Path.from_points([[35, 30, H], [35, 60, H]])
    mended, n = mend(straight, ctx.checker)
    assert n == 1 and len(mended.points) > 2
    assert check_plan(sc, mended) == []
    assert (mended.kinds == SegmentKind.DETOUR).all()
    clear = Path.from_points([[25, 30, H], [25, 60, H]])
    assert mend(clear, ctx.checker) == (clear, 0)


def test_a_proposals_fallback_is_computed_on_first_need_and_once():
    calls = []

    def later():
        calls.append(1)
        return [Target("late", 1.0, H)]

    p = Proposal((Target("first", 0.5, H),), fallback=later)
    assert next(p.all_targets()).label == "first"
    assert calls == []  # not needed yet
    assert [t.label for t in p.all_targets()] == ["first", "late"]
    assert [t.label for t in p.all_targets()] == ["first", "late"]
    assert calls == [1]
