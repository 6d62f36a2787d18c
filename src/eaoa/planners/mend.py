"""`mend` (SPEC §6): every segment of a path that breaks the rules (SPEC §8) re-routed round the
inflated footprints — the last step of the walk and of the whole flight's legs.

Inner vertices that break the rules themselves are dropped first; then a level segment is
replaced by a level route at its altitude (`eaoa.planners.detour.level_route`), a climbing or
descending one by a vertical move at one end and a level route at the other end's altitude
(both orders tried), and failing those by a climb over the obstacles near it (`_climb_over`).
The climbs' candidate points (`climb_points`) also serve the walk's `_skip`.
"""

from __future__ import annotations

import logging
from itertools import pairwise

import numpy as np

from eaoa.errors import InfeasibleError
from eaoa.path import Path, SegmentKind
from eaoa.planners.detour import MARGIN, PathChecker, level_route

__all__ = ["climb_points", "mend", "scene_near"]

log = logging.getLogger(__name__)


def scene_near(checker: PathChecker, p: np.ndarray, q: np.ndarray, reach: float) -> list[int]:
    """Obstacles within ``reach`` of the segment p → q (none in an empty scene)."""
    return checker.scene.near(p, q, reach) if len(checker.scene) else []


def mend(path: Path, checker: PathChecker) -> tuple[Path, int]:
    """Re-route every segment that breaks the rules (SPEC §8) round the inflated footprints.

    Inner vertices that break the rules themselves are dropped first. A level segment is
    replaced by a level route at its altitude (`level_route`); a climbing or descending one by
    a vertical move at one end and a level route at the other end's altitude (both orders are
    tried); failing those, by a climb over the obstacles near it (`_climb_over`). The routes stay
    inside the checker's fence (SPEC §14, the area plus half a cell) except the whole flight's
    legs; a segment with no way inside it is routed outside and becomes a ``TRANSIT`` leg. Raises
    `InfeasibleError` when none exists. Returns the path (the same object when nothing broke
    the rules) and how many segments were re-routed.
    """
    c = checker.clearance
    pts, kinds = path.points, path.kinds
    if len(pts) < 2:
        return path, 0
    ok = _segments_ok(checker, pts, kinds)
    if ok.all():
        return path, 0
    pts, kinds = _drop_bad_vertices(pts, kinds, checker.unfenced)
    ok = _segments_ok(checker, pts, kinds)
    if ok.all():  # dropping the bad vertices was enough
        return Path(pts, kinds), 0
    bad = np.flatnonzero(~ok)
    out_pts = [pts[: bad[0] + 1]]
    out_kinds = [kinds[: bad[0]]]
    mended = 0
    for n, i in enumerate(bad):
        p, q = pts[i], pts[i + 1]
        k = int(kinds[i])
        reach = float(np.linalg.norm(q - p)) + 10 * c + 10.0
        leg = k in _LEG_KINDS
        mid = _mend_segment(checker.unfenced if leg else checker, p, q, reach)
        if mid is None and not leg and checker.fenced:
            # no way inside the fence (SPEC §14): round it, flown as a transit leg
            mid = _mend_segment(checker.unfenced, p, q, reach)
            if mid is not None:
                k = int(SegmentKind.TRANSIT)
                log.warning("segment %d re-routed outside the area plus half a cell", i)
        if mid is None:
            raise InfeasibleError(
                f"segment {i} of the path, ({p[0]:.1f}, {p[1]:.1f}, {p[2]:.1f}) → "
                f"({q[0]:.1f}, {q[1]:.1f}, {q[2]:.1f}), cannot be re-routed round the obstacles "
                "and no-fly zones"
            )
        mended += 1
        out_pts.append(mid)
        out_pts.append(q[None])
        out_kinds.append(np.full(len(mid) + 1, k if k != SegmentKind.SWEEP else SegmentKind.DETOUR))
        nxt = bad[n + 1] if n + 1 < len(bad) else len(pts) - 1
        out_pts.append(pts[i + 2: nxt + 1])
        out_kinds.append(kinds[i + 1: nxt])
    out = Path(np.vstack(out_pts), np.concatenate(out_kinds).astype(np.int8)).merged()
    return out, mended


#: The whole flight's legs (SPEC §14), the only segments that may leave the fence.
_LEG_KINDS = frozenset(int(k) for k in (SegmentKind.TAKEOFF, SegmentKind.TRANSIT,
                                         SegmentKind.RETURN, SegmentKind.LANDING))


def _segments_ok(checker: PathChecker, pts: np.ndarray, kinds: np.ndarray) -> np.ndarray:
    """`PathChecker.segments_ok` of a path's segments, the transit legs without the fence."""
    ok = checker.segments_ok(pts[:-1], pts[1:])
    leg = np.isin(kinds, list(_LEG_KINDS)) if checker.fenced else np.zeros(len(ok), dtype=bool)
    if leg.any():
        ok[leg] = checker.unfenced.segments_ok(pts[:-1][leg], pts[1:][leg])
    return ok


def _drop_bad_vertices(pts: np.ndarray, kinds: np.ndarray, checker: PathChecker):
    """The path without its inner vertices that break the rules themselves (a transition vertex
    of phase 1's no-fly-zone routing, or a visit moved out of a zone, within clearance of an
    obstacle): no re-routing of the segments next to such a vertex can help. The segment that
    replaces two is a detour if either was, else keeps the first one's kind."""
    vertex_ok = checker.segments_ok(pts, pts)
    vertex_ok[0] = vertex_ok[-1] = True
    if vertex_ok.all():
        return pts, kinds
    keep = np.flatnonzero(vertex_ok)
    new_kinds = []
    for a, b in pairwise(keep):
        ks = kinds[a:b]
        new_kinds.append(SegmentKind.DETOUR if (ks == SegmentKind.DETOUR).any() else ks[0])
    return pts[keep], np.asarray(new_kinds, dtype=np.int8)


def _mend_segment(checker: PathChecker, p: np.ndarray, q: np.ndarray, reach: float):
    """Interior vertices (M, 3) of an admissible replacement of p → q, or None."""
    options = [p[2]] if abs(p[2] - q[2]) <= 1e-9 else [p[2], q[2]]
    for z in options:
        route = level_route(checker, p, q, z, reach)
        if route is None:
            continue
        poly = np.vstack([p, route, q])  # vertical moves at the ends when z differs
        if checker.polyline_ok(poly):
            return np.vstack([route[0:1] if abs(p[2] - z) > 1e-9 else np.zeros((0, 3)),
                              route[1:-1],
                              route[-1:] if abs(q[2] - z) > 1e-9 else np.zeros((0, 3))])
    return _climb_over(checker, p, q)


def _climb_over(checker: PathChecker, p: np.ndarray, q: np.ndarray):
    """p → p↑ → q↑ → q over the obstacles near the segment (their top + clearance + `MARGIN`),
    when that stays under the ceiling and keeps every rule; failing that, a level route at that
    level, or at the ceiling, round the no-fly zones and what still stands that high (a
    transition that crosses a zone's corner inside a tree's crown climbs over the crown and
    goes round the zone up there), stepping aside first when p's own column is not clear;
    interior (M, 3) or None."""
    scene = checker.scene
    if len(scene) == 0:
        return None
    near = scene.near(p, q, checker.clearance + MARGIN)
    if not near:
        return None
    top = max(float(scene.obstacles[i].bounds()[5]) for i in near)
    z = max(top + checker.clearance + MARGIN, p[2], q[2])
    if z <= checker.z_max:
        mid = np.array([[p[0], p[1], z], [q[0], q[1], z]])
        if checker.polyline_ok(np.vstack([p, mid, q])):
            return mid
    reach = float(np.linalg.norm(q - p)) + 10 * checker.clearance + 10.0
    for level in sorted({min(z, checker.z_max), checker.z_max}):
        if level < max(p[2], q[2]) - 1e-9:
            continue
        for a in climb_points(checker, p, level):
            route = level_route(checker, a[-1], q, level, reach)
            if route is None:
                continue
            mid = np.vstack([a, route[1:]])  # ends above q: a vertical move there
            if checker.polyline_ok(np.vstack([p, mid, q])):
                return mid
    return None


#: Where `_climb_points` looks for a clear column beside p: directions and distances
#: (× (clearance + 1 m)).
_CLIMB_DIRECTIONS = 12
_CLIMB_STEPS = (1.0, 2.0, 4.0)


def climb_points(checker: PathChecker, p: np.ndarray, z: float, tries: int = 3) -> list:
    """How to climb from p to the level ``z``: straight up ((p↑) alone), else, when p's column
    meets an obstacle (a path vertex under a tree's crown bulge), a level step aside to the
    nearest clear column first ((p′, p′↑)); up to ``tries`` ways, all checked at once."""
    up = np.array([[p[0], p[1], z]])
    if checker.polyline_ok(np.vstack([p, up])):
        return [up]
    ang = np.linspace(0.0, 2 * np.pi, _CLIMB_DIRECTIONS, endpoint=False)
    d = np.outer(_CLIMB_STEPS, np.ones_like(ang)).ravel() * (checker.clearance + 1.0)
    a = np.tile(ang, len(_CLIMB_STEPS))
    side = np.column_stack([p[0] + d * np.cos(a), p[1] + d * np.sin(a), np.full(len(a), p[2])])
    top = side.copy()
    top[:, 2] = z
    ok = checker.segments_ok(np.repeat(p[None], len(side), 0), side) & checker.segments_ok(side, top)
    return [np.vstack([side[k], top[k]]) for k in np.flatnonzero(ok)[:tries]]
