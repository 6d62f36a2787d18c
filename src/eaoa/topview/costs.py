"""What one metre flown straight and one degree turned cost under an energy model (SPEC §18).

The grid planners (`discard`, `egcpp`) and phase 1's ordering of the sweep lines price a route
edge by edge: λ·length + γ·turn, the shape of the paper's Eq. 12. `edge_costs` gives that
pair for the scenario's own energy model at the scenario's speed and rotation rate, so those
routes are chosen by the model that prices the flight, not by the paper's λ, γ.

- A segment-wise model (`eaoa.energy.SegmentModel`: ``linear``, ``zeng``, ``difranco``) is
  additive: at one altitude a straight leg costs ``leg_kj`` in proportion to its length and a
  turn ``turn_kj`` in proportion to its angle, so the pair is exact — λ = ``leg_kj`` of 1 m
  level flight, γ = ``turn_kj`` of 1°. Under ``linear`` they are the scenario's λ and γ
  themselves (the paper's 0.1164 kJ/m, 0.0173 kJ/deg by default).
- Any other model (``flight``: the trajectory of SPEC §13 from rest to rest, whose turns cost
  braking and re-accelerating) is not additive; its pair is measured on the model itself at
  the scenario's speed, by differences that cancel the start and the stop: λ = (E(2ℓ) −
  E(ℓ))/ℓ of straight level legs, γ = (E(ℓ ∠90° ℓ) − E(2ℓ))/90 of a leg with one right-angle
  corner, ℓ = `PROBE_M`. The whole flight is still priced by the model itself wherever a
  candidate is ranked (`flight_cost`); only the searches' edge weights use
  the pair.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from eaoa.errors import InfeasibleError
from eaoa.path import Path, SegmentKind
from eaoa.topview.router import NoFlyRouter

__all__ = ["PROBE_M", "EdgeCosts", "edge_costs", "flight_cost"]

#: The length of the probe legs that measure a non-additive model's λ, γ. [m]
PROBE_M = 100.0

#: The altitude of the probe legs (any: they are level). [m]
_PROBE_Z = 10.0


@dataclass(frozen=True)
class EdgeCosts:
    """Energy per metre flown straight [kJ/m] and per degree turned [kJ/deg]."""

    per_m: float
    per_deg: float


def _energy(model, xy, speed: float, rotation_rate: float) -> float:
    pts = np.column_stack([np.asarray(xy, dtype=float), np.full(len(xy), _PROBE_Z)])
    return float(model.breakdown(Path.from_points(pts), speed, rotation_rate).total_kj)


def edge_costs(model, speed: float, rotation_rate: float) -> EdgeCosts:
    """λ [kJ/m] and γ [kJ/deg] of ``model`` at ``speed`` [m/s] and ``rotation_rate`` [deg/s]
    (module doc: exact for a segment-wise model, measured by differences otherwise)."""
    leg, turn = getattr(model, "leg_kj", None), getattr(model, "turn_kj", None)
    if callable(leg) and callable(turn):
        one = np.ones(1)
        lam = float(leg(one, one, np.zeros(1), speed)[0])
        gamma = float(turn(one, rotation_rate)[0])
    else:
        ell = PROBE_M
        e1 = _energy(model, [[0.0, 0.0], [ell, 0.0]], speed, rotation_rate)
        e2 = _energy(model, [[0.0, 0.0], [2 * ell, 0.0]], speed, rotation_rate)
        ec = _energy(model, [[0.0, 0.0], [ell, 0.0], [ell, ell]], speed, rotation_rate)
        lam = (e2 - e1) / ell
        gamma = max((ec - e2) / 90.0, 0.0)
    if not (math.isfinite(lam) and lam > 0):
        lam = math.ulp(1.0)  # a model that charges nothing for distance: still prefer short
    return EdgeCosts(lam, gamma if math.isfinite(gamma) else 0.0)


def flight_cost(path: Path, home, altitude: float, router: NoFlyRouter, model, speed: float,
                rotation_rate: float) -> float:
    """Energy [kJ] under ``model`` of the flight home → take-off to ``altitude`` → ``path`` →
    home → landing, the transit legs routed round the no-fly zones (SPEC §14); the path's own
    energy when ``home`` is None."""
    if home is None or len(path) == 0:
        return float(model.breakdown(path, speed, rotation_rate).total_kj)
    h = np.asarray(home, dtype=float)[:2]
    z = float(altitude)
    first, last = path.points[0], path.points[-1]
    try:
        to_first = router.route(h, first[:2])
        to_home = router.route(last[:2], h)
    except InfeasibleError:
        return math.inf
    pts = np.vstack([
        [[*h, 0.0]], np.column_stack([to_first, np.full(len(to_first), z)]), path.points,
        np.column_stack([to_home, np.full(len(to_home), z)]), [[*h, 0.0]],
    ])
    kinds = np.concatenate([
        [int(SegmentKind.TAKEOFF)], np.full(len(to_first), int(SegmentKind.TRANSIT)), path.kinds,
        np.full(len(to_home), int(SegmentKind.RETURN)), [int(SegmentKind.LANDING)],
    ])
    return float(model.breakdown(Path(pts, kinds), speed, rotation_rate).total_kj)
