"""Path kinematics: vertices, turn angles and completion time (paper §4.1, Eq. 9–11; SPEC §7).

Pure functions over arrays, below both `eaoa.energy` (which prices turns) and `eaoa.metrics`
(which reports them), so that neither has to import the other.

- `lengths` — the Euclidean length of 3-vectors (``np.linalg.norm`` along the last axis);
- `merge_points` — the vertices of a polyline with zero-length segments merged;
- `turn_angles` — Eq. 9–10, the turn at every interior vertex [deg];
- `completion_time` — Eq. 11, τ = T/v + ΣΦ/ω [s];
- `check_motion` — the speed and rotation rate every time or energy figure needs.
"""

from __future__ import annotations

import math

import numpy as np

from eaoa.errors import UserInputError

__all__ = ["check_motion", "completion_time", "lengths", "merge_points", "turn_angles",
           "vertex_turns"]


def lengths(v) -> np.ndarray:
    """Euclidean length of each 3-vector of ``v`` (..., 3): ``np.linalg.norm(v, axis=-1)`` bit
    for bit (the same squares added in the same order), without its reduction over an axis of
    three — three to five times faster on the thousands of legs a frame's windows price."""
    v = np.asarray(v, dtype=float)
    if v.shape[-1:] != (3,):
        return np.linalg.norm(v, axis=-1)
    x, y, z = v[..., 0], v[..., 1], v[..., 2]
    return np.sqrt(x * x + y * y + z * z)


_lengths = lengths  # (`vertex_turns` has an argument of that name)


def merge_points(points, tol: float = 1e-9) -> np.ndarray:
    """The vertices of a polyline with zero-length segments merged (SPEC §7). (M, 3) [m]"""
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    if len(pts) < 2:
        return pts
    keep = np.concatenate([[True], lengths(np.diff(pts, axis=0)) > tol])
    return pts[keep]


def vertex_turns(v: np.ndarray, lengths: np.ndarray | None = None) -> np.ndarray:
    """Eq. 9–10 at the interior vertices of polylines ``v`` (..., N, 3) with no zero-length
    segment (the law of cosines, the cosine clamped to [−1, 1]); shape (..., N − 2). [deg]

    Batched: ``v`` may hold many polylines of the same vertex count (e.g. every candidate
    detour of a frontal decision at once). ``lengths`` (..., N − 1): the segments' lengths,
    ``norm(diff(v))``, when the caller has them (the legs' prices need them too).
    """
    v = np.asarray(v, dtype=float)
    e = _lengths(np.diff(v, axis=-2)) if lengths is None else lengths
    e12, e23 = e[..., :-1], e[..., 1:]
    e13 = _lengths(v[..., 2:, :] - v[..., :-2, :])
    cos = np.clip((e12**2 + e23**2 - e13**2) / (2 * e12 * e23), -1.0, 1.0)
    return np.degrees(np.pi - np.arccos(cos))


def turn_angles(points) -> np.ndarray:
    """Turn angle at every interior vertex of a polyline (Eq. 9–10). [deg]

    Φ₁₂₃ = π − arccos((e₁₂² + e₂₃² − e₁₃²) / (2·e₁₂·e₂₃)), with e the 3-D Euclidean distances
    between consecutive vertices v₁, v₂, v₃ and the cosine clamped to [−1, 1]. Zero-length
    segments (repeated waypoints) are merged first, so a polyline of M distinct consecutive
    vertices gives M − 2 angles (N − 2 when no waypoint repeats).

    Parameters
    ----------
    points : array-like, shape (N, 3)
        Waypoints. [m]

    Returns
    -------
    ndarray, shape (M - 2,)
        Φ at vertices 1 … M − 2 of the merged polyline, in [0, 180]. [deg]
    """
    v = merge_points(points)
    if len(v) < 3:
        return np.zeros(0)
    return vertex_turns(v)


def check_motion(speed: float, rotation_rate: float) -> None:
    """`UserInputError` unless speed [m/s] and rotation rate [deg/s] are finite and > 0."""
    if not (math.isfinite(speed) and speed > 0):
        raise UserInputError(f"speed must be a finite number > 0 m/s, got {speed!r}")
    if not (math.isfinite(rotation_rate) and rotation_rate > 0):
        raise UserInputError(f"rotation_rate must be a finite number > 0 deg/s, got {rotation_rate!r}")


def completion_time(length, turn_sum_deg, speed: float, rotation_rate: float) -> float:
    """Mission completion time τ = T/v + ΣΦ/ω (Eq. 11). [s]

    Parameters
    ----------
    length : T, path length [m]
    turn_sum_deg : ΣΦ, sum of the turn angles [deg]
    speed : v [m/s], > 0
    rotation_rate : ω [deg/s], > 0

    Examples
    --------
    The paper's Table 1 EAOA row: T = 486.514 m, ΣΦ = 1107° at 8 m/s and 30 deg/s gives
    τ = 60.814 + 36.9 = 97.714 s.
    """
    check_motion(speed, rotation_rate)
    return float(length) / speed + float(turn_sum_deg) / rotation_rate
