"""Phase 1's column pieces flown in the order of least energy (SPEC §18), and the estimate
that ranks the sweep angles of ``auto``.

`order_problem` prices the links between the pieces (`eaoa.topview.order` solves it),
`ordered_candidate` builds the plan of the order found, `better_order` keeps it only when its
whole flight (`eaoa.topview.costs.flight_cost`) costs less than the boustrophedon's;
`boustrophedon_estimate` is the cheap price of the four boustrophedons of a grid.
"""

from __future__ import annotations

import logging
import math

import numpy as np

from eaoa.errors import InfeasibleError
from eaoa.topview.assemble import CANDIDATES, CORNERS, assemble_plan, visit_grid
from eaoa.topview.costs import edge_costs, flight_cost
from eaoa.topview.order import OrderProblem, column_pieces, solve_order
from eaoa.topview.router import NoFlyRouter
from eaoa.topview.types import CoveragePlan, Grid

__all__ = ["ROUTED_LINKS_MAX", "better_order", "boustrophedon_estimate", "order_problem", "ordered_candidate"]

log = logging.getLogger(__name__)


#: The optimised order is not searched when more links than this must be routed round the
#: no-fly zones (each is a shortest-path search).
ROUTED_LINKS_MAX = 3000


def _angle_deg(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Angle between the vectors a[..., :] and b[..., :] (0 where one is zero). [deg]"""
    cross = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    dot = np.einsum("...i,...i->...", a, b)
    return np.degrees(np.arctan2(np.abs(cross), dot))


def _polyline_cost(poly: np.ndarray, h_in, h_out, costs) -> float:
    """λ·length + γ·turns of a routed link, with the turns from ``h_in`` into it and out of it
    into ``h_out`` (either None: no turn there). [kJ]"""
    seg = np.diff(poly, axis=0)
    seg = seg[np.hypot(seg[:, 0], seg[:, 1]) > 1e-12]
    if len(seg) == 0:
        return 0.0 if h_in is None or h_out is None else costs.per_deg * float(_angle_deg(h_in, h_out))
    turn = float(_angle_deg(seg[:-1], seg[1:]).sum())
    if h_in is not None:
        turn += float(_angle_deg(h_in, seg[0]))
    if h_out is not None:
        turn += float(_angle_deg(seg[-1], h_out))
    return costs.per_m * float(np.hypot(seg[:, 0], seg[:, 1]).sum()) + costs.per_deg * turn


def _flyable(router: NoFlyRouter, a, b):
    """The routed way a → b (inside the fence, else outside it round the zones), or None."""
    try:
        return router.route(a, b)
    except InfeasibleError:
        try:
            return router.unfenced.route(a, b)
        except InfeasibleError:
            return None


def order_problem(grid: Grid, pieces, visit_xy: np.ndarray, router: NoFlyRouter, home,
                  costs) -> OrderProblem | None:
    """The link costs of the order search over ``pieces`` (`eaoa.topview.order`), from and to
    ``home`` (x, y) when given; None when too many links need routing (`ROUTED_LINKS_MAX`)."""
    u = np.asarray(grid.u, dtype=float)
    lo = np.array([visit_xy[q.r0, q.col] for q in pieces])
    hi = np.array([visit_xy[q.r1, q.col] for q in pieces])
    n = 2 * len(pieces)
    entry = np.empty((n, 2))
    leave = np.empty((n, 2))
    entry[0::2], leave[0::2] = lo, hi
    entry[1::2], leave[1::2] = hi, lo
    head = np.tile(u, (n, 1))
    head[1::2] *= -1.0
    d = entry[None, :, :] - leave[:, None, :]  # (from, to, 2)
    dist = np.hypot(d[..., 0], d[..., 1])
    near = dist <= 1e-9
    turn = np.where(near, _angle_deg(head[:, None, :], head[None, :, :]),
                    _angle_deg(head[:, None, :], d) + _angle_deg(d, head[None, :, :]))
    link = costs.per_m * dist + costs.per_deg * turn
    piece = np.arange(n) // 2
    link[piece[:, None] == piece[None, :]] = np.inf  # a piece is flown once
    i, j = np.nonzero(np.isfinite(link) & ~near)
    bad = router.enters(leave[i], entry[j]) if len(i) else np.zeros(0, dtype=bool)
    if int(bad.sum()) > ROUTED_LINKS_MAX:
        return None
    for a, b in zip(i[bad].tolist(), j[bad].tolist(), strict=True):
        poly = _flyable(router, leave[a], entry[b])
        link[a, b] = np.inf if poly is None else _polyline_cost(poly, head[a], head[b], costs)
    first, last = np.zeros(n), np.zeros(n)
    if home is not None:
        h = np.asarray(home, dtype=float)[:2]
        free = router.unfenced
        for k in range(n):
            go = _flyable(free, h, entry[k]) if free.enters(h[None], entry[k][None])[0] \
                else np.vstack([h, entry[k]])
            back = _flyable(free, leave[k], h) if free.enters(leave[k][None], h[None])[0] \
                else np.vstack([leave[k], h])
            first[k] = np.inf if go is None else _polyline_cost(go, None, head[k], costs)
            last[k] = np.inf if back is None else _polyline_cost(back, head[k], None, costs)
    return OrderProblem(link, first, last)


def _corner_at(grid: Grid, point: np.ndarray) -> str:
    """Compass name of the grid-rectangle corner nearest the direction of ``point`` from the
    grid's centre."""
    centre = (np.asarray(grid.origin) + 0.5 * grid.n_cols * grid.cell_width * grid.w
              + 0.5 * grid.n_rows * grid.cell_length * grid.u)
    d = np.asarray(point, dtype=float)[:2] - centre
    scores = {name: float(np.dot(d, v)) for name, v in CORNERS.items()}
    best = max(scores.values())
    return next(k for k, v in scores.items() if v >= best - 1e-9 * (1 + abs(best)))


def ordered_candidate(grid: Grid, altitude: float, *, router: NoFlyRouter, home=None,
                      costs) -> CoveragePlan | None:
    """The coverage plan flying the column pieces in the order of least edge cost
    (`eaoa.topview.order.solve_order`), or None when no order was searched or it is the
    boustrophedon's own (nothing new to price)."""
    kept = np.asarray(grid.kept, dtype=bool)
    pieces = column_pieces(kept)
    if len(pieces) < 2:
        return None
    visit_xy = visit_grid(grid, router)
    problem = order_problem(grid, pieces, visit_xy, router, home, costs)
    if problem is None:
        return None
    order = solve_order(problem)
    if not order:
        return None
    rows_l, cols_l, line_l = [], [], []
    for ln, k in enumerate(order):
        q = pieces[k // 2]
        r = np.arange(q.r0, q.r1 + 1)
        if k % 2:
            r = r[::-1]
        rows_l.append(r)
        cols_l.append(np.full(len(r), q.col))
        line_l.append(np.full(len(r), ln))
    rows, cols = np.concatenate(rows_l), np.concatenate(cols_l)
    first_dir = 1 if order[0] % 2 == 0 else -1
    return assemble_plan(grid, router, visit_xy, rows, cols, np.concatenate(line_l), altitude,
                     first_dir, _corner_at(grid, visit_xy[rows[0], cols[0]]))


def better_order(plan: CoveragePlan, energy: float, altitude: float, *, router: NoFlyRouter,
                 home, model, speed: float, rotation_rate: float) -> CoveragePlan | None:
    """The plan of the optimised piece order (`ordered_candidate`) on ``plan``'s grid when its
    whole flight (`flight_cost`) costs less than ``energy`` [kJ] under ``model``, else None."""
    cand = ordered_candidate(plan.grid, altitude, router=router, home=home,
                             costs=edge_costs(model, speed, rotation_rate))
    if cand is None:
        return None
    e = flight_cost(cand.path, home, altitude, router.unfenced, model, speed, rotation_rate)
    return cand if e < energy - 1e-9 * max(1.0, abs(energy)) else None


def boustrophedon_estimate(grid: Grid, home, costs) -> float:
    """An estimate [kJ] of the least of the four boustrophedons of ``grid`` (`sweep_candidates`)
    with the transit legs from and to ``home`` (x, y) when given: the kept cells' centres
    joined straight, λ·length + γ·turns under ``costs`` (`eaoa.topview.costs.edge_costs`) —
    no routing round the zones, no plan built: what ranks the angles of ``auto``."""
    kept = np.asarray(grid.kept, dtype=bool)
    cols_present = np.flatnonzero(kept.any(axis=0))
    if not len(cols_present):
        return math.inf
    centres = grid.centres()
    h = None if home is None else np.asarray(home, dtype=float)[:2]
    best = math.inf
    for side, first_dir in CANDIDATES:
        order = cols_present if side == 0 else cols_present[::-1]
        parts = []
        for i, c in enumerate(order):
            r = np.flatnonzero(kept[:, c])
            if (first_dir if i % 2 == 0 else -first_dir) < 0:
                r = r[::-1]
            parts.append(centres[r, c])
        xy = np.vstack(parts)
        if h is not None:
            xy = np.vstack([h, xy, h])
        seg = np.diff(xy, axis=0)
        seg = seg[np.hypot(seg[:, 0], seg[:, 1]) > 1e-9]
        e = costs.per_m * float(np.hypot(seg[:, 0], seg[:, 1]).sum())
        if len(seg) > 1:
            e += costs.per_deg * float(_angle_deg(seg[:-1], seg[1:]).sum())
        best = min(best, e)
    return best
