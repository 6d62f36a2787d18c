"""Phase 1's path through the kept cells in a given order of visits (SPEC §2).

`assemble_plan` joins the visits of an order — the boustrophedon's (`eaoa.topview.sweep`) or an
optimised one (`eaoa.topview.ordered`) — into a `CoveragePlan`:

- ``SWEEP`` segments between the visits of two kept cells adjacent on one sweep line (and
  across the cell of a one-cell field);
- ``TRANSITION`` segments from the end of one sweep line to the start of the next, between the
  pieces of a sweep line split by non-kept cells, a hole or a no-fly zone, and every segment
  routed round a no-fly zone (`eaoa.topview.router`).

A kept cell whose centre lies inside a no-fly zone (it is kept for its free part) is visited at
the point of its free part nearest to its centre, pulled `NFZ_MARGIN` away from the zone when
the free part is wide enough — or at the vertex of the route round the zone just before it,
when that lies within `SNAP_FRACTION` of a cell (a tiny last leg would only turn the camera's
heading, `_snap_visits`). A field of one kept cell is flown across that cell along the track,
from its entry edge through its centre to its exit edge (shortened where that would leave the
fence or enter a zone): a plan of one waypoint would have no heading for the camera, no length
and no energy.
"""

from __future__ import annotations

import logging

import numpy as np
import shapely
from shapely.ops import nearest_points

from eaoa.errors import InfeasibleError
from eaoa.path import Path, SegmentKind
from eaoa.topview.grid import cell_polygons
from eaoa.topview.router import NoFlyRouter
from eaoa.topview.types import CoveragePlan, Grid

__all__ = ["CANDIDATES", "CORNERS", "SNAP_FRACTION", "assemble_plan", "corner_name", "visit_grid", "visit_points"]

log = logging.getLogger(__name__)


#: Compass names of the start corners and their directions (x east, y north).
CORNERS: dict[str, tuple[float, float]] = {
    "sw": (-1.0, -1.0), "se": (1.0, -1.0), "nw": (-1.0, 1.0), "ne": (1.0, 1.0),
}


_SWEEP, _TRANS = int(SegmentKind.SWEEP), int(SegmentKind.TRANSITION)


def visit_points(grid: Grid, rows: np.ndarray, cols: np.ndarray, router: NoFlyRouter) -> np.ndarray:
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


def corner_name(grid: Grid, col_side: int, direction: int) -> str:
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


def assemble_plan(grid: Grid, router: NoFlyRouter, visit_xy: np.ndarray, rows: np.ndarray,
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
CANDIDATES: tuple[tuple[int, int], ...] = ((0, 1), (0, -1), (1, 1), (1, -1))


def visit_grid(grid: Grid, router: NoFlyRouter) -> np.ndarray:
    """Where each kept cell is visited (`visit_points`), as an (n_rows, n_cols, 2) array."""
    rows_all, cols_all = np.nonzero(np.asarray(grid.kept, dtype=bool))
    visit_xy = np.zeros((grid.n_rows, grid.n_cols, 2))
    visit_xy[rows_all, cols_all] = visit_points(grid, rows_all, cols_all, router)
    return visit_xy
