"""Splicing obstacle bypasses into the phase-1 path, and mending them (SPEC §6).

A method that bypasses blocked runs (`eaoa`, `eaoa-optimal`, `basic`, `flyover`) only says
*where* the UAV should be on the plane P: a lateral offset s and an altitude z (`Target`). This
module turns a target into waypoints and checks every new segment against the obstacle solids,
the no-fly zones and the altitude band, trying in turn:

1. ``direct`` — the paper's detour A → S → A″, S held across a run of several cells
   (A → S₁ → Sₙ → A″, S at the planes of the first and last blocked cells);
2. ``held`` — S held over the along-track extent of the obstacles in the way,
   A → S_entry → S_exit → A″, so the legs climb or slide in free air;
3. ``boxed`` — the move to S made at A itself and back at A″ (A → S(0) → S(t″) → A″).

The method gives its targets in order of preference; the first shape of the first target that
passes all checks is used. When none does, the planner falls back to the 2-D detour round the
obstacles' footprints (``route-2d``), then to leaving the run's cells uncovered; it never emits
a segment that fails the checks.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import Polygon

from eaoa.errors import InfeasibleError
from eaoa.path import Path, SegmentKind
from eaoa.planners.runs import Run
from eaoa.scene.index import Scene
from eaoa.topview.sweep import NoFlyRouter

__all__ = ["Bypass", "PathChecker", "Target", "bypass_run", "route_2d", "splice"]

log = logging.getLogger(__name__)

#: Extra distance kept beyond the clearance by held detours and 2-D routes. [m]
MARGIN = 0.05
#: Tolerance of the clearance checks. [m]
TOL = 1e-6


@dataclass(frozen=True)
class Target:
    """Where a method wants the UAV on P: lateral ``s`` (right of the track) and altitude ``z``."""

    label: str
    s: float  #: [m]
    z: float  #: [m]


@dataclass(frozen=True, eq=False)
class Bypass:
    """The waypoints (M, 3) that replace a run's blocked cell centres between A and A″."""

    run: Run
    shape: str  #: "direct", "held", "boxed", "route-2d" or "none"
    target: Target | None
    points: np.ndarray
    uncovered: bool = False


class PathChecker:
    """Checks polylines against SPEC §8: clearance from every solid, no-fly zones, altitude band."""

    def __init__(
        self,
        scene: Scene,
        no_fly_zones: Sequence[Polygon],
        clearance: float,
        z_min: float,
        z_max: float,
    ) -> None:
        self.scene = scene
        self.router = NoFlyRouter(no_fly_zones)
        self.clearance = float(clearance)
        self.z_min = float(z_min)
        self.z_max = float(z_max)

    def segments_ok(self, p0: np.ndarray, p1: np.ndarray) -> np.ndarray:
        """(K,) bool: each segment p0[i] → p1[i] (K, 3) keeps every rule."""
        p0 = np.atleast_2d(p0)
        p1 = np.atleast_2d(p1)
        ok = np.ones(len(p0), dtype=bool)
        if len(p0) == 0:
            return ok
        z = np.concatenate([p0[:, 2], p1[:, 2]])
        band = (z >= self.z_min - TOL) & (z <= self.z_max + TOL)
        ok &= band[: len(p0)] & band[len(p0):]
        if len(self.scene):
            d = self.scene.segment_clearance(p0, p1, max_distance=self.clearance)
            ok &= d >= self.clearance - TOL
        if self.router.active:
            ok &= ~self.router.enters(p0[:, :2], p1[:, :2])
        return ok

    def polyline_ok(self, pts: np.ndarray) -> bool:
        pts = np.asarray(pts, dtype=float)
        if len(pts) < 2:
            return True
        return bool(self.segments_ok(pts[:-1], pts[1:]).all())


def _extent(run: Run, scene: Scene, indices: Sequence[int]) -> tuple[float, float] | None:
    """Along-track extent (t_min, t_max) from A of the given obstacles [m]."""
    if not indices:
        return None
    ext = np.array([scene.obstacles[i].along_extent(run.u, run.a) for i in indices])
    return float(ext[:, 0].min()), float(ext[:, 1].max())


def _shapes(run: Run, target: Target, extent: tuple[float, float] | None, c: float):
    """Candidate interiors (label, (M, 3)) for a target, in order of preference."""
    l, n, t_end = run.cell_length, run.n, run.t_end
    s, z = target.s, target.z

    def pts(ts):
        return np.array([[*run.point(t, s), z] for t in ts])

    yield "direct", pts([l] if n == 1 else [l, n * l])
    if extent is not None:
        t_in = float(np.clip(extent[0] - c - MARGIN, 0.0, l))
        t_out = float(np.clip(extent[1] + c + MARGIN, n * l, t_end))
        yield "held", pts([t_in, t_out])
    yield "boxed", pts([0.0, t_end])


def bypass_run(
    run: Run,
    targets: Sequence[Target],
    checker: PathChecker,
    altitude: float,
    obstacles_in_way: Sequence[int],
    before: np.ndarray | None = None,
    after: np.ndarray | None = None,
) -> Bypass | None:
    """The first admissible shape of the first admissible target, or None.

    ``before``/``after`` are the path vertices just before a virtual A and after a virtual A″
    (the legs to them are checked too).
    """
    a3 = np.array([*run.a, altitude])
    a23 = np.array([*run.a2, altitude])
    extent = _extent(run, checker.scene, obstacles_in_way)
    head = [before] if (run.a_virtual and before is not None) else []
    tail = [after] if (run.a2_virtual and after is not None) else []
    for target in targets:
        for shape, interior in _shapes(run, target, extent, checker.clearance):
            poly = np.vstack([*head, a3, interior, a23, *tail])
            if checker.polyline_ok(poly):
                return Bypass(run, shape, target, interior)
    return None


def route_2d(
    run: Run,
    checker: PathChecker,
    altitude: float,
    before: np.ndarray | None = None,
    after: np.ndarray | None = None,
) -> Bypass | None:
    """The 2-D detour: the shortest route from A to A″ at ``altitude`` round the footprints of
    the obstacles near the run (inflated by the clearance and `MARGIN`) and the no-fly zones."""
    scene = checker.scene
    c = checker.clearance + MARGIN
    reach = run.t_end + 4.0 * run.cell_length
    near = scene.near([*run.a, altitude], [*run.a2, altitude], reach) if len(scene) else []
    zones = [ob_fp for i in near if not (ob_fp := scene.obstacles[i].footprint(inflate=c)).is_empty]
    if checker.router.active:
        zones.append(checker.router.blocked)
    if not zones:
        return None
    router = NoFlyRouter(zones, margin=MARGIN)
    try:
        xy = router.route(run.a, run.a2)
    except InfeasibleError:
        return None
    interior = np.column_stack([xy[1:-1], np.full(len(xy) - 2, altitude)])
    head = [before] if (run.a_virtual and before is not None) else []
    tail = [after] if (run.a2_virtual and after is not None) else []
    poly = np.vstack([*head, [*run.a, altitude], interior, [*run.a2, altitude], *tail])
    if not checker.polyline_ok(poly):
        return None
    return Bypass(run, "route-2d", None, interior)


def run_vertices(run: Run, cell_vertex: np.ndarray, n_points: int) -> tuple[int, int]:
    """Path-vertex indices (i0, i1): the splice keeps points[..i0] and points[i1..]."""
    i0 = int(cell_vertex[run.first - 1]) if not run.a_virtual else int(cell_vertex[run.first]) - 1
    i1 = int(cell_vertex[run.last + 1]) if not run.a2_virtual else int(cell_vertex[run.last]) + 1
    return i0, min(i1, n_points)


def splice(path: Path, cell_vertex: np.ndarray, bypasses: Sequence[Bypass], altitude: float) -> Path:
    """The phase-1 path with each run's blocked cell centres replaced by its bypass.

    A bypass's segments are ``DETOUR``; the legs to a virtual A or from a virtual A″ keep the
    kind of the phase-1 segment they replace.
    """
    pts, kinds = path.points, path.kinds
    out_pts: list[np.ndarray] = []
    out_kinds: list[np.ndarray] = []
    pos = 0  # next phase-1 vertex to copy
    for bp in sorted(bypasses, key=lambda b: b.run.first):
        run = bp.run
        i0, i1 = run_vertices(run, cell_vertex, len(pts))
        # phase-1 vertices up to i0 (inclusive), with their segments
        if i0 >= pos:
            out_pts.append(pts[pos: i0 + 1])
            out_kinds.append(kinds[pos: i0])
        new = []
        new_kinds = []
        if run.a_virtual:
            new.append([*run.a, altitude])
            new_kinds.append(kinds[i0] if 0 <= i0 < len(kinds) else int(SegmentKind.TRANSITION))
        for p in bp.points:
            new.append(p)
            new_kinds.append(int(SegmentKind.DETOUR))
        if run.a2_virtual:
            new.append([*run.a2, altitude])
            new_kinds.append(int(SegmentKind.DETOUR))
        # the segment into points[i1]
        if i1 < len(pts):
            if run.a2_virtual:
                new_kinds.append(kinds[i1 - 1] if i1 - 1 < len(kinds) else int(SegmentKind.TRANSITION))
            else:
                new_kinds.append(int(SegmentKind.DETOUR))
        if i0 < 0:  # the path starts at the virtual A: no segment leads into it
            new_kinds = new_kinds[1:]
        if new:
            out_pts.append(np.asarray(new, dtype=float).reshape(-1, 3))
        out_kinds.append(np.asarray(new_kinds, dtype=np.int8))
        pos = i1
    out_pts.append(pts[pos:])
    out_kinds.append(kinds[pos:])
    return Path(np.vstack(out_pts), np.concatenate(out_kinds).astype(np.int8))


def footprints_union(scene: Scene, indices: Sequence[int], inflate: float):
    """Union of the obstacles' footprints, each buffered by ``inflate`` [m]."""
    return shapely.union_all([scene.obstacles[i].footprint(inflate=inflate) for i in indices])
