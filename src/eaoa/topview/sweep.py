"""Phase 1, the boustrophedon coverage path through the kept cells (SPEC §2, paper §3.2, [14]).

The path visits the kept cells column after column (columns are sweep lines), alternating the
direction. Four candidates — start at the first or the last column × first direction along the
track u or against it, i.e. the four corners of the grid — are built and the one of least energy
under the given energy model is kept ([14] chooses the start point and the scan direction).
Ties go to the first in the order (first column, +u), (first column, −u), (last column, +u),
(last column, −u). With a home (SPEC §14) the energy compared is that of the whole flight as
phase 1 sees it (`flight_cost`): take-off at home to H, the transit to the candidate's first
waypoint, the path, the return from its last waypoint and the landing, the transit legs routed
round the no-fly zones (phase 1 knows no obstacles; phase 2 routes the legs round them).

The path of an order of visits is joined by `eaoa.topview.assemble` (segments ``SWEEP`` along
a sweep line, ``TRANSITION`` between them; where each cell is visited; the one-cell field), the
ways round the no-fly zones and inside the fence are `eaoa.topview.router`'s, an optimised
order of the column pieces is `eaoa.topview.ordered`'s (``optimise_order``), the whole flight's
price `eaoa.topview.costs.flight_cost`. `merge_moved_visits` then straightens the visits of
cells whose centre lies in a zone where that sees no less and costs less (SPEC §18).
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import replace

import numpy as np
import shapely
from shapely.geometry import Polygon

from eaoa.energy import get_model
from eaoa.errors import ScenarioError
from eaoa.geometry import union
from eaoa.path import Path
from eaoa.topview.assemble import (
    CANDIDATES,
    CORNERS,
    SNAP_FRACTION,
    assemble_plan,
    corner_name,
    visit_grid,
)
from eaoa.topview.costs import flight_cost
from eaoa.topview.footprint import footprint_hulls
from eaoa.topview.ordered import better_order
from eaoa.topview.router import NoFlyRouter
from eaoa.topview.types import CoveragePlan, Grid

__all__ = ["MERGE_PASSES", "merge_moved_visits", "plan_boustrophedon", "sweep_candidates"]

log = logging.getLogger(__name__)


def sweep_candidates(
    grid: Grid,
    altitude: float,
    *,
    no_fly_zones: Sequence[Polygon] = (),
    router: NoFlyRouter | None = None,
) -> list[CoveragePlan]:
    """The four boustrophedon candidates, in the order of the module docstring.

    Parameters
    ----------
    grid : the top-view grid (kept cells)
    altitude : H, height of the whole path [m]
    no_fly_zones : polygons never to be entered [m]
    router : reuse a `NoFlyRouter` (built from `no_fly_zones` when None)

    Raises
    ------
    ScenarioError
        No cell is kept.
    InfeasibleError
        A kept cell cannot be reached outside the no-fly zones.
    """
    if router is None:
        router = NoFlyRouter(no_fly_zones)
    kept = np.asarray(grid.kept, dtype=bool)
    if not kept.any():
        raise ScenarioError(
            "grid: no cell is kept (area too small for the cell, covered by no-fly zones, "
            "or min_coverage too high)"
        )
    cols_present = np.flatnonzero(kept.any(axis=0))
    visit_xy = visit_grid(grid, router)

    plans = []
    for side, first_dir in CANDIDATES:
        order = cols_present if side == 0 else cols_present[::-1]
        rows_l, cols_l, line_l = [], [], []
        for i, c in enumerate(order):
            r = np.flatnonzero(kept[:, c])
            direction = first_dir if i % 2 == 0 else -first_dir
            if direction < 0:
                r = r[::-1]
            rows_l.append(r)
            cols_l.append(np.full(len(r), c))
            line_l.append(np.full(len(r), i))
        plans.append(assemble_plan(grid, router, visit_xy, np.concatenate(rows_l),
                               np.concatenate(cols_l), np.concatenate(line_l), altitude,
                               first_dir, corner_name(grid, side, first_dir)))
    return plans


def plan_boustrophedon(
    grid: Grid,
    altitude: float,
    *,
    no_fly_zones: Sequence[Polygon] = (),
    energy_model=None,
    speed: float = 8.0,
    rotation_rate: float = 30.0,
    start: str | None = None,
    home=None,
    router: NoFlyRouter | None = None,
    keep_in: Polygon | None = None,
    optimise_order: bool = False,
) -> CoveragePlan:
    """The boustrophedon coverage path of least energy among the four candidates (SPEC §2),
    or the optimised piece order when its whole flight costs less (SPEC §18).

    Parameters
    ----------
    grid : the top-view grid
    altitude : H [m]
    no_fly_zones : polygons never to be entered [m]
    energy_model : an `eaoa.energy.EnergyModel` (default: ``linear`` with the paper's λ, γ)
    speed, rotation_rate : v [m/s] and ω [deg/s] given to the energy model
    start : a fixed start corner (``"sw"``, ``"se"``, ``"nw"``, ``"ne"``): the candidate whose
        grid corner lies furthest in that compass direction; None = least energy
    home : (x, y) of the take-off point [m], or None: with a home the least energy is that of
        the whole flight (`flight_cost`)
    router : reuse a `NoFlyRouter` of ``no_fly_zones`` (and its fence)
    keep_in : the fence (`eaoa.topview.fence.keep_in`) the path's transitions are routed
        inside, when ``router`` is None; None = no fence
    optimise_order : also price the column pieces flown in their optimised order
        (`ordered_candidate`, `eaoa.topview.order`; not with a fixed ``start``), kept only when
        its whole flight costs less than the best boustrophedon's; False = the paper's phase 1
        (the boustrophedon, [14]'s start corner)
    """
    if start is not None and start not in CORNERS:
        raise ScenarioError(f"grid.start: must be one of {', '.join(CORNERS)}, got {start!r}")
    if router is None:
        router = NoFlyRouter(no_fly_zones, keep_in=keep_in)
    plans = sweep_candidates(grid, altitude, no_fly_zones=no_fly_zones, router=router)
    if start is not None:
        v = np.asarray(CORNERS[start])
        centre = (np.asarray(grid.origin) + 0.5 * grid.n_cols * grid.cell_width * grid.w
                  + 0.5 * grid.n_rows * grid.cell_length * grid.u)
        scores = []
        for (side, d) in CANDIDATES:
            cw = 0.0 if side == 0 else grid.n_cols * grid.cell_width
            cl = 0.0 if d > 0 else grid.n_rows * grid.cell_length
            corner = np.asarray(grid.origin) + cw * grid.w + cl * grid.u
            scores.append(float(np.dot(corner - centre, v)))
        best = max(scores)
        idx = next(i for i, s in enumerate(scores) if s >= best - 1e-9 * (1 + abs(best)))
        return plans[idx]
    model = energy_model if energy_model is not None else get_model("linear")
    energies = [flight_cost(p.path, home, altitude, router.unfenced, model, speed, rotation_rate)
                for p in plans]
    least = min(energies)
    idx = next(i for i, e in enumerate(energies) if e <= least + 1e-9 * max(1.0, abs(least)))
    if optimise_order:
        best = better_order(plans[idx], least, altitude, router=router, home=home, model=model,
                            speed=speed, rotation_rate=rotation_rate)
        if best is not None:
            return best
    return plans[idx]


def _local_energy(model, pts: np.ndarray, speed: float, rotation_rate: float) -> float:
    return float(model.breakdown(Path.from_points(pts), speed, rotation_rate).total_kj)


#: Passes of `merge_moved_visits` over the visits (a chain of moved visits straightens over a
#: few: each move changes its neighbours' straight way).
MERGE_PASSES = 3


def merge_moved_visits(plan: CoveragePlan, router: NoFlyRouter, free, model, speed: float,
                       rotation_rate: float) -> CoveragePlan:
    """Phase 1's plan with each cell visited away from its centre (the centre lies in a no-fly
    zone, module doc) visited instead on the straight way between the vertices before and
    after its visit, where that sees no less and costs less: coverage first, then energy
    (SPEC §18).

    The visit's vertex v moves to the point of the segment v − 1 → v + 1 nearest to it (kept
    `SNAP_FRACTION` of the segment from either end), when that segment stays out of the zones
    and in the fence: the vertex is then on a straight leg, no turn. It moves when the ground
    seen in ``free`` (area − no-fly zones) along the whole path is not smaller — measured
    exactly, within the hulls of the two segments that change — and the energy under ``model``
    of the vertices v − 2 … v + 2 (legs and turns: the part of the path that changes; exact
    for a segment-wise model) is smaller. The leg to a free point a few decimetres off the
    route turns the camera's heading twice: `discard`, which leaves such cells, saw as much
    for less (issue 19's two-zones scene). Visits are tried in visit order, each against the
    plan as the previous moves left it, in up to `MERGE_PASSES` passes (a chain of such visits
    straightens over a few); the cells, their vertices and the sweep lines stay.
    """
    grid = plan.grid
    if free is None or free.is_empty or len(plan.cells) < 2:
        return plan
    rows, cols = plan.cells[:, 0], plan.cells[:, 1]
    moved = np.flatnonzero(router.unfenced.inside(grid.centres(rows, cols).reshape(-1, 2)))
    if not len(moved):
        return plan
    pts = plan.path.points.copy()
    W, L, H = grid.cell_width, grid.cell_length, float(np.median(pts[:, 2]))
    shapely.prepare(free)
    changed = False
    for _ in range(MERGE_PASSES):
        moved_now = False
        for k in moved.tolist():
            v = int(plan.cell_vertex[k])
            if v == 0 or v + 1 >= len(pts):
                continue
            a, b = pts[v - 1], pts[v + 1]
            ab = b[:2] - a[:2]
            n2 = float(ab @ ab)
            if n2 <= 1e-18 or router.enters(a[None, :2], b[None, :2])[0]:
                continue
            t = float(np.clip((pts[v, :2] - a[:2]) @ ab / n2, SNAP_FRACTION, 1.0 - SNAP_FRACTION))
            new = pts.copy()
            new[v] = a + t * (b - a)
            lo, hi = max(v - 2, 0), min(v + 3, len(pts))
            e_old = _local_energy(model, pts[lo:hi], speed, rotation_rate)
            e_new = _local_energy(model, new[lo:hi], speed, rotation_rate)
            if not e_new < e_old - 1e-9 * max(1.0, abs(e_old)):
                continue
            # the seen ground changes only within the hulls of segments v − 1 and v
            hulls = footprint_hulls(pts, W, L, H)
            mine = footprint_hulls(new[v - 1:v + 2], W, L, H)
            window = shapely.intersection(
                shapely.union_all([hulls[v - 1], hulls[v], *mine]), free)
            others = np.delete(np.arange(len(hulls)), [v - 1, v])
            rest = list(hulls[others[shapely.intersects(hulls[others], window)]])
            seen_old = shapely.area(shapely.intersection(
                union(np.array([*rest, hulls[v - 1], hulls[v]], dtype=object)), window))
            seen_new = shapely.area(shapely.intersection(
                union(np.array([*rest, *mine], dtype=object)), window))
            if seen_new < seen_old - 1e-9 * max(1.0, float(seen_old)):
                continue
            pts = new
            changed = moved_now = True
            log.debug("cell (%d, %d): visited on the way past its zone", rows[k], cols[k])
        if not moved_now:
            break
    if not changed:
        return plan
    return replace(plan, path=Path(pts, plan.path.kinds))
