"""Phase 1's way round the no-fly zones (SPEC §2, §14): `NoFlyRouter`.

A segment that would enter a no-fly zone (meet its interior) is replaced by the shortest path
round the zones: a visibility graph over the vertices of the zones buffered outwards by
`NFZ_MARGIN`, solved with `scipy.sparse.csgraph.dijkstra`. With a fence (``keep_in``, SPEC §14:
the coverage path never leaves the area plus half a cell, `eaoa.topview.fence`) the outside of
the fence is one more no-fly region: a transition across a concave field's bay goes round it
inside the fence (the graph gains the fence's reflex corners); only where no way exists inside
it (a zone cutting the field in two) is the transition flown outside, as a ``TRANSIT`` leg
(`NoFlyRouter.unfenced`). The planners' rule of SPEC §8 (`eaoa.rules`) routes with it too.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence

import numpy as np
import shapely
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra
from shapely.geometry import Polygon
from shapely.geometry.polygon import orient

from eaoa.errors import InfeasibleError

__all__ = ["DEEP_INSIDE", "NFZ_MARGIN", "NoFlyRouter"]

log = logging.getLogger(__name__)


#: Distance kept from the no-fly zones by routed transitions (the graph's vertex buffer). [m]
NFZ_MARGIN = 0.05


#: Depth [m] inside a no-fly zone past which a segment meets the zone's interior beyond any
#: rounding doubt (`NoFlyRouter.enters`: the zones shrunk by it are a quick, exact first test).
DEEP_INSIDE = 1e-6


class NoFlyRouter:
    """Straight-line tests against the no-fly zones and shortest routes round them.

    Parameters
    ----------
    no_fly_zones : polygons never to be entered (their interiors) [m]
    margin : outward buffer of the zones' vertices used as the graph's nodes [m]
    keep_in : the fence (SPEC §14) the routes stay in, or None
    turn_off : where a route must not turn (the obstacles' clearance footprints beside the
        zones, `turn_off_region`): graph nodes inside it are dropped and the corners of its
        outline, ``margin`` out, are added. The legs may still cross it (phase 2 bypasses the
        obstacles on them); only a turning point there could not be left in 3-D.
    """

    def __init__(self, no_fly_zones: Sequence[Polygon], margin: float = NFZ_MARGIN,
                 keep_in: Polygon | None = None, turn_off: Polygon | None = None) -> None:
        self.margin = float(margin)
        self.turn_off = None if turn_off is None or turn_off.is_empty else turn_off
        zones = [z for z in no_fly_zones if z is not None and not z.is_empty]
        self.blocked = shapely.union_all(zones) if zones else None
        self._deep = None  # the zones shrunk by DEEP_INSIDE (`enters`' quick test), lazily
        if self.blocked is not None:
            shapely.prepare(self.blocked)
        self.keep_in = None if keep_in is None or keep_in.is_empty else keep_in
        if self.keep_in is not None:
            shapely.prepare(self.keep_in)
        self._nodes: np.ndarray | None = None
        self._adj: np.ndarray | None = None
        self._cache: dict[tuple, np.ndarray] = {}
        self._free: NoFlyRouter | None = None

    @property
    def active(self) -> bool:
        return (self.blocked is not None and not self.blocked.is_empty) or self.keep_in is not None

    @property
    def unfenced(self) -> NoFlyRouter:
        """The same zones without the fence (the whole flight's transit legs may leave it)."""
        if self.keep_in is None:
            return self
        if self._free is None:
            self._free = NoFlyRouter([] if self.blocked is None else [self.blocked], self.margin,
                                     turn_off=self.turn_off)
        return self._free

    def leaves(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Whether each segment a[i] → b[i] leaves the fence ``keep_in``. (K,) bool"""
        a, b = _as_xy(a), _as_xy(b)
        if self.keep_in is None or len(a) == 0:
            return np.zeros(len(a), dtype=bool)
        return ~shapely.covers(self.keep_in, _segment_geoms(a, b))

    def enters(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Whether each segment a[i] → b[i] leaves the fence or meets a zone's interior. (K,) bool"""
        a, b = _as_xy(a), _as_xy(b)
        zones = self.blocked is not None and not self.blocked.is_empty
        if len(a) == 0 or (self.keep_in is None and not zones):
            return np.zeros(len(a), dtype=bool)
        geoms = _segment_geoms(a, b)  # built once for both tests
        out = (~shapely.covers(self.keep_in, geoms) if self.keep_in is not None
               else np.zeros(len(a), dtype=bool))
        if zones:
            # Meeting the interior is relate "T********" (slow: no prepared form). A segment
            # reaching DEEP_INSIDE into a zone meets it beyond doubt — first tried at three of
            # its points, then as a whole — and one that misses the zone never does: both are
            # prepared tests; relate decides only the segments grazing a zone's edge.
            if self._deep is None:
                self._deep = shapely.buffer(self.blocked, -DEEP_INSIDE, join_style="mitre",
                                            mitre_limit=2.0)
                shapely.prepare(self._deep)
            deep = np.zeros(len(a), dtype=bool)
            for f in (0.5, 0.25, 0.75):
                k = np.flatnonzero(~deep)
                p = a[k] + f * (b[k] - a[k])
                deep[k] = shapely.intersects_xy(self._deep, p[:, 0], p[:, 1])
            k = np.flatnonzero(~deep)
            deep[k] = shapely.intersects(self._deep, geoms[k])
            out |= deep
            near = np.flatnonzero(~deep)
            near = near[shapely.intersects(self.blocked, geoms[near])]
            if len(near):
                out[near] |= shapely.relate_pattern(geoms[near], self.blocked, "T********")
        return out

    def inside(self, pts: np.ndarray) -> np.ndarray:
        """Whether each point lies in a zone's interior. (K,) bool"""
        pts = np.atleast_2d(np.asarray(pts, dtype=float))
        if not self.active or len(pts) == 0:
            return np.zeros(len(pts), dtype=bool)
        out = np.zeros(len(pts), dtype=bool)
        if self.blocked is not None and not self.blocked.is_empty:
            out |= shapely.contains_properly(self.blocked, shapely.points(pts))
        if self.keep_in is not None:
            out |= ~shapely.covers(self.keep_in, shapely.points(pts))
        return out

    def _graph(self) -> tuple[np.ndarray, np.ndarray]:
        if self._nodes is None:
            rings = []
            if self.blocked is not None and not self.blocked.is_empty:
                grown = shapely.buffer(self.blocked, self.margin, join_style="mitre", mitre_limit=2.0)
                rings += [shapely.get_exterior_ring(g) for g in shapely.get_parts(grown)]
                for g in shapely.get_parts(grown):
                    rings.extend(shapely.get_interior_ring(g, i) for i in range(shapely.get_num_interior_rings(g)))
            parts = [shapely.get_coordinates(r)[:-1] for r in rings if r is not None and not r.is_empty]
            if self.keep_in is not None:  # the fence's reflex corners, pulled inwards by the margin
                parts += _fence_nodes(self.keep_in, self.margin)
            if self.turn_off is not None:  # round the obstacles beside the zones, not in them
                ring = shapely.buffer(self.turn_off, self.margin, join_style="mitre", mitre_limit=2.0)
                parts += [shapely.get_coordinates(shapely.get_exterior_ring(g))[:-1]
                          for g in shapely.get_parts(ring)]
            if not parts or sum(len(q) for q in parts) == 0:
                self._nodes, self._adj = np.zeros((0, 2)), np.zeros((0, 0))
                return self._nodes, self._adj
            nodes = np.vstack(parts)
            nodes = nodes[~self.inside(nodes)]
            if self.turn_off is not None:
                nodes = nodes[~shapely.intersects_xy(self.turn_off, nodes[:, 0], nodes[:, 1])]
            n = len(nodes)
            i, j = np.triu_indices(n, 1)
            vis = ~self.enters(nodes[i], nodes[j])
            adj = np.zeros((n, n))
            d = np.linalg.norm(nodes[i] - nodes[j], axis=1)
            adj[i[vis], j[vis]] = d[vis]
            adj[j[vis], i[vis]] = d[vis]
            self._nodes, self._adj = nodes, adj
        return self._nodes, self._adj

    def route(self, a, b) -> np.ndarray:
        """Shortest polyline from a to b avoiding the zones' interiors, (M, 2) with a and b. [m]

        Raises
        ------
        InfeasibleError
            b cannot be reached from a (one of them is enclosed by no-fly zones).
        """
        a = np.asarray(a, dtype=float)
        b = np.asarray(b, dtype=float)
        key = (*a.round(9), *b.round(9))
        if key in self._cache:
            return self._cache[key]
        if not self.enters(a[None], b[None])[0]:
            out = np.vstack([a, b])
        else:
            nodes, adj = self._graph()
            n = len(nodes)
            full = np.zeros((n + 2, n + 2))
            full[:n, :n] = adj
            for k, p in ((n, a), (n + 1, b)):
                vis = ~self.enters(np.repeat(p[None], n, axis=0), nodes)
                d = np.linalg.norm(nodes - p, axis=1)
                full[k, :n] = np.where(vis, d, 0.0)
                full[:n, k] = full[k, :n]
            dist, pred = dijkstra(csr_matrix(full), indices=n, return_predecessors=True)
            if not np.isfinite(dist[n + 1]) and self.turn_off is not None:
                # no way turning only off the obstacles: turn where the zones alone allow
                out = NoFlyRouter([] if self.blocked is None else [self.blocked], self.margin,
                                  keep_in=self.keep_in).route(a, b)
                self._cache[key] = out
                self._cache[(*b.round(9), *a.round(9))] = out[::-1]
                return out
            if not np.isfinite(dist[n + 1]):
                raise InfeasibleError(
                    f"no route from ({a[0]:.3f}, {a[1]:.3f}) to ({b[0]:.3f}, {b[1]:.3f}) "
                    "outside the no-fly zones"
                )
            chain = [n + 1]
            while chain[-1] != n:
                chain.append(int(pred[chain[-1]]))
            allpts = np.vstack([nodes, a, b])
            out = allpts[chain[::-1]]
        self._cache[key] = out
        self._cache[(*b.round(9), *a.round(9))] = out[::-1]
        return out


def _as_xy(a) -> np.ndarray:
    return np.atleast_2d(np.asarray(a, dtype=float))


def _segment_geoms(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The segments a[i] → b[i] as shapely geometries (K,): a point where a[i] = b[i]."""
    same = np.all(np.abs(a - b) <= 1e-12, axis=1)
    if not same.any():  # the usual case, without the masked object-array writes
        return shapely.linestrings(np.stack([a, b], axis=1))
    geoms = np.empty(len(a), dtype=object)
    if (~same).any():
        geoms[~same] = shapely.linestrings(np.stack([a[~same], b[~same]], axis=1))
    if same.any():
        geoms[same] = shapely.points(a[same])
    return geoms


def _fence_nodes(keep_in: Polygon, margin: float) -> list[np.ndarray]:
    """The reflex corners of the fence, pulled ``margin`` inwards: the only places a shortest
    route inside the fence bends at (its convex arcs never are)."""
    shrunk = shapely.buffer(keep_in, -margin, join_style="mitre", mitre_limit=2.0)
    out = []
    for g in shapely.get_parts(shrunk):
        g = orient(g, sign=1.0)  # exterior counter-clockwise, holes clockwise: inside on the left
        for ring in [g.exterior, *g.interiors]:
            xy = np.asarray(ring.coords)[:-1]
            if len(xy) < 3:
                continue
            d_in = xy - np.roll(xy, 1, axis=0)
            d_out = np.roll(xy, -1, axis=0) - xy
            cross = d_in[:, 0] * d_out[:, 1] - d_in[:, 1] * d_out[:, 0]
            out.append(xy[cross < 0])
    return out
