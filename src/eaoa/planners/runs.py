"""Blocked cells and blocked runs on the phase-1 path (SPEC §4).

A cell on the path is *blocked* when the straight nominal path through it comes within the
clearance of an obstacle (3-D test, for the methods that see the frontal view), or when an
obstacle's footprint inflated by the clearance meets it (2-D test, for the methods that only see
the top view: they cannot tell a 4 m tree below a 10 m flight from a 15 m one). A *blocked run* is
a maximal sequence of consecutive blocked cells, adjacent on one sweep line.

A, A″ and the blocked stretches are taken at the points where phase 1 actually visits the
cells (the path's vertices), not at the grid centres: a centre in a no-fly zone is visited at
the nearest free point, and a bypass must join the path there.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely

from eaoa.planners.types import BlockTest
from eaoa.scene.index import Scene
from eaoa.topview.types import CoveragePlan

__all__ = [
    "Run", "blocked_runs", "blocked_visits", "cell_obstacle_mask", "visit_directions", "visit_points",
]


@dataclass(frozen=True, eq=False)
class Run:
    """A maximal run of blocked visits ``first..last`` (indices into ``coverage.cells``).

    The local track frame of the run: origin A, unit direction ``u`` of travel, right normal
    ``r = (u_y, −u_x)``; along-track coordinate t from A. The blocked cells' centres are at
    t = l, 2l, …, n·l and A″ (the centre of the cell after the run) at t = (n + 1)·l, l the
    along-track cell length. A or A″ is *virtual* (a point one cell before the first, or after
    the last, blocked cell) when the run starts or ends its sweep line.
    """

    line: int
    first: int
    last: int
    u: np.ndarray  #: (2,) unit direction of travel
    a: np.ndarray  #: (2,) A [m]
    a2: np.ndarray  #: (2,) A″ [m]
    a_virtual: bool
    a2_virtual: bool
    cell_length: float  #: l [m]

    @property
    def n(self) -> int:
        return self.last - self.first + 1

    @property
    def key(self) -> tuple:
        """The run as a value (its visits and track frame): equal for the same run met by two
        methods' walks, e.g. as a memo key (`eaoa.planners.context.PlanContext.memo`)."""
        return (self.line, self.first, self.last, self.u.tobytes(), self.a.tobytes(),
                self.a2.tobytes(), self.a_virtual, self.a2_virtual, self.cell_length)

    @property
    def r(self) -> np.ndarray:
        return np.array([self.u[1], -self.u[0]])

    @property
    def t_end(self) -> float:
        """Along-track distance from A to A″ [m]."""
        return (self.n + 1) * self.cell_length

    def point(self, t, s) -> np.ndarray:
        """xy of the point at along-track t and lateral s (to the right) [m]: (2,), or (n, 2)
        for arrays of t or s."""
        t, s = np.asarray(t, dtype=float)[..., None], np.asarray(s, dtype=float)[..., None]
        return self.a + t * self.u + s * self.r


def visit_directions(coverage: CoveragePlan) -> np.ndarray:
    """Unit direction of travel (K, 2) at each visited cell (along its sweep line)."""
    grid = coverage.grid
    rows = coverage.cells[:, 0].astype(int)
    lines = coverage.line.astype(int)
    sign = np.zeros(len(rows))
    for ln in np.unique(lines):  # one entry per sweep line, not per cell
        idx = np.flatnonzero(lines == ln)
        step = rows[idx[-1]] - rows[idx[0]]
        if step == 0:
            step = coverage.first_direction * (1 if ln % 2 == 0 else -1)
        sign[idx] = np.sign(step)
    return sign[:, None] * grid.u[None, :]


def visit_points(coverage: CoveragePlan) -> np.ndarray:
    """Where phase 1 visits each cell (K, 2): its centre, or the nearest point outside a no-fly
    zone when the centre is in one (the path's own vertex, ``coverage.cell_vertex``). [m]"""
    if len(coverage.cells) == 0:
        return np.zeros((0, 2))
    return np.asarray(coverage.path.points, dtype=float)[coverage.cell_vertex.astype(int), :2]


def blocked_visits(
    coverage: CoveragePlan, scene: Scene, altitude: float, clearance: float,
    mode: BlockTest | str = BlockTest.FRONTAL,
) -> np.ndarray:
    """Which visits (K,) are blocked: their cell's stretch of the nominal track, at ``altitude``,
    comes within ``clearance`` of an obstacle (`BlockTest.FRONTAL`, ``"3d"``) or meets a footprint
    inflated by ``clearance`` (`BlockTest.TOP_VIEW`, ``"2d"``). [m]"""
    if mode not in set(BlockTest):
        raise ValueError(f"mode must be '3d' or '2d', got {mode!r}")
    k = len(coverage.cells)
    if k == 0 or len(scene) == 0:
        return np.zeros(k, dtype=bool)
    grid = coverage.grid
    centres = visit_points(coverage)
    half = 0.5 * grid.cell_length * visit_directions(coverage)
    p0, p1 = centres - half, centres + half
    if mode == BlockTest.FRONTAL:
        z = np.full((k, 1), float(altitude))
        return ~scene.segments_clear(np.hstack([p0, z]), np.hstack([p1, z]), clearance)
    else:
        lines = shapely.linestrings(np.stack([p0, p1], axis=1))
        feet = _footprints(scene, clearance)
        tree = shapely.STRtree(feet)
        li, _ = tree.query(lines, predicate="intersects")
        out = np.zeros(k, dtype=bool)
        out[li] = True
        return out


def _footprints(scene: Scene, inflate: float) -> np.ndarray:
    """The obstacles' footprints inflated by ``inflate`` (cached by the solids) [m]."""
    return np.array([ob.footprint(inflate=inflate) for ob in scene.obstacles], dtype=object)


def cell_obstacle_mask(grid, scene: Scene, clearance: float) -> np.ndarray:
    """Grid cells (n_rows, n_cols) whose rectangle meets an obstacle footprint inflated by
    ``clearance`` — the cells the 2-D grid planners (`discard`, `egcpp`) remove. [m]"""
    mask = np.zeros((grid.n_rows, grid.n_cols), dtype=bool)
    if len(scene) == 0:
        return mask
    rows, cols = np.meshgrid(np.arange(grid.n_rows), np.arange(grid.n_cols), indexing="ij")
    rows, cols = rows.ravel(), cols.ravel()
    o = np.asarray(grid.origin, dtype=float)
    lo = o + (cols * grid.cell_width)[:, None] * grid.w + (rows * grid.cell_length)[:, None] * grid.u
    du, dw = grid.cell_length * grid.u, grid.cell_width * grid.w
    rings = np.stack([lo, lo + du, lo + du + dw, lo + dw], axis=1)
    cells = shapely.polygons(rings)
    feet = _footprints(scene, clearance)
    ci, _ = shapely.STRtree(feet).query(cells, predicate="intersects")
    mask.ravel()[np.unique(ci)] = True
    return mask


def blocked_runs(coverage: CoveragePlan, blocked: np.ndarray) -> list[Run]:
    """The maximal runs of blocked visits adjacent on one sweep line, in path order."""
    cells = coverage.cells.astype(int)
    lines = coverage.line.astype(int)
    k = len(cells)
    if k == 0 or not blocked.any():
        return []
    dirs = visit_directions(coverage)
    l = float(coverage.grid.cell_length)
    centres = visit_points(coverage)

    def adjacent(i: int, j: int) -> bool:
        """Visits i then j are consecutive cells of one sweep line."""
        return (
            0 <= i < k and 0 <= j < k and lines[i] == lines[j] and cells[i, 1] == cells[j, 1]
            and abs(cells[i, 0] - cells[j, 0]) == 1
        )

    runs: list[Run] = []
    i = 0
    while i < k:
        if not blocked[i]:
            i += 1
            continue
        j = i
        while j + 1 < k and blocked[j + 1] and adjacent(j, j + 1):
            j += 1
        u = dirs[i]
        a_virtual = not adjacent(i - 1, i)
        a2_virtual = not adjacent(j, j + 1)
        a = centres[i] - l * u if a_virtual else centres[i - 1]
        a2 = centres[j] + l * u if a2_virtual else centres[j + 1]
        runs.append(Run(int(lines[i]), i, j, u, a, a2, a_virtual, a2_virtual, l))
        i = j + 1
    return runs
