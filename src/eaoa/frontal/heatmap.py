"""Heatmaps rendered from the scene (SPEC §4; paper §3.4, Eq. 3–5).

The obstacles' silhouettes, projected along the track onto the plane P and inflated by the
clearance, are polygons in the (s, z) plane: s = lateral offset to the right of the direction of
travel [m], z = height [m]. A cell's value v ∈ [0, 1] is the fraction of its area covered by the
union of the silhouettes (v = 0: the cell is in Γʷ, Eq. 4; v > 0: in Γᶜ, Eq. 5).

Method: exact area, computed analytically and vectorised in numpy. The silhouettes are merged
with `eaoa.geometry.checked_union` (so overlaps count once, and no silhouette is lost); the
area of the union inside every sub-cell then follows from Green's theorem over the union's
oriented boundary (see `_coverage`), in time linear in the number of (edge piece, row) pairs.
From the scene, the solids' plain silhouettes (their pieces, `SilhouettePieces`) over the span
widened by the clearance c are merged in one union, which is then buffered once by c: the
Minkowski sum distributes over the union, (∪ Sᵢ) ⊕ B(c) = ∪ (Sᵢ ⊕ B(c)), so this is the union
of the inflated silhouettes at one union and one buffer instead of one each per solid. Per-cell
``shapely.intersection`` gives the same numbers (the tests use it as the oracle) but costs
about 12 ms for 10 obstacles against under 1 ms here. A cell's value is the mean of its 2×2
sub-cells, which is exactly its covered fraction (the four sub-cells tile it with equal areas).

Covered fractions within 1e-12 of 0 or 1 are snapped to 0 or 1, so that a silhouette edge lying
on a cell edge (up to floating-point round-off) leaves no spurious sliver.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

import numpy as np
import shapely
from shapely.geometry.base import BaseGeometry

from eaoa.errors import FrameError
from eaoa.frontal.types import Frame, Heatmap, cell_means, clamp
from eaoa.geometry import checked_union
from eaoa.scene.common import QUAD_SEGS, SilhouettePieces, conforms

__all__ = ["heatmap_from_scene", "heatmap_to_image", "render_silhouettes"]

_SNAP = 1e-12
#: snap-rounding grid of the silhouettes' union [m] (frame coordinates are metres: 1e-10 m is far
#: below a sub-cell and far above rounding)
FRAME_GRID = 1e-10


def _polygonal_parts(geom: BaseGeometry) -> list[BaseGeometry]:
    """The polygons of a (multi)polygon or collection, empty ones dropped."""
    if geom is None or geom.is_empty:
        return []
    if geom.geom_type == "Polygon":
        return [geom]
    if hasattr(geom, "geoms"):
        return [p for g in geom.geoms for p in _polygonal_parts(g)]
    return []


def _ring_edges(union: BaseGeometry) -> tuple[np.ndarray, ...]:
    """Edges (xa, za, xb, zb) of the polygonal parts of ``union``, vertical ones left out
    (they add no area): exteriors counter-clockwise, holes clockwise (so that the covered region
    lies to the left)."""
    parts = _polygonal_parts(union)
    if not parts:
        return (np.empty(0),) * 4
    polys = shapely.orient_polygons(np.asarray(parts, dtype=object), exterior_cw=False)
    if shapely.get_num_interior_rings(polys).any():
        polys = shapely.get_rings(polys)
    xy, ring = shapely.get_coordinates(polys, return_index=True)  # one index per ring
    xa, za, xb, zb = xy[:-1, 0], xy[:-1, 1], xy[1:, 0], xy[1:, 1]
    keep = (ring[1:] == ring[:-1]) & (xa != xb)
    return xa[keep], za[keep], xb[keep], zb[keep]


def _coverage(frame: Frame, union: BaseGeometry) -> np.ndarray:
    """Exact covered fraction of each sub-cell (2·rows, 2·cols) by ``union`` (frame coords).

    Green's theorem on the cell rectangle R = [x0, x1] × [z0, z1]: for a region bounded by
    counter-clockwise rings, area(P ∩ R) = −∮ 1[x0, x1](x) · (clamp(z, z0, z1) − z0) dx. Each
    edge is split at the column lines; each piece contributes to the rows it spans (the exact
    integral of a clamped linear function) and a full row height to every row below it (added
    with a cumulative sum down the column). The work is linear in the number of (edge piece,
    row) pairs, all of it vectorised.
    """
    nr, nc = 2 * frame.rows, 2 * frame.cols
    sw, sh = frame.width / nc, frame.height / nr
    xa, za, xb, zb = _ring_edges(union)
    if xa.size == 0:
        return np.zeros((nr, nc))
    xl, xr = np.minimum(xa, xb), np.maximum(xa, xb)
    j0 = clamp(np.floor(xl / sw).astype(np.int64), 0, nc - 1)
    j1 = clamp(np.ceil(xr / sw).astype(np.int64) - 1, 0, nc - 1)
    inside = (xr > 0.0) & (xl < frame.width)
    # (edge piece) = one edge clipped to one column.
    k, col = _expand(np.where(inside, j1 - j0 + 1, 0), j0)
    xak, xbk, zak = xa[k], xb[k], za[k]
    cl = np.maximum(xl[k], col * sw)
    cr = np.minimum(xr[k], (col + 1) * sw)
    ok = cr > cl
    col, cl, cr, xak, xbk, zak, zbk = col[ok], cl[ok], cr[ok], xak[ok], xbk[ok], zak[ok], zb[k[ok]]
    slope = (zbk - zak) / (xbk - xak)
    zl = zak + (cl - xak) * slope
    zr = zak + (cr - xak) * slope
    dx = np.where(xbk > xak, cr - cl, cl - cr)  # signed along the edge's direction
    lo, hi = np.minimum(zl, zr), np.maximum(zl, zr)
    r_top = np.floor((frame.h_max - hi) / sh).astype(np.int64)
    r_bot = np.floor((frame.h_max - lo) / sh).astype(np.int64)
    # Every row strictly below the piece gets a full row height: dx · sh, via a cumsum down
    # each column, laid out column-major so that the cumsum runs along memory (bincount adds
    # in the order of its input, as np.add.at does).
    below = clamp(r_bot + 1, 0, nr)
    acc = np.bincount(col * (nr + 1) + below, weights=dx * sh, minlength=nc * (nr + 1))
    acc = np.cumsum(acc.reshape(nc, nr + 1), axis=1)[:, :nr].T
    # The rows the piece spans: dx · ∫₀¹ (clamp(z(t), z0, z1) − z0) dt, exactly.
    ra, rb = clamp(r_top, 0, nr), clamp(r_bot, -1, nr - 1)
    p, row = _expand(np.maximum(rb - ra + 1, 0), ra)
    z1 = frame.h_max - row * sh
    z0 = z1 - sh
    plo, phi = lo[p], hi[p]
    u0, u1 = np.maximum(plo, z0), np.minimum(phi, z1)
    span = phi - plo
    flat = span <= 0.0
    safe = np.where(flat, 1.0, span)
    c = np.where(
        flat,
        clamp(plo, z0, z1) - z0,
        np.maximum(u1 - u0, 0.0) / safe * (0.5 * (u0 + u1) - z0)
        + np.maximum(phi - np.maximum(plo, z1), 0.0) / safe * sh,
    )
    part = np.bincount(row * nc + col[p], weights=dx[p] * c, minlength=nr * nc)
    frac = part.reshape(nr, nc).astype(np.float64, copy=False)  # (int when no piece spans a row)
    frac += acc
    np.divide(np.negative(frac, out=frac), sw * sh, out=frac)
    frac[frac < _SNAP] = 0.0
    frac[frac > 1.0 - _SNAP] = 1.0
    return frac


def _expand(counts: np.ndarray, first: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Ragged expansion: item i repeated ``counts[i]`` times, with the values ``first[i]``,
    ``first[i] + 1``, … — (item index, value) of every copy, in order."""
    item = np.repeat(np.arange(counts.size), counts)
    starts = np.cumsum(counts) - counts
    return item, first[item] + (np.arange(item.size) - starts[item])


def render_silhouettes(
    frame: Frame, polygons: Iterable[BaseGeometry], lateral0: float = 0.0
) -> Heatmap:
    """Heatmap of the union of silhouette polygons over Γ and its 2×2 sub-cells (SPEC §4).

    Parameters
    ----------
    frame : Frame
        The frame F and its grid Γ.
    polygons : iterable of shapely (Multi)Polygon
        Silhouettes in the (s, z) plane: s = lateral offset to the right of the direction of
        travel [m], z = height [m].
    lateral0 : float
        The s of the frame's centre [m] (0: the frame is centred on the track). A point at s lies
        at y = b/2 + (s − lateral0) from the frame's left edge.

    Returns
    -------
    Heatmap
        ``sub`` (2·rows, 2·cols): exact covered fraction of each sub-cell; ``values`` (rows, cols):
        exact covered fraction of each cell (Eq. 3).
    """
    return _render(frame, polygons, lateral0, 0.0)


def _render(frame: Frame, polygons: Iterable[BaseGeometry], lateral0: float, inflate: float) -> Heatmap:
    """`render_silhouettes` of the union of ``polygons`` buffered by ``inflate`` [m]."""
    shift = frame.width / 2.0 - float(lateral0)
    geoms = [g for g in polygons if g is not None and not g.is_empty]
    bad = [g.geom_type for g in geoms if not _polygonal_parts(g)]
    if bad:
        raise FrameError(f"silhouettes must be polygons, got {bad[0]}")
    sub = np.zeros((2 * frame.rows, 2 * frame.cols))
    if geoms:
        moved = shapely.transform(np.asarray(geoms, dtype=object), lambda xy: xy + np.array([shift, 0.0]))
        union = checked_union(moved, grid=FRAME_GRID)
        if inflate > 0:
            union = union.buffer(inflate, quad_segs=QUAD_SEGS)
        sub = _coverage(frame, union)
    return Heatmap(frame=frame, values=cell_means(sub), sub=sub)


def heatmap_from_scene(
    frame: Frame,
    obstacles: Iterable,
    origin_xy: Sequence[float],
    direction_xy: Sequence[float],
    span: tuple[float, float],
    clearance: float,
    lateral0: float = 0.0,
) -> Heatmap:
    """Heatmap of the obstacles seen on the plane P (SPEC §4; paper §3.4 Step 1).

    Parameters
    ----------
    frame : Frame
        The frame F on P.
    obstacles : iterable of obstacle solids
        `eaoa.scene.Obstacle`: ``along_extent`` and ``silhouette`` are used (or
        ``silhouette_pieces``, `eaoa.scene.SilhouettePieces`, where the solid has it).
    origin_xy : (x, y)
        The point of P on the track line (lateral zero) [m].
    direction_xy : (dx, dy)
        The track direction (normalised here) [-].
    span : (t0, t1)
        Along-track interval, measured from ``origin_xy`` along the direction, whose obstacles
        count (from A to the cell after the blocked run) [m].
    clearance : float
        Inflation of the solids (``uav.clearance``) [m]. An obstacle counts when its along-track
        extent widened by the clearance, [t_min − c, t_max + c], meets the span.
    lateral0 : float
        The s of the frame's centre [m] (see `render_silhouettes`).

    Returns
    -------
    Heatmap
    """
    d = np.asarray(direction_xy, dtype=np.float64).reshape(2)
    norm = math.hypot(d[0], d[1])
    if not math.isfinite(norm) or norm == 0.0:
        raise FrameError(f"track direction must be a non-zero vector, got {tuple(direction_xy)}")
    d = (float(d[0] / norm), float(d[1] / norm))
    o = tuple(float(v) for v in origin_xy)
    t0, t1 = sorted((float(span[0]), float(span[1])))
    c = float(clearance)
    if not math.isfinite(c) or c < 0.0:
        raise FrameError(f"clearance must be a non-negative number [m], got {clearance!r}")
    wide = (t0 - c, t1 + c)  # the span every solid's plain silhouette is taken over
    seen = []
    for ob in obstacles:
        lo, hi = ob.along_extent(d, o)
        if not (hi + c < t0 or lo - c > t1):
            seen.append(ob)
    pieces: list[BaseGeometry] = []
    for ob in seen:
        if len(seen) > 1 and conforms(ob, SilhouettePieces):
            pieces.extend(ob.silhouette_pieces(d, o, wide))
        else:  # (a lone solid merges its own parts, as its silhouette does)
            pieces.append(ob.silhouette(d, o, inflate=0.0, span=wide))
    return _render(frame, pieces, lateral0, c)


def heatmap_to_image(heatmap: Heatmap, sub: bool = False) -> np.ndarray:
    """The heatmap as an 8-bit grayscale image (0 = free … 255 = fully occupied), row 0 on top.

    Parameters
    ----------
    heatmap : Heatmap
    sub : bool
        Render the sub-cells (2·rows, 2·cols) instead of the cells.

    Returns
    -------
    ndarray (rows, cols) or (2·rows, 2·cols) uint8
    """
    v = heatmap.sub if sub else heatmap.values
    return np.rint(np.clip(v, 0.0, 1.0) * 255.0).astype(np.uint8)
