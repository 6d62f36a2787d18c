"""What every obstacle solid shares (SPEC §3): the contract, `Obstacle`, with the protocols of
what some solids offer besides (`ConvexUnion`, `BatchedSolid`, `BandFootprint`), and the
helpers of the solid families (`eaoa.scene.box`, `eaoa.scene.tree`, `eaoa.scene.plate`,
`eaoa.scene.mesh`, `eaoa.scene.raster`): polygonised circles and ellipses, point arrays, the
track frame of silhouettes, the parameter checks. `eaoa.scene.solids` gathers the families.
"""

from __future__ import annotations

import functools
import math
from typing import Any, Protocol, runtime_checkable

import numpy as np
import shapely
from shapely.geometry import Polygon

from eaoa.errors import ScenarioError

__all__ = [
    "CHUNK",
    "QUAD_SEGS",
    "BandFootprint",
    "BatchedSolid",
    "ConvexUnion",
    "Obstacle",
    "PairOwner",
    "SilhouettePieces",
    "as_points",
    "check_finite",
    "check_param",
    "circle_polygon",
    "conforms",
    "ellipse_polygon",
    "label",
    "pair_min",
    "pieces_silhouette",
    "track_frame",
    "union_of",
]


_CIRCLE_VERTICES = 64  #: vertices of a polygonised footprint circle
_ELLIPSE_VERTICES = 128  #: vertices of a polygonised silhouette ellipse (area error 0.02 %)
QUAD_SEGS = 16  #: segments per quarter circle of shapely buffers
CHUNK = 200_000  #: (point, part) pairs evaluated at once


@runtime_checkable
class Obstacle(Protocol):
    """What every obstacle solid offers: the contract with phase 2 and the invariant checkers
    (SPEC §3). Every length is in metres, in the local frame (x east, y north, z up); for a
    direction d the along-track coordinate is t = (p − o)·d and the lateral one s = (p − o)·r
    with r = (d_y, −d_x), to the right of the direction of travel.

    Callers use these members without probing; the extra protocols below say what some solids
    offer besides (`ConvexUnion`, `BatchedSolid`, `BandFootprint`).
    """

    @property
    def kind(self) -> str:
        """The family (``box``, ``tree``, ``dsm`` ...): the pictures' style and the messages."""
        ...

    @property
    def name(self) -> str:
        """The solid's name in messages ('' when it has none)."""
        ...

    def bounds(self) -> tuple[float, float, float, float, float, float]:
        """(xmin, ymin, zmin, xmax, ymax, zmax) of the solid."""
        ...

    def footprint(self, inflate: float = 0.0) -> Any:
        """The top view (a shapely Polygon or MultiPolygon), buffered by ``inflate``."""
        ...

    def distance(self, points: Any) -> np.ndarray:
        """(N,) Euclidean distance from ``points`` (N, 3) to the solid, 0 inside."""
        ...

    def contains(self, points: Any) -> np.ndarray:
        """(N,) whether each of ``points`` (N, 3) lies in the closed solid."""
        ...

    def segment_distance(self, p0: Any, p1: Any) -> np.ndarray:
        """(N,) the least distance to the solid along each segment p0[k] → p1[k] (N, 3)."""
        ...

    def along_extent(self, direction_xy: Any, origin_xy: Any) -> tuple[float, float]:
        """(t_min, t_max): the solid's extent along the horizontal ``direction_xy`` from
        ``origin_xy``."""
        ...

    def silhouette(
        self, direction_xy: Any, origin_xy: Any, inflate: float = 0.0, span: Any = None
    ) -> Any:
        """The solid projected along ``direction_xy`` onto the plane through ``origin_xy``
        perpendicular to it: a shapely geometry in the (s, z) plane, of the part whose t lies
        in ``span`` = (t0, t1) when given, buffered by ``inflate``. The span is widened by
        ``inflate`` on both sides, so ``silhouette(d, o, c, (t0, t1))`` is
        ``silhouette(d, o, 0, (t0 − c, t1 + c))`` buffered by c (the heatmap relies on it)."""
        ...


@runtime_checkable
class ConvexUnion(Obstacle, Protocol):
    """A solid that is a union of convex parts (the analytic solids): `eaoa.scene.Scene` packs
    the parts of all of them into one set of arrays, the pictures draw them, the depth camera
    casts rays at them."""

    def parts(self) -> tuple[list, list, list]:
        """Prisms ``[(xy (K, 2) CCW, z0, z1)]``, cylinders ``[(x, y, r, z0, z1)]`` and
        spheroids ``[(x, y, z, a, c)]`` whose union is the solid."""
        ...


@runtime_checkable
class SilhouettePieces(Obstacle, Protocol):
    """A solid whose silhouette is the union of simple polygons (the analytic solids' parts, a
    mesh's triangles): the heatmap merges the pieces of every solid in view in one union rather
    than one union per solid."""

    def silhouette_pieces(self, direction_xy: Any, origin_xy: Any, span: Any = None) -> list:
        """Polygons whose union is ``silhouette(direction_xy, origin_xy, 0, span)``."""
        ...


@runtime_checkable
class PairOwner(Protocol):
    """The source of many solids answered in one batch (`eaoa.scene.raster.RasterPrisms`)."""

    kind: str
    name: str
    lo: np.ndarray  #: (K, 3) lower corners of the boxes
    hi: np.ndarray  #: (K, 3) upper corners of the boxes

    def pair_distance(self, blocks: np.ndarray, a: np.ndarray, b: np.ndarray,
                      cutoff: Any = None) -> np.ndarray:
        """(K,) the least distance from segment a[k] → b[k] (K, 3) to solid ``blocks[k]``."""
        ...

    def cells(self, block: int) -> slice:
        """The rows of ``lo`` / ``hi`` that are the boxes of solid ``block``."""
        ...


@runtime_checkable
class BatchedSolid(Obstacle, Protocol):
    """One of the solids of a `PairOwner` (a raster block): `eaoa.scene.Scene` hands every
    (segment, solid) pair of one owner to ``owner.pair_distance`` at once. It is a union of the
    owner's axis-aligned boxes ``owner.lo[owner.cells(index)]`` … ``owner.hi[…]``; it stands
    where its source put it (it is never moved)."""

    @property
    def owner(self) -> PairOwner:
        ...

    @property
    def index(self) -> int:
        ...


@runtime_checkable
class BandFootprint(Obstacle, Protocol):
    """A solid whose top view within a height band is smaller than its footprint (a raster
    block: only the cells that reach the band)."""

    def band_footprint(self, z_lo: float, z_hi: float, inflate: float = 0.0) -> Any:
        """The top view of the part of the solid between ``z_lo`` and ``z_hi``, buffered."""
        ...


#: isinstance against the protocols above, decided once per (class, protocol).
_CONFORMS: dict[tuple[type, type], bool] = {}


def conforms(ob: Any, protocol: type) -> bool:
    """``isinstance(ob, protocol)`` for the runtime protocols of this module, decided once per
    class of solid: a solid's members are those of its class (every instance of a class conforms
    alike), and a structural check costs ~50 µs, too much for one per obstacle of a large scene.
    """
    key = (type(ob), protocol)
    hit = _CONFORMS.get(key)
    if hit is None:
        hit = _CONFORMS[key] = isinstance(ob, protocol)
    return hit


# --------------------------------------------------------------------------- helpers


def label(ob: Obstacle) -> str:
    """How messages name a solid: ``kind 'name'``, or its kind alone when it has no name."""
    return f"{ob.kind} {ob.name!r}" if ob.name else ob.kind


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
    k, cos, sin = _unit_polygon(n)
    xy = np.empty((n, 2))
    xy[:, 0] = cx_ + a * k * cos
    xy[:, 1] = cy_ + b * k * sin
    return shapely.polygons(xy)


@functools.lru_cache(maxsize=8)
def _unit_polygon(n: int) -> tuple[float, np.ndarray, np.ndarray]:
    """(1/cos(π/n), cos θ, sin θ) of the regular n-gon's vertex angles θ = 2πi/n (read-only)."""
    th = np.arange(n) * (2.0 * np.pi / n)
    cos, sin = np.cos(th), np.sin(th)
    cos.flags.writeable = sin.flags.writeable = False
    return float(1.0 / np.cos(np.pi / n)), cos, sin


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


def union_of(geoms: list[Any], inflate: float) -> Any:
    """The union of the non-empty ``geoms`` (an empty polygon when none), buffered by
    ``inflate`` [m] when positive."""
    geoms = [g for g in geoms if g is not None and not g.is_empty]
    if not geoms:
        return Polygon()
    g = shapely.union_all(geoms) if len(geoms) > 1 else geoms[0]
    if inflate > 0:
        g = g.buffer(inflate, quad_segs=QUAD_SEGS)
    return g


def pieces_silhouette(solid: Any, direction_xy: Any, origin_xy: Any, inflate: float,
                      span: Any) -> Any:
    """`Obstacle.silhouette` of a `SilhouettePieces` solid: its pieces over ``span`` widened
    by ``inflate`` on both sides, merged and buffered by ``inflate``."""
    if span is not None:
        span = (float(span[0]) - inflate, float(span[1]) + inflate)
    return union_of(solid.silhouette_pieces(direction_xy, origin_xy, span), inflate)


def check_param(cond: bool, kind: str, message: str) -> None:
    """`ScenarioError` ``<kind>: <message>`` unless ``cond``: a solid's parameters checked."""
    if not cond:
        raise ScenarioError(f"{kind}: {message}")


def check_finite(kind: str, **values: float) -> None:
    """`ScenarioError` naming the first of ``values`` that is not a finite number."""
    for key, v in values.items():
        check_param(math.isfinite(v), kind, f"{key} must be a finite number, got {v!r}")


def pair_min(n_points: int, n_parts: int, fn: Any) -> np.ndarray:
    """min over parts of ``fn(point_idx, part_idx)`` for every point, in chunks."""
    out = np.empty(n_points)
    step = max(1, CHUNK // max(n_parts, 1))
    for s in range(0, n_points, step):
        e = min(n_points, s + step)
        pi = np.repeat(np.arange(s, e), n_parts)
        ki = np.tile(np.arange(n_parts), e - s)
        out[s:e] = fn(pi, ki).reshape(e - s, n_parts).min(axis=1)
    return out
