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

Joining a run to the path. A virtual A (A″) — one cell before (after) a run that starts (ends)
its sweep line — may stand inside an obstacle beyond the line's end; every shape is therefore
also tried without it (``Bypass.use_a`` / ``use_a2`` False: the leg goes straight from the vertex
before to S, or from the last S to the vertex after; at the path's very start or end the path
simply starts or ends at the bypass). When a run ending at a virtual A″ is followed at once by a
run starting at a virtual A (``chained``), the second run checks the leg between them from the
first one's actual last point, and `splice` writes one segment kind for it.

Level routes (`level_route`, used by ``route-2d`` and by `eaoa.planners.mend.mend`) go round the
top view of each obstacle's part within the flight level ± clearance (`level_footprint`: a
tree's trunk only when the crown is above, a signboard's board only when its posts are below),
inflated by clearance + `MARGIN` with coarse outlines that contain the exact ones; an outline
holding an end point of the route (which is clear in 3-D) is shrunk to leave it outside, and
obstacles the route then passes too close to are added, up to 8 rounds.
"""

from __future__ import annotations

import itertools
import logging
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import Polygon

from eaoa.errors import InfeasibleError
from eaoa.path import Path, SegmentKind
from eaoa.planners.runs import Run
from eaoa.planners.types import BypassShape, Target
from eaoa.rules import PathChecker
from eaoa.scene.common import BandFootprint, conforms
from eaoa.scene.index import Scene
from eaoa.scene.solids import Box, Cylinder, Plate, Tree, circle_polygon
from eaoa.topview.router import NoFlyRouter

__all__ = [
    "Bypass",
    "PathChecker",  # re-exported: it lives in eaoa.rules
    "Target",
    "anchor_options",
    "bypass_run",
    "first_candidate",
    "level_route",
    "route_2d",
    "splice",
]

log = logging.getLogger(__name__)

#: Extra distance kept beyond the clearance by held detours and 2-D routes. [m]
MARGIN = 0.05

#: Vertices of the circles of `level_route`'s second try round an end point just beyond the
#: clearance (their bulge, 0.03 % of the radius, stays under a millimetre).
_FINE = 128

@dataclass(frozen=True, eq=False)
class Bypass:
    """The waypoints (M, 3) that replace a run's blocked cell centres between A and A″."""

    run: Run
    shape: BypassShape
    target: Target | None
    points: np.ndarray
    use_a: bool = True  #: a virtual A is flown through (False: the leg goes straight to S)
    use_a2: bool = True  #: a virtual A″ is flown through (False: straight on from the last S)
    #: flown as a transit leg (SPEC §14): the only way past leaves the area plus half a cell
    transit: bool = False

    @property
    def uncovered(self) -> bool:
        """Whether the run's cells are left uncovered (``ceiling``, ``none``)."""
        return not self.shape.covers

    def polyline(self, altitude: float, before=None, after=None) -> np.ndarray:
        """What the UAV flies (K, 3) [m]: ``before`` (when given), A (when flown), the bypass's
        points, A″ (when flown), ``after`` (when given); A and A″ at ``altitude``."""
        run = self.run
        mid = np.reshape(self.points, (-1, 3))
        ends = (before is not None) + self.use_a + self.use_a2 + (after is not None)
        out = np.empty((len(mid) + ends, 3))
        i = 0
        if before is not None:
            out[i] = before
            i += 1
        if self.use_a:
            out[i, :2], out[i, 2] = run.a, altitude
            i += 1
        out[i: i + len(mid)] = mid
        i += len(mid)
        if self.use_a2:
            out[i, :2], out[i, 2] = run.a2, altitude
            i += 1
        if after is not None:
            out[i] = after
        return out


def _extent(run: Run, scene: Scene, indices: Sequence[int]) -> tuple[float, float] | None:
    """Along-track extent (t_min, t_max) from A of the given obstacles [m]."""
    if not indices:
        return None
    ext = np.array([scene.obstacles[i].along_extent(run.u, run.a) for i in indices])
    return float(ext[:, 0].min()), float(ext[:, 1].max())


def _shapes(run: Run, target: Target, extent: tuple[float, float] | None, c: float):
    """Candidate interiors (shape, (M, 3)) for a target, in order of preference."""
    l, n, t_end = run.cell_length, run.n, run.t_end
    s, z = target.s, target.z

    def pts(ts):  # the points at each t, at height z
        out = np.empty((len(ts), 3))
        out[:, :2] = run.point(ts, s)
        out[:, 2] = z
        return out

    yield BypassShape.DIRECT, pts([l] if n == 1 else [l, n * l])
    if extent is not None:
        t_in = float(np.clip(extent[0] - c - MARGIN, 0.0, l))
        t_out = float(np.clip(extent[1] + c + MARGIN, n * l, t_end))
        yield BypassShape.HELD, pts([t_in, t_out])
    yield BypassShape.BOXED, pts([0.0, t_end])


def anchor_options(run: Run) -> list[tuple[bool, bool]]:
    """(use_a, use_a2) in order of preference: a virtual A/A″ may be skipped (it can stand in
    an obstacle beyond the line's end); the leg then goes from ``before`` / to ``after``, or
    the path starts / ends at the bypass."""
    heads = [True] + ([False] if run.a_virtual else [])  # no `before`: the path starts at S
    tails = [True] + ([False] if run.a2_virtual else [])  # no `after`: chained, or ends at S
    return [(h, t) for h in heads for t in tails]


def first_candidate(
    run: Run,
    target: Target,
    checker: PathChecker,
    altitude: float,
    obstacles_in_way: Sequence[int],
    before: np.ndarray | None = None,
    after: np.ndarray | None = None,
) -> tuple[Bypass, np.ndarray]:
    """The first shape `bypass_run` would try for ``target`` (with both anchors), and the
    polyline (M, 3) to check for it — so many runs can be checked in one query."""
    extent = _extent(run, checker.scene, obstacles_in_way)
    shape, interior = next(_shapes(run, target, extent, checker.clearance))
    bp = Bypass(run, shape, target, interior)
    return bp, bp.polyline(altitude, before, after)


#: How many of a run's candidates `bypass_run` checks one by one before the rest in one query.
_ONE_BY_ONE = 2


def bypass_run(
    run: Run,
    targets: Iterable[Target],
    checker: PathChecker,
    altitude: float,
    obstacles_in_way: Sequence[int],
    before: np.ndarray | None = None,
    after: np.ndarray | None = None,
    chained: bool = False,
    *,
    known: tuple[np.ndarray, np.ndarray] | None = None,
) -> Bypass | None:
    """The first admissible shape of the first admissible target, or None.

    ``before``/``after`` are the path vertices just before a virtual A and after a virtual A″
    (the legs to them are checked too). ``chained``: the vertex after a virtual A″ starts the
    next run, which checks the leg from this bypass's last point itself. ``known``: a polyline
    already checked and its per-segment answers (a segment's answer is its own, whichever query
    asks it): the candidate that is that polyline is not asked again.

    When no shape passes, one whose only failing segments are those legs — from ``before`` to
    A (or S) and from A″ (or the last S) to ``after``, blocked by an obstacle the run does not
    pass, as the phase-1 transition beside them is — is taken if each such leg has a route
    round the obstacles at the altitude of one of its ends (`_leg_mendable`), which `mend` (SPEC
    §6) then flies. Before, every shape failed on a leg no bypass could change, and the run fell
    to the 2-D route round its obstacles, passing its cells unseen (the wide run's gen-0010:
    over the box at 14.1 m fits; the transition beyond the run crosses a palm's crown).
    """
    extent = _extent(run, checker.scene, obstacles_in_way)
    options = anchor_options(run)
    lazy = ((bp, bp.polyline(altitude, before, after))
            for target in targets
            for shape, interior in _shapes(run, target, extent, checker.clearance)
            for bp in (Bypass(run, shape, target, interior, use_a=a, use_a2=a2)
                       for a, a2 in options))
    # the first candidates one by one (one of the first two nearly always fits, and the others
    # are not even built: on the 2 km bench square, 144 of the 148 runs whose first choice
    # fails take the second), then the others in one query; a segment's answer is its own,
    # whichever query asks it
    cands, oks = [], []
    for bp, poly in itertools.islice(lazy, _ONE_BY_ONE):
        if known is not None and np.array_equal(poly, known[0]):
            ok = known[1]
        else:
            ok = checker.segments_ok(poly[:-1], poly[1:])
        if ok.all():
            return bp
        cands.append((bp, poly))
        oks.append(ok)
    if not cands:
        return None
    rest = list(lazy)
    for (bp, _), ok in zip(rest, segments_ok_each(checker, [poly for _, poly in rest]),
                           strict=True):
        if ok.all():
            return bp
        oks.append(ok)
    cands += rest
    if before is None and after is None:
        return None
    mendable: dict[tuple[float, ...], bool] = {}
    for (bp, poly), ok in zip(cands, oks, strict=True):
        legs = np.zeros(len(ok), dtype=bool)  # the legs to `before` and `after`
        legs[0] |= before is not None
        legs[-1] |= after is not None
        if not ok[~legs].all():
            continue
        bad = np.flatnonzero(~ok)
        for i in bad:
            key = (*poly[i], *poly[i + 1])
            if key not in mendable:
                mendable[key] = _leg_mendable(checker, poly[i], poly[i + 1])
        if all(mendable[(*poly[i], *poly[i + 1])] for i in bad):
            return bp
    return None


def segments_ok_each(checker: PathChecker, polys: Sequence[np.ndarray]) -> list[np.ndarray]:
    """`PathChecker.segments_ok` of each polyline (N_k, 3), all in one query over their
    distinct segments (candidates share their legs to A and from A″)."""
    if not polys:
        return []
    seg = np.vstack([np.hstack([p[:-1], p[1:]]) for p in polys])
    uniq, inv = np.unique(seg, axis=0, return_inverse=True)
    ok = checker.segments_ok(uniq[:, :3], uniq[:, 3:])[inv.reshape(-1)]
    return np.split(ok, np.cumsum([len(p) - 1 for p in polys])[:-1])


def _leg_mendable(checker: PathChecker, p: np.ndarray, q: np.ndarray) -> bool:
    """Whether the leg p → q (3,) has a level route round the obstacles and no-fly zones at the
    altitude of p or of q (a vertical move at the other end) that keeps every rule: the first
    replacement `eaoa.planners.mend.mend` tries."""
    reach = float(np.linalg.norm(q - p)) + 10 * checker.clearance + 10.0
    for z in dict.fromkeys((float(p[2]), float(q[2]))):
        route = level_route(checker, p, q, z, reach)
        if route is not None and checker.polyline_ok(np.vstack([p, route, q])):
            return True
    return False


def _level_obstacles(scene: Scene, idx, altitude: float, c: float) -> list[int]:
    """Those of ``idx`` whose height range meets the layer ``altitude`` ± (c + MARGIN): the only
    ones a level route at that altitude must go round."""
    out = []
    for i in idx:
        b = scene.obstacles[i].bounds()
        if b[2] <= altitude + c + MARGIN and b[5] >= altitude - c - MARGIN:
            out.append(i)
    return out


def level_footprint(ob, altitude: float, c: float, grow: float | None = None, n: int = 12):
    """The top view of the part of ``ob`` within ``altitude`` ± c, inflated by c + `MARGIN`: what
    a level flight at ``altitude`` must stay out of (tighter than the whole footprint for a
    tree's crown above or a signboard's posts below the flight). ``grow`` overrides the
    inflation (the height band stays ± c + `MARGIN`). [m]

    Outlines are kept coarse (``n``-gons circumscribing the circles, 12 by default, mitred
    offsets of polygons, both containing the exact inflated outline) so the visibility graph of
    a route stays small.
    """
    lo, hi = altitude - c - MARGIN, altitude + c + MARGIN
    grow = c + MARGIN if grow is None else float(grow)

    def disk(x, y, r):
        return circle_polygon(x, y, r + grow, n=n)

    def offset(poly):
        return poly.buffer(grow, join_style="mitre", mitre_limit=2.0) if grow > 0 else poly

    if isinstance(ob, Tree):
        parts = []
        if ob.trunk_radius > 0 and ob.crown_base > 0 and lo <= ob.crown_base:
            parts.append(disk(ob.x, ob.y, ob.trunk_radius))
        half = 0.5 * (ob.top - ob.crown_base)
        if ob.crown_radius > 0 and half > 0 and lo <= ob.top and hi >= ob.crown_base:
            zc = ob.crown_base + half
            zz = min(max(zc, lo), hi)
            parts.append(disk(ob.x, ob.y,
                              ob.crown_radius * np.sqrt(max(0.0, 1.0 - ((zz - zc) / half) ** 2))))
        return shapely.union_all(parts) if parts else Polygon()
    if isinstance(ob, Plate):
        parts = []
        if ob.bottom <= hi and ob.top >= lo:
            parts.append(offset(Polygon(ob._board_xy())))
        if lo <= ob.bottom:
            parts += [disk(x, y, ob.post_radius) for x, y in ob._post_xy()]
        return shapely.union_all(parts) if parts else Polygon()
    if isinstance(ob, Cylinder):
        return disk(ob.x, ob.y, ob.radius)
    if isinstance(ob, Box):
        return offset(ob._polygon)
    if conforms(ob, BandFootprint):  # raster blocks: only the cells that reach the band
        return ob.band_footprint(lo, hi, inflate=grow)
    return ob.footprint(inflate=grow)


def level_route(
    checker: PathChecker, p: np.ndarray, q: np.ndarray, altitude: float, reach: float,
    rounds: int = 8,
) -> np.ndarray | None:
    """A level polyline (M, 3) from xy ``p`` to xy ``q`` at ``altitude``, with both ends, round
    the footprints (inflated by clearance + `MARGIN`) of the obstacles that reach that altitude
    and the no-fly zones; None when there is none.

    Footprints holding an end point (an end point is known to be clear: the footprint of a
    tree's crown is wider than its trunk at that height) are shrunk to leave it just outside,
    2·`MARGIN` inside it, or left out when a corner of the shrunk outline still holds it;
    obstacles the route then passes too close to are added and the route computed again, up
    to ``rounds`` times. When nothing is left to add and an outline was shrunk (an end point
    less than `MARGIN` beyond the clearance, between an obstacle and a no-fly zone's corner or
    a second obstacle: a route along the shrunk outline, or from its nearest corner to the end
    point, passes under the clearance), the route is tried once more round those outlines
    drawn with fine circles (`_FINE`-gons) and offset with round joins to 2·m inside the end
    point, their corners m out, m a third of the end points' least 3-D distance beyond the
    clearance (0.5 mm to `MARGIN`): no corner holds the end point, and a route as far from the
    band's widest section as the end point is as clear as the end point (the solids are
    round about their axes or straight-sided).
    """
    scene = checker.scene
    p, q = np.asarray(p, dtype=float)[:2], np.asarray(q, dtype=float)[:2]
    idx = set(scene.near([*p, altitude], [*q, altitude], reach)) if len(scene) else set()
    c = checker.clearance
    idx = set(_level_obstacles(scene, idx, altitude, c))
    ends = shapely.points([p, q])
    shrunk = tight = False
    slack = 0.0  # the end points' least 3-D distance beyond the clearance [m]
    for _ in range(rounds):
        zones, margin, shrunk_now = _level_zones(scene, idx, altitude, c, ends, tight, slack)
        shrunk = shrunk or shrunk_now
        if checker.router.blocked is not None:
            zones.append(checker.router.blocked)
        keep_in = checker.router.keep_in
        try:
            xy = (NoFlyRouter(zones, margin=margin, keep_in=keep_in).route(p, q)
                  if zones or keep_in is not None else np.vstack([p, q]))
        except InfeasibleError:
            return None
        poly = np.column_stack([xy, np.full(len(xy), altitude)])
        if checker.polyline_ok(poly):
            return poly
        bad = ~checker.segments_ok(poly[:-1], poly[1:])
        extra = set()
        for k in np.flatnonzero(bad):
            extra |= set(scene.near(poly[k], poly[k + 1], c)) if len(scene) else set()
        extra = set(_level_obstacles(scene, extra, altitude, c)) - idx
        if not extra:
            if not shrunk or tight:
                return None
            tight = True
            slack = float(scene.point_clearance([[*p, altitude], [*q, altitude]]).min()) - c
        idx |= extra
    return None


def _level_zones(scene, idx: set[int], altitude: float, c: float, ends, tight: bool,
                 slack: float) -> tuple[list, float, bool]:
    """One round of `level_route`: (the outlines to go round, the router's margin, whether
    an outline was shrunk) for the obstacles ``idx`` at ``altitude``, the end points ``ends``;
    ``tight``: the last round's fine outlines, ``slack`` the end points' least 3-D distance
    beyond the clearance ``c``."""
    zones, margin, shrunk = [], MARGIN, False
    for i in sorted(idx):
        ob = scene.obstacles[i]
        fp = level_footprint(ob, altitude, c)
        if fp.is_empty:
            continue
        if shapely.intersects(fp, ends).any():
            # an end point (clear in 3-D) stands in the coarse outline: go round the outline
            # shrunk to leave it just outside; the checks decide on the real clearance
            core = level_footprint(ob, altitude, c, grow=0.0)
            # an obstacle that only grazes the band (a crown's top at its edge) has no core
            d = 0.0 if core.is_empty else float(shapely.distance(core, ends).min())
            if d <= 2 * MARGIN:
                continue
            shrunk = True
            if tight:  # fine circles, round joins 2 m inside the end point, corners m out
                core = level_footprint(ob, altitude, c, grow=0.0, n=_FINE)
                d = float(shapely.distance(core, ends).min())
                m = min(MARGIN, max(slack / 3.0, 5e-4))
                fp = shapely.buffer(core, d - 2 * m, quad_segs=16)
                margin = min(margin, m)
            else:
                fp = level_footprint(ob, altitude, c, grow=d - 2 * MARGIN)
                if shapely.intersects(fp, ends).any():
                    continue
        zones.append(fp)
    return zones, margin, shrunk


def route_2d(
    run: Run,
    checker: PathChecker,
    altitude: float,
    before: np.ndarray | None = None,
    after: np.ndarray | None = None,
    chained: bool = False,
) -> Bypass | None:
    """The 2-D detour: the shortest route at ``altitude`` round the footprints of the obstacles
    that reach that altitude (inflated by the clearance and `MARGIN`) and the no-fly zones, from
    A to A″ — or from the vertex before a virtual A / to the vertex after a virtual A″, when the
    virtual point itself is not reachable."""
    reach = run.t_end + 4.0 * run.cell_length
    a3 = np.array([*run.a, altitude])
    a23 = np.array([*run.a2, altitude])
    level = lambda v: abs(float(v[2]) - altitude) <= 1e-9  # noqa: E731
    starts = [(True, a3)] + ([(False, before)] if run.a_virtual and before is not None else [])
    ends = [(True, a23)] + ([(False, after)] if run.a2_virtual and after is not None else [])
    for use_a, p in starts:
        for use_a2, q in ends:
            poly = level_route(checker, p, q, altitude, reach)
            if poly is None:
                continue
            # from / to a vertex off the flight level (a previous bypass's end): a vertical
            # move at its xy joins the level route
            keep_first = not use_a and not level(p)
            keep_last = not use_a2 and not level(q)
            interior = poly[(0 if keep_first else 1): (len(poly) if keep_last else -1)]
            bp = Bypass(run, BypassShape.ROUTE_2D, None, interior, use_a=use_a, use_a2=use_a2)
            if checker.polyline_ok(bp.polyline(altitude, before, after)):
                return bp
    return None


def run_vertices(run: Run, cell_vertex: np.ndarray, n_points: int) -> tuple[int, int]:
    """Path-vertex indices (i0, i1): the splice keeps points[..i0] and points[i1..]."""
    i0 = int(cell_vertex[run.first - 1]) if not run.a_virtual else int(cell_vertex[run.first]) - 1
    i1 = int(cell_vertex[run.last + 1]) if not run.a2_virtual else int(cell_vertex[run.last]) + 1
    return i0, min(i1, n_points)


def splice(path: Path, cell_vertex: np.ndarray, bypasses: Sequence[Bypass], altitude: float) -> Path:
    """The phase-1 path with each run's blocked cell centres replaced by its bypass.

    A bypass's segments are ``DETOUR``; the legs to a virtual A or from a virtual A″ keep the
    kind of the phase-1 segment they replace; a ``transit`` bypass's are all ``TRANSIT``.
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
        if run.a_virtual and bp.use_a:
            new.append([*run.a, altitude])
            new_kinds.append(kinds[i0] if 0 <= i0 < len(kinds) else int(SegmentKind.TRANSITION))
        for p in bp.points:
            new.append(p)
            new_kinds.append(int(SegmentKind.DETOUR))
        if run.a2_virtual and bp.use_a2:
            new.append([*run.a2, altitude])
            new_kinds.append(int(SegmentKind.DETOUR))
        # the segment into points[i1]
        if i1 < len(pts):
            if run.a2_virtual and bp.use_a2:
                new_kinds.append(kinds[i1 - 1] if i1 - 1 < len(kinds) else int(SegmentKind.TRANSITION))
            else:
                new_kinds.append(int(SegmentKind.DETOUR))
        if bp.transit:  # its legs may leave the fence: all of them are transit legs
            new_kinds = [int(SegmentKind.TRANSIT)] * len(new_kinds)
        if (i0 < 0 or i0 < pos) and new_kinds:
            # the path starts at the bypass, or the previous bypass (ending at a virtual A″ just
            # before this run) already gave the kind of the segment that leads into it
            new_kinds = new_kinds[1:]
        elif i0 < pos and not new and i1 >= len(pts) and out_kinds and len(out_kinds[-1]):
            # the path ends with the previous bypass: nothing follows its last point
            out_kinds[-1] = out_kinds[-1][:-1]
        if new:
            out_pts.append(np.asarray(new, dtype=float).reshape(-1, 3))
        out_kinds.append(np.asarray(new_kinds, dtype=np.int8))
        pos = i1
    out_pts.append(pts[pos:])
    out_kinds.append(kinds[pos:])
    return Path(np.vstack(out_pts), np.concatenate(out_kinds).astype(np.int8))
