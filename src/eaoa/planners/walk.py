"""Phase 2's walk along the coverage path, shared by the bypassing methods (SPEC §6).

`walk` finds the blocked runs, asks the method's `TargetPolicy` where to go on P for each run,
splices the first admissible bypass (`eaoa.planners.detour`) and falls back, in order, to the
2-D detour round the footprints and to leaving the run's cells uncovered. It then checks the
whole path once more and re-routes, round the inflated footprints, any other segment (a
transition between sweep lines, a leg to a virtual A) that comes too close to an obstacle.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from eaoa.avoidance.types import Decision
from eaoa.path import Path, SegmentKind
from eaoa.planners.base import PlanResult
from eaoa.planners.detour import (
    MARGIN,
    Bypass,
    PathChecker,
    Target,
    bypass_run,
    route_2d,
    run_vertices,
    splice,
)
from eaoa.planners.runs import Run, blocked_runs, blocked_visits
from eaoa.scenario.types import Scenario
from eaoa.scene.index import Scene
from eaoa.topview.sweep import NoFlyRouter
from eaoa.topview.types import CoveragePlan

__all__ = ["Proposal", "RunContext", "TargetPolicy", "corridor", "mend", "scene_of", "walk"]

log = logging.getLogger(__name__)


@dataclass(frozen=True, eq=False)
class RunContext:
    """What a policy may look at for one blocked run."""

    scenario: Scenario
    scene: Scene
    run: Run
    altitude: float  #: H [m]
    in_way: tuple[int, ...]  #: obstacles (indices in scene) in the run's corridor


@dataclass(frozen=True, eq=False)
class Proposal:
    """A policy's answer: targets in order of preference, and its decision (for reports)."""

    targets: tuple[Target, ...]
    decision: Decision | None = None
    notes: tuple[str, ...] = field(default=())


class TargetPolicy(Protocol):
    """Where a method wants the UAV on P for a blocked run."""

    name: str
    mode: str  #: "3d" (frontal view) or "2d" (top view) blocked-cell test

    def propose(self, ctx: RunContext) -> Proposal: ...


_SCENE_CACHE: list = [None, None]  # (obstacles tuple, Scene) of the last scenario planned


def scene_of(scenario: Scenario) -> Scene:
    """The scenario's obstacles as an indexed `Scene`, built once for a run of methods."""
    if _SCENE_CACHE[0] is not scenario.obstacles:
        _SCENE_CACHE[:] = [scenario.obstacles, Scene(scenario.obstacles)]
    return _SCENE_CACHE[1]


def corridor(scene: Scene, run: Run, half_width: float, clearance: float) -> tuple[int, ...]:
    """Obstacles whose footprint meets the run's corridor from A to A″, widened by clearance."""
    if len(scene) == 0:
        return ()
    return tuple(
        scene.in_corridor(run.a, run.u, -clearance, run.t_end + clearance, half_width + clearance)
    )


def walk(scenario: Scenario, coverage: CoveragePlan, policy: TargetPolicy) -> PlanResult:
    """Plan the mission of a bypassing method over phase 1's coverage path (SPEC §6)."""
    uav = scenario.uav
    H, c = uav.altitude, uav.clearance
    scene = scene_of(scenario)
    checker = PathChecker(scene, scenario.no_fly_zones, c, scenario.frame.h_min, uav.max_altitude)
    base = coverage.path
    blocked = blocked_visits(coverage, scene, H, c, mode=policy.mode)
    runs = blocked_runs(coverage, blocked)
    half_width = 0.5 * coverage.grid.cell_width
    bypasses: list[Bypass] = []
    decisions: list[Decision] = []
    uncovered: list[tuple[int, int]] = []
    warnings: list[str] = []
    run_info: list[dict] = []
    pts = base.points
    for run in runs:
        i0, i1 = run_vertices(run, coverage.cell_vertex, len(pts))
        before = pts[i0] if run.a_virtual and i0 >= 0 else None
        after = pts[i1] if run.a2_virtual and i1 < len(pts) else None
        ctx = RunContext(scenario, scene, run, H, corridor(scene, run, half_width, c))
        proposal = policy.propose(ctx)
        if proposal.decision is not None:
            decisions.append(proposal.decision)
        bp = bypass_run(run, proposal.targets, checker, H, ctx.in_way, before, after)
        if bp is None:
            bp = route_2d(run, checker, H, before, after)
            if bp is not None:
                warnings.append(f"run at cells {_cells(coverage, run)}: 2-D detour (no 3-D bypass fits)")
        if bp is None:
            bp = _skip(run, checker, H, before, after)
            cells = _cells(coverage, run)
            uncovered.extend(cells)
            warnings.append(f"cells {cells} left uncovered: no admissible bypass")
        bypasses.append(bp)
        run_info.append(_describe(coverage, run, bp, proposal))
    path = splice(base, coverage.cell_vertex, bypasses, H).merged()
    return PlanResult(
        method=policy.name,
        path=path,
        uncovered_cells=tuple(uncovered),
        decisions=tuple(decisions),
        warnings=tuple(warnings),
        info={"runs": run_info, "blocked_cells": int(blocked.sum())},
    )


def _cells(coverage: CoveragePlan, run: Run) -> list[tuple[int, int]]:
    return [tuple(int(v) for v in coverage.cells[k]) for k in range(run.first, run.last + 1)]


def _describe(coverage: CoveragePlan, run: Run, bp: Bypass, proposal: Proposal) -> dict:
    out = {
        "cells": [list(c) for c in _cells(coverage, run)],
        "shape": bp.shape,
        "target": None if bp.target is None else bp.target.label,
        "lateral_m": None if bp.target is None else float(bp.target.s),
        "altitude_m": None if bp.target is None else float(bp.target.z),
    }
    if proposal.notes:
        out["notes"] = list(proposal.notes)
    return out


def _skip(run: Run, checker: PathChecker, H: float, before, after) -> Bypass:
    """Leave the run uncovered: pass it at the ceiling when that is clear, else stop short of
    it at A and resume at A″ through the 2-D route of the no-fly zones only."""
    top = checker.z_max
    interior = np.array([[*run.a, top], [*run.a2, top]])
    head = [before] if (run.a_virtual and before is not None) else []
    tail = [after] if (run.a2_virtual and after is not None) else []
    poly = np.vstack([*head, [*run.a, H], interior, [*run.a2, H], *tail])
    if checker.polyline_ok(poly):
        return Bypass(run, "ceiling", None, interior, uncovered=True)
    from eaoa.errors import InfeasibleError

    raise InfeasibleError(
        f"no admissible way past the blocked cells near ({run.a[0]:.1f}, {run.a[1]:.1f}): "
        "raise uav.max_altitude or move the obstacle"
    )


def mend(path: Path, checker: PathChecker, scene: Scene, c: float) -> tuple[Path, int]:
    """Re-route (in 2-D, at the segment's altitude) every level segment that breaks the rules."""
    pts, kinds = path.points, path.kinds
    if len(pts) < 2:
        return path, 0
    ok = checker.segments_ok(pts[:-1], pts[1:])
    if ok.all():
        return path, 0
    bad = np.flatnonzero(~ok)
    out_pts = [pts[: bad[0] + 1]]
    out_kinds = [kinds[: bad[0]]]
    mended = 0
    for n, i in enumerate(bad):
        p, q = pts[i], pts[i + 1]
        near = scene.near(p, q, np.linalg.norm(q - p) + 10 * c + 10.0)
        zones = [scene.obstacles[j].footprint(inflate=c + MARGIN) for j in near]
        if checker.router.active:
            zones.append(checker.router.blocked)
        from eaoa.errors import InfeasibleError

        if abs(p[2] - q[2]) > 1e-9 or not zones:
            raise InfeasibleError(f"segment {i} of the path cannot be mended")
        try:
            xy = NoFlyRouter(zones, margin=MARGIN).route(p[:2], q[:2])
        except InfeasibleError as err:
            raise InfeasibleError(f"segment {i} of the path cannot be mended: {err}") from err
        mid = np.column_stack([xy[1:-1], np.full(len(xy) - 2, p[2])])
        if not checker.polyline_ok(np.vstack([p, mid, q])):
            raise InfeasibleError(f"segment {i} of the path cannot be mended")
        mended += 1
        out_pts.append(mid)
        out_pts.append(q[None])
        k = int(kinds[i])
        out_kinds.append(np.full(len(mid) + 1, k if k != SegmentKind.SWEEP else SegmentKind.DETOUR))
        nxt = bad[n + 1] if n + 1 < len(bad) else len(pts) - 1
        out_pts.append(pts[i + 2: nxt + 1])
        out_kinds.append(kinds[i + 1: nxt])
    return Path(np.vstack(out_pts), np.concatenate(out_kinds).astype(np.int8)), mended
