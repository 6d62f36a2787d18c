"""Raster obstacles: one vertical prism per cell, exact for clearance (SPEC §16).

A `HeightGrid` is a regular grid in the scenario's local frame (x east, y north, z up) [m]:
cell (i, j) covers x ∈ [x0 + j·res, x0 + (j + 1)·res], y ∈ [y0 + i·res, y0 + (i + 1)·res]
(row 0 is the southern row). ``top`` is the surface height of each cell and ``base`` the ground
under it, both in the local z [m]; a cell is an obstacle when ``top`` is finite and above
``base``. The obstacle cell (i, j) is the closed axis-aligned box
[x-range] × [y-range] × [base, top] — exactly the solid the raster describes, with no smoothing.

`RasterPrisms` turns the obstacle cells into *blocks*: the 8-connected components of the
obstacle mask (scipy.ndimage.label), each cut into tiles of at most ``block_cells`` × ``block_cells``
cells so that a block's bounding box stays tight. Every block is an obstacle object
(`RasterBlock`) with the whole `eaoa.scene.common.Obstacle` contract, so the rest of the planner
treats it like any solid; it is also a `BatchedSolid` (its owner answers for all its blocks at
once) and a `BandFootprint` (its top view within a height band is only the cells reaching it). The `eaoa.scene.Scene` index puts the blocks' bounding boxes in its STRtree and hands
all (segment, block) pairs of one query to `RasterPrisms.pair_distance` in one vectorised batch.

Exactness: the distance from a segment p(t) = a + t·(b − a), t ∈ [0, 1], to a box is the square
root of f(t) = Σᵢ max(loᵢ − pᵢ(t), 0, pᵢ(t) − hiᵢ)², a convex piecewise-quadratic function whose
pieces change only where pᵢ(t) crosses loᵢ or hiᵢ. Between consecutive breakpoints (and 0, 1)
f is one quadratic; its stationary point clipped to the piece is the piece's minimum, and the
least of the pieces' minima is the exact minimum (closed form, no iteration). Within a block the
candidate cells are pruned by the distance between the segment's and the cell's bounding boxes
(a lower bound) against the least distance from the segment's mid-point (an upper bound), so
pruning never drops the nearest cell.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import numpy as np
import shapely
from scipy import ndimage
from shapely.geometry import Polygon

from eaoa.errors import ScenarioError
from eaoa.scene.common import CHUNK, QUAD_SEGS, as_points, track_frame

__all__ = [
    "HeightGrid",
    "RasterBlock",
    "RasterPrisms",
    "point_box_distance",
    "segment_box_distance",
]

# --------------------------------------------------------------------------- exact box distances


def point_box_distance(p: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Distance from points p (K, 3) to the closed axis-aligned boxes [lo, hi] (K, 3) [m]."""
    e = np.maximum(np.maximum(lo - p, p - hi), 0.0)
    return np.sqrt(np.einsum("ij,ij->i", e, e))


def segment_box_distance(
    a: np.ndarray, b: np.ndarray, lo: np.ndarray, hi: np.ndarray
) -> np.ndarray:
    """Exact least distance from segments a → b (K, 3) to boxes [lo, hi] (K, 3) [m].

    Closed form over the pieces of the convex piecewise-quadratic squared distance (see the module
    docstring); 0 when the segment touches or enters the box.
    """
    a = np.asarray(a, dtype=float)
    d = np.asarray(b, dtype=float) - a
    k = len(a)
    if k == 0:
        return np.zeros(0)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # d ≈ 0: t off [0, 1]
        t_lo = (lo - a) / d
        t_hi = (hi - a) / d
    bp = np.concatenate([np.zeros((k, 1)), np.ones((k, 1)), t_lo, t_hi], axis=1)
    bp = np.where(np.isfinite(bp), np.clip(bp, 0.0, 1.0), 0.0)
    bp.sort(axis=1)
    t0, t1 = bp[:, :-1], bp[:, 1:]  # (K, 7) pieces
    mid = 0.5 * (t0 + t1)
    a3, d3, lo3, hi3 = a[:, None, :], d[:, None, :], lo[:, None, :], hi[:, None, :]
    pm = a3 + mid[..., None] * d3
    below, above = pm < lo3, pm > hi3
    ref = np.where(below, lo3, hi3)
    act = below | above
    c = np.where(act, a3 - ref, 0.0)  # p − ref = c + t·d on the active axes
    dd = np.where(act, d3, 0.0)
    num = -np.einsum("kpi,kpi->kp", c, dd)
    den = np.einsum("kpi,kpi->kp", dd, dd)
    with np.errstate(divide="ignore", invalid="ignore"):
        ts = np.where(den > 0.0, num / den, mid)
    ts = np.clip(ts, t0, t1)
    p = a3 + ts[..., None] * d3
    e = np.maximum(np.maximum(lo3 - p, p - hi3), 0.0)
    return np.sqrt(np.einsum("kpi,kpi->kp", e, e).min(axis=1))


def _aabb_gap(lo_a: np.ndarray, hi_a: np.ndarray, lo_b: np.ndarray, hi_b: np.ndarray) -> np.ndarray:
    """Distance between axis-aligned boxes (K, 3) (a lower bound of any distance between their
    contents) [m]."""
    e = np.maximum(np.maximum(lo_b - hi_a, lo_a - hi_b), 0.0)
    return np.sqrt(np.einsum("ij,ij->i", e, e))


# --------------------------------------------------------------------------- the grid


@dataclass(frozen=True, eq=False)
class HeightGrid:
    """A surface on a regular grid in the local frame (see the module docstring).

    ``top`` (ny, nx): surface height [m], NaN = no data (never an obstacle, and reported by the
    loaders); ``base`` (ny, nx): ground height under each cell [m]; ``x0, y0``: south-west
    corner [m]; ``res``: cell side [m].
    """

    top: np.ndarray
    base: np.ndarray
    x0: float
    y0: float
    res: float

    def __post_init__(self) -> None:
        top = np.asarray(self.top, dtype=float)
        base = np.broadcast_to(np.asarray(self.base, dtype=float), top.shape).copy()
        if top.ndim != 2:
            raise ScenarioError(f"a height grid must be 2-D, got shape {top.shape}")
        if not (math.isfinite(self.res) and self.res > 0):
            raise ScenarioError(f"a height grid needs a cell size > 0, got {self.res!r}")
        top.setflags(write=False)
        base.setflags(write=False)
        object.__setattr__(self, "top", top)
        object.__setattr__(self, "base", base)

    @property
    def shape(self) -> tuple[int, int]:
        return self.top.shape  # type: ignore[return-value]

    @property
    def extent(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) of the grid [m]."""
        ny, nx = self.shape
        return (self.x0, self.y0, self.x0 + nx * self.res, self.y0 + ny * self.res)

    def cell_boxes(self, mask: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(lo, hi) (K, 3) boxes of the cells where ``mask`` (default: the obstacle cells) [m]."""
        m = self.obstacle_mask() if mask is None else mask
        i, j = np.nonzero(m)
        lo = np.column_stack([self.x0 + j * self.res, self.y0 + i * self.res, self.base[i, j]])
        hi = np.column_stack(
            [self.x0 + (j + 1) * self.res, self.y0 + (i + 1) * self.res, self.top[i, j]]
        )
        return lo, hi

    def obstacle_mask(self) -> np.ndarray:
        """(ny, nx) bool: cells whose top is finite and above their base."""
        with np.errstate(invalid="ignore"):
            return np.isfinite(self.top) & (self.top > self.base)

    def sample(self, x: Any, y: Any, which: str = "top") -> np.ndarray:
        """The value of ``top`` or ``base`` in the cell holding each (x, y) [m] (NaN outside)."""
        arr = self.top if which == "top" else self.base
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        j = np.floor((x - self.x0) / self.res).astype(np.int64)
        i = np.floor((y - self.y0) / self.res).astype(np.int64)
        ny, nx = self.shape
        ok = (i >= 0) & (i < ny) & (j >= 0) & (j < nx)
        out = np.full(x.shape, np.nan)
        out[ok] = arr[i[ok], j[ok]]
        return out


# --------------------------------------------------------------------------- prisms and blocks


class RasterPrisms:
    """The obstacle cells of a `HeightGrid` as blocks of prisms (see the module docstring).

    Parameters
    ----------
    grid : HeightGrid
    kind : str
        The ``kind`` of the blocks (``"dsm"``, ``"lidar"``...), shown in reports and plots.
    name : str
        Prefix of the blocks' names.
    block_cells : int
        Largest side of a block, in cells.
    """

    def __init__(
        self, grid: HeightGrid, kind: str = "raster", name: str = "", block_cells: int = 16
    ) -> None:
        self.grid = grid
        self.kind = kind
        self.name = name or kind
        mask = grid.obstacle_mask()
        label, _ = ndimage.label(mask, structure=np.ones((3, 3), dtype=bool))
        i, j = np.nonzero(mask)
        bc = max(1, int(block_cells))
        ny, nx = grid.shape
        tiles_x = (nx + bc - 1) // bc
        tiles_y = (ny + bc - 1) // bc
        key = (label[i, j].astype(np.int64) * tiles_y + i // bc) * tiles_x + j // bc
        order = np.lexsort((j, i, key))
        i, j, key = i[order], j[order], key[order]
        _, start, count = np.unique(key, return_index=True, return_counts=True)
        self.cell_i = i
        self.cell_j = j
        self.start = np.append(start, len(i)).astype(np.intp)
        self.block_of_cell = np.repeat(np.arange(len(start)), count)
        res = grid.res
        self.lo = np.column_stack([grid.x0 + j * res, grid.y0 + i * res, grid.base[i, j]])
        self.hi = np.column_stack([grid.x0 + (j + 1) * res, grid.y0 + (i + 1) * res, grid.top[i, j]])
        nb = len(start)
        bl = np.full((nb, 3), np.inf)
        bh = np.full((nb, 3), -np.inf)
        np.minimum.at(bl, self.block_of_cell, self.lo)
        np.maximum.at(bh, self.block_of_cell, self.hi)
        self.block_bounds = np.hstack([bl, bh])
        self.blocks = tuple(RasterBlock(self, k) for k in range(nb))

    def __len__(self) -> int:
        return len(self.blocks)

    def __repr__(self) -> str:
        return f"RasterPrisms({self.kind!r}, {len(self.lo)} cells in {len(self.blocks)} blocks)"

    def cells(self, block: int) -> slice:
        """The slice of the cell arrays holding ``block``'s cells."""
        return slice(int(self.start[block]), int(self.start[block + 1]))

    # -- batched distances ------------------------------------------------------------------

    def pair_distance(
        self,
        blocks: np.ndarray,
        a: np.ndarray,
        b: np.ndarray,
        cutoff: float | np.ndarray | None = None,
    ) -> np.ndarray:
        """Exact least distance from segment a[k] → b[k] (K, 3) to block ``blocks[k]`` [m].

        ``cutoff``: pairs certainly farther than it may report any value > cutoff (``inf``).
        """
        blocks = np.asarray(blocks, dtype=np.intp).reshape(-1)
        n = len(blocks)
        out = np.full(n, np.inf)
        if n == 0:
            return out
        cut = np.full(n, np.inf) if cutoff is None else np.broadcast_to(
            np.asarray(cutoff, dtype=float), (n,)
        )
        cnt = self.start[blocks + 1] - self.start[blocks]
        # chunks of pairs holding about CHUNK cells each
        csum = np.cumsum(cnt)
        cuts = np.searchsorted(csum, np.arange(CHUNK, int(csum[-1]), CHUNK), "right")
        bounds = np.unique(np.concatenate([[0], cuts, [n]]))
        for s0, s1 in zip(bounds[:-1].tolist(), bounds[1:].tolist(), strict=True):
            sl = slice(s0, s1)
            out[sl] = self._pairs(blocks[sl], a[sl], b[sl], cnt[sl], cut[sl])
        return out

    def _pairs(self, blocks, a, b, cnt, cut) -> np.ndarray:
        n = len(blocks)
        out = np.full(n, np.inf)
        tot = int(cnt.sum())
        if tot == 0:
            return out
        k = np.repeat(np.arange(n), cnt)
        off = np.arange(tot) - np.repeat(np.cumsum(cnt) - cnt, cnt)
        cell = np.repeat(self.start[blocks], cnt) + off
        lo, hi = self.lo[cell], self.hi[cell]
        sa, sb = a[k], b[k]
        slo, shi = np.minimum(sa, sb), np.maximum(sa, sb)
        lb = _aabb_gap(slo, shi, lo, hi)
        ub = point_box_distance(0.5 * (sa + sb), lo, hi)
        ub_pair = np.full(n, np.inf)
        np.minimum.at(ub_pair, k, ub)
        keep = (lb <= ub_pair[k]) & (lb <= cut[k])
        if np.any(keep):
            d = segment_box_distance(sa[keep], sb[keep], lo[keep], hi[keep])
            np.minimum.at(out, k[keep], d)
        return out

    def pair_contains(self, blocks: np.ndarray, p: np.ndarray) -> np.ndarray:
        """Whether point p[k] (K, 3) lies in a cell of block ``blocks[k]`` (closed boxes)."""
        return self.pair_distance(blocks, p, p, cutoff=0.0) == 0.0


@dataclass(frozen=True, eq=False)
class RasterBlock:
    """One block of raster prisms: an `Obstacle`, a `BatchedSolid` (`eaoa.scene.Scene` hands
    its pairs to ``owner.pair_distance``, all blocks of one owner in one batch) and a
    `BandFootprint`."""

    owner: RasterPrisms = field(repr=False)
    index: int

    @property
    def kind(self) -> str:
        return self.owner.kind

    @property
    def name(self) -> str:
        return f"{self.owner.name} #{self.index}"

    @cached_property
    def _cells(self) -> tuple[np.ndarray, np.ndarray]:
        s = self.owner.cells(self.index)
        return self.owner.lo[s], self.owner.hi[s]

    @property
    def cell_count(self) -> int:
        return int(self.owner.start[self.index + 1] - self.owner.start[self.index])

    def bounds(self) -> tuple[float, float, float, float, float, float]:
        """(xmin, ymin, zmin, xmax, ymax, zmax) of the block's cells [m]."""
        return tuple(float(v) for v in self.owner.block_bounds[self.index])  # type: ignore[return-value]

    # -- top view ---------------------------------------------------------------------------

    def footprint(self, inflate: float = 0.0) -> Any:
        """Union of the block's cell squares, grown by ``inflate`` [m] (cached per inflate)."""
        cache = self.__dict__.setdefault("_footprint_cache", {})
        key = float(inflate)
        if key not in cache:
            lo, hi = self._cells
            squares = shapely.box(lo[:, 0], lo[:, 1], hi[:, 0], hi[:, 1])
            g = shapely.coverage_union_all(squares) if len(squares) > 1 else squares[0]
            if key > 0:
                g = g.buffer(key, quad_segs=QUAD_SEGS)
            cache[key] = g
        return cache[key]

    def band_footprint(self, z_lo: float, z_hi: float, inflate: float = 0.0) -> Any:
        """Union of the squares of the block's cells whose prism meets the height band from
        ``z_lo`` to ``z_hi`` [m], grown by ``inflate`` [m] (empty when none does): what a level
        flight in that band must stay out of — low cells below it are flown over."""
        lo, hi = self._cells
        meet = (lo[:, 2] <= z_hi) & (hi[:, 2] >= z_lo)
        if meet.all():
            return self.footprint(inflate)
        if not meet.any():
            return shapely.Polygon()
        cache = self.__dict__.setdefault("_band_cache", {})
        key = (float(z_lo), float(z_hi), float(inflate))
        if key not in cache:
            squares = shapely.box(lo[meet, 0], lo[meet, 1], hi[meet, 0], hi[meet, 1])
            g = shapely.coverage_union_all(squares) if len(squares) > 1 else squares[0]
            if inflate > 0:
                g = g.buffer(float(inflate), quad_segs=QUAD_SEGS)
            if len(cache) > 64:
                cache.clear()
            cache[key] = g
        return cache[key]

    # -- distances --------------------------------------------------------------------------

    def distance(self, points: Any) -> np.ndarray:
        """Exact distance from each point (N, 3) to the block's prisms, 0 inside [m].

        Pruned without loss: an upper bound u is the distance to the cell whose centre is nearest
        in the top view (a k-d tree over the cell centres); a cell within u has its square within
        u in the top view, so its centre within u + half the cell's diagonal — the cells in that
        disc (up to 24 per point, from the same tree) are measured exactly; a point with more
        is measured against every cell of the block.
        """
        p = as_points(points)
        lo, hi = self._cells
        k_all = len(lo)
        if k_all <= 24 or len(p) * k_all <= 20_000:
            return _brute_point_distance(p, lo, hi)
        tree = self._kd
        _, j0 = tree.query(p[:, :2], k=1)
        ub = point_box_distance(p, lo[j0], hi[j0])
        reach = ub + self.owner.grid.res * (0.5 * math.sqrt(2.0)) * (1 + 1e-9) + 1e-9
        dd, jj = tree.query(p[:, :2], k=24)
        found = dd <= reach[:, None]
        jc = np.where(found, jj, 0)
        e = np.maximum(np.maximum(lo[jc] - p[:, None, :], p[:, None, :] - hi[jc]), 0.0)
        d = np.where(found, np.sqrt(np.einsum("pki,pki->pk", e, e)), np.inf).min(axis=1)
        out = np.minimum(d, ub)
        more = found[:, -1]  # 24 cells in the disc: there may be more
        if np.any(more):
            out[more] = _brute_point_distance(p[more], lo, hi)
        return out

    @cached_property
    def _kd(self) -> Any:
        from scipy.spatial import cKDTree

        lo, hi = self._cells
        return cKDTree(0.5 * (lo[:, :2] + hi[:, :2]))

    def contains(self, points: Any) -> np.ndarray:
        """(N,) bool: each point inside (or on) one of the block's closed prisms."""
        return self.distance(points) == 0.0

    def segment_distance(self, p0: Any, p1: Any) -> np.ndarray:
        """Exact least distance from each segment p0[i] → p1[i] (N, 3) to the block [m]."""
        a, b = as_points(p0), as_points(p1)
        if a.shape != b.shape:
            raise ValueError(f"p0 and p1 differ in shape: {a.shape} vs {b.shape}")
        return self.owner.pair_distance(np.full(len(a), self.index), a, b)

    # -- frontal view -----------------------------------------------------------------------

    def _ts(self, direction_xy: Any, origin_xy: Any) -> tuple[np.ndarray, np.ndarray]:
        """(t, s) of the 4 top-view corners of every cell (K, 4) [m]."""
        d, r, o = track_frame(direction_xy, origin_xy)
        lo, hi = self._cells
        cx = np.stack([lo[:, 0], hi[:, 0], hi[:, 0], lo[:, 0]], axis=1) - o[0]
        cy = np.stack([lo[:, 1], lo[:, 1], hi[:, 1], hi[:, 1]], axis=1) - o[1]
        return cx * d[0] + cy * d[1], cx * r[0] + cy * r[1]

    def along_extent(self, direction_xy: Any, origin_xy: Any) -> tuple[float, float]:
        """(t_min, t_max): the block's extent along ``direction_xy`` from ``origin_xy`` [m]."""
        t, _ = self._ts(direction_xy, origin_xy)
        return float(t.min()), float(t.max())

    def silhouette(
        self,
        direction_xy: Any,
        origin_xy: Any,
        inflate: float = 0.0,
        span: tuple[float, float] | None = None,
    ) -> Any:
        """The block's prisms projected along ``direction_xy`` on the (s, z) plane (see
        ``eaoa.scene.solids``), the part with t in ``span`` widened by ``inflate``, buffered by
        ``inflate`` [m].

        Each cell square is clipped to the slab exactly (its s-range is taken over the corners in
        the slab and the points where its edges cross the slab's lines); the union of the cells'
        rectangles [s_min, s_max] × [base, top] is built as a skyline (per elementary s-interval,
        the highest top over the lowest base: exact when the bases are equal, as on flat ground;
        otherwise it adds only area below a neighbour's ground).
        """
        t, s = self._ts(direction_xy, origin_xy)
        lo, hi = self._cells
        if span is None:
            t0, t1 = -np.inf, np.inf
        else:
            t0, t1 = float(span[0]) - inflate, float(span[1]) + inflate
            if t1 < t0:
                return Polygon()
        smin, smax = _slab_s_range(t, s, t0, t1)
        ok = np.isfinite(smin) & (smax > smin)
        if not np.any(ok):
            return Polygon()
        geom = _skyline(smin[ok], smax[ok], lo[ok, 2], hi[ok, 2])
        if inflate > 0:
            geom = geom.buffer(inflate, quad_segs=QUAD_SEGS)
        return geom


def _brute_point_distance(p: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Distance from each point (N, 3) to the nearest of the boxes (K, 3), every box tried."""
    out = np.empty(len(p))
    step = max(1, CHUNK // max(1, len(lo)))
    for s in range(0, len(p), step):
        q = p[s : s + step, None, :]
        e = np.maximum(np.maximum(lo[None] - q, q - hi[None]), 0.0)
        out[s : s + step] = np.sqrt(np.einsum("pki,pki->pk", e, e).min(axis=1))
    return out


def _slab_s_range(
    t: np.ndarray, s: np.ndarray, t0: float, t1: float
) -> tuple[np.ndarray, np.ndarray]:
    """s-range (K,) of each convex quadrilateral (corners (K, 4) in (t, s), in ring order)
    clipped to the slab t ∈ [t0, t1]; NaN where it misses the slab."""
    inside = (t >= t0) & (t <= t1)
    cand = [np.where(inside, s, np.nan)]
    tn, sn = np.roll(t, -1, axis=1), np.roll(s, -1, axis=1)
    dt = tn - t
    for tl in (t0, t1):
        if not math.isfinite(tl):
            continue
        with np.errstate(divide="ignore", invalid="ignore"):
            u = (tl - t) / dt
        cross = (dt != 0) & (u >= 0.0) & (u <= 1.0)
        cand.append(np.where(cross, s + u * (sn - s), np.nan))
    c = np.concatenate(cand, axis=1)
    with np.errstate(invalid="ignore"), _quiet():
        return np.nanmin(c, axis=1), np.nanmax(c, axis=1)


class _quiet:
    """Silence numpy's all-NaN slice warnings inside nanmin/nanmax."""

    def __enter__(self):
        import warnings

        self._w = warnings.catch_warnings()
        self._w.__enter__()
        warnings.simplefilter("ignore", RuntimeWarning)

    def __exit__(self, *exc):
        return self._w.__exit__(*exc)


def _skyline(smin: np.ndarray, smax: np.ndarray, base: np.ndarray, top: np.ndarray) -> Any:
    """Polygon(s) of the union of rectangles [smin, smax] × [base, top] as a skyline: per
    elementary s-interval the highest top above the lowest base [m]."""
    edges = np.unique(np.concatenate([smin, smax]))
    m = len(edges) - 1
    i0 = np.searchsorted(edges, smin)
    i1 = np.searchsorted(edges, smax)
    span = i1 - i0
    k = np.repeat(np.arange(len(smin)), span)
    iv = np.repeat(i0, span) + (np.arange(len(k)) - np.repeat(np.cumsum(span) - span, span))
    up = np.full(m, -np.inf)
    dn = np.full(m, np.inf)
    np.maximum.at(up, iv, top[k])
    np.minimum.at(dn, iv, base[k])
    covered = np.isfinite(up)
    # runs of covered intervals
    flag = np.concatenate([[False], covered, [False]]).astype(np.int8)
    starts = np.nonzero(np.diff(flag) == 1)[0]
    ends = np.nonzero(np.diff(flag) == -1)[0]
    polys = []
    for a, b in zip(starts.tolist(), ends.tolist(), strict=True):
        u = up[a:b]
        floor = float(dn[a:b].min())
        xs = edges[a : b + 1]
        top_line = np.column_stack([np.repeat(xs, 2)[1:-1], np.repeat(u, 2)])
        ring = np.vstack([[xs[0], floor], top_line, [xs[-1], floor]])
        polys.append(Polygon(ring))
    if len(polys) == 1:
        return polys[0].buffer(0) if not polys[0].is_valid else polys[0]
    return shapely.union_all(polys)
