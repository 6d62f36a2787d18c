"""A scene of many obstacles with a spatial index for clearance queries (SPEC §3, §8.1).

`Scene` packs the convex parts of every analytic obstacle into one set of arrays (so a query
over thousands of (segment, part) pairs is one vectorised golden-section search per part kind)
and keeps a ``shapely.STRtree`` over the obstacles' top-view bounding boxes to find the candidate
pairs (the solids that are a `ConvexUnion`). A `BatchedSolid` (the raster blocks of
`eaoa.scene.raster`) is queried through its owner's ``pair_distance(blocks, a, b, cutoff)``: all
pairs of one owner in one vectorised call. Any other `Obstacle` (a mesh) answers one by one
through its own methods.

Exactness: the 2-D distance between a segment's and an obstacle's bounding boxes, and the 3-D
distance between their axis-aligned boxes, are lower bounds of the true distance, so pruning by
them never drops the nearest obstacle. Without ``max_distance`` the search radius of each segment
is the exact distance to the obstacle whose box is nearest in the top view (an upper bound of
the answer), so the result is the exact least distance to any obstacle.

A scene keeps its clearance answers by query (end points, reach, acceptance): the methods
planned on one scene, their metrics and their whole flights ask many of the same paths, and an
answer is a function of its query alone (bounded: `_MEMO_QUERIES`, `_MEMO_BYTES`).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np
import shapely
from shapely import STRtree

from eaoa.scene import convex as cx
from eaoa.scene.common import BatchedSolid, ConvexUnion, Obstacle, conforms
from eaoa.scene.common import as_points as _points

__all__ = ["Scene"]

_PAIR_CHUNK = 100_000
#: The clearance memo of a scene (`Scene._clearance`): most queries kept, and most bytes of
#: end points held as keys, before it starts again (a batch of methods on one scene asks the
#: same paths several times; one long run must not grow it without bound).
_MEMO_QUERIES = 1024
_MEMO_BYTES = 32 << 20


class Scene:
    """The static obstacles of a scenario with a spatial index.

    Parameters
    ----------
    obstacles : iterable of solids from :mod:`eaoa.scene.solids`

    Attributes
    ----------
    obstacles : tuple
        The obstacles, in the given order; indices returned by the queries refer to it.
    bounds : (M, 6) float array
        (xmin, ymin, zmin, xmax, ymax, zmax) of each obstacle [m] (read-only).
    tree : shapely.STRtree
        Over the top-view bounding boxes of the obstacles.
    """

    def __init__(self, obstacles: Iterable[Obstacle]) -> None:
        self._obstacles = tuple(obstacles)
        m = len(self._obstacles)
        self._bounds = np.array([o.bounds() for o in self._obstacles], dtype=float).reshape(m, 6)
        self._bounds.setflags(write=False)
        self._boxes = shapely.box(
            self._bounds[:, 0], self._bounds[:, 1], self._bounds[:, 3], self._bounds[:, 4]
        )
        self._tree = STRtree(self._boxes)
        # the obstacles that answer for themselves (not packed into the convex parts)
        self._mesh = np.array([not conforms(o, ConvexUnion) for o in self._obstacles],
                              dtype=bool)
        # obstacles whose owner answers for all of them at once (raster blocks): owner number
        # per obstacle (-1: none) and the obstacle's index in its owner
        self._owners: list[Any] = []
        self._owner_of = np.full(m, -1, dtype=np.intp)
        self._owned_index = np.zeros(m, dtype=np.intp)
        seen: dict[int, int] = {}
        for j in np.nonzero(self._mesh)[0]:
            if not conforms(self._obstacles[j], BatchedSolid):
                continue
            owner = self._obstacles[j].owner
            if id(owner) not in seen:
                seen[id(owner)] = len(self._owners)
                self._owners.append(owner)
            self._owner_of[j] = seen[id(owner)]
            self._owned_index[j] = self._obstacles[j].index
        pr: list = []
        cy: list = []
        sp: list = []
        for j, o in enumerate(self._obstacles):
            if self._mesh[j]:
                continue
            a, b, c = o.parts()
            pr += [(*p, j) for p in a]
            cy += [(*q, j) for q in b]
            sp += [(*s, j) for s in c]
        self._parts = cx.ConvexParts.build(pr, cy, sp)
        # CSR: the parts of obstacle j in group g are order[g][start[g][j] : start[g][j + 1]]
        self._csr: dict[str, tuple[np.ndarray, np.ndarray]] = {}
        self._part_aabb: dict[str, np.ndarray] = {}
        for g in self._parts.groups:
            own = self._parts.owner(g)
            order = np.argsort(own, kind="stable")
            start = np.searchsorted(own[order], np.arange(m + 1))
            self._csr[g] = (order, start)
            self._part_aabb[g] = self._parts.aabb(g)
        self._top_views: dict[int, tuple[list[Any], list[tuple[float, float, float]]]] = {}
        # answers of `_clearance` by query: methods planned on one scene fly many of the same
        # paths (eaoa and eaoa-optimal often agree; the metrics and the whole flight measure a
        # path that planning checked), and the answer is a function of the query alone
        self._memo: dict[tuple, np.ndarray] = {}
        self._memo_bytes = 0

    # ------------------------------------------------------------------ values

    @property
    def obstacles(self) -> tuple[Obstacle, ...]:
        return self._obstacles

    @property
    def bounds(self) -> np.ndarray:
        return self._bounds

    @property
    def tree(self) -> STRtree:
        return self._tree

    def __len__(self) -> int:
        return len(self._obstacles)

    def __repr__(self) -> str:
        return f"Scene({len(self._obstacles)} obstacles)"

    # ------------------------------------------------------------------ clearance

    def segment_clearance(
        self, p0: Any, p1: Any, max_distance: float | None = None
    ) -> np.ndarray:
        """Least distance from each segment p0[i] → p1[i] (N, 3) to any obstacle [m].

        Parameters
        ----------
        p0, p1 : (N, 3) float
            Segment end points [m].
        max_distance : float, optional
            Only distances up to this value matter [m]: obstacles farther are not examined and a
            segment with none within reach gets ``inf``. Values ≤ ``max_distance`` are exact.
            Without it the answer is the exact least distance to any obstacle (``inf`` for an
            empty scene).

        Returns
        -------
        (N,) float, 0 where a segment touches or enters an obstacle.
        """
        return self._clearance(p0, p1, max_distance)

    def segments_clear(self, p0: Any, p1: Any, clearance: float, tol: float = 0.0) -> np.ndarray:
        """(N,) bool: whether each segment p0[i] → p1[i] (N, 3) keeps ``clearance`` − ``tol``
        [m] from every obstacle — ``segment_clearance(p0, p1, clearance) >= clearance - tol``,
        answered without the exact distance of a segment that is certainly too near: its
        search stops at the first point found nearer than that (golden ``accept``)."""
        bar = float(clearance) - float(tol)
        d = self._clearance(p0, p1, float(clearance), accept=float(np.nextafter(bar, -np.inf)))
        return d >= bar

    def _clearance(self, p0: Any, p1: Any, max_distance: float | None,
                   accept: float | None = None, shared: bool = False) -> np.ndarray:
        """`segment_clearance`; with ``accept``, a value ≤ accept may be any such value; with
        ``shared`` (and ``max_distance``) only the least over all segments is exact
        (`_pair_distance`)."""
        a = _points(p0)
        b = _points(p1)
        if a.shape != b.shape:
            raise ValueError(f"p0 and p1 differ in shape: {a.shape} vs {b.shape}")
        n = len(a)
        if n == 0 or not self._obstacles:
            return np.full(n, np.inf)
        key = (a.tobytes(), b.tobytes(), max_distance, accept, shared)
        hit = self._memo.get(key)
        if hit is None:
            hit = self._clearance_of(a, b, max_distance, accept, shared)
            hit.setflags(write=False)
            if len(self._memo) >= _MEMO_QUERIES or self._memo_bytes >= _MEMO_BYTES:
                self._memo.clear()  # (one call: safe beside another thread's lookups)
                self._memo_bytes = 0
            self._memo[key] = hit
            self._memo_bytes += 2 * a.nbytes
        return hit.copy()

    def _clearance_of(self, a: np.ndarray, b: np.ndarray, max_distance: float | None,
                      accept: float | None, shared: bool) -> np.ndarray:
        """`_clearance` of the (N, 3) end points, N > 0, in a scene with obstacles."""
        n = len(a)
        out = np.full(n, np.inf)
        lo = np.minimum(a, b)
        hi = np.maximum(a, b)
        if max_distance is None:
            lines = shapely.linestrings(np.stack([a[:, :2], b[:, :2]], axis=1))
            si, oj = self._tree.query_nearest(lines, all_matches=False)
            ub = np.full(n, np.inf)
            ub[si] = self._pair_distance(si, oj, a, b, mode="bound")
            radius = ub
        else:
            radius = np.full(n, float(max_distance))
        radius = _slack(radius)  # the bounds are computed differently from the distances
        qb = shapely.box(lo[:, 0] - radius, lo[:, 1] - radius, hi[:, 0] + radius, hi[:, 1] + radius)
        si, oj = self._tree.query(qb, predicate="intersects")
        keep = cx.aabb_distance(lo[si], hi[si], self._bounds[oj]) <= radius[si]
        si, oj = si[keep], oj[keep]
        if len(si):
            cut = None if max_distance is None else float(_slack(np.array([max_distance]))[0])
            np.minimum.at(out, si, self._pair_distance(si, oj, a, b, mode="min", cutoff=cut,
                                                       accept=accept, shared=shared))
        if max_distance is not None:
            out[out > max_distance] = np.inf
        return out

    def point_clearance(self, points: Any) -> np.ndarray:
        """Least distance from each point (N, 3) to any obstacle [m] (0 inside one)."""
        p = _points(points)
        return self.segment_clearance(p, p)

    def path_clearance(self, points: Any, upto: float | None = None) -> float:
        """Least clearance [m] of the polyline through ``points`` (N, 3) (``inf`` if no obstacle or
        no point). With ``upto`` [m] only a clearance below it is wanted: the value is exact
        when it is below ``upto``, else some value ≥ it (the search stops there)."""
        p = _points(points)
        if len(p) == 0:
            return float("inf")
        if len(p) == 1:
            return float(self.point_clearance(p)[0])
        # a path's least clearance is nearly always small (it passes obstacles at about the
        # UAV's clearance): searched first within a short reach, where only the obstacles near
        # the path count, and only for the least over the segments (a pair whose lower bound
        # exceeds the path's least end-point distance is never searched along); the whole
        # search only when none is in reach
        reach = _PATH_REACH if upto is None else min(_PATH_REACH, float(upto))
        near = float(np.min(self._clearance(p[:-1], p[1:], reach, shared=True)))
        if near <= reach or (upto is not None and upto <= _PATH_REACH):
            return near
        return float(np.min(self.segment_clearance(p[:-1], p[1:])))

    def near(self, p0: Sequence[float], p1: Sequence[float], radius: float) -> list[int]:
        """Indices (ascending) of the obstacles within ``radius`` [m] of the segment p0 → p1."""
        a = _points(p0)[:1]
        b = _points(p1)[:1]
        if not self._obstacles:
            return []
        lo, hi = np.minimum(a, b)[0], np.maximum(a, b)[0]
        reach = float(_slack(np.array([radius]))[0])
        q = shapely.box(lo[0] - reach, lo[1] - reach, hi[0] + reach, hi[1] + reach)
        oj = np.sort(self._tree.query(q, predicate="intersects"))
        if len(oj) == 0:
            return []
        lows = np.repeat(lo[None], len(oj), axis=0)
        highs = np.repeat(hi[None], len(oj), axis=0)
        oj = oj[cx.aabb_distance(lows, highs, self._bounds[oj]) <= reach]
        si = np.zeros(len(oj), dtype=np.intp)
        d = self._pair_distance(si, oj, a, b, cutoff=radius, accept=radius)
        return [int(j) for j in oj[d <= radius]]

    def pairs_within(
        self, p0: Any, p1: Any, seg: Any, obs: Any, radius: float
    ) -> np.ndarray:
        """For each pair k, whether obstacle ``obs[k]`` lies within ``radius`` [m] of segment
        ``p0[seg[k]] → p1[seg[k]]`` (p0, p1: (N, 3)) — one vectorised pass over all pairs."""
        a = _points(p0)
        b = _points(p1)
        si = np.asarray(seg, dtype=np.intp).reshape(-1)
        oj = np.asarray(obs, dtype=np.intp).reshape(-1)
        if len(si) == 0:
            return np.zeros(0, dtype=bool)
        d = self._pair_distance(si, oj, a, b, cutoff=radius, accept=radius)
        return d <= radius

    # ------------------------------------------------------------------ frontal view

    def in_corridor(
        self,
        origin_xy: Sequence[float],
        direction_xy: Sequence[float],
        t0: float,
        t1: float,
        half_width: float,
    ) -> list[int]:
        """Indices (ascending) of the obstacles whose footprint meets the strip
        {origin + t·d + s·r : t ∈ [t0, t1], |s| ≤ half_width} (d the unit direction, r its right
        normal) [m]. Round footprints are tested exactly (centre-to-strip distance ≤ radius)."""
        if not self._obstacles:
            return []
        dx, dy = np.asarray(direction_xy, dtype=float).reshape(2).tolist()
        n = float(np.hypot(dx, dy))
        dx, dy = dx / n, dy / n  # (r = (dy, −dx))
        ox, oy = np.asarray(origin_xy, dtype=float).reshape(2).tolist()
        strip = shapely.polygons([(ox + t * dx + s * dy, oy + t * dy - s * dx)
                                  for t, s in ((t0, -half_width), (t1, -half_width),
                                               (t1, half_width), (t0, half_width))])
        cand = np.sort(self._tree.query(strip, predicate="intersects"))
        hit = []
        for j in cand:
            if self._mesh[j]:  # a solid that answers for itself
                ok = self._obstacles[j].footprint().intersects(strip)
            else:
                polys, circles = self._top_view(int(j))
                ok = any(p.intersects(strip) for p in polys) or any(
                    strip.distance(shapely.Point(x, y)) <= rad for x, y, rad in circles
                )
            if ok:
                hit.append(int(j))
        return hit

    def _top_view(self, j: int) -> tuple[list[Any], list[tuple[float, float, float]]]:
        """The exact top view of packed solid ``j``, from its parts (cached): the prisms'
        footprints, and one circle (x, y, r) per centre of its round parts, the widest there."""
        view = self._top_views.get(j)
        if view is None:
            order, start = self._csr["prism"]
            polys = list(shapely.polygons(self._parts.prism_xy[order[start[j]:start[j + 1]]]))
            widest: dict[tuple[float, float], float] = {}
            for g, rows, radius in (("cyl", self._parts.cyl, 2), ("sph", self._parts.sph, 3)):
                order, start = self._csr[g]
                for x, y, r in rows[order[start[j]:start[j + 1]]][:, [0, 1, radius]].tolist():
                    widest[(x, y)] = max(widest.get((x, y), 0.0), r)
            view = self._top_views[j] = (polys, [(x, y, r) for (x, y), r in widest.items()])
        return view

    # ------------------------------------------------------------------ internals

    def _pair_distance(
        self,
        si: np.ndarray,
        oj: np.ndarray,
        a: np.ndarray,
        b: np.ndarray,
        mode: str = "exact",
        cutoff: float | None = None,
        accept: float | None = None,
        shared: bool = False,
    ) -> np.ndarray:
        """Distance of segment si[k] to obstacle oj[k] for every pair k [m].

        ``mode``: ``"exact"`` every pair exact; ``"min"`` only the least value per segment is
        exact (a pair whose lower bound exceeds an upper bound of its segment's least distance
        reports an upper bound of its own distance); ``"bound"`` an upper bound per pair (the
        least end-point distance, no search along the segment).

        ``cutoff``: only values ≤ cutoff need be exact (a pair certainly farther reports some
        value > cutoff). ``accept``: a pair may report any value ≤ accept once one is found
        (for "within accept" tests). Meshes ignore both and are always exact. ``shared``
        (with ``"min"``): only the least value over *all* pairs is exact (every segment is
        bounded by the least upper bound of any).
        """
        res = np.full(len(si), np.inf)
        if len(si) == 0:
            return res
        pair = np.arange(len(si))
        work = []
        for g in self._parts.groups:
            order, start = self._csr[g]
            cnt = start[oj + 1] - start[oj]
            tot = int(cnt.sum())
            if tot == 0:
                continue
            k = np.repeat(pair, cnt)
            off = np.arange(tot) - np.repeat(np.cumsum(cnt) - cnt, cnt)
            part = order[np.repeat(start[oj], cnt) + off]
            work.append((g, k, part, si[k]))
        mesh_pairs = np.nonzero(self._mesh[oj])[0]
        own = self._owner_of[oj[mesh_pairs]]
        for g, owner in enumerate(self._owners):
            sel = mesh_pairs[own == g]
            if len(sel):
                res[sel] = owner.pair_distance(
                    self._owned_index[oj[sel]], a[si[sel]], b[si[sel]], cutoff=cutoff
                )
        alone = mesh_pairs[own < 0]
        for j in np.unique(oj[alone]):
            sel = alone[oj[alone] == j]
            res[sel] = self._obstacles[j].segment_distance(a[si[sel]], b[si[sel]])
        if mode in ("min", "bound"):
            seg_ub = np.full(len(a), np.inf)
            np.minimum.at(seg_ub, si, res)
            for w, (g, k, part, s) in enumerate(work):
                da = np.empty(len(k))
                db = np.empty(len(k))
                for sl in _chunks(len(k)):
                    da[sl] = cx.point_distance(self._parts, g, part[sl], a[s[sl]])
                    db[sl] = cx.point_distance(self._parts, g, part[sl], b[s[sl]])
                ub = np.minimum(da, db)
                np.minimum.at(res, k, ub)
                np.minimum.at(seg_ub, s, ub)
                work[w] = (g, k, part, s, da, db)
            if mode == "bound":
                return res
            if shared:
                seg_ub[:] = seg_ub.min()
        degenerate = np.all(a == b, axis=1)
        for g, k, part, s, *ends in work:
            if mode == "min":
                lo = np.minimum(a[s], b[s])
                hi = np.maximum(a[s], b[s])
                keep = ~degenerate[s] & (
                    cx.aabb_distance(lo, hi, self._part_aabb[g][part]) < seg_ub[s]
                )
                k, part, s = k[keep], part[keep], s[keep]
                ends = [e[keep] for e in ends]
            for sl in _chunks(len(k)):
                cut = None
                if mode == "min":  # a pair above its segment's upper bound is not the least
                    cut = seg_ub[s[sl]] if cutoff is None else np.minimum(seg_ub[s[sl]], cutoff)
                elif cutoff is not None:
                    cut = cutoff
                d = cx.segment_distance(
                    self._parts, g, part[sl], a[s[sl]], b[s[sl]], cutoff=cut, accept=accept,
                    f_ends=(ends[0][sl], ends[1][sl]) if ends else None,
                )
                np.minimum.at(res, k[sl], d)
        return res


#: The reach [m] within which `Scene.path_clearance` looks first.
_PATH_REACH = 10.0


def _slack(radius: np.ndarray) -> np.ndarray:
    """A search radius grown by a few ulps' worth (1e-9 relative + 1e-9 m) against rounding."""
    return radius * (1.0 + 1e-9) + 1e-9


def _chunks(n: int) -> list[slice]:
    return [slice(c, min(n, c + _PAIR_CHUNK)) for c in range(0, n, _PAIR_CHUNK)]
