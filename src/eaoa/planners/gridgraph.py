"""The 8-connected graph of grid cells shared by the grid baselines (`discard`, `egcpp`).

Nodes are cell centres; a move joins the centres of two 8-adjacent cells. An orthogonal move stays
inside its two cells; a diagonal move also touches the corner shared with the two side cells, so
it is allowed only when neither side cell is *forbidden* (it never cuts a blocked cell's corner).
Moves whose segment enters a no-fly polygon are removed (shapely, vectorised).

Directions are numbered 0..7 counter-clockwise in the (row, col) index plane, starting along the
track: ``DIRECTIONS[d] = (drow, dcol)``. A step ``(drow, dcol)`` is the metric vector
``drow·cell_length·u + dcol·cell_width·w`` [m].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from eaoa.topview.types import Grid

__all__ = [
    "DIRECTIONS",
    "GridGraph",
    "build_grid_graph",
    "cell_rectangles",
    "direction_turn_deg",
    "energy_state_graph",
    "min_energy_routes",
    "no_fly_geometries",
    "route_cells",
    "segments_enter_no_fly",
    "segments_hit_cells",
    "segments_leave",
    "simplify_collinear",
    "step_lengths",
]

#: (drow, dcol) of the 8 moves, counter-clockwise from "along the track".
DIRECTIONS: tuple[tuple[int, int], ...] = (
    (1, 0),
    (1, 1),
    (0, 1),
    (-1, 1),
    (-1, 0),
    (-1, -1),
    (0, -1),
    (1, -1),
)
_DIR_ARRAY = np.array(DIRECTIONS, dtype=int)


def step_lengths(grid: Grid) -> np.ndarray:
    """Length of a move in each direction, shape (8,). [m]"""
    return np.hypot(_DIR_ARRAY[:, 0] * grid.cell_length, _DIR_ARRAY[:, 1] * grid.cell_width)


def direction_turn_deg(grid: Grid) -> np.ndarray:
    """Turn angle between consecutive moves, ``turn[d_in, d_out]``, shape (8, 8). [deg]

    The angle between the two metric step vectors: 0 straight on, 180 for a U-turn. It is the
    turn Φ of SPEC §7 at the shared vertex.
    """
    vec = np.column_stack([_DIR_ARRAY[:, 0] * grid.cell_length, _DIR_ARRAY[:, 1] * grid.cell_width])
    unit = vec / np.linalg.norm(vec, axis=1, keepdims=True)
    cos = np.clip(unit @ unit.T, -1.0, 1.0)
    turn = np.degrees(np.arccos(cos))
    turn[np.isclose(cos, 1.0, rtol=0.0, atol=1e-15)] = 0.0
    return turn


@dataclass(frozen=True, eq=False)
class GridGraph:
    """The move graph over the passable cells of a grid.

    Attributes
    ----------
    node_of : (n_rows, n_cols) int, node index of each passable cell, -1 elsewhere
    cells : (N, 2) int, (row, col) of node i (row-major order)
    src, dst : (E,) int, node indices of each directed move (both directions listed)
    direction : (E,) int, index in `DIRECTIONS` of each move
    length : (E,) float, metric length of each move [m]
    """

    node_of: np.ndarray
    cells: np.ndarray
    src: np.ndarray
    dst: np.ndarray
    direction: np.ndarray
    length: np.ndarray

    @property
    def n_nodes(self) -> int:
        return int(self.cells.shape[0])

    def csr(self) -> csr_matrix:
        """Sparse (N, N) adjacency weighted by move length [m]."""
        n = self.n_nodes
        return csr_matrix((self.length, (self.src, self.dst)), shape=(n, n))


def build_grid_graph(
    grid: Grid,
    passable: np.ndarray,
    *,
    forbidden: np.ndarray | None = None,
    no_fly=None,
    keep_in=None,
) -> GridGraph:
    """The 8-connected move graph over ``passable`` cells.

    Parameters
    ----------
    grid : the top-view grid (for the metric lengths and the no-fly test)
    passable : (n_rows, n_cols) bool, cells a path may visit
    forbidden : (n_rows, n_cols) bool, cells whose rectangle a diagonal move must not touch
        (default ``~passable``)
    no_fly : optional shapely geometry or sequence of polygons; moves entering one are dropped
    keep_in : optional polygon, the fence (SPEC §14, `eaoa.topview.fence.keep_in`); moves
        leaving it are dropped
    """
    passable = np.asarray(passable, dtype=bool)
    if passable.shape != (grid.n_rows, grid.n_cols):
        raise ValueError(
            f"passable has shape {passable.shape}, grid is {grid.n_rows}x{grid.n_cols}"
        )
    forbidden = ~passable if forbidden is None else np.asarray(forbidden, dtype=bool)
    n_rows, n_cols = passable.shape
    node_of = np.full(passable.shape, -1, dtype=int)
    rows, cols = np.nonzero(passable)
    node_of[rows, cols] = np.arange(rows.size)
    lengths = step_lengths(grid)

    src_l, dst_l, dir_l = [], [], []
    for d, (dr, dc) in enumerate(DIRECTIONS):
        r2, c2 = rows + dr, cols + dc
        ok = (r2 >= 0) & (r2 < n_rows) & (c2 >= 0) & (c2 < n_cols)
        ok[ok] = passable[r2[ok], c2[ok]]
        if dr != 0 and dc != 0:
            # the two side cells sharing the corner the diagonal passes through
            ok[ok] = ~forbidden[r2[ok], cols[ok]] & ~forbidden[rows[ok], c2[ok]]
        src_l.append(node_of[rows[ok], cols[ok]])
        dst_l.append(node_of[r2[ok], c2[ok]])
        dir_l.append(np.full(int(ok.sum()), d, dtype=int))
    src = np.concatenate(src_l)
    dst = np.concatenate(dst_l)
    direction = np.concatenate(dir_l)
    # canonical edge order (by source, then direction) so every consumer is deterministic
    order = np.lexsort((direction, src))
    src, dst, direction = src[order], dst[order], direction[order]
    cells = np.column_stack([rows, cols]).astype(int)
    if (no_fly is not None or keep_in is not None) and src.size:
        centres = grid.centres(cells[:, 0], cells[:, 1])
        bad = np.zeros(len(src), dtype=bool)
        if no_fly is not None:
            bad |= segments_enter_no_fly(centres[src], centres[dst], no_fly)
        if keep_in is not None:
            bad |= segments_leave(centres[src], centres[dst], keep_in)
        src, dst, direction = src[~bad], dst[~bad], direction[~bad]
    return GridGraph(node_of, cells, src, dst, direction, lengths[direction])


def cell_rectangles(grid: Grid, rows, cols, grow: float = 0.0) -> np.ndarray:
    """Shapely polygons of cells (rows[i], cols[i]), shape (K,), world coordinates [m].

    ``grow`` [m] enlarges each rectangle on every side (a tolerance for touching tests).
    """
    rows = np.asarray(rows, dtype=float).reshape(-1)
    cols = np.asarray(cols, dtype=float).reshape(-1)
    o = np.asarray(grid.origin, dtype=float) - grow * (grid.u + grid.w)
    du = (grid.cell_length + 2 * grow) * grid.u
    dw = (grid.cell_width + 2 * grow) * grid.w
    lo = (
        o + (cols * grid.cell_width)[:, None] * grid.w + (rows * grid.cell_length)[:, None] * grid.u
    )
    ring = np.stack([lo, lo + du, lo + du + dw, lo + dw], axis=1)
    return shapely.polygons(ring)


def _lines(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    a = np.asarray(a, dtype=float)[:, :2]
    b = np.asarray(b, dtype=float)[:, :2]
    return shapely.linestrings(np.stack([a, b], axis=1))


def segments_hit_cells(grid: Grid, a: np.ndarray, b: np.ndarray, cells: np.ndarray) -> np.ndarray:
    """Whether each segment ``a[i] → b[i]`` touches the closed rectangle of any given cell.

    Touching is tested with a tolerance of 1e-6 of the cell size, so that a segment through a
    cell's corner counts as touching it despite rounding.

    Parameters
    ----------
    a, b : (M, 2) or (M, 3) segment ends [m] (z ignored)
    cells : (B, 2) int, (row, col) of the cells to avoid

    Returns
    -------
    (M,) bool
    """
    a = np.atleast_2d(np.asarray(a, dtype=float))
    b = np.atleast_2d(np.asarray(b, dtype=float))
    hit = np.zeros(len(a), dtype=bool)
    cells = np.asarray(cells, dtype=int).reshape(-1, 2)
    if len(a) == 0 or len(cells) == 0:
        return hit
    grow = 1e-6 * max(grid.cell_length, grid.cell_width)
    tree = shapely.STRtree(cell_rectangles(grid, cells[:, 0], cells[:, 1], grow))
    seg_idx, _ = tree.query(_lines(a, b), predicate="intersects")
    hit[np.unique(seg_idx)] = True
    return hit


def no_fly_geometries(no_fly) -> np.ndarray:
    """No-fly zones as an object array of shapely geometries (from a geometry or a sequence)."""
    if isinstance(no_fly, shapely.Geometry):
        return np.array([no_fly], dtype=object)
    geoms = [g if isinstance(g, shapely.Geometry) else shapely.Polygon(g) for g in no_fly]
    return np.array(geoms, dtype=object)


def segments_enter_no_fly(a: np.ndarray, b: np.ndarray, no_fly) -> np.ndarray:
    """Whether each segment ``a[i] → b[i]`` enters the interior of a no-fly polygon, (M,) bool.

    ``no_fly`` is a shapely geometry or a sequence of polygons (shapely or vertex lists) [m].
    Running along a zone's boundary is allowed; crossing into it is not.
    """
    a = np.atleast_2d(np.asarray(a, dtype=float))
    b = np.atleast_2d(np.asarray(b, dtype=float))
    bad = np.zeros(len(a), dtype=bool)
    geoms = no_fly_geometries(no_fly)
    if len(a) == 0 or geoms.size == 0:
        return bad
    lines = _lines(a, b)
    tree = shapely.STRtree(geoms)
    seg_idx, geom_idx = tree.query(lines, predicate="intersects")
    if seg_idx.size:
        inside = shapely.relate_pattern(lines[seg_idx], geoms[geom_idx], "T********")
        bad[np.unique(seg_idx[inside])] = True
    return bad


def segments_leave(a: np.ndarray, b: np.ndarray, keep_in) -> np.ndarray:
    """Whether each segment ``a[i] → b[i]`` leaves the polygon ``keep_in`` (is not covered by
    it), (M,) bool [m]."""
    a = np.atleast_2d(np.asarray(a, dtype=float))
    b = np.atleast_2d(np.asarray(b, dtype=float))
    if len(a) == 0:
        return np.zeros(0, dtype=bool)
    shapely.prepare(keep_in)
    return ~shapely.covers(keep_in, _lines(a, b))


def simplify_collinear(rc: np.ndarray) -> np.ndarray:
    """Drop the interior vertices of a grid route where the step direction does not change.

    ``rc`` is an (n, 2) int array of (row, col) of consecutive 8-adjacent cells; the result keeps
    the first and last cells and every cell where the route turns.
    """
    rc = np.asarray(rc, dtype=int).reshape(-1, 2)
    if len(rc) <= 2:
        return rc
    steps = np.diff(rc, axis=0)
    turns = np.any(steps[1:] != steps[:-1], axis=1)
    keep = np.concatenate([[True], turns, [True]])
    return rc[keep]


def energy_state_graph(graph: GridGraph, grid: Grid, lam: float, gamma: float) -> csr_matrix:
    """The move graph lifted to headings, weighted by energy in the shape of Eq. 12. [kJ]

    State ``8·i + d`` is "at node i, arrived by a move in direction d"; state ``8·N + i`` is "at
    node i with no heading yet" (a route's start: its first move costs no turn). The move i → j in
    direction d' from state (i, d) costs ``lam·length + gamma·turn(d, d')``.

    Parameters
    ----------
    lam : energy per metre [kJ/m] (> 0);  gamma : energy per degree of turn [kJ/deg] — the
        scenario's energy model's (`eaoa.topview.costs.edge_costs`, SPEC §18)
    """
    n = graph.n_nodes
    turn = direction_turn_deg(grid)
    heads = np.arange(8)
    src_h = (graph.src[:, None] * 8 + heads[None, :]).ravel()
    dst_state = graph.dst * 8 + graph.direction
    dst_h = np.repeat(dst_state, 8)
    w_h = (
        lam * graph.length[:, None] + gamma * turn[heads[None, :], graph.direction[:, None]]
    ).ravel()
    src_0 = 8 * n + graph.src
    w_0 = lam * graph.length
    return csr_matrix(
        (
            np.concatenate([w_h, w_0]),
            (np.concatenate([src_h, src_0]), np.concatenate([dst_h, dst_state])),
        ),
        shape=(9 * n, 9 * n),
    )


def min_energy_routes(state_graph: csr_matrix, n_nodes: int, source: int, limit: float = np.inf):
    """Least-energy routes from node ``source`` (no initial heading) to every node.

    ``limit`` [kJ] stops the search at that energy (nodes beyond it are reported unreachable).

    Returns
    -------
    energy : (N,) least energy to reach each node, inf if unreachable [kJ]
    last_dir : (N,) int, heading of the last move of that route (-1 for the source itself)
    pred : (9N,) int, the state predecessor tree (for `route_cells`)
    """
    dist, pred = dijkstra(
        state_graph, indices=8 * n_nodes + source, return_predecessors=True, limit=limit
    )
    per_node = dist[: 8 * n_nodes].reshape(n_nodes, 8)
    last_dir = np.argmin(per_node, axis=1)
    energy = per_node[np.arange(n_nodes), last_dir]
    energy[source] = 0.0
    last_dir[source] = -1
    return energy, last_dir, pred


def route_cells(
    pred: np.ndarray, n_nodes: int, source: int, target: int, last_dir: int
) -> list[int]:
    """The nodes of the route ending at state (target, last_dir), from ``source`` (inclusive)."""
    if target == source:
        return [source]
    out = []
    state = 8 * target + int(last_dir)
    start_state = 8 * n_nodes + source
    while state != start_state:
        if state < 0:
            raise ValueError(f"node {target} is not reachable from node {source}")
        out.append(state // 8)
        state = int(pred[state])
    out.append(source)
    return out[::-1]
