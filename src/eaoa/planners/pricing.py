"""Pricing many short pieces of a path at once under the scenario's energy model (SPEC §18).

A `Piece` is a polyline (K, 3) of which only a part is priced: the segments from vertex ``lo``
to vertex ``hi`` and the turns at the vertices strictly between them, plus the turn at ``lo``
(``turn_lo``, it needs the vertex before) and at ``hi`` (``turn_hi``, it needs the vertex after).
The vertices outside [lo, hi] are context: the neighbours the UAV really flies from and to, so
the turns where a bypass joins the path are priced with the angle it really turns by.

`price_pieces` prices every piece in one vectorised call:

- a segment-wise model (`SegmentModel`: ``linear``, ``zeng``, ``difranco``) through its
  ``leg_kj`` and ``turn_kj`` on all segments and vertices at once — what a piece costs is then
  exactly its share of the whole path's energy (legs and turns are additive);
- the ``flight`` model (SPEC §13) by flying all pieces as one route with the vehicle and
  payload (one call of the trajectory solver), the UAV at rest at each piece's first and last
  context vertex; the priced legs' energies are summed. For a vehicle that stops at every
  waypoint (the M100) this is exact; for one that passes its waypoints (the Iris+) the speed
  at the context ends is not the one flown through them, which the context vertices keep
  away from the priced legs;
- any other model piece by piece through its ``breakdown`` of the priced part.

Consecutive repeated vertices are merged first, as every model merges them.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from eaoa.energy import SegmentModel
from eaoa.energy.flight import FlightEnergyModel
from eaoa.flight.power import power_w
from eaoa.flight.trajectory import Route, solve
from eaoa.kinematics import lengths, vertex_turns
from eaoa.path import Path

__all__ = ["Piece", "price_batch", "price_pieces"]

_TOL = 1e-9


@dataclass(frozen=True, eq=False)
class Piece:
    """A polyline (K, 3) [m] whose vertices ``lo``…``hi`` are priced (module doc)."""

    points: np.ndarray
    lo: int
    hi: int
    turn_lo: bool = True
    turn_hi: bool = True


def _merged(pieces: Sequence[Piece]):
    """All pieces' vertices concatenated without consecutive repeats within a piece: (points
    (N, 3), owner (N,) piece index, local index (N,), lo (P,), hi (P,)) with lo/hi re-indexed."""
    pts = np.vstack([np.asarray(p.points, dtype=float).reshape(-1, 3) for p in pieces])
    sizes = np.array([len(p.points) for p in pieces])
    owner = np.repeat(np.arange(len(pieces)), sizes)
    first = np.ones(len(pts), dtype=bool)
    if len(pts) > 1:
        same = np.all(np.abs(np.diff(pts, axis=0)) <= _TOL, axis=1) & (owner[1:] == owner[:-1])
        first[1:] = ~same
    start = np.concatenate([[0], np.cumsum(sizes)[:-1]])
    # each original vertex's index among its piece's kept vertices
    kept_rank = np.cumsum(first) - 1
    piece_base = kept_rank[start]
    lo = np.array([p.lo for p in pieces]) + start
    hi = np.array([p.hi for p in pieces]) + start
    lo_new, hi_new = kept_rank[lo] - piece_base, kept_rank[hi] - piece_base
    pts, owner = pts[first], owner[first]
    starts = np.concatenate([[0], np.flatnonzero(np.diff(owner)) + 1]) if len(owner) else np.zeros(0, int)
    local = np.arange(len(pts)) - np.repeat(starts, np.diff(np.append(starts, len(pts))))
    return pts, owner, local, lo_new, hi_new


def price_batch(model, points: np.ndarray, lo: int, hi: int, speed: float,
                rotation_rate: float) -> np.ndarray:
    """`price_pieces` of P polylines of one vertex count, ``points`` (P, K, 3), all priced from
    vertex ``lo`` to ``hi`` with the turns at both (e.g. every free window's detour of a frame)
    [kJ]: a segment-wise model in array operations alone, no piece objects."""
    points = np.asarray(points, dtype=float)
    if len(points) == 0:
        return np.zeros(0)
    if isinstance(model, SegmentModel) and lo >= 1 and hi <= points.shape[1] - 2:
        span = points[:, lo - 1: hi + 2]
        d = np.diff(span, axis=1)
        seg = lengths(d)
        dd = d[:, 1:-1]
        legs = model.leg_kj(seg[:, 1:-1], np.hypot(dd[..., 0], dd[..., 1]), dd[..., 2], speed)
        if np.all(seg > _TOL):
            turns = vertex_turns(span, seg).sum(axis=-1)
            return legs.sum(axis=-1) + np.asarray(model.turn_kj(turns, rotation_rate), dtype=float)
    return price_pieces(model, [Piece(p, lo, hi) for p in points], speed, rotation_rate)


def price_pieces(model, pieces: Sequence[Piece], speed: float, rotation_rate: float) -> np.ndarray:
    """Energy (P,) [kJ] of each piece's priced part (module doc)."""
    if not pieces:
        return np.zeros(0)
    if isinstance(model, SegmentModel):
        return _segment_prices(model, pieces, speed, rotation_rate)
    if isinstance(model, FlightEnergyModel):
        return _flight_prices(model, pieces, speed)
    out = []
    for p in pieces:
        part = np.asarray(p.points, dtype=float)[p.lo: p.hi + 1]
        out.append(model.breakdown(Path.from_points(part).merged(), speed, rotation_rate).total_kj
                   if len(part) > 1 else 0.0)
    return np.asarray(out, dtype=float)


def _segment_prices(model: SegmentModel, pieces, speed, rotation_rate) -> np.ndarray:
    pts, owner, local, lo, hi = _merged(pieces)
    n = len(pieces)
    out = np.zeros(n)
    if len(pts) < 2:
        return out
    d = np.diff(pts, axis=0)
    inside = owner[1:] == owner[:-1]  # segment j joins vertices j, j+1 of one piece
    seg_owner = owner[:-1]
    seg_local = local[:-1]
    priced = inside & (seg_local >= lo[seg_owner]) & (seg_local < hi[seg_owner])
    length = lengths(d)
    legs = model.leg_kj(length, np.hypot(d[:, 0], d[:, 1]), d[:, 2], speed)
    out += np.bincount(seg_owner[priced], weights=legs[priced], minlength=n)
    if len(pts) >= 3:
        v_owner = owner[1:-1]
        v_local = local[1:-1]
        ok = (owner[:-2] == v_owner) & (owner[2:] == v_owner)
        e12 = length[:-1]
        e23 = length[1:]
        e13 = lengths(pts[2:] - pts[:-2])
        with np.errstate(divide="ignore", invalid="ignore"):
            cos = np.clip((e12**2 + e23**2 - e13**2) / (2 * e12 * e23), -1.0, 1.0)
        phi = np.where(ok, np.degrees(np.pi - np.arccos(np.nan_to_num(cos, nan=1.0))), 0.0)
        lo_v, hi_v = lo[v_owner], hi[v_owner]
        turn_lo = np.array([p.turn_lo for p in pieces])[v_owner]
        turn_hi = np.array([p.turn_hi for p in pieces])[v_owner]
        take = ok & (((v_local > lo_v) & (v_local < hi_v))
                     | ((v_local == lo_v) & turn_lo) | ((v_local == hi_v) & turn_hi))
        deg = np.bincount(v_owner[take], weights=phi[take], minlength=n)
        out += np.asarray(model.turn_kj(deg, rotation_rate), dtype=float)
    return out


def _flight_prices(model: FlightEnergyModel, pieces, speed) -> np.ndarray:
    pts, owner, local, lo, hi = _merged(pieces)
    n = len(pieces)
    out = np.zeros(n)
    if len(pts) < 2:
        return out
    v = model.vehicle
    # one route through every piece; the connecting legs between pieces are flown but not
    # priced, the UAV at rest at each piece's ends. A connecting leg of no length is dropped.
    last = np.r_[owner[1:] != owner[:-1], True]
    firsts = np.r_[True, owner[1:] != owner[:-1]]
    joint_same = np.r_[False, np.all(np.abs(np.diff(pts, axis=0)) <= _TOL, axis=1)] & firsts
    keep = ~joint_same
    rpts = pts[keep]
    # index of each original vertex in the route
    ridx = np.cumsum(keep) - 1
    m = len(rpts)
    if m < 2:
        return out
    stop = np.full(m, v.waypoint_mode == "stop")
    stop[ridx[firsts]] = True
    stop[ridx[last]] = True
    stop[0] = stop[-1] = True
    legs = m - 1
    route = Route(rpts, stop, np.zeros(m), np.full(m, v.corner_radius),
                  np.full(legs, min(speed, v.max_speed)), np.full(legs, v.climb_speed),
                  np.full(legs, v.descent_speed), np.ones(legs, dtype=int), np.ones(m, dtype=bool))
    tr = solve(route, v, model.payload)
    # the dwell at a leg's end (settling, yawing to the next leg at a stop) belongs to its end
    # vertex, priced as a turn is: motion per leg, dwell per vertex
    hover = float(power_w(v, model.payload, 0.0, 0.0, 0.0))
    dwell_kj = hover * tr.dwell / 1000.0
    motion = tr.energy_j / 1000.0 - dwell_kj
    # the leg from original vertex j to j+1 of one piece is route leg ridx[j]
    inside = owner[1:] == owner[:-1]
    seg_owner, seg_local = owner[:-1], local[:-1]
    priced = inside & (seg_local >= lo[seg_owner]) & (seg_local < hi[seg_owner])
    j = np.flatnonzero(priced)
    out += np.bincount(seg_owner[j], weights=motion[ridx[j]], minlength=n)
    # the dwell at original vertex j (j > 0 in the route) ends route leg ridx[j] - 1
    at = ridx - 1
    turn_lo = np.array([p.turn_lo for p in pieces])[owner]
    turn_hi = np.array([p.turn_hi for p in pieces])[owner]
    lo_v, hi_v = lo[owner], hi[owner]
    take = (at >= 0) & (((local > lo_v) & (local < hi_v)) | ((local == lo_v) & turn_lo & (local > 0))
                        | ((local == hi_v) & turn_hi & ~last))
    k = np.flatnonzero(take)
    out += np.bincount(owner[k], weights=dwell_kj[at[k]], minlength=n)
    return out
