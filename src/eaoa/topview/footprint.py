"""The ground the downward camera sees along a path (SPEC §7's coverage): one convex hull per
straight segment, merged. Phase 1 measures with it what a change to its path sees
(`eaoa.topview.sweep`, `eaoa.topview.assemble`); `eaoa.metrics` reports the coverage rate with it."""

from __future__ import annotations

import numpy as np
import shapely

from eaoa.geometry import union
from eaoa.path import Path

__all__ = ["footprint_hulls", "footprint_region"]


def footprint_region(path: Path, cell_width: float, cell_length: float, altitude: float):
    """The ground region seen by the downward camera along `path` (shapely geometry). [m]

    The footprint at height z is the grid cell's rectangle (``cell_length`` along the direction
    of travel, ``cell_width`` across) scaled by z/H, H = `altitude`, centred below the UAV and
    oriented along the segment's horizontal direction (a vertical segment keeps the previous
    direction). Along a straight segment the footprint's centre and scale vary linearly, so the
    region it sweeps is exactly the convex hull of the footprints at the two ends (for convex
    A, B: ∪ₜ((1 − t)A + tB) = conv(A ∪ B)); this is the limit of sampling the path every ≤ 1 m
    (SPEC §7) without its cost — one polygon per segment, all built as one array and merged with
    `eaoa.geometry.union` (snap-rounded: GEOS's floating overlay can drop a swath).
    """
    pts = _drop_collinear(path.merged().points)
    if len(pts) == 0:
        return shapely.Polygon()
    return union(footprint_hulls(pts, cell_width, cell_length, altitude))


def footprint_hulls(pts: np.ndarray, cell_width: float, cell_length: float,
                    altitude: float) -> np.ndarray:
    """The region each segment of the polyline ``pts`` (M, 3) sweeps (`footprint_region`), as
    an array of M − 1 convex polygons (one for a single point). [m]"""
    pts = np.asarray(pts, dtype=float)
    if len(pts) == 1:
        pts = np.vstack([pts, pts])
    d = np.diff(pts[:, :2], axis=0)
    h = np.hypot(d[:, 0], d[:, 1])
    # direction of each segment; vertical segments inherit the previous (else next, else east)
    ok = h > 1e-9
    idx = np.where(ok, np.arange(len(h)), -1)
    idx = np.maximum.accumulate(idx)
    if not ok.any():
        dirs = np.tile([1.0, 0.0], (len(h), 1))
    else:
        first = int(np.argmax(ok))
        idx[idx < 0] = first
        dirs = d[idx] / h[idx, None]
    nrm = np.column_stack([-dirs[:, 1], dirs[:, 0]])
    corners = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], dtype=float) * 0.5  # (along, across)
    z = np.clip(pts[:, 2], 0.0, None) / altitude
    hulls = []
    for end in (0, 1):
        c = pts[end : len(pts) - 1 + end, :2]  # (S, 2) segment start / end
        s = z[end : len(pts) - 1 + end]
        along = corners[:, 0][None, :] * (cell_length * s)[:, None]  # (S, 4)
        across = corners[:, 1][None, :] * (cell_width * s)[:, None]
        hulls.append(c[:, None, :] + along[..., None] * dirs[:, None, :]
                     + across[..., None] * nrm[:, None, :])
    coords = np.concatenate(hulls, axis=1)  # (S, 8, 2)
    # The hull of the 8 corners, read as a line through them: GEOS hulls the same coordinates in
    # the same order (the same polygons, bit for bit), without building 8·S point geometries.
    return shapely.convex_hull(shapely.linestrings(coords))


def _drop_collinear(pts: np.ndarray) -> np.ndarray:
    """Drop interior vertices where the 3-D polyline goes straight on (the swept region is the
    same: a straight run sweeps the hull of its end footprints)."""
    if len(pts) < 3:
        return pts
    a = pts[1:-1] - pts[:-2]
    b = pts[2:] - pts[1:-1]
    cross = np.linalg.norm(np.cross(a, b), axis=1)
    dot = np.einsum("ij,ij->i", a, b)
    scale = np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1)
    straight = (cross <= 1e-12 * scale) & (dot > 0)
    return pts[np.concatenate([[True], ~straight, [True]])]
