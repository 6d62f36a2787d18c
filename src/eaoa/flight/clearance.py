"""Flown clearance (SPEC §13): what keeps the trajectory a multirotor actually flies as safe as
the planned polyline.

A waypoint the autopilot passes through is not flown over: the vehicle turns early, within its
acceptance (corner) radius, on a cut that lies inside the corner (`trajectory.corner_arcs`) —
nearer to the obstacle a detour bends round, or into the no-fly zone a route skirts. On the
built-in scenarios (`demo`, `paper-1`, `liechtenstein-farm`) the cut of a 2 m radius comes up to
0.2 m inside the clearance at detour corners, or enters a no-fly zone. `safe_corner_radii` gives every vertex the largest radius of a halving ladder
(`DEFAULT_CORNER_RADIUS_M`, ½, ¼ … down to `MIN_CORNER_RADIUS_M`) whose cut keeps every rule
of SPEC §8 (as judged by a segment checker such as `eaoa.planners.detour.PathChecker.segments_ok`),
and 0 where none does: there the vehicle must stop at the waypoint (a hold of `STOP_HOLD_S`).
The exported missions carry both (`eaoa.export.corners`).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from eaoa.flight.trajectory import corner_arcs

__all__ = [
    "DEFAULT_CORNER_RADIUS_M",
    "MIN_CORNER_RADIUS_M",
    "STOP_HOLD_S",
    "radius_ladder",
    "safe_corner_radii",
]

#: The corner radius an autopilot takes a pass-through waypoint with when the mission does not
#: say [m]: ArduCopter's WPNAV_RADIUS default (200 cm), the `iris-plus` profile's corner radius.
DEFAULT_CORNER_RADIUS_M = 2.0
#: The smallest acceptance radius written [m]; below it the vehicle stops instead.
MIN_CORNER_RADIUS_M = 0.25
#: The hold [s] that makes ArduPilot and PX4 stop at a waypoint (p1 of NAV_WAYPOINT).
STOP_HOLD_S = 1.0

SegmentsOk = Callable[[np.ndarray, np.ndarray], np.ndarray]


def radius_ladder(r0: float = DEFAULT_CORNER_RADIUS_M, r_min: float = MIN_CORNER_RADIUS_M) -> list[float]:
    """r0, r0/2, r0/4, … while ≥ r_min [m]."""
    out = []
    r = float(r0)
    while r >= r_min - 1e-12:
        out.append(r)
        r /= 2.0
    return out


def safe_corner_radii(points, segments_ok: SegmentsOk, *, r0: float = DEFAULT_CORNER_RADIUS_M,
                      r_min: float = MIN_CORNER_RADIUS_M, n_arc: int = 8) -> np.ndarray:
    """Per vertex of the polyline `points` (N, 3) [m], the largest corner radius of
    `radius_ladder` (r0, r0/2, … ≥ r_min) whose corner cut passes `segments_ok(p0, p1)` ((K, 3)
    each → (K,) bool) on every chord of its `n_arc`-point arc; 0 where no radius passes (the
    vehicle has to stop there). The two ends, and vertices that do not turn, get r0.

    Vectorised over the vertices: one checker call per radius of the ladder.
    """
    pts = np.asarray(points, dtype=float)
    n = len(pts)
    out = np.full(n, float(r0))
    if n < 3:
        return out
    pending = np.flatnonzero(corner_arcs(pts, r0, 2)[1]) + 1  # the turning vertices
    out[pending] = 0.0
    for r in radius_ladder(r0, r_min):
        if not len(pending):
            break
        arcs, _ = corner_arcs(pts, r, n_arc)
        sel = arcs[pending - 1]  # (K, n_arc, 3)
        p0 = sel[:, :-1].reshape(-1, 3)
        p1 = sel[:, 1:].reshape(-1, 3)
        ok = np.asarray(segments_ok(p0, p1), dtype=bool).reshape(len(pending), n_arc - 1).all(axis=1)
        out[pending[ok]] = r
        pending = pending[~ok]
    return out
