"""The geometry of the analytic solids (box, cylinder, tree, palm, plate), all from one union of
convex parts (`eaoa.scene.convex`): footprint, distance, containment, segment distance,
silhouette and along-track extent, exact (see `eaoa.scene.solids`).
"""

from __future__ import annotations

import math
from functools import cached_property
from typing import Any

import numpy as np
import shapely
from shapely.geometry import Polygon

from eaoa.scene import convex as cx
from eaoa.scene.common import (
    QUAD_SEGS,
    as_points,
    circle_polygon,
    ellipse_polygon,
    pair_min,
    pieces_silhouette,
    track_frame,
    union_of,
)

__all__ = ["ConvexSolid"]


class ConvexSolid:
    """Geometry shared by the analytic solids, all from ``_part_lists`` (a union of convex parts)
    and ``_footprint_shapes`` (the exact top view: polygons and circles)."""

    def _part_lists(self) -> tuple[list, list, list]:  # pragma: no cover - abstract
        """(prisms [(xy (K,2) CCW, z0, z1)], cylinders [(cx, cy, r, z0, z1)],
        spheroids [(cx, cy, cz, a, c)])."""
        raise NotImplementedError

    def _footprint_shapes(self) -> tuple[list[Polygon], list[tuple[float, float, float]]]:
        raise NotImplementedError  # pragma: no cover - abstract

    @cached_property
    def _parts(self) -> cx.ConvexParts:
        pr, cy, sp = self.parts()
        return cx.ConvexParts.build(
            [(*p, 0) for p in pr], [(*c, 0) for c in cy], [(*s, 0) for s in sp]
        )

    def parts(self) -> tuple[list, list, list]:
        """The convex parts whose union is the solid [m]: prisms ``[(xy (K, 2) CCW, z0, z1)]``,
        cylinders ``[(cx, cy, r, z0, z1)]``, spheroids ``[(cx, cy, cz, a, c)]`` (a horizontal,
        c vertical semi-axis). Pictures and every `Scene` built over the solid read these
        (computed once: the solid is immutable; do not modify the lists)."""
        return self._part_cache

    @cached_property
    def _part_cache(self) -> tuple[list, list, list]:
        return self._part_lists()

    # -- top view -----------------------------------------------------------------------------

    def bounds(self) -> tuple[float, float, float, float, float, float]:
        """(xmin, ymin, zmin, xmax, ymax, zmax) of the solid [m] (computed once: solids are
        immutable, and every `Scene` built over them asks)."""
        return self._bounds

    @cached_property
    def _bounds(self) -> tuple[float, float, float, float, float, float]:
        boxes = np.vstack([self._parts.aabb(g) for g in self._parts.groups])
        lo = boxes[:, :3].min(axis=0)
        hi = boxes[:, 3:].max(axis=0)
        return (float(lo[0]), float(lo[1]), float(lo[2]), float(hi[0]), float(hi[1]), float(hi[2]))

    def footprint(self, inflate: float = 0.0) -> Any:
        """Top view of the solid, grown by ``inflate`` [m] (Minkowski sum with a disk).

        Round outlines are circumscribed polygons (the result contains the true footprint).
        The result is cached per ``inflate`` (shapely geometries are immutable).
        """
        cache = self.__dict__.setdefault("_footprint_cache", {})
        key = float(inflate)
        if key not in cache:
            cache[key] = self._footprint(key)
        return cache[key]

    def _footprint(self, inflate: float) -> Any:
        polys, circles = self._footprint_shapes()
        geoms = [p.buffer(inflate, quad_segs=QUAD_SEGS) if inflate > 0 else p for p in polys]
        geoms += [circle_polygon(x, y, r + inflate) for x, y, r in circles]
        return union_of(geoms, 0.0)

    # -- distances ----------------------------------------------------------------------------

    def distance(self, points: Any) -> np.ndarray:
        """Euclidean distance from each point (N, 3) to the solid, 0 inside or on it [m]."""
        p = as_points(points)
        out = np.full(len(p), np.inf)
        parts = self._parts
        for g in parts.groups:
            n = parts.count(g)
            if n and len(p):
                d = pair_min(len(p), n, lambda pi, ki, g=g: cx.point_distance(parts, g, ki, p[pi]))
                out = np.minimum(out, d)
        return out

    def contains(self, points: Any) -> np.ndarray:
        """(N,) bool: each point (N, 3) inside the closed solid."""
        p = as_points(points)
        out = np.zeros(len(p), dtype=bool)
        parts = self._parts
        for g in parts.groups:
            for k in range(parts.count(g)):
                out |= parts.contains_fn(g, np.full(len(p), k))(p)
        return out

    def segment_distance(self, p0: Any, p1: Any) -> np.ndarray:
        """Least distance from each segment p0[i] → p1[i] (N, 3) to the solid [m].

        Exact to ~1e-7 m: the distance to each convex part along the segment is convex in the
        segment parameter and is minimised by golden-section search; the least over parts is
        taken. Never more than the distance of either end point.
        """
        a = as_points(p0)
        b = as_points(p1)
        if a.shape != b.shape:
            raise ValueError(f"p0 and p1 differ in shape: {a.shape} vs {b.shape}")
        parts = self._parts
        # an upper bound first (the end points), so a part certainly farther than the best
        # found so far stops its search early (its value is then not the least one)
        out = np.minimum(self.distance(a), self.distance(b))
        for g in parts.groups:
            n = parts.count(g)
            if n and len(a):
                d = pair_min(
                    len(a),
                    n,
                    lambda pi, ki, g=g, ub=out: cx.segment_distance(
                        parts, g, ki, a[pi], b[pi], cutoff=ub[pi]
                    ),
                )
                out = np.minimum(out, d)
        return out

    # -- frontal view -------------------------------------------------------------------------

    def along_extent(self, direction_xy: Any, origin_xy: Any) -> tuple[float, float]:
        """(t_min, t_max): the solid's extent along the horizontal ``direction_xy``, measured
        from ``origin_xy`` [m]."""
        d, _, o = track_frame(direction_xy, origin_xy)
        parts = self._parts
        lo, hi = [], []
        if parts.count("prism"):
            t = (parts.prism_xy - o) @ d
            lo.append(t.min())
            hi.append(t.max())
        for arr, ri in ((parts.cyl, 2), (parts.sph, 3)):
            if len(arr):
                t = (arr[:, :2] - o) @ d
                lo.append((t - arr[:, ri]).min())
                hi.append((t + arr[:, ri]).max())
        return float(min(lo)), float(max(hi))

    def silhouette(
        self,
        direction_xy: Any,
        origin_xy: Any,
        inflate: float = 0.0,
        span: tuple[float, float] | None = None,
    ) -> Any:
        """The solid projected along ``direction_xy`` onto the (s, z) plane through ``origin_xy``.

        Parameters
        ----------
        direction_xy : (2,) float
            Horizontal direction of travel (normalised here).
        origin_xy : (2,) float
            A point of the projection plane [m]; s = (p − origin)·r, r = (d_y, −d_x), is the
            lateral offset to the right of the direction of travel [m].
        inflate : float
            Clearance [m]: the projection of solid ⊕ ball(inflate) is projection ⊕ disk(inflate),
            so the plain silhouette is buffered by ``inflate``.
        span : (t0, t1), optional
            Keep only the part of the solid whose along-track coordinate t = (p − origin)·d lies
            in [t0, t1] [m]. Exact for every part: a convex prism is clipped to the slab; a
            cylinder or spheroid contributes its cross-section at the slab point nearest its axis
            (cross-sections shrink away from the axis, so that one holds all the others). With
            ``inflate`` the slab is widened by ``inflate`` on both sides before the buffer (a
            conservative superset of the inflated solid's part in the span).

        Returns
        -------
        shapely Polygon (or MultiPolygon when the parts in the span are disjoint; empty Polygon
        when nothing is in the span), coordinates (s, z) [m]. Round outlines are circumscribed
        polygons (they contain the exact outline; area error < 0.1 %).
        """
        return pieces_silhouette(self, direction_xy, origin_xy, inflate, span)

    def silhouette_pieces(
        self, direction_xy: Any, origin_xy: Any, span: tuple[float, float] | None = None
    ) -> list[Any]:
        """The polygons, one per part in ``span``, whose union is ``silhouette(direction_xy,
        origin_xy, 0, span)`` (not merged: the heatmap merges the pieces of every solid in view
        at once). Empty when nothing is in the span."""
        d, r, o = track_frame(direction_xy, origin_xy)
        if span is None:
            t0, t1 = -np.inf, np.inf
        else:
            t0, t1 = float(span[0]), float(span[1])
            if t1 < t0:
                return []
        parts = self._parts
        geoms: list[Any] = []
        if parts.count("prism"):
            smin, smax, ok = _prism_slab_interval(parts.prism_xy, d, r, o, t0, t1)
            z = parts.prism_z[ok]
            boxes = shapely.box(smin[ok], z[:, 0], smax[ok], z[:, 1])
            geoms.extend(boxes[shapely.area(boxes) > 0])
        for arr, ri in ((parts.cyl, 2), (parts.sph, 3)):
            for row in arr:
                rad = row[ri]
                tc = float((row[:2] - o) @ d)
                sc = float((row[:2] - o) @ r)
                off = 0.0 if t0 <= tc <= t1 else min(abs(tc - t0), abs(tc - t1))
                if off > rad:
                    continue
                k = math.sqrt(max(0.0, 1.0 - (off / rad) ** 2))
                if ri == 2:  # cylinder: rectangle of the chord width
                    if k > 0:
                        geoms.append(shapely.box(sc - rad * k, row[3], sc + rad * k, row[4]))
                else:  # spheroid: the cross-section ellipse scaled by k
                    if k > 0:
                        geoms.append(ellipse_polygon(sc, row[2], rad * k, row[4] * k))
        return geoms


def _prism_slab_interval(xy, d, r, o, t0, t1):
    """s-range of each convex polygon (P, K, 2) clipped to the slab t0 ≤ t ≤ t1 (exact): the s of
    its corners inside the slab and of its edges' crossings of the slab's finite sides."""
    rel = xy - o
    t = rel @ d  # (P, K)
    s = rel @ r
    tn = np.concatenate([t[:, 1:], t[:, :1]], axis=1)  # the next corner (np.roll, cheaper)
    sn = np.concatenate([s[:, 1:], s[:, :1]], axis=1)
    cand_s = [np.where((t >= t0) & (t <= t1), s, np.nan)]
    sides = [tb for tb in (t0, t1) if math.isfinite(tb)]
    if sides:  # both sides at once: (B, P, K)
        tb = np.array(sides)[:, None, None]
        dt = tn - t
        cross = ((t - tb) * (tn - tb) <= 0) & (dt != 0)
        u = (tb - t) / np.where(dt != 0, dt, 1.0)  # (where dt = 0 the edge does not cross)
        cand_s.extend(np.where(cross, s + u * (sn - s), np.nan))
    allc = np.concatenate(cand_s, axis=1)
    ok = ~np.isnan(allc).all(axis=1)
    allc = np.where(ok[:, None], allc, 0.0)
    smin = np.fmin.reduce(allc, axis=1)  # nanmin, without its copies
    smax = np.fmax.reduce(allc, axis=1)
    return smin, smax, ok


# --------------------------------------------------------------------------- the solids
