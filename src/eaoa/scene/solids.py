"""Obstacle solids (SPEC §3). Every obstacle is an exact solid in the local frame [m].

Constructors (fields) are the contract with the scenario loader; the geometry methods are the
contract with phase 2 and the invariant checkers:

- ``bounds() -> (xmin, ymin, zmin, xmax, ymax, zmax)``
- ``footprint(inflate=0.0) -> shapely Polygon`` (top view, optionally buffered) [m]
- ``distance(points (N, 3)) -> (N,)`` Euclidean distance to the solid, 0 inside [m]
- ``contains(points (N, 3)) -> (N,) bool``
- ``segment_distance(p0 (N, 3), p1 (N, 3)) -> (N,)`` least distance along each segment [m]
- ``silhouette(direction_xy, origin_xy, inflate=0.0, span=None) -> shapely Polygon`` in the
  (s, z) plane: the solid projected along the horizontal unit ``direction_xy`` onto the plane
  through ``origin_xy`` perpendicular to it; s = signed lateral offset to the right of the
  direction of travel [m], z = height [m]
- ``along_extent(direction_xy, origin_xy) -> (t_min, t_max)`` the solid's extent along the
  direction, measured from ``origin_xy`` [m]

Conventions: x east, y north, z up [m]; yaw [deg] counter-clockwise from east. For a direction
d = (d_x, d_y) the along-track coordinate is t = (p − o)·d and the lateral one is s = (p − o)·r
with r = (d_y, −d_x) (to the right of the direction of travel).

The analytic solids (box, cylinder, tree, palm, plate) are unions of convex parts
(:mod:`eaoa.scene.convex`): a box with a non-convex footprint is split into triangular prisms by a
constrained Delaunay triangulation, a tree is a trunk cylinder and a crown spheroid, a plate is an
oriented thin box and post cylinders. Distances are exact (closed forms; Eberly's bisection for the
spheroid), segment distances are exact to ~1e-7 m (golden section on a convex function per part),
silhouettes are exact up to the polygonisation of round outlines (circumscribed polygons, so the
polygon always contains the true outline; area error < 0.1 %).

Round outlines in footprints are circumscribed 64-gons (conservative: they contain the true disk);
buffers of polygons use 16 segments per quarter circle.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, Protocol, runtime_checkable

import numpy as np
import shapely
from shapely.geometry import Polygon
from shapely.geometry.polygon import orient

from eaoa.errors import ScenarioError, UserInputError
from eaoa.extras import require
from eaoa.scene import convex as cx

__all__ = [
    "Box",
    "Cylinder",
    "Mesh",
    "MeshSupportError",
    "Obstacle",
    "Palm",
    "Plate",
    "Tree",
    "circle_polygon",
    "ellipse_polygon",
    "track_frame",
]

_CIRCLE_VERTICES = 64  #: vertices of a polygonised footprint circle
_ELLIPSE_VERTICES = 128  #: vertices of a polygonised silhouette ellipse (area error 0.02 %)
_QUAD_SEGS = 16  #: segments per quarter circle of shapely buffers
_CHUNK = 200_000  #: (point, part) pairs evaluated at once


class MeshSupportError(UserInputError):
    """A mesh obstacle was used without the optional ``mesh`` extra (trimesh) installed."""


@runtime_checkable
class Obstacle(Protocol):
    """What every obstacle solid offers (see the module docstring)."""

    kind: str
    name: str


# --------------------------------------------------------------------------- helpers


def circle_polygon(cx_: float, cy_: float, r: float, n: int = _CIRCLE_VERTICES) -> Polygon:
    """Regular n-gon circumscribed about the circle of centre (cx_, cy_) and radius r [m].

    Circumscribed, so it contains the disk; its area exceeds πr² by (n/π)·tan(π/n) − 1
    (0.08 % for n = 64).
    """
    return ellipse_polygon(cx_, cy_, r, r, n)


def ellipse_polygon(cx_: float, cy_: float, a: float, b: float, n: int = _ELLIPSE_VERTICES) -> Polygon:
    """n-gon circumscribed about the axis-aligned ellipse of semi-axes a (x) and b (y) [m].

    It is the affine image of the regular n-gon circumscribed about the unit circle, so it
    contains the ellipse; area error (n/π)·tan(π/n) − 1 (0.02 % for n = 128).
    """
    if a <= 0 or b <= 0:
        return Polygon()
    th = np.arange(n) * (2.0 * np.pi / n)
    k = 1.0 / np.cos(np.pi / n)
    return Polygon(np.column_stack([cx_ + a * k * np.cos(th), cy_ + b * k * np.sin(th)]))


def as_points(points: Any) -> np.ndarray:
    """``points`` as a float (N, 3) array (one point may be given flat); ValueError otherwise."""
    p = np.asarray(points, dtype=float)
    if p.ndim == 1:
        p = p.reshape(1, -1)
    if p.ndim != 2 or p.shape[1] != 3:
        raise ValueError(f"points must have shape (N, 3), got {np.shape(points)}")
    return p


def _unit(direction_xy: Any) -> np.ndarray:
    d = np.asarray(direction_xy, dtype=float).reshape(2)
    n = float(np.hypot(d[0], d[1]))
    if not np.isfinite(n) or n == 0.0:
        raise ValueError(f"direction_xy must be a non-zero 2-vector, got {direction_xy!r}")
    return d / n


def track_frame(direction_xy: Any, origin_xy: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(d, r, o): the unit track direction, its right normal and the origin, each (2,) — the
    frame every silhouette is drawn in (t along d, s along r, from o) [m]."""
    d = _unit(direction_xy)
    r = np.array([d[1], -d[0]])
    o = np.asarray(origin_xy, dtype=float).reshape(2)
    return d, r, o


def _union(geoms: list[Any], inflate: float) -> Any:
    geoms = [g for g in geoms if g is not None and not g.is_empty]
    if not geoms:
        return Polygon()
    g = shapely.union_all(geoms) if len(geoms) > 1 else geoms[0]
    if inflate > 0:
        g = g.buffer(inflate, quad_segs=_QUAD_SEGS)
    return g


def _check(cond: bool, kind: str, message: str) -> None:
    if not cond:
        raise ScenarioError(f"{kind}: {message}")


def _finite(kind: str, **values: float) -> None:
    for key, v in values.items():
        _check(math.isfinite(v), kind, f"{key} must be a finite number, got {v!r}")


def _pair_min(n_points: int, n_parts: int, fn: Any) -> np.ndarray:
    """min over parts of ``fn(point_idx, part_idx)`` for every point, in chunks."""
    out = np.empty(n_points)
    step = max(1, _CHUNK // max(n_parts, 1))
    for s in range(0, n_points, step):
        e = min(n_points, s + step)
        pi = np.repeat(np.arange(s, e), n_parts)
        ki = np.tile(np.arange(n_parts), e - s)
        out[s:e] = fn(pi, ki).reshape(e - s, n_parts).min(axis=1)
    return out


# --------------------------------------------------------------------------- the convex-union base


class _ConvexSolid:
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
        geoms = [p.buffer(inflate, quad_segs=_QUAD_SEGS) if inflate > 0 else p for p in polys]
        geoms += [circle_polygon(x, y, r + inflate) for x, y, r in circles]
        return _union(geoms, 0.0)

    # -- distances ----------------------------------------------------------------------------

    def distance(self, points: Any) -> np.ndarray:
        """Euclidean distance from each point (N, 3) to the solid, 0 inside or on it [m]."""
        p = as_points(points)
        out = np.full(len(p), np.inf)
        parts = self._parts
        for g in parts.groups:
            n = parts.count(g)
            if n and len(p):
                d = _pair_min(len(p), n, lambda pi, ki, g=g: cx.point_distance(parts, g, ki, p[pi]))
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
                d = _pair_min(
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
        d, r, o = track_frame(direction_xy, origin_xy)
        if span is None:
            t0, t1 = -np.inf, np.inf
        else:
            t0, t1 = float(span[0]) - inflate, float(span[1]) + inflate
            if t1 < t0:
                return Polygon()
        parts = self._parts
        geoms: list[Any] = []
        if parts.count("prism"):
            smin, smax, ok = _prism_slab_interval(parts.prism_xy, d, r, o, t0, t1)
            z = parts.prism_z[ok]
            boxes = shapely.box(smin[ok], z[:, 0], smax[ok], z[:, 1])
            geoms.extend(g for g in boxes if g.area > 0)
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
        return _union(geoms, inflate)


def _prism_slab_interval(xy, d, r, o, t0, t1):
    """s-range of each convex polygon (P, K, 2) clipped to the slab t0 ≤ t ≤ t1 (exact)."""
    rel = xy - o
    t = rel @ d  # (P, K)
    s = rel @ r
    tn = np.roll(t, -1, axis=1)
    sn = np.roll(s, -1, axis=1)
    cand_s = [np.where((t >= t0) & (t <= t1), s, np.nan)]
    for tb in (t0, t1):
        if not np.isfinite(tb):
            continue
        dt = tn - t
        cross = ((t - tb) * (tn - tb) <= 0) & (dt != 0)
        with np.errstate(divide="ignore", invalid="ignore"):
            u = (tb - t) / dt
        cand_s.append(np.where(cross, s + u * (sn - s), np.nan))
    allc = np.concatenate(cand_s, axis=1)
    ok = np.any(~np.isnan(allc), axis=1)
    with np.errstate(invalid="ignore"):
        smin = np.nanmin(np.where(ok[:, None], allc, 0.0), axis=1)
        smax = np.nanmax(np.where(ok[:, None], allc, 0.0), axis=1)
    return smin, smax, ok


# --------------------------------------------------------------------------- the solids


@dataclass(frozen=True)
class Box(_ConvexSolid):
    """Vertical prism: footprint polygon (counter-clockwise or not), z in [base, top]. Buildings.

    A convex footprint is one convex prism; a non-convex one is split into triangular prisms by a
    constrained Delaunay triangulation (``shapely.constrained_delaunay_triangles``).
    """

    footprint_xy: tuple[tuple[float, float], ...]
    base: float
    top: float
    name: str = ""
    kind: str = field(default="box", init=False)

    def __post_init__(self) -> None:
        _finite("box", base=self.base, top=self.top)
        _check(self.top > self.base, "box", f"top ({self.top}) must be above base ({self.base})")
        xy = np.asarray(self.footprint_xy, dtype=float)
        _check(xy.ndim == 2 and xy.shape[1] == 2 and len(xy) >= 3, "box",
               "footprint needs at least 3 [x, y] vertices")
        _check(bool(np.all(np.isfinite(xy))), "box", "footprint vertices must be finite")
        poly = Polygon(xy)
        _check(poly.is_valid and poly.area > 0, "box",
               f"footprint is not a simple polygon of positive area ({shapely.is_valid_reason(poly)})")

    @cached_property
    def _polygon(self) -> Polygon:
        return orient(Polygon(self.footprint_xy), sign=1.0)

    def _footprint_shapes(self):
        return [self._polygon], []

    def _part_lists(self):
        poly = self._polygon
        hull = poly.convex_hull
        if hull.area - poly.area <= 1e-12 * max(hull.area, 1.0):
            pieces = [poly]
        else:
            pieces = [orient(t, sign=1.0) for t in shapely.constrained_delaunay_triangles(poly).geoms]
        prisms = [(np.asarray(p.exterior.coords)[:-1], self.base, self.top) for p in pieces]
        return prisms, [], []


@dataclass(frozen=True)
class Cylinder(_ConvexSolid):
    """Vertical cylinder: centre (x, y), radius, z in [base, top]. Poles, trunks."""

    x: float
    y: float
    radius: float
    base: float
    top: float
    name: str = ""
    kind: str = field(default="cylinder", init=False)

    def __post_init__(self) -> None:
        _finite("cylinder", x=self.x, y=self.y, radius=self.radius, base=self.base, top=self.top)
        _check(self.radius > 0, "cylinder", f"radius ({self.radius}) must be positive")
        _check(self.top > self.base, "cylinder",
               f"top ({self.top}) must be above base ({self.base})")

    def _footprint_shapes(self):
        return [], [(self.x, self.y, self.radius)]

    def _part_lists(self):
        return [], [(self.x, self.y, self.radius, self.base, self.top)], []


@dataclass(frozen=True)
class Tree(_ConvexSolid):
    """Trunk cylinder (trunk_radius, z in [0, crown_base]) ∪ crown ellipsoid centred at
    (x, y, (crown_base + top)/2) with semi-axes (crown_radius, crown_radius, (top - crown_base)/2).

    A zero trunk radius or crown base means no trunk; a zero crown radius or top = crown_base
    means no crown (at least one of them must exist).
    """

    x: float
    y: float
    top: float
    trunk_radius: float
    crown_radius: float
    crown_base: float
    name: str = ""
    kind: str = field(default="tree", init=False)

    def __post_init__(self) -> None:
        k = self.kind
        _finite(k, x=self.x, y=self.y, top=self.top, trunk_radius=self.trunk_radius,
                crown_radius=self.crown_radius, crown_base=self.crown_base)
        _check(self.trunk_radius >= 0, k, f"trunk_radius ({self.trunk_radius}) must be ≥ 0")
        _check(self.crown_radius >= 0, k, f"crown_radius ({self.crown_radius}) must be ≥ 0")
        _check(0 <= self.crown_base <= self.top, k,
               f"crown_base ({self.crown_base}) must lie in [0, top = {self.top}]")
        _, cy, sp = self._part_lists()
        _check(bool(cy or sp), k, "has neither a trunk nor a crown")

    def _has_trunk(self) -> bool:
        return self.trunk_radius > 0 and self.crown_base > 0

    def _has_crown(self) -> bool:
        return self.crown_radius > 0 and self.top > self.crown_base

    def _footprint_shapes(self):
        r = max(self.trunk_radius if self._has_trunk() else 0.0,
                self.crown_radius if self._has_crown() else 0.0)
        return [], [(self.x, self.y, r)]

    def _part_lists(self):
        cyl = [(self.x, self.y, self.trunk_radius, 0.0, self.crown_base)] if self._has_trunk() else []
        half = (self.top - self.crown_base) / 2.0
        sph = ([(self.x, self.y, self.crown_base + half, self.crown_radius, half)]
               if self._has_crown() else [])
        return [], cyl, sph


@dataclass(frozen=True)
class Palm(Tree):
    """A tree with palm defaults: thin tall trunk, flat wide crown."""

    kind: str = field(default="palm", init=False)


@dataclass(frozen=True)
class Plate(_ConvexSolid):
    """Signboard: thin box (centre, width, thickness, yaw, z in [bottom, top]) ∪ optional posts
    (vertical cylinders of ``post_radius`` from the ground to ``bottom`` at the given lateral
    offsets along the board's width, measured from its centre)."""

    x: float
    y: float
    width: float
    thickness: float
    yaw: float  # [deg], counter-clockwise from east, of the board's width axis
    bottom: float
    top: float
    posts: tuple[float, ...] = ()
    post_radius: float = 0.05
    name: str = ""
    kind: str = field(default="plate", init=False)

    def __post_init__(self) -> None:
        _finite("plate", x=self.x, y=self.y, width=self.width, thickness=self.thickness,
                yaw=self.yaw, bottom=self.bottom, top=self.top, post_radius=self.post_radius)
        _check(self.width > 0, "plate", f"width ({self.width}) must be positive")
        _check(self.thickness > 0, "plate", f"thickness ({self.thickness}) must be positive")
        _check(self.top > self.bottom, "plate",
               f"top ({self.top}) must be above bottom ({self.bottom})")
        if self.posts:
            _check(self.post_radius > 0, "plate",
                   f"post_radius ({self.post_radius}) must be positive")

    def _axes(self) -> tuple[np.ndarray, np.ndarray]:
        a = math.radians(self.yaw)
        return np.array([math.cos(a), math.sin(a)]), np.array([-math.sin(a), math.cos(a)])

    def _board_xy(self) -> np.ndarray:
        u, n = self._axes()
        c = np.array([self.x, self.y])
        hw, ht = self.width / 2.0, self.thickness / 2.0
        return np.array([c - hw * u - ht * n, c + hw * u - ht * n, c + hw * u + ht * n,
                         c - hw * u + ht * n])

    def _post_xy(self) -> list[tuple[float, float]]:
        if self.bottom <= 0:
            return []
        u, _ = self._axes()
        return [(self.x + off * u[0], self.y + off * u[1]) for off in self.posts]

    def _footprint_shapes(self):
        return [Polygon(self._board_xy())], [(px, py, self.post_radius) for px, py in self._post_xy()]

    def _part_lists(self):
        posts = [(px, py, self.post_radius, 0.0, self.bottom) for px, py in self._post_xy()]
        return [(self._board_xy(), self.bottom, self.top)], posts, []


# --------------------------------------------------------------------------- meshes


_MESH_STEP = 0.05  #: sampling step of Mesh.segment_distance [m]


@dataclass(frozen=True)
class Mesh:
    """A triangle mesh file (STL/OBJ/PLY), optional extra (needs trimesh).

    The file's vertices are scaled by ``scale``, turned by ``yaw`` [deg] about the vertical axis
    and moved by (x, y, z) [m]. Point distances are exact (brute force over the triangles,
    vectorised); ``contains`` uses the generalised winding number (robust for closed meshes,
    orientation-agnostic); ``segment_distance`` samples each segment every 0.05 m and refines the
    best sample by a golden-section search over its neighbouring interval (a mesh is not convex,
    so this finds the least distance to within the refinement unless two minima lie closer than
    the sampling step).
    """

    file: str
    x: float = 0.0
    y: float = 0.0
    z: float = 0.0
    scale: float = 1.0
    yaw: float = 0.0
    name: str = ""
    kind: str = field(default="mesh", init=False)

    @cached_property
    def _triangles(self) -> np.ndarray:
        """(F, 3, 3) triangles in the local frame [m]."""
        trimesh = require("trimesh", "mesh", f"mesh obstacle {self.file!r}", error=MeshSupportError)
        try:
            m = trimesh.load(self.file, force="mesh")
        except Exception as err:
            raise ScenarioError(f"mesh: cannot read file {self.file!r}: {err}") from err
        v = np.asarray(m.vertices, dtype=float) * float(self.scale)
        f = np.asarray(m.faces, dtype=np.intp)
        if len(f) == 0:
            raise ScenarioError(f"mesh: file {self.file!r} holds no triangles")
        if not np.all(np.isfinite(v)):
            raise ScenarioError(f"mesh: file {self.file!r} has vertices that are not finite "
                                "numbers (NaN or infinity)")
        a = math.radians(self.yaw)
        rot = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
        v[:, :2] = v[:, :2] @ rot.T
        v += np.array([self.x, self.y, self.z])
        return v[f]

    def bounds(self) -> tuple[float, float, float, float, float, float]:
        """(xmin, ymin, zmin, xmax, ymax, zmax) of the mesh [m]."""
        t = self._triangles.reshape(-1, 3)
        lo, hi = t.min(axis=0), t.max(axis=0)
        return (float(lo[0]), float(lo[1]), float(lo[2]), float(hi[0]), float(hi[1]), float(hi[2]))

    def footprint(self, inflate: float = 0.0) -> Any:
        """Top view: union of the triangles projected on the ground, buffered by ``inflate`` [m]."""
        return _union(_projected_triangles(self._triangles[..., :2]), inflate)

    def distance(self, points: Any) -> np.ndarray:
        """Euclidean distance from each point (N, 3) to the mesh solid, 0 inside [m]."""
        p = as_points(points)
        d = _mesh_surface_distance(self._triangles, p)
        return np.where(self.contains(p), 0.0, d)

    def contains(self, points: Any) -> np.ndarray:
        """(N,) bool: generalised winding number |w| > 0.5 (inside a closed mesh)."""
        return np.abs(_winding_number(self._triangles, as_points(points))) > 0.5

    def segment_distance(self, p0: Any, p1: Any) -> np.ndarray:
        """Least distance along each segment (N, 3) → (N, 3) [m]: samples every 0.05 m, then a
        golden-section refinement around the best sample (see the class docstring)."""
        a = as_points(p0)
        b = as_points(p1)
        if len(a) == 0:
            return np.zeros(0)
        seg = b - a
        length = np.linalg.norm(seg, axis=1)
        ns = np.maximum(np.ceil(length / _MESH_STEP).astype(int), 1) + 1
        owner = np.repeat(np.arange(len(a)), ns)
        start = np.cumsum(ns) - ns
        k = np.arange(len(owner)) - np.repeat(start, ns)
        t = k / np.repeat(ns - 1, ns)
        dist = self.distance(a[owner] + t[:, None] * seg[owner])
        best = np.full(len(a), np.inf)
        np.minimum.at(best, owner, dist)
        # index of the best sample of each segment (first one among ties)
        is_best = dist == best[owner]
        first = np.full(len(a), -1)
        idx = np.nonzero(is_best)[0][::-1]
        first[owner[idx]] = idx
        tb = t[first]
        h = 1.0 / (ns - 1)
        lo = np.clip(tb - h, 0.0, 1.0)
        hi = np.clip(tb + h, 0.0, 1.0)
        iters = cx.golden_iterations(float(np.max(length * (hi - lo))), 1e-7)
        _, ref = cx.golden_min(
            lambda u: self.distance(a + (lo + u * (hi - lo))[:, None] * seg), len(a), iters
        )
        return np.minimum(best, ref)

    def along_extent(self, direction_xy: Any, origin_xy: Any) -> tuple[float, float]:
        """(t_min, t_max) of the mesh along ``direction_xy`` from ``origin_xy`` [m]."""
        d, _, o = track_frame(direction_xy, origin_xy)
        t = (self._triangles[..., :2].reshape(-1, 2) - o) @ d
        return float(t.min()), float(t.max())

    def silhouette(
        self,
        direction_xy: Any,
        origin_xy: Any,
        inflate: float = 0.0,
        span: tuple[float, float] | None = None,
    ) -> Any:
        """Union of the triangles projected on the (s, z) plane (see ``Box.silhouette``), then
        buffered by ``inflate`` [m]. With ``span`` a triangle is kept whole when its along-track
        extent meets [t0 − inflate, t1 + inflate] (conservative)."""
        d, r, o = track_frame(direction_xy, origin_xy)
        tri = self._triangles
        rel = tri[..., :2] - o
        t = rel @ d  # (F, 3)
        s = rel @ r
        keep = np.ones(len(tri), dtype=bool)
        if span is not None:
            keep = (t.max(axis=1) >= span[0] - inflate) & (t.min(axis=1) <= span[1] + inflate)
        sz = np.stack([s, tri[..., 2]], axis=-1)[keep]
        return _union(_projected_triangles(sz), inflate)


def _projected_triangles(xy: np.ndarray) -> list[Polygon]:
    """Shapely triangles from (F, 3, 2) coordinates, dropping degenerate (zero-area) ones."""
    e1 = xy[:, 1] - xy[:, 0]
    e2 = xy[:, 2] - xy[:, 0]
    area = 0.5 * np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    good = xy[area > 1e-12]
    return list(shapely.polygons(good))


def _mesh_surface_distance(tri: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Exact distance from points (N, 3) to the union of triangles (F, 3, 3), in chunks [m]."""
    out = np.empty(len(p))
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    ab, ac = b - a, c - a
    nrm = np.cross(ab, ac)
    nn = np.einsum("ij,ij->i", nrm, nrm)
    good = nn > 0
    d00 = np.einsum("ij,ij->i", ab, ab)
    d01 = np.einsum("ij,ij->i", ab, ac)
    d11 = np.einsum("ij,ij->i", ac, ac)
    den = d00 * d11 - d01 * d01
    den = np.where(good, den, 1.0)
    step = max(1, _CHUNK // len(tri))
    for s in range(0, len(p), step):
        q = p[s : s + step, None, :]  # (n, 1, 3)
        w = q - a  # (n, F, 3)
        d20 = np.einsum("nfj,fj->nf", w, ab)
        d21 = np.einsum("nfj,fj->nf", w, ac)
        v = (d11 * d20 - d01 * d21) / den
        u = (d00 * d21 - d01 * d20) / den
        inside = good & (v >= 0) & (u >= 0) & (v + u <= 1)
        plane = np.abs(np.einsum("nfj,fj->nf", w, nrm)) / np.sqrt(np.where(good, nn, 1.0))
        best = np.full(w.shape[:2], np.inf)
        for e0, e1 in ((a, b), (b, c), (c, a)):
            ed = e1 - e0
            ee = np.einsum("ij,ij->i", ed, ed)
            wq = q - e0
            tt = np.clip(np.einsum("nfj,fj->nf", wq, ed) / np.where(ee > 0, ee, 1.0), 0.0, 1.0)
            r = wq - tt[..., None] * ed
            best = np.minimum(best, np.einsum("nfj,nfj->nf", r, r))
        dist = np.where(inside, plane, np.sqrt(best))
        out[s : s + step] = dist.min(axis=1)
    return out


def _winding_number(tri: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Generalised winding number of the triangle soup about each point (Van Oosterom–Strackee)."""
    out = np.empty(len(p))
    step = max(1, _CHUNK // len(tri))
    for s in range(0, len(p), step):
        q = p[s : s + step, None, None, :]
        v = tri[None] - q  # (n, F, 3, 3)
        ln = np.linalg.norm(v, axis=-1)  # (n, F, 3)
        A, B, C = v[:, :, 0], v[:, :, 1], v[:, :, 2]
        la, lb, lc = ln[..., 0], ln[..., 1], ln[..., 2]
        det = np.einsum("nfj,nfj->nf", A, np.cross(B, C))
        den = (la * lb * lc + np.einsum("nfj,nfj->nf", A, B) * lc
               + np.einsum("nfj,nfj->nf", A, C) * lb + np.einsum("nfj,nfj->nf", B, C) * la)
        out[s : s + step] = np.arctan2(det, den).sum(axis=1) / (2.0 * np.pi)
    return out
