"""What the onboard loop sees in a depth frame (SPEC §19), from the frame alone.

- `pooled_points` — the depth image min-pooled `POOL` × `POOL` (the nearest return of each
  block: a thin pole is never lost between samples) and back-projected to world points, with
  their distance t ahead, s to the right and the pad that covers a pooled pixel's footprint;
- `coarse_points` — once more 2 × 2 and labelled by connected surface (`surface_groups`): what
  the tracker of moving obstacles groups;
- `point_path`, `path_at`, `segments_clear_of_points` — the remaining path against the points.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from eaoa.online.camera import ray_coefficients
from eaoa.online.types import DepthFrame

__all__ = ["POOL", "Points", "Track", "coarse_points", "path_at", "point_path", "pooled_points",
           "segments_clear_of_points", "surface_groups"]

POOL = 4  #: min-pooling block of the depth image [px]


@dataclass(frozen=True, eq=False)
class Points:
    """The pooled returns of one frame: world xyz (N, 3), t ahead, s right, pad [m] each."""

    xyz: np.ndarray
    t: np.ndarray
    s: np.ndarray
    pad: np.ndarray
    origin: np.ndarray
    fw: np.ndarray
    rt: np.ndarray
    pooled: np.ndarray  #: (h, w) the min-pooled depth image [m]
    ap: np.ndarray  #: (w,) lateral slope of each pooled column
    bp: np.ndarray  #: (h,) vertical slope of each pooled row


@dataclass
class Track:
    c: np.ndarray  # (3,) centroid [m]
    v: np.ndarray  # (2,) horizontal velocity [m/s]
    t: float
    hits: int
    radius: float
    pts: np.ndarray  # (K, 3) the last points of the group, world


def pooled_points(frame: DepthFrame) -> Points:
    """Back-projection of the 4 × 4 min-pooled depth image (see the module docstring)."""
    cam = frame.camera
    d = frame.depth
    h, w = (cam.height // POOL) * POOL, (cam.width // POOL) * POOL
    d = d[:h, :w]
    cols = d[:, 0::POOL].copy()  # element-wise minima of strided views (a reduce over a
    for k in range(1, POOL):  # 4-long axis is many times slower)
        np.minimum(cols, d[:, k::POOL], out=cols)
    pooled = cols[0::POOL].copy()
    for k in range(1, POOL):
        np.minimum(pooled, cols[k::POOL], out=pooled)
    a, b = ray_coefficients(cam)
    ap = a[:w].reshape(-1, POOL).mean(axis=1)
    bp = b[:h].reshape(-1, POOL).mean(axis=1)
    i, j = np.nonzero(np.isfinite(pooled))
    lam = pooled[i, j].astype(np.float64)
    yaw = frame.pose.yaw
    fw = np.array([math.cos(yaw), math.sin(yaw)])
    rt = np.array([math.sin(yaw), -math.cos(yaw)])
    s = lam * ap[j]
    up = lam * bp[i]
    o = np.asarray(frame.pose.position, dtype=float)
    xyz = np.column_stack([o[0] + lam * fw[0] + s * rt[0], o[1] + lam * fw[1] + s * rt[1],
                           o[2] + up])
    pad = (0.5 * POOL * math.sqrt(2.0)) * lam / cam.focal_px
    return Points(xyz, lam, s, pad, o, fw, rt, pooled, ap, bp)


def coarse_points(pts: Points) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The pooled image min-pooled once more 2 × 2 (8 × 8 pixels a point) and back-projected:
    (xyz (M, 3), surface label (M,) of `surface_groups`, edge (M,): on the view's left or right
    border) — what the tracker groups (a quarter of the points, the same surfaces)."""
    p = pts.pooled
    h, w = (p.shape[0] // 2) * 2, (p.shape[1] // 2) * 2
    p = p[:h, :w]
    c = np.minimum(np.minimum(p[0::2, 0::2], p[0::2, 1::2]), np.minimum(p[1::2, 0::2], p[1::2, 1::2]))
    ap = 0.5 * (pts.ap[0:w:2] + pts.ap[1:w:2])
    bp = 0.5 * (pts.bp[0:h:2] + pts.bp[1:h:2])
    i, j = np.nonzero(np.isfinite(c))
    lam = c[i, j].astype(np.float64)
    s = lam * ap[j]
    o, fw, rt = pts.origin, pts.fw, pts.rt
    xyz = np.column_stack([o[0] + lam * fw[0] + s * rt[0], o[1] + lam * fw[1] + s * rt[1],
                           o[2] + lam * bp[i]])
    edge = (j == 0) | (j == c.shape[1] - 1)  # cut by the side of the view: its centroid drifts
    return xyz, surface_groups(c)[i, j], edge


def surface_groups(pooled: np.ndarray) -> np.ndarray:
    """Connected surfaces of the pooled depth image: neighbouring returns whose depths differ
    by less than 0.3 m + 5 % are one surface. The graph is labelled as an image of twice the
    resolution whose odd pixels are its edges (`scipy.ndimage.label`, 4-connected)."""
    valid = np.isfinite(pooled)
    h, w = pooled.shape
    with np.errstate(invalid="ignore"):
        near = np.fmin(pooled[:, 1:], pooled[:, :-1])
        dh = (np.abs(pooled[:, 1:] - pooled[:, :-1]) < 0.3 + 0.05 * near) & valid[:, 1:] & valid[:, :-1]
        near = np.fmin(pooled[1:], pooled[:-1])
        dv = (np.abs(pooled[1:] - pooled[:-1]) < 0.3 + 0.05 * near) & valid[1:] & valid[:-1]
    g = np.zeros((2 * h - 1, 2 * w - 1), dtype=bool)
    g[::2, ::2] = valid
    g[::2, 1::2] = dh
    g[1::2, ::2] = dv
    lab, _ = ndimage.label(g)
    return lab[::2, ::2] - 1


def point_path(xyz: np.ndarray, path: np.ndarray):
    """(distance to the polyline, arclength of the nearest point on it) per point."""
    if len(path) < 2 or len(xyz) == 0:
        return np.full(len(xyz), np.inf), np.zeros(len(xyz))
    a, b = path[:-1], path[1:]
    ab = b - a
    L = np.linalg.norm(ab, axis=1)
    cum = np.concatenate([[0.0], np.cumsum(L)])[:-1]
    ap = xyz[:, None, :] - a[None]
    u = np.clip(np.einsum("nsj,sj->ns", ap, ab) / np.maximum(L * L, 1e-12), 0.0, 1.0)
    q = a[None] + u[..., None] * ab[None]
    dist = np.linalg.norm(xyz[:, None, :] - q, axis=2)
    k = dist.argmin(axis=1)
    n = np.arange(len(xyz))
    return dist[n, k], cum[k] + u[n, k] * L[k]


def segments_clear_of_points(p0: np.ndarray, p1: np.ndarray, pts: np.ndarray, need: np.ndarray) -> bool:
    """Whether every segment p0[i] → p1[i] keeps ``need`` (per point) from every point."""
    if len(pts) == 0:
        return True
    for a, b in zip(p0, p1, strict=True):
        ab = b - a
        L2 = float(ab @ ab)
        u = np.clip(((pts - a) @ ab) / max(L2, 1e-12), 0.0, 1.0)
        d = np.linalg.norm(pts - (a + u[:, None] * ab), axis=1)
        if np.any(d < need):
            return False
    return True


def path_at(path: np.ndarray, s: float) -> tuple[np.ndarray, int]:
    """The point at arclength s of a polyline and the index of the vertex after it."""
    L = np.linalg.norm(np.diff(path, axis=0), axis=1)
    cum = np.concatenate([[0.0], np.cumsum(L)])
    if s >= cum[-1]:
        return path[-1].copy(), len(path) - 1
    k = int(np.searchsorted(cum, s, side="right") - 1)
    w = (s - cum[k]) / max(L[k], 1e-12)
    return path[k] + w * (path[k + 1] - path[k]), k + 1
