"""An independent check of SPEC §8's invariants on any planned path.

It uses none of the planner's machinery (no `Scene` index, no `PathChecker`, no no-fly router,
nothing of phase 1: the fence's half width comes from the scenario's cell, `eaoa.topview.cell`),
only each obstacle solid's own exact functions and shapely, so that it can judge the planners:

1. collision-free — every segment's distance to every obstacle solid by brute force over ALL
   obstacles with the solid's own ``segment_distance``, and a dense-sampling cross-check (points
   every `SAMPLE_STEP` along each segment: ``distance`` ≥ clearance − tol and never ``contains``).
   A segment (or sample) whose axis-aligned box lies farther than the clearance from the solid's
   ``bounds`` is certified by that gap alone — it is a lower bound of the true distance, since the
   segment lies inside its box and the solid inside its bounds — and only the others are measured;
2. never inside a no-fly zone — each segment's 2-D line must not meet a zone's interior
   (``relate_pattern(line, zone, 'T********')``);
3. altitude within [frame.h_min, uav.max_altitude];
4. the fence (SPEC §14) — no segment but the whole flight's legs (take-off, transit, return,
   landing) leaves the area plus half a cell, h = ½·√(W² + L²) of the scenario's grid cell
   (`eaoa.topview.fence`): each segment must be covered by area ⊕ disc(h) (drawn finely, with
   the tolerance; a coverage path without kinds is checked on every segment);

plus: at least one point (a single waypoint — a hover over the one cell a method keeps — is
checked as a segment of length 0), all finite, kinds aligned and valid. The batch runs it on every plan
(`eaoa.batch`) and the tests on every method's output.

Over real ground (``terrain:``, `eaoa.terrain.ground`) the path is in the ground-following frame
(z = height above the ground below), so (3) is the band above the ground and (1) holds with the
scenario's clearance, which the loader set to the asked clearance / σ(s_max) so that the
Euclidean clearance over the real ground follows; `eaoa.terrain.ground.check_over_ground` checks
the lifted path in absolute 3-D without the frame.

`check_flight` checks a whole flight (SPEC §14: home → take-off → transit → coverage → return →
landing) the same way; only its two ends, home on the ground, may stand below ``frame.h_min``,
and its first and last segments must be the vertical take-off and landing at home.
"""

from __future__ import annotations

import numpy as np
import shapely

from eaoa.path import Path, SegmentKind
from eaoa.scenario.types import Scenario
from eaoa.topview.cell import scenario_fence_half_width
from eaoa.topview.fence import fence_polygon

__all__ = ["LEG_KINDS", "SAMPLE_STEP", "check_flight", "check_plan"]

SAMPLE_STEP = 0.1  #: spacing of the dense-sampling cross-check [m]


def _points_of(path) -> np.ndarray:
    pts = path.points if isinstance(path, Path) else path
    return np.asarray(pts, dtype=float).reshape(-1, 3)


def _samples(p0: np.ndarray, p1: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Points every ≤ `SAMPLE_STEP` along each segment, both ends included, and their segment."""
    seg = np.linalg.norm(p1 - p0, axis=1)
    counts = np.maximum(np.ceil(seg / SAMPLE_STEP).astype(int), 1)
    idx = np.repeat(np.arange(len(seg)), counts + 1)
    starts = np.concatenate([[0], np.cumsum(counts + 1)[:-1]])
    frac = (np.arange(len(idx)) - np.repeat(starts, counts + 1)) / np.repeat(counts, counts + 1)
    return p0[idx] + frac[:, None] * (p1 - p0)[idx], idx


def _box_gap(lo: np.ndarray, hi: np.ndarray, bounds) -> np.ndarray:
    """Distance between the boxes [lo, hi] (N, 3) and one solid's ``bounds`` box: a lower bound
    of the distance between anything inside them [m]."""
    b = np.asarray(bounds, dtype=float)
    gap = np.maximum(np.maximum(b[:3] - hi, lo - b[3:]), 0.0)
    return np.sqrt((gap * gap).sum(axis=1))


def check_plan(scenario: Scenario, path, *, tol: float = 1e-6, ground_ends: bool = False,
               fence: bool | None = None) -> list[str]:
    """Every violation of SPEC §8.1–8.3 and of the fence (§14) by ``path`` (a `Path` or an
    (N, 3) array [m]); [] = ok.

    ``tol`` [m] absorbs rounding (a path written with 1e-9 m digits still passes).
    ``ground_ends``: the first and last points may stand on the ground (z = 0) below
    ``frame.h_min`` (a whole flight's home). ``fence``: check the fence (4); by default on a
    `Path` (its whole-flight legs exempt by their kinds) and on a bare (N, 3) array that is a
    coverage path, but not on a bare array with ``ground_ends`` (a whole flight given as points:
    its legs to and from home cannot be told from the coverage part).
    """
    if fence is None:
        fence = isinstance(path, Path) or not ground_ends
    problems: list[str] = []
    pts = _points_of(path)
    if len(pts) == 0:
        return ["path has no point"]
    if not np.all(np.isfinite(pts)):
        return ["path has non-finite coordinates"]
    if isinstance(path, Path):
        kinds = np.asarray(path.kinds)
        valid = {int(k) for k in SegmentKind}
        if len(kinds) != len(pts) - 1:
            problems.append(f"{len(kinds)} kinds for {len(pts)} points")
        elif not set(kinds.tolist()) <= valid:
            problems.append(f"unknown segment kinds {sorted(set(kinds.tolist()) - valid)}")
    uav = scenario.uav
    c = float(uav.clearance)
    z_lo, z_hi = float(scenario.frame.h_min), float(uav.max_altitude)
    z = pts[:, 2]
    lo = np.full(len(z), z_lo)
    if ground_ends:
        lo[[0, -1]] = min(z_lo, 0.0)
    low = np.flatnonzero((z < lo - tol) | (z > z_hi + tol))
    for i in low[:5]:
        problems.append(f"point {i} at altitude {z[i]:.4f} m outside [{float(lo[i])}, {z_hi}]")
    # a single waypoint (a hover over the one cell a method keeps) is checked as a segment of
    # length 0: its point must keep every rule
    p0, p1 = (pts[:-1], pts[1:]) if len(pts) > 1 else (pts, pts)
    # (1) brute force over every obstacle with its own exact segment distance (a segment the
    # bounds' gap already puts beyond the clearance is not measured: the gap is a lower bound)
    lo_s, hi_s = np.minimum(p0, p1), np.maximum(p0, p1)
    near = c + 1.0  # measured exactly below this gap [m]
    for ob in scenario.obstacles:
        name = f"{ob.kind} {ob.name!r}"
        sel = np.flatnonzero(_box_gap(lo_s, hi_s, ob.bounds()) < near)
        if not len(sel):
            continue
        d = np.asarray(ob.segment_distance(p0[sel], p1[sel]), dtype=float)
        bad = sel[np.flatnonzero(~(d >= c - tol))]
        d_of = dict(zip(sel.tolist(), d.tolist(), strict=True))
        for i in bad[:3]:
            problems.append(
                f"segment {i} {p0[i].round(3).tolist()}→{p1[i].round(3).tolist()} is "
                f"{d_of[int(i)]:.4f} m from {name} (clearance {c})"
            )
    # (1') dense sampling: distance and containment at points every SAMPLE_STEP
    if scenario.obstacles:
        samples, idx = _samples(p0, p1)
        for ob in scenario.obstacles:
            name = f"{ob.kind} {ob.name!r}"
            sel = np.flatnonzero(_box_gap(samples, samples, ob.bounds()) < near)
            if not len(sel):
                continue
            pts_ = samples[sel]
            d = np.asarray(ob.distance(pts_), dtype=float)
            inside = np.asarray(ob.contains(pts_), dtype=bool)
            bad = np.flatnonzero(~(d >= c - tol) | inside)
            if len(bad):
                k = bad[0]
                problems.append(
                    f"sample {pts_[k].round(3).tolist()} of segment {idx[sel[k]]} is {d[k]:.4f} m "
                    f"from {name}{' (inside)' if inside[k] else ''}"
                )
    # (2) no-fly zones: the 2-D line must not meet a zone's interior
    if scenario.no_fly_zones:
        a, b = p0[:, :2], p1[:, :2]
        still = np.all(np.abs(a - b) <= 1e-12, axis=1)
        geoms = np.where(still, shapely.points(a), shapely.linestrings(np.stack([a, b], axis=1)))
        for zi, zone in enumerate(scenario.no_fly_zones):
            hit = np.flatnonzero(shapely.relate_pattern(geoms, zone, "T********"))
            for i in hit:
                problems.append(f"segment {i} {a[i].round(3).tolist()}→{b[i].round(3).tolist()} "
                                f"enters no-fly zone {zi}")
    if fence:
        problems += _fence_problems(scenario, pts, path.kinds if isinstance(path, Path) else None, tol)
    return problems


#: The whole flight's legs: the only segments allowed to leave the fence (SPEC §14).
LEG_KINDS = frozenset(int(k) for k in (SegmentKind.TAKEOFF, SegmentKind.TRANSIT,
                                        SegmentKind.RETURN, SegmentKind.LANDING))


def _fence_problems(scenario: Scenario, pts: np.ndarray, kinds, tol: float) -> list[str]:
    """The segments (not legs) that leave the area plus half a cell (module doc, 4)."""
    half = scenario_fence_half_width(scenario)
    area = scenario.area
    region = fence_polygon(area, half, tol)
    shapely.prepare(region)
    a, b = pts[:-1, :2], pts[1:, :2]
    test = np.ones(len(a), dtype=bool)
    if kinds is not None and len(kinds) == len(a):
        test = ~np.isin(np.asarray(kinds), list(LEG_KINDS))
    idx = np.flatnonzero(test)
    if len(idx) == 0:
        return []
    still = np.all(np.abs(a[idx] - b[idx]) <= 1e-12, axis=1)
    geoms = np.where(still, shapely.points(a[idx]),
                     shapely.linestrings(np.stack([a[idx], b[idx]], axis=1)))
    out = []
    for i in idx[~shapely.covers(region, geoms)][:5]:
        t = np.linspace(0.0, 1.0, 65)[:, None]
        d = float(shapely.distance(area, shapely.points(a[i] + t * (b[i] - a[i]))).max())
        out.append(f"segment {i} {a[i].round(3).tolist()}→{b[i].round(3).tolist()} leaves the "
                   f"area plus half a cell ({half:.2f} m) by {max(d - half, 0.0):.2f} m")
    return out


def check_flight(scenario: Scenario, path: Path, home=None, *, tol: float = 1e-6) -> list[str]:
    """Every violation of SPEC §8.1–8.3 and §14 by a whole flight ``path``; [] = ok.

    Besides `check_plan` on every segment: the flight starts and ends at the same point on the
    ground (z = 0), at ``home`` (x, y) [m] when given; its first segment is a vertical
    ``TAKEOFF``, its last a vertical ``LANDING``, and those kinds appear nowhere else.
    """
    pts = _points_of(path)
    if len(pts) < 4:
        return [f"flight has {len(pts)} point(s), needs at least 4 (take-off, leg, landing)"]
    problems = []
    kinds = np.asarray(path.kinds)
    up, down = int(SegmentKind.TAKEOFF), int(SegmentKind.LANDING)
    if len(kinds) == len(pts) - 1:
        if kinds[0] != up or kinds[-1] != down:
            problems.append(f"flight starts with kind {kinds[0]} and ends with {kinds[-1]}, "
                            "not TAKEOFF … LANDING")
        if (kinds[1:] == up).any() or (kinds[:-1] == down).any():
            problems.append("TAKEOFF or LANDING segments inside the flight")
    for name, (a, b) in {"take-off": (pts[0], pts[1]), "landing": (pts[-2], pts[-1])}.items():
        if np.hypot(*(b - a)[:2]) > tol:
            problems.append(f"the {name} {a.round(3).tolist()}→{b.round(3).tolist()} is not vertical")
    if abs(pts[0, 2]) > tol or abs(pts[-1, 2]) > tol:
        problems.append(f"flight ends at z {pts[0, 2]:.3f} / {pts[-1, 2]:.3f} m, not on the ground")
    if np.linalg.norm(pts[0] - pts[-1]) > tol:
        problems.append(f"flight lands at {pts[-1].round(3).tolist()}, took off at "
                        f"{pts[0].round(3).tolist()}")
    if home is not None and np.hypot(*(pts[0, :2] - np.asarray(home, dtype=float)[:2])) > tol:
        problems.append(f"flight takes off at {pts[0, :2].round(3).tolist()}, home is "
                        f"{np.asarray(home, dtype=float)[:2].round(3).tolist()}")
    return problems + check_plan(scenario, path, tol=tol, ground_ends=True)
