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

A field of one kept cell is flown across that cell along the track, from its entry edge through
its centre to its exit edge (shortened where that would leave the fence or enter a zone): a plan
of one waypoint would have no heading for the camera, no length and no energy.

Segments:
- ``SWEEP`` — between the centres of two kept cells adjacent on one sweep line (and across the
  cell of a one-cell field);
- ``TRANSITION`` — from the end of one sweep line to the start of the next, between the pieces
  of a sweep line split by non-kept cells, a hole or a no-fly zone, and every segment routed
  round a no-fly zone.

A segment that would enter a no-fly zone (meet its interior) is replaced by the shortest path
round the zones: a visibility graph over the vertices of the zones buffered outwards by
`NFZ_MARGIN`, solved with `scipy.sparse.csgraph.dijkstra`. With a fence (``keep_in``, SPEC §14:
the coverage path never leaves the area plus half a cell, `eaoa.topview.fence`) the outside of
the fence is one more no-fly region: a transition across a concave field's bay goes round it
inside the fence (the graph gains the fence's reflex corners); only where no way exists inside
it (a zone cutting the field in two) is the transition flown outside, as a ``TRANSIT`` leg.
Flying over the bounding rectangle within half a cell of the area is allowed. A kept cell whose centre lies inside a no-fly zone (it is kept for
its free part) is visited at the point of its free part nearest to its centre, pulled
`NFZ_MARGIN` away from the zone when the free part is wide enough — or at the vertex of the
route round the zone just before it, when that lies within `SNAP_FRACTION` of a cell (a tiny
last leg would only turn the camera's heading, `_snap_visits`).
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence
from dataclasses import replace

import numpy as np
import shapely
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra
from shapely.geometry import Polygon
from shapely.geometry.polygon import orient
from shapely.ops import nearest_points

from eaoa.energy import get_model
from eaoa.errors import InfeasibleError, ScenarioError
from eaoa.geometry import union
from eaoa.path import Path, SegmentKind
from eaoa.topview.costs import edge_costs
from eaoa.topview.footprint import footprint_hulls
from eaoa.topview.grid import cell_polygons
from eaoa.topview.order import OrderProblem, column_pieces, solve_order
from eaoa.topview.types import CoveragePlan, Grid

__all__ = [
    "CORNERS",
    "NFZ_MARGIN",
    "NoFlyRouter",
    "better_order",
    "boustrophedon_estimate",
    "flight_cost",
    "merge_moved_visits",
    "order_problem",
    "ordered_candidate",
    "plan_boustrophedon",
    "sweep_candidates",
]

log = logging.getLogger(__name__)

#: Distance kept from the no-fly zones by routed transitions (the graph's vertex buffer). [m]
NFZ_MARGIN = 0.05

#: Depth [m] inside a no-fly zone past which a segment meets the zone's interior beyond any
#: rounding doubt (`NoFlyRouter.enters`: the zones shrunk by it are a quick, exact first test).
DEEP_INSIDE = 1e-6

#: Compass names of the start corners and their directions (x east, y north).
CORNERS: dict[str, tuple[float, float]] = {
    "sw": (-1.0, -1.0), "se": (1.0, -1.0), "nw": (-1.0, 1.0), "ne": (1.0, 1.0),
}

_SWEEP, _TRANS = int(SegmentKind.SWEEP), int(SegmentKind.TRANSITION)


class NoFlyRouter:
    """Straight-line tests against the no-fly zones and shortest routes round them.

    Parameters
    ----------
    no_fly_zones : polygons never to be entered (their interiors) [m]
    margin : outward buffer of the zones' vertices used as the graph's nodes [m]
    keep_in : the fence (SPEC §14) the routes stay in, or None
    turn_off : where a route must not turn (the obstacles' clearance footprints beside the
        zones, `turn_off_region`): graph nodes inside it are dropped and the corners of its
        outline, ``margin`` out, are added. The legs may still cross it (phase 2 bypasses the
        obstacles on them); only a turning point there could not be left in 3-D.
    """

    def __init__(self, no_fly_zones: Sequence[Polygon], margin: float = NFZ_MARGIN,
                 keep_in: Polygon | None = None, turn_off: Polygon | None = None) -> None:
        self.margin = float(margin)
        self.turn_off = None if turn_off is None or turn_off.is_empty else turn_off
        zones = [z for z in no_fly_zones if z is not None and not z.is_empty]
        self.blocked = shapely.union_all(zones) if zones else None
        self._deep = None  # the zones shrunk by DEEP_INSIDE (`enters`' quick test), lazily
        if self.blocked is not None:
            shapely.prepare(self.blocked)
        self.keep_in = None if keep_in is None or keep_in.is_empty else keep_in
        if self.keep_in is not None:
            shapely.prepare(self.keep_in)
        self._nodes: np.ndarray | None = None
        self._adj: np.ndarray | None = None
        self._cache: dict[tuple, np.ndarray] = {}
        self._free: NoFlyRouter | None = None

    @property
    def active(self) -> bool:
        return (self.blocked is not None and not self.blocked.is_empty) or self.keep_in is not None

    @property
    def unfenced(self) -> NoFlyRouter:
        """The same zones without the fence (the whole flight's transit legs may leave it)."""
        if self.keep_in is None:
            return self
        if self._free is None:
            self._free = NoFlyRouter([] if self.blocked is None else [self.blocked], self.margin,
                                     turn_off=self.turn_off)
        return self._free

    def leaves(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Whether each segment a[i] → b[i] leaves the fence ``keep_in``. (K,) bool"""
        a, b = _as_xy(a), _as_xy(b)
        if self.keep_in is None or len(a) == 0:
            return np.zeros(len(a), dtype=bool)
        return ~shapely.covers(self.keep_in, _segment_geoms(a, b))

    def enters(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Whether each segment a[i] → b[i] leaves the fence or meets a zone's interior. (K,) bool"""
        a, b = _as_xy(a), _as_xy(b)
        zones = self.blocked is not None and not self.blocked.is_empty
        if len(a) == 0 or (self.keep_in is None and not zones):
            return np.zeros(len(a), dtype=bool)
        geoms = _segment_geoms(a, b)  # built once for both tests
        out = (~shapely.covers(self.keep_in, geoms) if self.keep_in is not None
               else np.zeros(len(a), dtype=bool))
        if zones:
            # Meeting the interior is relate "T********" (slow: no prepared form). A segment
            # reaching DEEP_INSIDE into a zone meets it beyond doubt — first tried at three of
            # its points, then as a whole — and one that misses the zone never does: both are
            # prepared tests; relate decides only the segments grazing a zone's edge.
            if self._deep is None:
                self._deep = shapely.buffer(self.blocked, -DEEP_INSIDE, join_style="mitre",
                                            mitre_limit=2.0)
                shapely.prepare(self._deep)
            deep = np.zeros(len(a), dtype=bool)
            for f in (0.5, 0.25, 0.75):
                k = np.flatnonzero(~deep)
                p = a[k] + f * (b[k] - a[k])
                deep[k] = shapely.intersects_xy(self._deep, p[:, 0], p[:, 1])
            k = np.flatnonzero(~deep)
            deep[k] = shapely.intersects(self._deep, geoms[k])
            out |= deep
            near = np.flatnonzero(~deep)
            near = near[shapely.intersects(self.blocked, geoms[near])]
            if len(near):
                out[near] |= shapely.relate_pattern(geoms[near], self.blocked, "T********")
        return out

    def inside(self, pts: np.ndarray) -> np.ndarray:
        """Whether each point lies in a zone's interior. (K,) bool"""
        pts = np.atleast_2d(np.asarray(pts, dtype=float))
        if not self.active or len(pts) == 0:
            return np.zeros(len(pts), dtype=bool)
        out = np.zeros(len(pts), dtype=bool)
        if self.blocked is not None and not self.blocked.is_empty:
            out |= shapely.contains_properly(self.blocked, shapely.points(pts))
        if self.keep_in is not None:
            out |= ~shapely.covers(self.keep_in, shapely.points(pts))
        return out

    def _graph(self) -> tuple[np.ndarray, np.ndarray]:
        if self._nodes is None:
            rings = []
            if self.blocked is not None and not self.blocked.is_empty:
                grown = shapely.buffer(self.blocked, self.margin, join_style="mitre", mitre_limit=2.0)
                rings += [shapely.get_exterior_ring(g) for g in shapely.get_parts(grown)]
                for g in shapely.get_parts(grown):
                    rings.extend(shapely.get_interior_ring(g, i) for i in range(shapely.get_num_interior_rings(g)))
            parts = [shapely.get_coordinates(r)[:-1] for r in rings if r is not None and not r.is_empty]
            if self.keep_in is not None:  # the fence's reflex corners, pulled inwards by the margin
                parts += _fence_nodes(self.keep_in, self.margin)
            if self.turn_off is not None:  # round the obstacles beside the zones, not in them
                ring = shapely.buffer(self.turn_off, self.margin, join_style="mitre", mitre_limit=2.0)
                parts += [shapely.get_coordinates(shapely.get_exterior_ring(g))[:-1]
                          for g in shapely.get_parts(ring)]
            if not parts or sum(len(q) for q in parts) == 0:
                self._nodes, self._adj = np.zeros((0, 2)), np.zeros((0, 0))
                return self._nodes, self._adj
            nodes = np.vstack(parts)
            nodes = nodes[~self.inside(nodes)]
            if self.turn_off is not None:
                nodes = nodes[~shapely.intersects_xy(self.turn_off, nodes[:, 0], nodes[:, 1])]
            n = len(nodes)
            i, j = np.triu_indices(n, 1)
            vis = ~self.enters(nodes[i], nodes[j])
            adj = np.zeros((n, n))
            d = np.linalg.norm(nodes[i] - nodes[j], axis=1)
            adj[i[vis], j[vis]] = d[vis]
            adj[j[vis], i[vis]] = d[vis]
            self._nodes, self._adj = nodes, adj
        return self._nodes, self._adj

    def route(self, a, b) -> np.ndarray:
        """Shortest polyline from a to b avoiding the zones' interiors, (M, 2) with a and b. [m]

        Raises
        ------
        InfeasibleError
            b cannot be reached from a (one of them is enclosed by no-fly zones).
        """
        a = np.asarray(a, dtype=float)
        b = np.asarray(b, dtype=float)
        key = (*a.round(9), *b.round(9))
        if key in self._cache:
            return self._cache[key]
        if not self.enters(a[None], b[None])[0]:
            out = np.vstack([a, b])
        else:
            nodes, adj = self._graph()
            n = len(nodes)
            full = np.zeros((n + 2, n + 2))
            full[:n, :n] = adj
            for k, p in ((n, a), (n + 1, b)):
                vis = ~self.enters(np.repeat(p[None], n, axis=0), nodes)
                d = np.linalg.norm(nodes - p, axis=1)
                full[k, :n] = np.where(vis, d, 0.0)
                full[:n, k] = full[k, :n]
            dist, pred = dijkstra(csr_matrix(full), indices=n, return_predecessors=True)
            if not np.isfinite(dist[n + 1]) and self.turn_off is not None:
                # no way turning only off the obstacles: turn where the zones alone allow
                out = NoFlyRouter([] if self.blocked is None else [self.blocked], self.margin,
                                  keep_in=self.keep_in).route(a, b)
                self._cache[key] = out
                self._cache[(*b.round(9), *a.round(9))] = out[::-1]
                return out
            if not np.isfinite(dist[n + 1]):
                raise InfeasibleError(
                    f"no route from ({a[0]:.3f}, {a[1]:.3f}) to ({b[0]:.3f}, {b[1]:.3f}) "
                    "outside the no-fly zones"
                )
            chain = [n + 1]
            while chain[-1] != n:
                chain.append(int(pred[chain[-1]]))
            allpts = np.vstack([nodes, a, b])
            out = allpts[chain[::-1]]
        self._cache[key] = out
        self._cache[(*b.round(9), *a.round(9))] = out[::-1]
        return out


def _as_xy(a) -> np.ndarray:
    return np.atleast_2d(np.asarray(a, dtype=float))


def _segment_geoms(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The segments a[i] → b[i] as shapely geometries (K,): a point where a[i] = b[i]."""
    same = np.all(np.abs(a - b) <= 1e-12, axis=1)
    geoms = np.empty(len(a), dtype=object)
    if (~same).any():
        geoms[~same] = shapely.linestrings(np.stack([a[~same], b[~same]], axis=1))
    if same.any():
        geoms[same] = shapely.points(a[same])
    return geoms


def _fence_nodes(keep_in: Polygon, margin: float) -> list[np.ndarray]:
    """The reflex corners of the fence, pulled ``margin`` inwards: the only places a shortest
    route inside the fence bends at (its convex arcs never are)."""
    shrunk = shapely.buffer(keep_in, -margin, join_style="mitre", mitre_limit=2.0)
    out = []
    for g in shapely.get_parts(shrunk):
        g = orient(g, sign=1.0)  # exterior counter-clockwise, holes clockwise: inside on the left
        for ring in [g.exterior, *g.interiors]:
            xy = np.asarray(ring.coords)[:-1]
            if len(xy) < 3:
                continue
            d_in = xy - np.roll(xy, 1, axis=0)
            d_out = np.roll(xy, -1, axis=0) - xy
            cross = d_in[:, 0] * d_out[:, 1] - d_in[:, 1] * d_out[:, 0]
            out.append(xy[cross < 0])
    return out


def _visit_points(grid: Grid, rows: np.ndarray, cols: np.ndarray, router: NoFlyRouter) -> np.ndarray:
    """Where each kept cell is visited: its centre, or the nearest free point (module doc)."""
    pts = grid.centres(rows, cols).reshape(-1, 2)
    bad = np.flatnonzero(router.unfenced.inside(pts))  # a centre is within the fence
    if len(bad):
        polys = cell_polygons(grid, rows[bad], cols[bad])
        keep_off = shapely.buffer(router.blocked, router.margin)
        for k, poly in zip(bad, polys, strict=True):
            target = shapely.difference(poly, keep_off)
            if target.is_empty:
                target = shapely.difference(poly, router.blocked)
            q = nearest_points(target, shapely.Point(pts[k]))[0]
            pts[k] = (q.x, q.y)
            log.debug("cell (%d, %d): centre in a no-fly zone, visited at (%.3f, %.3f)",
                      rows[k], cols[k], q.x, q.y)
    return pts


#: A visit point moved out of a zone that lies within this fraction of the cell's smaller side
#: of the route vertex before it is visited at that vertex (`_snap_visits`).
SNAP_FRACTION = 0.05


def _snap_visits(p2: np.ndarray, kinds: np.ndarray, vertex: np.ndarray, router: NoFlyRouter,
                 snap: float, moved: np.ndarray):
    """Merge a visit point moved out of a zone (``moved``, per visit) into the route vertex
    just before it when they are less than
    ``snap`` [m] apart and the way on from that vertex is clear: a cell whose centre lies in a
    zone is visited at the nearest free point, which the route round the zone's corner passes
    a few decimetres away; the tiny last leg between them would turn the camera's heading (and
    its footprint) for nothing — the plan then sees less than one that skips the cell (SPEC
    §8.5). (points, kinds, cell_vertex)"""
    drop = []
    is_visit = np.zeros(len(p2), dtype=bool)
    is_visit[vertex] = True
    for k, v in enumerate(vertex):
        if not moved[k]:  # a cell visited at its centre stays there
            continue
        if v == 0 or v + 1 >= len(p2) or is_visit[v - 1]:
            continue
        if np.linalg.norm(p2[v] - p2[v - 1]) >= snap:
            continue
        if router.enters(p2[v - 1][None], p2[v + 1][None])[0]:
            continue
        drop.append(v)
        vertex[k] = v - 1
    if not drop:
        return p2, kinds, vertex
    keep = np.ones(len(p2), dtype=bool)
    keep[drop] = False
    seg_keep = np.ones(len(kinds), dtype=bool)
    seg_keep[np.asarray(drop) - 1] = False  # the tiny leg into each merged visit
    shift = np.cumsum(~keep)
    vertex = vertex - shift[vertex]
    return p2[keep], kinds[seg_keep], vertex


def _across_one_cell(grid: Grid, router: NoFlyRouter, c: np.ndarray, direction: int):
    """The path of a field of one kept cell: through its visit point ``c`` along the track
    (``direction`` · u), from its entry edge to its exit edge — the camera, heading along the
    track, then sweeps the cell it claims (a single waypoint would have no heading, no length
    and no energy). Each half is shortened, by bisection, where it would leave the fence or
    enter a no-fly zone. (points (M, 2), kinds (M − 1,), cell_vertex (1,))"""
    u = np.asarray(grid.u, dtype=float) * float(direction)
    ends = []
    for sign in (-1.0, 1.0):
        e = c + sign * 0.5 * grid.cell_length * u
        if router.enters(c[None], e[None])[0]:
            lo, hi = 0.0, 1.0
            for _ in range(30):
                mid = 0.5 * (lo + hi)
                if router.enters(c[None], (c + mid * (e - c))[None])[0]:
                    hi = mid
                else:
                    lo = mid
            e = c + lo * (e - c)
        ends.append(e)
    pts = [p for p in (ends[0], c, ends[1])]
    keep = [0, 1, 2]
    if np.linalg.norm(ends[0] - c) <= 1e-6:
        keep.remove(0)
    if np.linalg.norm(ends[1] - c) <= 1e-6:
        keep.remove(2)
    out = np.array([pts[i] for i in keep])
    return out, np.full(len(out) - 1, _SWEEP, dtype=np.int8), np.array([keep.index(1)])


def _route(router: NoFlyRouter, a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, int]:
    """A routed transition's points after ``a`` and its kind: inside the fence (``TRANSITION``)
    when a way exists there, else round the no-fly zones outside it (``TRANSIT``: the only
    kind of coverage segment allowed to leave the fence, e.g. between two parts of the area a
    zone separates; logged)."""
    try:
        return router.route(a, b)[1:], _TRANS
    except InfeasibleError:
        if router.keep_in is None:
            raise
    via = router.unfenced.route(a, b)[1:]
    log.warning("no way from (%.1f, %.1f) to (%.1f, %.1f) inside the area plus half a cell: "
                "flown as a transit leg outside it", a[0], a[1], b[0], b[1])
    return via, int(SegmentKind.TRANSIT)


def _corner_name(grid: Grid, col_side: int, direction: int) -> str:
    """Compass name of the grid-rectangle corner a candidate starts from."""
    cw = 0.0 if col_side == 0 else grid.n_cols * grid.cell_width
    cl = 0.0 if direction > 0 else grid.n_rows * grid.cell_length
    corner = np.asarray(grid.origin) + cw * grid.w + cl * grid.u
    centre = (np.asarray(grid.origin) + 0.5 * grid.n_cols * grid.cell_width * grid.w
              + 0.5 * grid.n_rows * grid.cell_length * grid.u)
    d = corner - centre
    scores = {name: float(np.dot(d, v)) for name, v in CORNERS.items()}
    best = max(scores.values())
    return next(n for n, s in scores.items() if s >= best - 1e-9 * (1 + abs(best)))


def _assemble(grid: Grid, router: NoFlyRouter, visit_xy: np.ndarray, rows: np.ndarray,
              cols: np.ndarray, line: np.ndarray, altitude: float, first_dir: int,
              corner: str) -> CoveragePlan:
    """The coverage plan visiting cells (rows[i], cols[i]) in this order, ``line`` the sweep
    line (piece pass) of each visit: straight segments, routed where one would enter a zone or
    leave the fence, moved visits snapped (module doc)."""
    xy = visit_xy[rows, cols]
    kinds = np.where((line[1:] == line[:-1]) & (np.abs(np.diff(rows)) == 1), _SWEEP, _TRANS)
    blocked = router.enters(xy[:-1], xy[1:]) if len(xy) > 1 else np.zeros(0, dtype=bool)

    pts: list[np.ndarray] = [xy[:1]]
    kind_parts: list[np.ndarray] = []
    vertex = np.zeros(len(xy), dtype=int)
    n_pts = 1
    # chunks of consecutive straight segments are appended at once; blocked ones are routed
    bad = np.flatnonzero(blocked)
    start = 0
    for k in [*bad.tolist(), len(xy) - 1]:
        # straight segments start..k-1 (visits start+1..k)
        if k > start:
            pts.append(xy[start + 1 : k + 1])
            kind_parts.append(kinds[start:k])
            vertex[start + 1 : k + 1] = n_pts + np.arange(k - start)
            n_pts += k - start
        if k < len(xy) - 1 and blocked[k]:
            via, kind = _route(router, xy[k], xy[k + 1])
            pts.append(via)
            kind_parts.append(np.full(len(via), kind))
            n_pts += len(via)
            vertex[k + 1] = n_pts - 1
            start = k + 1
        else:
            start = k
    p2 = np.vstack(pts)
    kinds_all = np.concatenate(kind_parts) if kind_parts else np.zeros(0, dtype=np.int8)
    if len(xy) == 1:  # one cell in all: fly across it along the track (module doc)
        p2, kinds_all, vertex = _across_one_cell(grid, router, xy[0], first_dir)
    else:
        moved = np.any(np.abs(xy - grid.centres(rows, cols).reshape(-1, 2)) > 1e-9, axis=1)
        p2, kinds_all, vertex = _snap_visits(p2, kinds_all, vertex, router,
                                             SNAP_FRACTION * min(grid.cell_width, grid.cell_length),
                                             moved)
    p3 = np.column_stack([p2, np.full(len(p2), float(altitude))])
    path = Path(p3, kinds_all)
    return CoveragePlan(
        grid=grid,
        path=path,
        cells=np.column_stack([rows, cols]).astype(int),
        cell_vertex=vertex,
        line=line.astype(int),
        start_corner=corner,
        first_direction=int(first_dir),
    )


#: candidate order: (column side 0 = first / 1 = last, first direction)
_CANDIDATES: tuple[tuple[int, int], ...] = ((0, 1), (0, -1), (1, 1), (1, -1))


def _visit_grid(grid: Grid, router: NoFlyRouter) -> np.ndarray:
    """Where each kept cell is visited (`_visit_points`), as an (n_rows, n_cols, 2) array."""
    rows_all, cols_all = np.nonzero(np.asarray(grid.kept, dtype=bool))
    visit_xy = np.zeros((grid.n_rows, grid.n_cols, 2))
    visit_xy[rows_all, cols_all] = _visit_points(grid, rows_all, cols_all, router)
    return visit_xy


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
    visit_xy = _visit_grid(grid, router)

    plans = []
    for side, first_dir in _CANDIDATES:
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
        plans.append(_assemble(grid, router, visit_xy, np.concatenate(rows_l),
                               np.concatenate(cols_l), np.concatenate(line_l), altitude,
                               first_dir, _corner_name(grid, side, first_dir)))
    return plans


def flight_cost(path: Path, home, altitude: float, router: NoFlyRouter, model, speed: float,
                rotation_rate: float) -> float:
    """Energy [kJ] under ``model`` of the flight home → take-off to ``altitude`` → ``path`` →
    home → landing, the transit legs routed round the no-fly zones (SPEC §14); the path's own
    energy when ``home`` is None."""
    if home is None or len(path) == 0:
        return float(model.breakdown(path, speed, rotation_rate).total_kj)
    h = np.asarray(home, dtype=float)[:2]
    z = float(altitude)
    first, last = path.points[0], path.points[-1]
    try:
        to_first = router.route(h, first[:2])
        to_home = router.route(last[:2], h)
    except InfeasibleError:
        return math.inf
    pts = np.vstack([
        [[*h, 0.0]], np.column_stack([to_first, np.full(len(to_first), z)]), path.points,
        np.column_stack([to_home, np.full(len(to_home), z)]), [[*h, 0.0]],
    ])
    kinds = np.concatenate([
        [int(SegmentKind.TAKEOFF)], np.full(len(to_first), int(SegmentKind.TRANSIT)), path.kinds,
        np.full(len(to_home), int(SegmentKind.RETURN)), [int(SegmentKind.LANDING)],
    ])
    return float(model.breakdown(Path(pts, kinds), speed, rotation_rate).total_kj)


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
        for (side, d) in _CANDIDATES:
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
    visit_xy = _visit_grid(grid, router)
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
    return _assemble(grid, router, visit_xy, rows, cols, np.concatenate(line_l), altitude,
                     first_dir, _corner_at(grid, visit_xy[rows[0], cols[0]]))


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
    for side, first_dir in _CANDIDATES:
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
