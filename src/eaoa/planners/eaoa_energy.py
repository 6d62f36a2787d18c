"""Method `eaoa-energy` (beyond the paper; SPEC §18): every way past each blocked run, priced by
the scenario's energy model, chosen jointly.

For each blocked run (the frontal test of `eaoa`) the candidates are the ways the other
bypassing methods pass it, and more:

- the free windows of the frontal frame Γ: `eaoa`'s (the paper's search), `eaoa-optimal`'s
  (the nearest free window), the cheapest under the model (``window-energy``), and the
  cheapest window of each of the `REGIONS` cheapest connected regions of free windows
  (``window-1``…; a region is a set of free windows touching at half-cell steps: a gap to
  the left, one to the right, the air above);
- the climb over (`flyover`'s target), the 2-D sides of `basic` and the cell edges of
  `basic-edge`, each flown as the walk flies a target (S held across the run: ``direct``,
  ``held`` or ``boxed``, the first admissible, `eaoa.planners.detour`);
- where no target fits, the best way leaves cells unseen, or none of a bypassing method's own
  targets at the run (`_method_targets`: `flyover`'s are `basic`'s sides under a crown too
  tall to climb, `basic-edge`'s the cell's edges) has an admissible way, that method's search
  (`bypass_run`: a shape whose only failing legs `mend` can route counts there, priced
  mended: `_as_flown`) and, where a shut-out method's search finds nothing (it flies the
  route then; where no target fits, every method is shut out), the level route round the
  footprints (``route-2d``);
- leaving the run's cells uncovered (``leave``, the walk's `_skip`) — only where no way
  that covers them is admissible (coverage comes first, so it could never be taken then).

Every candidate is spliced and checked as the walk checks its bypasses (`PathChecker`, SPEC §8
and §14; all of a run's candidate polylines in one query) and priced by the scenario's energy
model over the legs and turns it changes — from the vertex before it to the one after, the
turns where it joins the path included (`eaoa.planners.pricing`: the flight model of SPEC §13
with the vehicle and payload for ``model: flight``). Its coverage is the number of the run's
cells it leaves unseen (a ``leave``, or a bypass passing cells more than half a cell aside).

The choice over the sequence of runs is a dynamic programme (`eaoa.planners.choose`): a run
chained to the one before starts where that bypass left the UAV, and two runs that share a
vertex share the turn there, so the price of a candidate depends on the candidate before it;
the DP's state is that candidate, and its choice is exact over the candidate set — coverage
first, then energy, ties to the earlier candidate (in the order above).

The guarantee (SPEC §18, checked in the tests and the batch summary): at equal coverage, the
whole-flight energy of `eaoa-energy` is at most that of `eaoa`, `eaoa-optimal`, `basic`,
`basic-edge` and `flyover` (+0.1 %), with a final safeguard where the top-view methods see
other runs (`EnergyChoicePlanner`). Under a segment-wise model (``linear``, ``zeng``,
``difranco``) and the flight model of a vehicle that stops at its waypoints the pieces' prices
add up to the path's energy exactly, so the DP's optimum is the cheapest path over the
candidates; for a vehicle that passes its waypoints (the Iris+) the prices are those of the
pieces flown from rest to rest between their neighbours — close, not additive. The
frontal methods' own ways are among the candidates of each run; `basic` and `basic-edge` see
longer runs (the top view marks cells whose obstacle stands below the flight), which
`eaoa-energy` flies straight or passes by the same sides.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np
from scipy import ndimage

from eaoa.avoidance.decide import decide
from eaoa.avoidance.objective import Candidates, CostFn
from eaoa.avoidance.optimal import free_windows
from eaoa.avoidance.types import Decision
from eaoa.errors import InfeasibleError
from eaoa.frontal.heatmap import heatmap_from_scene
from eaoa.path import Path
from eaoa.planners.basic import basic_targets
from eaoa.planners.basic_edge import edge_targets
from eaoa.planners.choose import choose
from eaoa.planners.context import PlanContext
from eaoa.planners.detour import (
    Bypass,
    _extent,
    _shapes,
    anchor_options,
    bypass_run,
    route_2d,
    segments_ok_each,
)
from eaoa.planners.eaoa import _nfz_walls, frame_for
from eaoa.planners.flyover import FlyoverPolicy
from eaoa.planners.mend import mend
from eaoa.planners.policies import BYPASSING
from eaoa.planners.pricing import Piece, price_batch, price_pieces
from eaoa.planners.runs import blocked_runs, blocked_visits
from eaoa.planners.types import BlockTest, PlanResult, Target, WayPast
from eaoa.planners.walk import (
    Proposal,
    RunContext,
    _anchor_vertices,
    _cells,
    _checked,
    _outcome,
    _Settled,
    _skip_or_leave,
    _Step,
    _steps,
    _unseen_cells,
    corridor,
    passed_aside,
    walk_result,
    walked,
)
from eaoa.topview.types import CoveragePlan

__all__ = ["REGIONS", "EnergyChoicePlanner", "EnergyChoicePolicy", "window_cost"]

#: How many regions of free windows give their cheapest window as a candidate.
REGIONS = 4


def window_cost(ctx: PlanContext, h: float) -> CostFn:
    """The detour A → S → A″ to a window at (Δs, Δz) from the drone, priced by the scenario's
    model over A − h·u → A → S → A″ → A″ + h·u (as `model_detour_cost`), every window in one
    vectorised call (`price_pieces`) [kJ]."""
    sc = ctx.scenario
    v, w = sc.uav.speed, sc.uav.rotation_rate
    H = sc.uav.altitude

    def cost(ds, dz):
        ds, dz = np.broadcast_arrays(np.asarray(ds, dtype=float), np.asarray(dz, dtype=float))
        flat_s, flat_z = ds.ravel(), dz.ravel()
        pts = np.zeros((len(flat_s), 5, 3))
        pts[:, :, 0] = np.array([-h, 0.0, h, 2 * h, 3 * h])
        pts[:, :, 2] = H
        pts[:, 2, 1] = flat_s
        pts[:, 2, 2] = H + flat_z
        return price_batch(ctx.energy, pts, 1, 3, v, w).reshape(ds.shape)

    return cost


def _region_targets(decision: Decision, cost: CostFn, count: int, H: float) -> list[Target]:
    """The cheapest window of each of the ``count`` cheapest regions of free windows (ties:
    the nearer window, then the module's rule of `eaoa.avoidance.objective`)."""
    hm = decision.heatmap
    if hm is None or not decision.blocked or count <= 0:
        return []
    rows, cols = free_windows(hm.sub == 0)
    if len(rows) == 0:
        return []
    cands = Candidates(frame=hm.frame, m_cell=decision.drone_cell, sub_rows=rows, sub_cols=cols)
    lat, alt = cands.centres()
    ds, dz = lat - decision.drone[0], alt - decision.drone[1]
    e = np.asarray(cost(ds, dz), dtype=float)
    grid = np.zeros((hm.sub.shape[0] - 1, hm.sub.shape[1] - 1), dtype=bool)
    grid[rows, cols] = True
    labels, _ = ndimage.label(grid, structure=np.ones((3, 3), dtype=bool))
    lab = labels[rows, cols]
    # each region's first window by (cost, distance, row, col): among those at the region's
    # least cost (all of them where a cost is NaN, which sorts last)
    least = np.full(labels.max() + 1, np.inf)
    np.minimum.at(least, lab, e)
    keep = np.flatnonzero(e == least[lab]) if np.isfinite(e).all() else np.arange(len(e))
    near = Candidates(hm.frame, decision.drone_cell, rows[keep], cols[keep]).distances()
    order = keep[np.lexsort((cols[keep], rows[keep], near, e[keep]))]
    _, first = np.unique(lab[order], return_index=True)
    best = order[first]
    best = best[np.lexsort((best, e[best]))][:count]
    return [Target(f"window-{n + 1}", float(ds[i]), float(H + dz[i])) for n, i in enumerate(best)]


def _sides(ctx: RunContext) -> list[Target]:
    """`basic`'s two sides (nearer first) and `basic-edge`'s two cell edges on those sides."""
    sides = basic_targets(ctx)
    return [*sides, *edge_targets(ctx, sides)]


@dataclass(frozen=True)
class EnergyChoicePolicy:
    """The targets of every way past a run (module doc), in order of preference."""

    name: str = "eaoa-energy"
    mode: BlockTest = BlockTest.FRONTAL
    regions: int = REGIONS

    def propose(self, ctx: RunContext) -> Proposal:
        sc, run = ctx.scenario, ctx.run
        c, H = sc.uav.clearance, sc.uav.altitude
        frame = frame_for(ctx)
        walls = _nfz_walls(ctx)

        def render(fr):
            idx = corridor(ctx.scene, run, 0.5 * fr.width, c)
            obstacles = [ctx.scene.obstacles[i] for i in idx] + walls
            return heatmap_from_scene(fr, obstacles, run.a, run.u, (0.0, run.t_end), c)

        cost = window_cost(ctx.plan, run.cell_length)
        heat = render(frame)
        kw = dict(render=render, max_growth=max(sc.frame.max_growth, 0),
                  max_altitude=sc.uav.max_altitude)
        m = 0.5 * frame.width
        paper = decide(heat, m, H, strategy="paper", **kw)
        nearest = decide(heat, m, H, strategy="optimal", **kw)
        targets: list[Target] = []
        for label, d in (("eaoa", paper), ("eaoa-optimal", nearest)):
            if d.blocked and d.found and d.offset is not None:
                ds, dz = d.offset
                targets.append(Target(label, float(ds), float(H + dz)))
        targets += _region_targets(nearest, cost, self.regions, H)
        targets += FlyoverPolicy().propose(ctx).targets
        return Proposal(tuple(targets), nearest, fallback=lambda: _sides(ctx))


@dataclass(frozen=True, eq=False)
class _Way:
    """One candidate way past a run: its label, bypass, the vertices around it, its parent
    group (the end point of the run before it starts from; None: any), cells left unseen, and
    whether it was found admissible (its polyline, which holds its core, checked: SPEC §8)."""

    label: str
    bypass: Bypass
    before: np.ndarray | None
    after: np.ndarray | None
    group: int | None
    unseen: int
    admissible: bool = False

    def core(self, H: float) -> np.ndarray:
        """What it changes (K, 3): from the path vertex it leaves to the one it rejoins."""
        run = self.bypass.run
        return self.bypass.polyline(H, self.before if run.a_virtual else None,
                                    self.after if run.a2_virtual else None)

    def end(self, H: float) -> tuple:
        """Where it leaves the UAV (the walk's end point: A″, else its last point)."""
        return tuple(float(v) for v in np.round(self.core(H)[-1], 9))


#: Ways checked per query when only the best of a run's ways matters (`_ways`, ``lazy``).
_BATCH = 6


def _unseen(run, coverage: CoveragePlan, bp: Bypass, H: float, before, after) -> int:
    """The run's cells a way leaves unseen: all when it does not cover them, else those more
    than half a cell from its top view (as the walk counts them: `passed_aside`)."""
    if not bp.shape.covers:
        return run.n
    return int(passed_aside(coverage, run, bp, H, before, after).sum())


def _options(st: _Step, ctx: PlanContext, coverage: CoveragePlan, H: float, before, after,
             group: int | None) -> list[_Way]:
    """Every way the targets of a run can be flown (not yet checked), in the walk's order:
    target by target (equal targets once), shape by shape, from both anchors or without them.
    Their ``unseen`` is the walk's count (`_unseen`): none within half a cell of the track (S
    is held across the run's cells); farther aside, the legs to and from S may still pass a
    cell's centre within half a cell (gen-1458-demo: `eaoa`'s window 8.8 m aside of 7.9 sees
    both cells, as the walk counts them), so those are measured."""
    run, checker = st.run, ctx.checker
    targets: dict[tuple, Target] = {}
    for t in st.proposal.all_targets():
        targets.setdefault((round(t.s, 9), round(t.z, 9)), t)
    extent = _extent(run, checker.scene, st.ctx.in_way)
    options = anchor_options(run)
    half = 0.5 * coverage.grid.cell_width
    out = []
    for t in targets.values():
        far = abs(t.s) > half + 1e-9
        for shape, interior in _shapes(run, t, extent, checker.clearance):
            for use_a, use_a2 in options:
                bp = Bypass(run, shape, t, interior, use_a=use_a, use_a2=use_a2)
                out.append(_Way(t.label, bp, before, after, group,
                                _unseen(run, coverage, bp, H, before, after) if far else 0))
    return out


def _best_admissible(jobs: dict[int, tuple[list[_Way], np.ndarray]], checker,
                     H: float) -> dict[int, tuple[int | None, int]]:
    """For each run k of ``jobs`` ({k: (ways, order)}), the first admissible way in ``order``
    and how many were checked: `_BATCH` ways per run per round, every run's in one query."""
    out: dict[int, tuple[int | None, int]] = {}
    pos = dict.fromkeys(jobs, 0)
    while pos:
        cands, owner = [], []
        for k, p in pos.items():
            ways, order = jobs[k]
            for i in order[p: p + _BATCH]:
                w = ways[i]
                cands.append((k, w.bypass, w.bypass.polyline(H, w.before, w.after)))
                owner.append((k, int(i)))
        good = _checked(cands, checker)
        hits: dict[int, int] = {}
        for (k, i), g in zip(owner, good, strict=True):
            if g and k not in hits:
                hits[k] = i
        for k in list(pos):
            ways, order = jobs[k]
            step = min(_BATCH, len(order) - pos[k])
            if k in hits:
                rank = int(np.flatnonzero(order == hits[k])[0])
                out[k] = (hits[k], rank + 1)
                del pos[k]
            elif pos[k] + step >= len(order):
                out[k] = (None, len(order))
                del pos[k]
            else:
                pos[k] += step
    return out


def _method_targets(st: _Step) -> tuple[tuple[str, ...], ...]:
    """The targets each bypassing method tries before its 2-D route at this run, by label, in
    its order: `eaoa` and `eaoa-optimal` their window, then `basic`'s sides (the sides alone
    when the search finds none); `flyover` the climb alone — `basic`'s sides when the
    obstacles are too tall to fly over, no target at all when none stands on the track;
    `basic` its sides; `basic-edge` the cell's edges, then the sides (on a run its top view
    sees as the frontal test does; elsewhere the safeguard plans it)."""
    fly = FlyoverPolicy().propose(st.ctx)
    sides = ("basic-left", "basic-right")
    flyover = ("flyover",) if fly.targets else (sides if fly.fallback is not None else ())
    return (("eaoa", *sides), ("eaoa-optimal", *sides), flyover, sides,
            ("edge-left", "edge-right", *sides))


def _in_order(targets: list[Target], labels: tuple[str, ...]) -> list[Target]:
    """Those of ``targets`` that ``labels`` names, in a method's order: by the first place of
    their kind in ``labels`` (a side, an edge or a window; sides and edges nearer first)."""
    def kind(label: str) -> str:
        return label.rsplit("-", 1)[0] if label.startswith(("basic-", "edge-")) else label

    kinds = [kind(lab) for lab in labels]
    return sorted((t for t in targets if t.label in labels), key=lambda t: kinds.index(kind(t.label)))


def _methods_shut_out(trials: dict[int, list[_Way]], best_of: dict,
                      methods: Sequence[tuple[tuple[str, ...], ...]], checker,
                      H: float) -> dict[int, list[tuple[str, ...]]]:
    """For the runs settled by their best way alone, the methods (their targets, ``methods``:
    each run's `_method_targets`) none of whose targets has an admissible way: such a method
    flies `bypass_run`'s mendable shape or the 2-D route, so both must be candidates too (else
    it could pass the run more cheaply than every candidate). A method whose targets include the best way's is not shut out; for
    the others every way of their targets is checked, all runs in one query (a method with no
    target at all is shut out)."""
    pending: dict[int, list[tuple[str, ...]]] = {}
    cands, owner = [], []
    for k, ways in trials.items():
        hit = best_of.get(k, (None, 0))[0]
        if hit is None:
            continue  # no target fits: `_finish` shuts every method out
        best = ways[hit].label
        open_ = [t for t in methods[k] if best not in t]
        if not open_:
            continue
        pending[k] = open_
        labels = set().union(*open_)
        for w in ways:
            if w.label in labels:
                cands.append((k, w.bypass, w.bypass.polyline(H, w.before, w.after)))
                owner.append((k, w.label))
    ok: dict[int, set[str]] = {}
    for (k, label), good in zip(owner, _checked(cands, checker), strict=True):
        if good:
            ok.setdefault(k, set()).add(label)
    out = {k: [t for t in open_ if not set(t) & ok.get(k, set())] for k, open_ in pending.items()}
    return {k: shut for k, shut in out.items() if shut}


def _finish(st: _Step, ctx: PlanContext, coverage: CoveragePlan, H: float, before, after,
            group: int | None, ways: list[_Way], methods: tuple[tuple[str, ...], ...],
            shut: Sequence[tuple[str, ...]] = ()) -> list[_Way]:
    """The ways found, with each method's own search (`bypass_run`) where no target fits, a
    way found leaves cells unseen or the method is ``shut`` out (none of its targets has an
    admissible way: `_methods_shut_out`; every method where no target fits); the level route
    round the footprints (``route-2d``, a visibility graph: the dearest to build) where
    nothing is found or a shut-out method's search finds nothing (it flies the route then:
    gen-0207-liechtenstein-farm, where `eaoa`'s search found a shape and `basic`'s did not,
    had no route among its candidates before); and leaving the cells (``leave``)
    when nothing else does; deduplicated, their unseen cells counted (``ways``' own counts kept:
    `_options` counts them as the walk does). ``methods``: the run's `_method_targets`."""
    run, checker = st.run, ctx.checker
    if not ways:  # no target fits: every method is shut out (each flies its search or the route)
        shut = methods
    found = [(w.label, w.bypass) for w in ways]
    given = {id(w.bypass): w for w in ways}  # `_checked` found these admissible
    search = methods if not ways or any(w.unseen for w in ways) else tuple(shut)
    every = list(st.proposal.all_targets())
    routed = False  # a shut-out method that flies the route
    for labels in search:  # each such method's targets, in its order
        # the walk's own search, which also keeps a shape whose only failing legs are those
        # to the phase-1 vertices beyond a virtual A/A″ when `mend` can route them: the method
        # flies that (mended: priced so, `_as_flown`) and sees the run's cells
        mine = _in_order(every, labels)
        bp = bypass_run(run, mine, checker, H, st.ctx.in_way, before, after, st.chained)
        if bp is not None and bp.target is not None:
            found.append((bp.target.label, bp))
        elif labels in shut:
            routed = True
    if not found or routed:
        r2 = route_2d(run, checker, H, before, after, st.chained)
        if r2 is not None:
            found.append(("route-2d", r2))
    if not found:
        try:
            found.append(("leave", _skip_or_leave(run, checker, H, before, after, st.chained)))
        except InfeasibleError:
            return []
    out: list[_Way] = []
    seen: set = set()
    for label, bp in found:
        key = (bp.shape, bp.use_a, bp.use_a2, np.round(bp.points, 9).tobytes())
        if key in seen:
            continue
        seen.add(key)
        w = given.get(id(bp))
        unseen = w.unseen if w is not None else _unseen(run, coverage, bp, H, before, after)
        out.append(_Way(label, bp, before, after, group, unseen, w is not None))
    return out


def _ways(st: _Step, ctx: PlanContext, coverage: CoveragePlan, H: float, before, after,
          group: int | None, methods: tuple[tuple[str, ...], ...]) -> list[_Way]:
    """Every target's first admissible way past a run from ``before`` (the walk's order),
    then `_finish`."""
    trials = _options(st, ctx, coverage, H, before, after, group)
    found: dict[str, _Way] = {}
    labels = list(dict.fromkeys(w.label for w in trials))
    for first in (True, False):
        pool = [w for w in trials if w.label not in found]
        if first:
            pool = [next(w for w in pool if w.label == lab) for lab in labels]
        cands = [(0, w.bypass, w.bypass.polyline(H, w.before, w.after)) for w in pool]
        for w, good in zip(pool, _checked(cands, ctx.checker), strict=True):
            if good and w.label not in found:
                found[w.label] = w
    ways = [found[lab] for lab in labels if lab in found]
    shut = [t for t in methods if not set(t) & found.keys()]
    return _finish(st, ctx, coverage, H, before, after, group, ways, methods, shut)


def _skipped(trials: list[_Way], price: np.ndarray, order: np.ndarray, hit: int | None,
             checked: int) -> list[WayPast]:
    """What a run's report says of the targets not taken: each one's cheapest way, found
    inadmissible (checked before the one taken) or not checked (dearer than it)."""
    rank = np.empty(len(order), dtype=int)
    rank[order] = np.arange(len(order))
    out: dict[str, WayPast] = {}
    taken = None if hit is None else trials[hit].label
    for i in order:
        w = trials[i]
        if w.label == taken or w.label in out:
            continue
        out[w.label] = WayPast(w.label, w.bypass.shape, float(price[i]), w.unseen,
                               admissible=False if rank[i] < checked else None)
    return list(out.values())


def _context_vertices(st: _Step, pts: np.ndarray, way: _Way):
    """The fixed path vertices just before and after a way's core (None where there is none)."""
    run = st.run
    i0, i1 = st.span
    c0 = pts[i0 - 1] if i0 >= 1 and (not run.a_virtual or way.before is not None) else None
    c1 = None
    if i1 + 1 < len(pts) and (not run.a2_virtual or way.after is not None):
        c1 = pts[i1 + 1]
    return c0, c1


def plan_energy(ctx: PlanContext, coverage: CoveragePlan,
                policy: EnergyChoicePolicy | None = None) -> PlanResult:
    """Plan `eaoa-energy` over phase 1's coverage path (module doc)."""
    policy = policy or EnergyChoicePolicy()
    H = ctx.scenario.uav.altitude
    checker = ctx.checker
    blocked = blocked_visits(coverage, ctx.scene, H, checker.clearance, mode=policy.mode)
    steps = _steps(ctx, coverage, policy, blocked_runs(coverage, blocked))
    anchors = _anchor_vertices(steps, checker, coverage.path.points)
    n = len(steps)
    dependent = [k > 0 and (st.after_prev or st.span[0] <= steps[k - 1].span[1])
                 for k, st in enumerate(steps)]
    lazy = [not dependent[k] and not (k + 1 < n and dependent[k + 1]) for k in range(n)]
    stages, prices, unseen, reports = _stages(ctx, coverage, policy, steps, anchors, dependent,
                                              lazy, H)
    best = choose(unseen, prices)
    chosen = [stages[k][j] for k, j in enumerate(best.picks)]
    settled = [_Settled(w.bypass, w.before, w.after) for w in chosen]
    warnings: list[str] = []
    for st, w in zip(steps, chosen, strict=True):
        if not w.bypass.shape.covers:
            warnings.append(f"cells {_cells(coverage, st.run)} left uncovered: no admissible bypass"
                            + ("; the way past leaves the area plus half a cell (a transit leg)"
                               if w.bypass.transit else ""))
    seen_not = _unseen_cells(coverage, steps, settled, H)
    for k, cells in seen_not.items():
        settled[k] = replace(settled[k], notes=(
            f"cells {cells} not seen: the bypass passes them more than half a cell aside",))
        warnings.append(f"cells {cells} left uncovered: the way past the obstacles passes them "
                        "more than half a cell aside")
    outcomes = []
    for k, (st, done) in enumerate(zip(steps, settled, strict=True)):
        j = best.picks[k]
        parent = best.picks[k - 1] if k > 0 else 0
        row = prices[k][parent]
        ways = [(i, w) for i, w in enumerate(stages[k]) if np.isfinite(row[i])]
        choices = (*(WayPast(w.label, w.bypass.shape, float(row[i]), w.unseen, i == j)
                     for i, w in ways), *reports[k])
        note = f"way taken: {chosen[k].label} ({row[j]:.3f} kJ) of {len(choices)} priced"
        outcome = _outcome(coverage, ctx.scene, st, done)
        outcomes.append(replace(outcome, choices=choices, notes=(*outcome.notes, note)))
    return walk_result(policy.name, coverage, settled, outcomes, seen_not, warnings, blocked, H)


def _stages(ctx: PlanContext, coverage: CoveragePlan, policy: EnergyChoicePolicy,
            steps: list[_Step], anchors: list[tuple], dependent: list[bool], lazy: list[bool],
            H: float) -> tuple[list[list[_Way]], list[np.ndarray], list[np.ndarray],
                               list[list[WayPast]]]:
    """Every run's ways past and their prices, the stages of `choose`'s DP: (ways, prices
    (parent × way), each way's unseen cells, the ways skipped unchecked) per run.

    A run on its own (``lazy``: most) matters to the DP only by its best way, so every way is
    priced as drawn and they are checked in that order, every such run's next few in one
    query; a run chained to the one before starts its ways where that one's ended."""
    checker = ctx.checker
    pts = coverage.path.points
    n = len(steps)
    jobs, trials, trial_prices = {}, {}, {}
    for k, st in enumerate(steps):
        if lazy[k]:
            before, after = anchors[k]
            trials[k] = _options(st, ctx, coverage, H, before, after, None)
            # ranked as drawn (mending every trial's legs would cost more than the search)
            trial_prices[k] = (_price_stage(ctx, st, pts, trials[k], [], False, False, None, H,
                                            as_flown=False)[0]
                               if trials[k] else np.zeros(0))
            order = np.lexsort((np.arange(len(trials[k])), trial_prices[k],
                                np.array([w.unseen for w in trials[k]], dtype=int)))
            jobs[k] = (trials[k], order)
    best_of = _best_admissible({k: j for k, j in jobs.items() if len(j[1])}, checker, H)
    methods = [_method_targets(st) for st in steps]  # each run's, once
    shut_out = _methods_shut_out(trials, best_of, methods, checker, H)
    stages: list[list[_Way]] = []
    prices: list[np.ndarray] = []
    unseen: list[np.ndarray] = []
    reports: list[list[WayPast]] = []
    tick = ctx.report(f"runs ({policy.name})")
    for k, st in enumerate(steps):
        if tick is not None:
            tick(k, n)
        before, after = anchors[k]
        prev = stages[-1] if stages else []
        skipped: list[WayPast] = []
        parent_group = None
        if lazy[k]:
            hit, checked = best_of.get(k, (None, 0))
            found = [] if hit is None else [trials[k][hit]]
            ways = _finish(st, ctx, coverage, H, before, after, None, found, methods[k],
                           shut_out.get(k, ()))
            skipped = _skipped(trials[k], trial_prices[k], jobs[k][1], hit, checked)
        elif st.after_prev and before is not None and prev:
            ends = list(dict.fromkeys(w.end(H) for w in prev))
            ways = []
            for g, e in enumerate(ends):
                ways += _ways(st, ctx, coverage, H, np.array(e), after, g, methods[k])
            parent_group = np.array([ends.index(w.end(H)) for w in prev])
        else:
            ways = _ways(st, ctx, coverage, H, before, after, None, methods[k])
        if not ways:
            raise InfeasibleError(f"no admissible way past the blocked cells {_cells(coverage, st.run)}")
        price = _price_stage(ctx, st, pts, ways, prev, dependent[k],
                             k + 1 < n and dependent[k + 1], parent_group, H)
        stages.append(ways)
        reports.append(skipped)
        prices.append(price)
        unseen.append(np.array([w.unseen for w in ways]))
    if tick is not None:
        tick(n, n)
    return stages, prices, unseen, reports


def _price_stage(ctx: PlanContext, st: _Step, pts: np.ndarray, ways: list[_Way],
                 prev: list[_Way], dependent: bool, next_dependent: bool,
                 parent_group: np.ndarray | None, H: float, *, as_flown: bool = True) -> np.ndarray:
    """The stage's price table (m_prev, m) [kJ]: each way's legs and turns; where the run
    depends on the one before (chained, or sharing a vertex), the turn where it joins is priced
    with the vertex before it on each parent's way, and a way made for one parent's end point
    is ``inf`` after the others. ``as_flown``: each way's legs that break SPEC §8 priced
    mended (`_as_flown`), else as drawn."""
    sc = ctx.scenario
    m_prev = max(len(prev), 1)
    table = np.full((m_prev, len(ways)), np.inf)
    pieces, cells = [], []
    prev_cores = [w.core(H) for w in prev] if dependent else []
    cores = [w.core(H) for w in ways]
    if as_flown:
        cores = _as_flown(cores, ctx.checker, [w.admissible for w in ways])
    for j, w in enumerate(ways):
        core = cores[j]
        c0, c1 = _context_vertices(st, pts, w)
        parents = [None] if not dependent or not prev else range(len(prev))
        for i in parents:
            if i is not None and parent_group is not None and parent_group[i] != w.group:
                continue
            head = c0
            if i is not None:
                pc = prev_cores[i]
                head = pc[-2] if len(pc) >= 2 else c0
            ctx_pts = [*([] if head is None else [head]), *core, *([] if c1 is None else [c1])]
            lo = 0 if head is None else 1
            pieces.append(Piece(np.asarray(ctx_pts, dtype=float), lo, lo + len(core) - 1,
                                turn_lo=head is not None,
                                turn_hi=c1 is not None and not next_dependent))
            cells.append((i, j))
    values = price_pieces(ctx.energy, pieces, sc.uav.speed, sc.uav.rotation_rate)
    for (i, j), v in zip(cells, values, strict=True):
        if i is None:
            table[:, j] = v
        else:
            table[i, j] = v
    return table


def _as_flown(cores: list[np.ndarray], checker, admissible) -> list[np.ndarray]:
    """The ways' cores as the plan will fly them: a core with a leg that breaks SPEC §8 (a leg
    to a phase-1 vertex that `bypass_run` keeps because `mend` can route it) priced with that
    leg mended, as `eaoa.planners.registry.run_method` mends the plan — not straight through
    the obstacle, which would price it below what is flown. The cores of ways found
    ``admissible`` are flown as drawn (not checked again)."""
    out = list(cores)
    todo = [j for j, ok in enumerate(admissible) if not ok]
    for j, ok in zip(todo, segments_ok_each(checker, [cores[j] for j in todo]), strict=True):
        if not ok.all():
            try:
                out[j] = mend(Path.from_points(cores[j]), checker)[0].points
            except InfeasibleError:
                pass  # priced as drawn: the plan's own mend will say it
    return out


def _needs_safeguard(ctx: PlanContext, coverage: CoveragePlan) -> bool:
    """Whether the top-view methods (`basic`, `basic-edge`) may pass a stretch more cheaply than
    any sequence of the DP's candidates: their runs are not the frontal ones. A top-view run
    that holds two or more frontal runs (one detour past both), a bypass that drops waypoints
    the vehicle would stop at (the flight model), or a detour round an obstacle below the
    flight that cuts a corner of the sweep (the wide run: 0.2–1.3 % cheaper than the straight
    track on 6 of 644 generated scenes) can each cost less — so wherever a top-view run is not
    a frontal one."""
    H, c = ctx.scenario.uav.altitude, ctx.checker.clearance
    front = blocked_visits(coverage, ctx.scene, H, c, mode=BlockTest.FRONTAL)
    top = blocked_visits(coverage, ctx.scene, H, c, mode=BlockTest.TOP_VIEW)
    return bool((top != front).any())


def _energy_of(ctx: PlanContext, result: PlanResult) -> float:
    """The energy [kJ] of ``result``'s path as it is flown: mended as every method's plan is
    (`eaoa.planners.registry.run_method`: a segment that breaks SPEC §8 re-routed in 2-D)."""
    return _path_energy(ctx, mend(result.path, ctx.checker)[0])


def _path_energy(ctx: PlanContext, path: Path) -> float:
    sc = ctx.scenario
    return float(ctx.energy.breakdown(path.merged(), sc.uav.speed,
                                      sc.uav.rotation_rate).total_kj)


#: The rivals of the safeguard: the top-view methods where their runs are not the frontal ones;
#: every bypassing method when the DP's own plan needed mending (its pieces were priced before
#: the 2-D re-routing that mend adds, so its price is not the flight's).
_TOP_VIEW_RIVALS = (BYPASSING["basic"], BYPASSING["basic-edge"])
_ALL_RIVALS = tuple(BYPASSING.values())


@dataclass(frozen=True)
class EnergyChoicePlanner:
    """The `eaoa-energy` method (module doc).

    The final safeguard: where the DP over the frontal runs cannot see what the top-view
    methods do (`_needs_safeguard`), `basic` and `basic-edge` are planned too; where the DP's
    plan breaks SPEC §8 somewhere its checks did not look (mend re-routes it, at a cost the DP
    did not price), every bypassing method is. The plan of fewest cells unseen, then least
    energy of the whole coverage path as flown (mended) under the scenario's model, is kept
    (ties: the DP's); the warnings say when another method's way was flown.
    """

    name: str = "eaoa-energy"

    def plan(self, ctx: PlanContext, coverage: CoveragePlan) -> PlanResult:
        best = plan_energy(ctx, coverage)
        flown = mend(best.path, ctx.checker)[0]
        mended = flown is not best.path
        if not mended and not _needs_safeguard(ctx, coverage):
            return best
        key = (len(best.uncovered_cells), _path_energy(ctx, flown))
        for policy in _ALL_RIVALS if mended else _TOP_VIEW_RIVALS:
            try:
                other = walked(ctx, coverage, policy)
                k = (len(other.uncovered_cells), _energy_of(ctx, other))
            except InfeasibleError:
                continue
            if k < key:
                key = k
                best = replace(other, method=self.name, warnings=(
                    *other.warnings,
                    f"the way {policy.name} passes the obstacles flown: as flown it costs less "
                    "under the energy model than the sequence of ways chosen over the frontal "
                    "runs"))
        return best
