"""The planned path: an ``(N, 3)`` array of waypoints plus the kind of each segment.

Every stage (phase 1, the planners, metrics, exports, plots) passes this one frozen value.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import numpy as np

__all__ = ["Path", "SegmentKind"]


class SegmentKind(IntEnum):
    """What a segment of the path is for (energy and plots are broken down by it)."""

    SWEEP = 0  #: along a sweep line, through cell centres
    TRANSITION = 1  #: from the end of one sweep line to the start of the next
    DETOUR = 2  #: an obstacle bypass spliced in by phase 2
    # the whole flight round the coverage path (SPEC §14)
    TAKEOFF = 3  #: vertical climb from home (on the ground) to the mission altitude
    TRANSIT = 4  #: from above home to the coverage path's first waypoint (also a way between
    #: two parts of the area that no-fly zones separate, outside the area's fence, SPEC §14)
    RETURN = 5  #: from the coverage path's last waypoint back to above home
    LANDING = 6  #: vertical descent from above home to the ground


@dataclass(frozen=True, eq=False)
class Path:
    """A polyline in the local frame.

    Attributes
    ----------
    points : ndarray, shape (N, 3)
        Waypoints x east, y north, z up (height above take-off ground). [m]
    kinds : ndarray, shape (N - 1,), int8
        `SegmentKind` of segment i, from ``points[i]`` to ``points[i + 1]``.
    """

    points: np.ndarray
    kinds: np.ndarray

    def __post_init__(self) -> None:
        pts = np.array(self.points, dtype=float, copy=True).reshape(-1, 3)
        kinds = np.array(self.kinds, dtype=np.int8, copy=True).reshape(-1)
        if len(pts) and kinds.shape[0] != len(pts) - 1:
            raise ValueError(f"kinds has {kinds.shape[0]} entries for {len(pts)} points")
        if not np.all(np.isfinite(pts)):
            raise ValueError("path points must be finite")
        pts.flags.writeable = False
        kinds.flags.writeable = False
        object.__setattr__(self, "points", pts)
        object.__setattr__(self, "kinds", kinds)

    @classmethod
    def from_points(cls, points, kind: SegmentKind | int = SegmentKind.SWEEP) -> Path:
        """A path whose segments all have the same kind."""
        pts = np.asarray(points, dtype=float).reshape(-1, 3)
        return cls(pts, np.full(max(len(pts) - 1, 0), int(kind), dtype=np.int8))

    @classmethod
    def empty(cls) -> Path:
        return cls(np.zeros((0, 3)), np.zeros(0, dtype=np.int8))

    def __len__(self) -> int:
        return len(self.points)

    @property
    def segment_lengths(self) -> np.ndarray:
        """Length of each segment, shape (N - 1,). [m]"""
        return np.linalg.norm(np.diff(self.points, axis=0), axis=1)

    @property
    def length_m(self) -> float:
        """Total path length T. [m]"""
        return float(self.segment_lengths.sum())

    def merged(self, tol: float = 1e-9) -> Path:
        """The same path with zero-length segments (duplicate waypoints) removed (the path
        itself when it has none: a path is immutable)."""
        if len(self.points) < 2:
            return self
        keep_seg = self.segment_lengths > tol
        if keep_seg.all():
            return self
        keep_pt = np.concatenate([[True], keep_seg])
        return Path(self.points[keep_pt], self.kinds[keep_seg])

    def append(self, other: Path, kind: SegmentKind | int = SegmentKind.TRANSITION) -> Path:
        """This path, then a segment of `kind` to the start of `other`, then `other`."""
        if len(self.points) == 0:
            return other
        if len(other.points) == 0:
            return self
        pts = np.vstack([self.points, other.points])
        kinds = np.concatenate([self.kinds, [int(kind)], other.kinds]).astype(np.int8)
        return Path(pts, kinds)
