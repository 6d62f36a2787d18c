"""Phase 2's walk along the coverage path, shared by the bypassing methods (SPEC §6).

`walk` finds the blocked runs, asks the method's `TargetPolicy` where to go on P for each run,
splices the first admissible bypass (`eaoa.planners.detour`) and falls back, in order, to the
2-D detour round the footprints and to leaving the run's cells uncovered. It then checks the
whole path once more and re-routes, round the inflated footprints, any other segment (a
transition between sweep lines, a leg to a virtual A) that comes too close to an obstacle.

Runs are walked in path order and each one's "vertex before" is where the previous bypass
really left the UAV (its last S when it skipped a virtual A″). Leaving a run uncovered
(`_skip`) tries every level of the altitude band from the ceiling down, with or without the
virtual A/A″, and at the path's start (end) starts (ends) the mission after (before) the run;
only when none of these is admissible does it raise `InfeasibleError`. After the walk,
`eaoa.planners.mend.mend` re-routes whatever else breaks the rules.

The result holds one `RunOutcome` per run (`eaoa.planners.types`): its cells, the obstacles
within clearance of the straight track A → A″ (all those in the corridor when none is), the
shape flown, the target, the policy's decision and notes.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import Protocol

import numpy as np
import shapely

from eaoa.avoidance.types import Decision
from eaoa.errors import InfeasibleError
from eaoa.path import Path
from eaoa.planners.context import PlanContext
from eaoa.planners.detour import (
    MARGIN,
    Bypass,
    PathChecker,
    bypass_run,
    first_candidate,
    level_route,
    route_2d,
    run_vertices,
    segments_ok_each,
    splice,
)
from eaoa.planners.mend import climb_points, scene_near
from eaoa.planners.runs import Run, blocked_runs, blocked_visits
from eaoa.planners.types import (
    BlockTest,
    BypassShape,
    ObstacleRef,
    PlanResult,
    RunOutcome,
    Target,
)
from eaoa.scenario.types import Scenario
from eaoa.scene.common import label
from eaoa.scene.index import Scene
from eaoa.topview.types import CoveragePlan

__all__ = ["Proposal", "RunContext", "TargetPolicy", "corridor", "walk", "walked"]

#: The note of a run whose 2-D detour was flown instead of the held 3-D bypass.
CHEAPER_2D_NOTE = "2-D detour flown: cheaper than holding S over the obstacle"


@dataclass(frozen=True, eq=False)
class RunContext:
    """What a policy may look at for one blocked run."""

    plan: PlanContext
    run: Run
    altitude: float  #: H [m]
    in_way: tuple[int, ...]  #: obstacles (indices in scene) in the run's corridor

    @property
    def scenario(self) -> Scenario:
        return self.plan.scenario

    @property
    def scene(self) -> Scene:
        return self.plan.scene


@dataclass(frozen=True, eq=False)
class Proposal:
    """A policy's answer: targets in order of preference, and its decision (for reports).

    ``fallback`` computes further targets, tried only when none of ``targets`` fits (the 2-D
    detour behind EAOA's decision costs a few shapely operations: most runs never need it).
    """

    targets: tuple[Target, ...]
    decision: Decision | None = None
    notes: tuple[str, ...] = field(default=())
    fallback: Callable[[], Sequence[Target]] | None = None

    def all_targets(self) -> Iterator[Target]:
        """``targets``, then the fallback's, computed on first need (once)."""
        yield from self.targets
        yield from self._later

    @cached_property
    def _later(self) -> tuple[Target, ...]:
        return tuple(self.fallback()) if self.fallback is not None else ()


class TargetPolicy(Protocol):
    """Where a method wants the UAV on P for a blocked run."""

    name: str
    mode: BlockTest  #: which cells it sees as blocked

    def propose(self, ctx: RunContext) -> Proposal: ...


@dataclass(frozen=True, eq=False)
class _Step:
    """One blocked run as the walk sees it before settling it."""

    ctx: RunContext
    span: tuple[int, int]  #: path-vertex indices (i0, i1) the bypass goes between
    chained: bool  #: ends at a virtual A″ right before the next run's virtual A
    after_prev: bool  #: starts at a virtual A inside the previous run's span
    blockers: tuple[int, ...]  #: the obstacles the run is about (indices in scene)
    proposal: Proposal

    @property
    def run(self) -> Run:
        return self.ctx.run


@dataclass(frozen=True, eq=False)
class _Settled:
    """How the walk settled one run: the bypass, the vertices flown before and after it (the
    previous one's end for a chained run; None where the path has none), and its own notes."""

    bypass: Bypass
    before: np.ndarray | None
    after: np.ndarray | None
    notes: tuple[str, ...] = ()


def corridor(scene: Scene, run: Run, half_width: float, clearance: float) -> tuple[int, ...]:
    """Obstacles whose footprint meets the run's corridor from A to A″, widened by clearance."""
    if len(scene) == 0:
        return ()
    return tuple(
        scene.in_corridor(run.a, run.u, -clearance, run.t_end + clearance, half_width + clearance)
    )


def walked(ctx: PlanContext, coverage: CoveragePlan, policy: TargetPolicy) -> PlanResult:
    """`walk`, once per context, phase-1 plan and policy: `compare` plans ``basic`` and
    ``basic-edge`` once where ``eaoa-energy``'s safeguard needs them too."""
    return ctx.memo("walk", (policy, coverage), lambda: walk(ctx, coverage, policy))


def walk(ctx: PlanContext, coverage: CoveragePlan, policy: TargetPolicy) -> PlanResult:
    """Plan the mission of a bypassing method over phase 1's coverage path (SPEC §6)."""
    H = ctx.scenario.uav.altitude
    checker = ctx.checker
    pts = coverage.path.points
    blocked = blocked_visits(coverage, ctx.scene, H, checker.clearance, mode=policy.mode)
    steps = _steps(ctx, coverage, policy, blocked_runs(coverage, blocked))
    anchors = _anchor_vertices(steps, checker, pts)
    quick, checked = _first_choices(steps, checker, pts, H, anchors)
    settled: list[_Settled] = []
    warnings: list[str] = []
    last_point: np.ndarray | None = None  # where the previous bypass left the UAV
    tick = ctx.report(f"runs ({policy.name})")  # the progress bar's per-run hook
    for k, st in enumerate(steps):
        if tick is not None:
            tick(k, len(steps))
        run = st.run
        # the vertex flown just before a virtual A: a phase-1 vertex (`_anchor_vertices`), or
        # the end of the previous bypass when that one ends at a virtual A″ right before this run
        before, after = anchors[k]
        if before is not None and st.after_prev and last_point is not None:
            before = last_point
        bp = quick[k]
        if bp is None:
            bp = bypass_run(run, st.proposal.all_targets(), checker, H, st.ctx.in_way, before,
                            after, st.chained, known=checked.get(k))
        if bp is None:
            bp = route_2d(run, checker, H, before, after, st.chained)
            if bp is not None:
                warnings.append(f"run at cells {_cells(coverage, run)}: 2-D detour (no 3-D bypass fits)")
        if bp is None:
            bp = _skip_or_leave(run, checker, H, before, after, st.chained)
            warnings.append(f"cells {_cells(coverage, run)} left uncovered: no admissible bypass"
                            + ("; the way past leaves the area plus half a cell (a transit leg)"
                               if bp.transit else ""))
        settled.append(_Settled(bp, before, after))
        last_point = _end_point(bp, before, H)
    if tick is not None:
        tick(len(steps), len(steps))
    for k, bp in _cheaper_fallbacks(steps, settled, checker, _bypass_cost(ctx), coverage).items():
        settled[k] = replace(settled[k], bypass=bp, notes=(CHEAPER_2D_NOTE,))
    unseen = _unseen_cells(coverage, steps, settled, H)
    for k, cells in unseen.items():
        settled[k] = replace(settled[k], notes=(
            *settled[k].notes,
            f"cells {cells} not seen: the bypass passes them more than half a cell aside"))
        warnings.append(f"cells {cells} left uncovered: the way past the obstacles passes them "
                        "more than half a cell aside")
    outcomes = tuple(_outcome(coverage, ctx.scene, st, done)
                     for st, done in zip(steps, settled, strict=True))
    return walk_result(policy.name, coverage, settled, outcomes, unseen, warnings, blocked, H)


def walk_result(method: str, coverage: CoveragePlan, settled: Sequence[_Settled],
                outcomes: Sequence[RunOutcome], unseen: dict[int, list[tuple[int, int]]],
                warnings: Sequence[str], blocked: np.ndarray, H: float) -> PlanResult:
    """The plan of a walk: the bypasses spliced into phase 1's path; uncovered, every cell of a
    run passed without covering it and those a covering bypass passes too far aside
    (``unseen`` by run index)."""
    path = splice(coverage.path, coverage.cell_vertex, [d.bypass for d in settled], H).merged()
    return PlanResult(
        method=method,
        path=path,
        uncovered_cells=tuple(c for k, o in enumerate(outcomes)
                              for c in (o.cells if not o.covered else unseen.get(k, ()))),
        runs=tuple(outcomes),
        warnings=tuple(warnings),
        blocked_cells=int(blocked.sum()),
    )


def _unseen_cells(coverage: CoveragePlan, steps: list[_Step], settled: list[_Settled],
                  H: float) -> dict[int, list[tuple[int, int]]]:
    """The cells of covered runs that the bypass flown does not see (SPEC §14: counted, never
    silent): those whose centre is more than half a cell width from the bypass's top view — a
    detour round the end of a long wall, far beside the cells, leaves them unseen. {k: cells}"""
    out: dict[int, list[tuple[int, int]]] = {}
    for k, (st, done) in enumerate(zip(steps, settled, strict=True)):
        if not done.bypass.shape.covers:
            continue
        far = passed_aside(coverage, st.run, done.bypass, H, done.before, done.after)
        if far.any():
            idx = np.arange(st.run.first, st.run.last + 1)[far]
            out[k] = [(int(r), int(c)) for r, c in coverage.cells[idx]]
    return out


def passed_aside(coverage: CoveragePlan, run: Run, bp: Bypass, H: float, before, after) -> np.ndarray:
    """(run.n,) bool: the run's cells whose centre is more than half a cell width from the top
    view of ``bp`` flown from ``before`` to ``after`` (a covering bypass does not see them)."""
    half = 0.5 * coverage.grid.cell_width
    xy = bp.polyline(H, before, after)[:, :2]
    line = shapely.LineString(xy) if len(xy) > 1 else shapely.Point(xy[0])
    idx = np.arange(run.first, run.last + 1)
    centres = coverage.grid.centres(coverage.cells[idx, 0], coverage.cells[idx, 1]).reshape(-1, 2)
    return shapely.distance(line, shapely.points(centres)) > half + 1e-9


def _steps(ctx: PlanContext, coverage: CoveragePlan, policy: TargetPolicy,
           runs: list[Run]) -> list[_Step]:
    """Every blocked run with its span, corridor, blockers and the policy's proposal."""
    H, c = ctx.scenario.uav.altitude, ctx.checker.clearance
    half_width = 0.5 * coverage.grid.cell_width
    n = len(coverage.path.points)
    spans = [run_vertices(run, coverage.cell_vertex, n) for run in runs]
    corridors = [ctx.memo(("corridor", run.key, half_width, c), (),
                          lambda run=run: corridor(ctx.scene, run, half_width, c)) for run in runs]
    blockers = _blockers(ctx.scene, runs, corridors, H, c)
    joined = _joined(runs, spans, ctx.checker, coverage.path.points)
    out = []
    for k, run in enumerate(runs):
        rctx = RunContext(ctx, run, H, corridors[k])
        chained = joined[k]
        after_prev = run.a_virtual and spans[k][0] >= 0 and k > 0 and joined[k - 1]
        out.append(_Step(rctx, spans[k], chained, after_prev, blockers[k], policy.propose(rctx)))
    return out


def _joined(runs: list[Run], spans: list[tuple[int, int]], checker: PathChecker,
            pts: np.ndarray) -> list[bool]:
    """Per run, whether it is chained to the next one: the next starts at a virtual A and no
    admissible phase-1 vertex stands between them — their spans overlap, or every vertex
    between a virtual A″ and that A breaks the rules itself (a transition's corner round the
    field's notch inside the box both runs are blocked by). The next run then starts where
    this one's bypass leaves the UAV; the vertices between are dropped by `mend`."""
    out = []
    for k, run in enumerate(runs):
        nxt = runs[k + 1] if k + 1 < len(runs) else None
        if nxt is None or not nxt.a_virtual:
            out.append(False)
            continue
        lo, hi = spans[k][1], spans[k + 1][0]
        between = pts[max(lo, 0): hi + 1]
        out.append(hi < lo or (run.a2_virtual and len(between) > 0
                               and not checker.unfenced.segments_ok(between, between).any()))
    return out


def _end_point(bp: Bypass, before, H: float) -> np.ndarray | None:
    """Where a bypass leaves the UAV: A″, else its last point, else A, else ``before``."""
    run = bp.run
    if bp.use_a2 or not run.a2_virtual:
        return np.array([*run.a2, H])
    if len(bp.points):
        return np.asarray(bp.points[-1], dtype=float)
    if bp.use_a and run.a_virtual:
        return np.array([*run.a, H])
    return before


def _bypass_cost(ctx: PlanContext) -> Callable[[np.ndarray], float]:
    """Energy [kJ] of a short polyline (M, 3) under the scenario's model, turns included."""
    model = ctx.energy
    v, w = ctx.scenario.uav.speed, ctx.scenario.uav.rotation_rate

    def cost(points: np.ndarray) -> float:
        return float(model.breakdown(Path.from_points(points).merged(), v, w).total_kj)

    return cost


def _flown(bp: Bypass, pts: np.ndarray, span: tuple[int, int], done: _Settled, H: float):
    """The polyline a bypass makes the UAV fly, from the vertex before A to the one after A″
    (so the turns at A and A″ count)."""
    run = bp.run
    i0, i1 = span
    head = done.before if run.a_virtual else (pts[i0 - 1] if i0 >= 1 else None)
    tail = done.after if run.a2_virtual else (pts[i1 + 1] if i1 + 1 < len(pts) else None)
    return bp.polyline(H, head, tail)


def _checked(cands: list[tuple[int, Bypass, np.ndarray]], checker: PathChecker) -> list[bool]:
    """Whether each candidate's polyline keeps every rule: one clearance query for all."""
    return [bool(ok.all()) for ok in segments_ok_each(checker, [poly for _, _, poly in cands])]


#: A ``direct`` EAOA bypass is priced against the 2-D way only when it climbs more than this. [m]
_CLIMB_WORTH_PRICING = 1.0


def _cheaper_fallbacks(steps: list[_Step], settled: list[_Settled], checker: PathChecker,
                       energy, coverage: CoveragePlan) -> dict[int, Bypass]:
    """Runs whose EAOA bypass is better flown as the 2-D detour behind it: {k: Bypass}.

    The frontal decision's window is the nearest free one on the frame, not the cheapest way
    past: when the frame (Eq. 1–2, narrow on a small cell) is narrower than the obstacle, the
    only free window may be far above, and a climb costs more than stepping aside (under the
    Di Franco model a metre of climb costs about four of cruise); when the straight legs would
    graze the obstacle so that S is held over its depth, stepping aside can cost less too.
    Energy-aware, the planner then flies the cheapest of its bypass and the 2-D detours behind
    it (both sides; the run's notes say so; the decision is kept for the reports) — unless it
    passes more of the run's cells unseen (coverage first, SPEC §18). Runs chained to a
    neighbour keep their bypass; the 2-D alternatives are checked in one query.
    """
    pts = coverage.path.points
    cands = []
    for k, (st, done) in enumerate(zip(steps, settled, strict=True)):
        proposal, bp = st.proposal, done.bypass
        if (proposal.fallback is None or not proposal.targets or bp.target is None
                or not any(bp.target is t for t in proposal.targets)
                or st.chained or st.after_prev):
            continue
        if bp.shape == BypassShape.DIRECT and bp.target.z <= st.ctx.altitude + _CLIMB_WORTH_PRICING:
            continue  # a level or nearly level step aside: the 2-D way is no cheaper
        for target in list(proposal.fallback())[:2]:
            alt, poly = first_candidate(st.run, target, checker, st.ctx.altitude,
                                        st.ctx.in_way, done.before, done.after)
            cands.append((k, alt, poly))
    out: dict[int, Bypass] = {}
    best: dict[int, float] = {}
    unseen: dict[int, int] = {}  #: cells the run's own bypass passes unseen
    for (k, alt, _), good in zip(cands, _checked(cands, checker), strict=True):
        if not good:
            continue
        done, H, span, run = settled[k], steps[k].ctx.altitude, steps[k].span, steps[k].run
        if k not in best:
            best[k] = energy(_flown(done.bypass, pts, span, done, H))
            unseen[k] = passed_aside(coverage, run, done.bypass, H, done.before, done.after).sum()
        if passed_aside(coverage, run, alt, H, done.before, done.after).sum() > unseen[k]:
            continue
        e = energy(_flown(alt, pts, span, done, H))
        if e < best[k]:
            best[k], out[k] = e, alt
    return out


#: How many phase-1 vertices beyond a virtual A / A″ `_anchor_vertices` looks for one that is
#: admissible itself.
_ANCHOR_LOOKAHEAD = 3


def _anchor_vertices(steps: list[_Step], checker: PathChecker, pts) -> list[tuple]:
    """Per run, (before, after): the phase-1 vertex flown just before a virtual A and just after
    a virtual A″ (None where the run has none, or where the vertex after belongs to the next,
    chained run, which checks the leg from this bypass's end itself).

    A vertex that breaks the rules itself (a transition's corner round a no-fly zone inside a
    tree's crown clearance) can be reached by no bypass, and `mend` drops it from the path
    anyway: the nearest admissible vertex beyond it (up to `_ANCHOR_LOOKAHEAD`, never past the
    neighbouring run's span) is the one the bypass has to reach instead."""
    vertex_ok = checker.unfenced.segments_ok(pts, pts)
    out = []
    for k, st in enumerate(steps):
        run, (i0, i1) = st.run, st.span
        before = after = None
        if run.a_virtual and i0 >= 0:
            lo = max(steps[k - 1].span[1] if k > 0 else 0, i0 - _ANCHOR_LOOKAHEAD)
            j = next((j for j in range(i0, lo - 1, -1) if vertex_ok[j]), i0)
            before = pts[j]
        if run.a2_virtual and i1 < len(pts) and not st.chained:
            hi = min(steps[k + 1].span[0] if k + 1 < len(steps) else len(pts) - 1,
                     i1 + _ANCHOR_LOOKAHEAD, len(pts) - 1)
            j = next((j for j in range(i1, hi + 1) if vertex_ok[j]), i1)
            after = pts[j]
        out.append((before, after))
    return out


def _first_choices(steps: list[_Step], checker: PathChecker, pts, H: float, anchors: list[tuple]
                   ) -> tuple[list[Bypass | None], dict[int, tuple[np.ndarray, np.ndarray]]]:
    """Each run's first choice (first target, first shape, both anchors) checked in ONE
    vectorised clearance query over all runs; None where it fails or depends on the bypass
    before (a run chained to the previous one), which the walk then settles run by run. With
    them, {k: (polyline, per-segment answers)} of the first choices that fail: `bypass_run`
    starts from that same polyline and need not ask again (half its clearance time)."""
    out: list[Bypass | None] = [None] * len(steps)
    failed: dict[int, tuple[np.ndarray, np.ndarray]] = {}
    cands = []
    for k, st in enumerate(steps):
        run = st.run
        if not st.proposal.targets or st.after_prev:
            continue  # after_prev: its `before` is where the previous bypass leaves the UAV
        before, after = anchors[k]
        bp, poly = first_candidate(run, st.proposal.targets[0], checker, H, st.ctx.in_way,
                                   before, after)
        cands.append((k, bp, poly))
    answers = segments_ok_each(checker, [poly for _, _, poly in cands])
    for (k, bp, poly), ok in zip(cands, answers, strict=True):
        if ok.all():
            out[k] = bp
        else:
            failed[k] = (poly, ok)
    return out, failed


def _cells(coverage: CoveragePlan, run: Run) -> list[tuple[int, int]]:
    return [tuple(int(v) for v in coverage.cells[k]) for k in range(run.first, run.last + 1)]


def _blockers(
    scene: Scene, runs: list[Run], corridors: list[tuple[int, ...]], H: float, c: float
) -> list[tuple[int, ...]]:
    """Per run, those of its corridor's obstacles within ``c`` of the straight track A → A″ at
    H (all of them when none is: a 2-D method's run blocked by a footprint below the flight);
    one vectorised query over every (run, obstacle) pair."""
    seg = np.repeat(np.arange(len(runs)), [len(idx) for idx in corridors])
    obs = np.fromiter((i for idx in corridors for i in idx), dtype=np.intp, count=len(seg))
    if len(seg) == 0:
        return [() for _ in runs]
    a = np.array([[*run.a, H] for run in runs])
    b = np.array([[*run.a2, H] for run in runs])
    near = scene.pairs_within(a, b, seg, obs, c)
    out = []
    for k, idx in enumerate(corridors):
        hit = tuple(int(i) for i in obs[(seg == k) & near])
        out.append(hit or tuple(idx))
    return out


def _outcome(coverage: CoveragePlan, scene: Scene, st: _Step, done: _Settled) -> RunOutcome:
    obstacles = tuple(
        ObstacleRef(int(i), scene.obstacles[i].kind, scene.obstacles[i].name)
        for i in st.blockers
    )
    return RunOutcome(
        cells=tuple(_cells(coverage, st.run)),
        obstacles=obstacles,
        shape=done.bypass.shape,
        target=done.bypass.target,
        decision=st.proposal.decision,
        notes=(*st.proposal.notes, *done.notes),
    )


def _skip_or_leave(run: Run, checker: PathChecker, H: float, before, after,
                   chained: bool = False) -> Bypass:
    """`_skip` inside the fence, else — when the only way past leaves the area plus half a cell
    (an obstacle or a zone on the field's edge) — the same way without it, flown as a transit
    leg (SPEC §5: never fail while a way exists; §14: only transit legs leave the fence)."""
    try:
        return _skip(run, checker, H, before, after, chained)
    except InfeasibleError:
        if not checker.fenced:
            raise
    return replace(_skip(run, checker.unfenced, H, before, after, chained), transit=True)


def _skip(run: Run, checker: PathChecker, H: float, before, after, chained: bool = False) -> Bypass:
    """Leave the run uncovered: pass it at the ceiling when that is clear (straight up at A,
    across, down at A″), else at any lower level of the band, from the top down, else along a
    level route round the no-fly zones above the obstacles near it (or at the ceiling)."""
    step = max(checker.clearance, 0.5)
    levels = np.arange(checker.z_max, checker.z_min - 1e-9, -step)
    options = [(True, True)]
    options += [(False, True)] if run.a_virtual and before is not None else []
    options += [(True, False)] if run.a2_virtual and after is not None else []

    def first_ok(interior: np.ndarray) -> Bypass | None:
        for use_a, use_a2 in options:
            bp = Bypass(run, BypassShape.CEILING, None, interior, use_a=use_a, use_a2=use_a2)
            if checker.polyline_ok(bp.polyline(H, before, after)):
                return bp
        return None

    for z in levels:
        found = first_ok(np.array([[*run.a, z], [*run.a2, z]]))
        if found is not None:
            return found
    # a level route round the no-fly zones (and what still stands that high), above the
    # obstacles near the run or at the ceiling
    a3, a23 = np.array([*run.a, H]), np.array([*run.a2, H])
    reach = run.t_end + 4.0 * run.cell_length
    near = scene_near(checker, a3, a23, reach)
    route_levels = {checker.z_max}
    if near:
        top = max(float(checker.scene.obstacles[i].bounds()[5]) for i in near)
        route_levels.add(min(top + checker.clearance + MARGIN, checker.z_max))
    # from A (or, for a virtual A, from the vertex before it: A may stand in a no-fly zone) to
    # A″ (or the vertex after a virtual A″)
    starts = [(True, a3)] + ([(False, before)] if run.a_virtual and before is not None else [])
    stops = [(True, a23)] + ([(False, after)] if run.a2_virtual and after is not None else [])
    # the levels just above the obstacles and the ceiling first; then, before giving up, every
    # level of the band from the top down (a way under a crown or beside a zone that only a
    # lower level leaves open: SPEC §5, never fail while a way exists)
    band = [z for z in levels if all(abs(z - r) > 1e-9 for r in route_levels)]
    for z in [*sorted(z for z in route_levels if z >= H), *band]:
        for use_a, p in starts:
            for use_a2, q in stops:
                for up in climb_points(checker, p, z):  # straight up, or a step aside first
                    for down in climb_points(checker, q, z):
                        route = level_route(checker, up[-1], down[-1], z, reach)
                        if route is None:
                            continue
                        bp = Bypass(run, BypassShape.CEILING, None,
                                    np.vstack([up, route[1:-1], down[::-1]]),
                                    use_a=use_a, use_a2=use_a2)
                        if checker.polyline_ok(bp.polyline(H, before, after)):
                            return bp
    # a run at the very start (end) of the path: start (end) the mission after (before) it
    cut = np.zeros((0, 3))
    if run.a_virtual and before is None and not (run.a2_virtual and chained):
        if not run.a2_virtual or after is None or checker.polyline_ok(np.vstack([a23, after])):
            return Bypass(run, BypassShape.NONE, None, cut, use_a=False)
        return Bypass(run, BypassShape.NONE, None, cut, use_a=False, use_a2=False)
    if run.a2_virtual and after is None and not chained:
        return Bypass(run, BypassShape.NONE, None, cut, use_a=False, use_a2=False)
    if chained and run.a2_virtual:
        # a virtual A″ inside an obstacle, the next run chained to this one: stop over A″ at a
        # level of the band, and the next run comes down from there (tried last, after every
        # way that flies A″ itself)
        heads = [True] + ([False] if run.a_virtual and before is not None else [])
        for z in levels:
            for use_a in heads:
                bp = Bypass(run, BypassShape.CEILING, None, np.array([[*run.a, z], [*run.a2, z]]),
                            use_a=use_a, use_a2=False)
                if checker.polyline_ok(bp.polyline(H, before, None)):
                    return bp
        # the straight way to above A″ crosses a no-fly zone: a level route round it to there
        for z in [*sorted(z for z in route_levels if z >= H), *band]:
            for use_a, p in starts:
                for up in climb_points(checker, p, z):
                    route = level_route(checker, up[-1], np.array([*run.a2, z]), z, reach)
                    if route is None:
                        continue
                    bp = Bypass(run, BypassShape.CEILING, None, np.vstack([up, route[1:]]),
                                use_a=use_a, use_a2=False)
                    if checker.polyline_ok(bp.polyline(H, before, None)):
                        return bp
    raise InfeasibleError(
        f"no admissible way past the blocked cells from ({run.a[0]:.1f}, {run.a[1]:.1f}) to "
        f"({run.a2[0]:.1f}, {run.a2[1]:.1f}): " + _closed_because(checker, near)
    )


def _closed_because(checker: PathChecker, near: Sequence[int]) -> str:
    """Why no way is open (for the message of `InfeasibleError`): it names what stands above
    the ceiling only when something does."""
    tall = [i for i in near
            if float(checker.scene.obstacles[i].bounds()[5]) + checker.clearance > checker.z_max]
    if tall:
        obs = [checker.scene.obstacles[i] for i in tall[:3]]
        names = ", ".join(label(ob) for ob in obs)
        more = f" and {len(tall) - 3} more" if len(tall) > 3 else ""
        return (f"obstacles and no-fly zones close the way round them and {names}{more} "
                f"stand{'s' if len(tall) == 1 else ''} above uav.max_altitude "
                f"({checker.z_max:g} m) less the clearance")
    return (f"obstacles and no-fly zones close the way round them, and no level route over them "
            f"under uav.max_altitude ({checker.z_max:g} m) passes the no-fly zones")
