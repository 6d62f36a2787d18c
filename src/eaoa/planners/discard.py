"""Baseline `discard` (SPEC §6; the paper's refs. [10]/[31]): obstacle cells are removed.

Phase 1's visit order is kept; every visit of a blocked cell is dropped. Between two consecutive
remaining visits the phase-1 path is kept when it stays clear of every blocked cell's rectangle;
otherwise the link is replaced by the least-energy route (under the scenario's energy model's
cost of a metre and of a degree, `eaoa.topview.costs.edge_costs`) through neighbouring cell centres on
the 8-connected grid of non-blocked cells (the whole bounding grid, kept or not: flying over the
part of the rectangle within half a cell of the area is allowed; with the fence of SPEC §14 no
move leaves it), with no diagonal cutting a blocked cell's
corner, and its collinear points removed. The removed cells stay uncovered (the paper, §2,
criticises exactly this: "the whole cell won't be covered").
"""

from __future__ import annotations

import itertools
import logging

import numpy as np
from scipy.sparse.csgraph import connected_components

from eaoa.energy import get_model
from eaoa.errors import InfeasibleError, UserInputError
from eaoa.path import Path, SegmentKind
from eaoa.planners.gridgraph import (
    build_grid_graph,
    energy_state_graph,
    min_energy_routes,
    route_cells,
    segments_enter_no_fly,
    segments_hit_cells,
    segments_leave,
    simplify_collinear,
)
from eaoa.planners.types import PlanResult
from eaoa.topview.costs import edge_costs
from eaoa.topview.types import CoveragePlan

__all__ = ["plan_discard"]

log = logging.getLogger(__name__)

#: The routes' edge costs when none are given: the default energy model's (``linear``), per
#: metre [kJ/m] and per degree of turn [kJ/deg] (`eaoa.topview.costs.edge_costs`).
DEFAULT_COSTS = edge_costs(get_model(), 8.0, 30.0)


def _check_inputs(coverage: CoveragePlan, blocked: np.ndarray, altitude: float) -> np.ndarray:
    grid = coverage.grid
    blocked = np.asarray(blocked)
    if blocked.shape != (grid.n_rows, grid.n_cols):
        raise UserInputError(
            f"discard: blocked has shape {blocked.shape}, the grid is {grid.n_rows}x{grid.n_cols}"
        )
    if not (np.isfinite(altitude) and altitude > 0):
        raise UserInputError(
            f"discard: altitude must be a positive number of metres, got {altitude}"
        )
    return blocked.astype(bool)


def plan_discard(
    coverage: CoveragePlan,
    blocked: np.ndarray,
    altitude: float,
    *,
    no_fly=None,
    lam: float = DEFAULT_COSTS.per_m,
    gamma: float = DEFAULT_COSTS.per_deg,
    keep_in=None,
) -> PlanResult:
    """Phase 1's sweep with the obstacle cells removed and routed around (method ``discard``).

    Parameters
    ----------
    coverage : phase 1's coverage plan (visit order, sweep lines, path)
    blocked : (n_rows, n_cols) bool, cells holding an obstacle footprint inflated by clearance
    altitude : constant flight altitude of the whole path [m]
    no_fly : optional no-fly polygons (shapely geometry or sequence of polygons) [m]; detours
        and shortened links never enter them
    lam, gamma : what a metre flown [kJ/m] and a degree turned [kJ/deg] cost, pricing the detour
        routes: the scenario's energy model's (`eaoa.topview.costs.edge_costs`, the method
        ``discard`` passes them); default the default model's (``linear``)
    keep_in : optional polygon, the fence of SPEC §14 (the area plus half a cell,
        `eaoa.topview.fence.keep_in`); detours and shortened links never leave it

    Returns
    -------
    PlanResult
        ``method="discard"``; the path at ``altitude``, its segments SWEEP (along one sweep
        line), TRANSITION (between lines) or DETOUR (routes round removed cells);
        ``uncovered_cells`` the removed cells (row, col), sorted. The path runs from the
        first remaining cell centre to the last one (phase 1's path before its first and after
        its last visit is not part of the sweep), but for a one-cell field, flown across its
        cell as phase 1 flies it.
    """
    grid = coverage.grid
    blocked = _check_inputs(coverage, blocked, altitude)
    if not lam > 0 or gamma < 0:
        raise UserInputError(f"discard: need lambda > 0 and gamma >= 0, got {lam}, {gamma}")
    cells = np.asarray(coverage.cells, dtype=int).reshape(-1, 2)
    graph = build_grid_graph(grid, ~blocked, forbidden=blocked, no_fly=no_fly, keep_in=keep_in)
    keep, warnings = _reachable(graph, cells, blocked)
    kept_idx = np.flatnonzero(keep)
    removed = sorted({(int(r), int(c)) for r, c in cells[~keep]})
    if kept_idx.size == 0:
        raise InfeasibleError("discard: every cell of the coverage path is blocked")
    links = _links(coverage, kept_idx)
    link_bad = _bad_links(grid, links, blocked, no_fly, keep_in)
    state_graph = energy_state_graph(graph, grid, lam, gamma) if link_bad.any() else None
    vertex = np.asarray(coverage.cell_vertex, dtype=int).reshape(-1)
    phase1 = coverage.path
    z = float(altitude)
    pts: list[np.ndarray] = [np.append(phase1.points[vertex[kept_idx[0]], :2], z)]
    kinds: list[int] = []
    one_cell = len(cells) == 1 and kept_idx.size == 1
    if one_cell and vertex[0] > 0:  # a one-cell field is flown across its cell (phase 1)
        pts = [np.append(p, z) for p in phase1.points[: vertex[0] + 1, :2]]
        kinds = phase1.kinds[: vertex[0]].tolist()
    for (a, b, cand, link_kinds), is_bad in zip(links, link_bad, strict=True):
        if is_bad:
            xy = _route(grid, graph, state_graph, cells[a], cells[b], cand, lam, gamma)
            link_kinds = [int(SegmentKind.DETOUR)] * len(xy)
        else:
            xy = cand[1:]
        pts.extend(np.column_stack([xy, np.full(len(xy), z)]))
        kinds.extend(link_kinds)
    if one_cell:
        pts.extend(np.append(p, z) for p in phase1.points[vertex[0] + 1:, :2])
        kinds.extend(phase1.kinds[vertex[0]:].tolist())
    path = Path(np.array(pts).reshape(-1, 3), np.array(kinds, dtype=np.int8)).merged()
    return PlanResult(
        method="discard",
        path=path,
        uncovered_cells=tuple(removed),
        warnings=tuple(warnings),
    )


def _reachable(graph, cells: np.ndarray, blocked: np.ndarray) -> tuple[np.ndarray, list[str]]:
    """Which visits are kept: not blocked, and in the largest connected part of the free grid
    (the others cannot be reached); the warning when some are cut off."""
    keep = ~blocked[cells[:, 0], cells[:, 1]] if len(cells) else np.zeros(0, dtype=bool)
    if not keep.any():
        return keep, []
    _, labels = connected_components(graph.csr(), directed=False)
    comp = labels[graph.node_of[cells[keep, 0], cells[keep, 1]]]
    main = int(np.argmax(np.bincount(comp)))  # ties: the lowest label, the first cell row-major
    unreachable = np.flatnonzero(keep)[comp != main]
    if not unreachable.size:
        return keep, []
    keep[unreachable] = False
    msg = f"{unreachable.size} cell(s) cut off by obstacles or no-fly zones left uncovered"
    log.warning("discard: %s", msg)
    return keep, [msg]  # the CLI and the page name the method in front


def _links(coverage: CoveragePlan, kept_idx: np.ndarray) -> list[tuple]:
    """Phase 1's own link between each two consecutive kept visits a, b, without the centres
    of the dropped visits: (a, b, xy (K, 2), segment kinds)."""
    lines = np.asarray(coverage.line, dtype=int).reshape(-1)
    vertex = np.asarray(coverage.cell_vertex, dtype=int).reshape(-1)
    phase1 = coverage.path
    links = []
    for a, b in itertools.pairwise(kept_idx):
        dropped = set(vertex[a + 1 : b].tolist())
        idx = [v for v in range(vertex[a], vertex[b] + 1) if v not in dropped]
        if b == a + 1:
            link_kinds = phase1.kinds[vertex[a] : vertex[b]].tolist()
        else:
            kind = SegmentKind.SWEEP if lines[a] == lines[b] else SegmentKind.TRANSITION
            link_kinds = [int(kind)] * (len(idx) - 1)
        links.append((a, b, phase1.points[idx, :2], link_kinds))
    return links


def _bad_links(grid, links: list[tuple], blocked: np.ndarray, no_fly, keep_in) -> np.ndarray:
    """Which links cross a blocked cell's rectangle, or, shortened past a dropped visit, enter
    a no-fly zone or leave the fence: one vectorised test of every link segment."""
    seg_link = np.concatenate(
        [np.full(len(p) - 1, i) for i, (_, _, p, _) in enumerate(links)] or [[]]
    )
    seg_a = np.concatenate([p[:-1] for _, _, p, _ in links] or [np.zeros((0, 2))])
    seg_b = np.concatenate([p[1:] for _, _, p, _ in links] or [np.zeros((0, 2))])
    bad = segments_hit_cells(grid, seg_a, seg_b, np.argwhere(blocked))
    if no_fly is not None or keep_in is not None:
        shortened = np.array([b != a + 1 for a, b, _, _ in links], dtype=bool)
        test = shortened[seg_link.astype(int)] if seg_link.size else np.zeros(0, dtype=bool)
        if no_fly is not None:
            bad[test] |= segments_enter_no_fly(seg_a[test], seg_b[test], no_fly)
        if keep_in is not None:
            bad[test] |= segments_leave(seg_a[test], seg_b[test], keep_in)
    link_bad = np.zeros(len(links), dtype=bool)
    link_bad[seg_link[bad].astype(int)] = True
    return link_bad


def _route(grid, graph, state_graph, cell_a, cell_b, cand: np.ndarray, lam: float,
           gamma: float) -> np.ndarray:
    """The least-energy route's cell centres (K, 2) after ``cell_a`` up to ``cell_b``, its
    collinear points removed: searched in a neighbourhood first (a local detour), over the
    whole grid when the target is farther."""
    s = int(graph.node_of[tuple(cell_a)])
    t = int(graph.node_of[tuple(cell_b)])
    step = max(grid.cell_length, grid.cell_width)
    gap = float(np.linalg.norm(cand[-1] - cand[0]))
    limit = lam * (2.0 * gap + 6.0 * step) + gamma * 720.0
    energy, last_dir, pred = min_energy_routes(state_graph, graph.n_nodes, s, limit=limit)
    if not np.isfinite(energy[t]):
        energy, last_dir, pred = min_energy_routes(state_graph, graph.n_nodes, s)
    route = simplify_collinear(graph.cells[route_cells(pred, graph.n_nodes, s, t, int(last_dir[t]))])
    return grid.centres(route[1:, 0], route[1:, 1])
