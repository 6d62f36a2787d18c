"""Waypoints on a straight run merged (SPEC §17): a mission needs the turns, not every cell.

The planner's path has one vertex per grid cell, so a 2 ha field holds a few hundred vertices
of which most sit in the middle of a straight sweep line. A mission app flies a straight leg
between two waypoints exactly as it flies the chain of collinear ones, so the inner vertices of a
straight run are dropped. A vertex is kept when

- the path turns there (it is off the straight line from the previous kept vertex to the next
  vertex by more than ``tol_m``, or the path reverses),
- the segment kind changes there (the start and end of every detour, transition, transit), or
- the height changes there (a climb or descent starts or ends: the vertex's z differs from
  either neighbour's by more than ``tol_m``).

The first and the last vertex are always kept. Every dropped vertex lies within ``tol_m`` of the
merged leg that replaces it (checked for each run, not only for each triple, so that a slow
curve is never straightened), so the merged mission flies the same line as the planned path.
The coverage path of SPEC §10 (``DIR/<method>.csv``) is not merged; only the mission formats.
"""

from __future__ import annotations

import itertools

import numpy as np

from eaoa.path import Path

__all__ = ["MERGE_TOLERANCE_M", "merge_straight_runs", "straight_run_mask"]

MERGE_TOLERANCE_M = 0.01  #: the largest distance of a dropped vertex from its merged leg [m]


def _point_segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance of each point ``p[i]`` from the segment ``a[i]``–``b[i]`` (3-D). [m]"""
    ab = b - a
    denom = np.einsum("ij,ij->i", ab, ab)
    t = np.where(denom > 0, np.einsum("ij,ij->i", p - a, ab) / np.where(denom > 0, denom, 1), 0)
    t = np.clip(t, 0.0, 1.0)
    return np.linalg.norm(p - (a + t[:, None] * ab), axis=1)


def straight_run_mask(path: Path, tol_m: float = MERGE_TOLERANCE_M) -> np.ndarray:
    """Boolean mask, shape (N,): True for the vertices a mission keeps (see the module doc)."""
    pts = np.asarray(path.points, dtype=float)
    n = len(pts)
    keep = np.ones(n, dtype=bool)
    if n < 3:
        return keep
    kinds = np.asarray(path.kinds)
    prev, mid, nxt = pts[:-2], pts[1:-1], pts[2:]
    same_kind = kinds[:-1] == kinds[1:]
    level = (np.abs(mid[:, 2] - prev[:, 2]) <= tol_m) & (np.abs(nxt[:, 2] - mid[:, 2]) <= tol_m)
    forward = np.einsum("ij,ij->i", mid - prev, nxt - mid) > 0
    on_line = _point_segment_distance(mid, prev, nxt) <= tol_m
    candidate = same_kind & level & forward & on_line
    keep[1:-1] = ~candidate
    # Each run of dropped vertices must lie within tol of the chord between the kept vertices
    # around it; a run that does not (a slow curve) is kept whole.
    kept = np.flatnonzero(keep)
    for a, b in itertools.pairwise(kept):
        if b - a < 2:
            continue
        inner = pts[a + 1 : b]
        d = _point_segment_distance(
            inner, np.repeat(pts[a][None], len(inner), 0), np.repeat(pts[b][None], len(inner), 0)
        )
        if np.any(d > tol_m):
            keep[a + 1 : b] = True
    return keep


def merge_straight_runs(path: Path, tol_m: float = MERGE_TOLERANCE_M) -> Path:
    """The path with the inner vertices of straight, level runs of one segment kind dropped.

    Duplicate vertices (zero-length segments) are removed first. The kind of a merged leg is
    the kind of the segments it replaces (they are all the same by construction).
    """
    path = path.merged()
    keep = straight_run_mask(path, tol_m)
    if keep.all():
        return path
    idx = np.flatnonzero(keep)
    return Path(path.points[idx], path.kinds[idx[:-1]])
