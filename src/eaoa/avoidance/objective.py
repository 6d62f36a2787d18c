"""Candidate sets and the objectives that pick S_position among them (SPEC §5).

Both strategies (`paper`, `optimal`) only *search*: they return a `Candidates` value, the free
UAV-sized windows (2×2 blocks of zero sub-cells, top-left sub-cell indices). An objective then
*picks* one. Keeping the cost out of the search (STYLE §2) lets `paper`, `optimal` and the
`energy` objective share one search.

Geometry of a window whose top-left sub-cell is (sr, sc): its centre lies on the sub-cell grid
corner (sr + 1, sc + 1), i.e. lateral (sc + 1)·W′/2 from the frame's left edge and altitude
h_max − (sr + 1)·L′/2 [m]. M's centre is the corner (2·mr + 1, 2·mc + 1). Offsets between them are
therefore integer multiples of half a cell, which keeps the tie-breaking exact.

Tie-breaking rule (deterministic, used everywhere in `eaoa.avoidance`): least distance (two
distances within `TIE_TOL` are equal), then the smaller vertical move (keep the altitude: a
lateral move is preferred to a climb or a descent of the same length), then the smaller row
(higher: above is preferred to below), then the smaller column (left is preferred to right).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from eaoa.energy import EnergyModel, SegmentModel
from eaoa.energy.parameters import PAPER_LINEAR
from eaoa.errors import UserInputError
from eaoa.frontal.types import Frame
from eaoa.kinematics import lengths, vertex_turns
from eaoa.path import Path

__all__ = [
    "OBJECTIVES",
    "TIE_TOL",
    "Candidates",
    "CostFn",
    "Objective",
    "energy_objective",
    "linear_detour_cost",
    "model_detour_cost",
    "nearest",
    "resolve_objective",
]

#: Two distances closer than this are a tie [m].
TIE_TOL = 1e-9

#: ``cost(lateral_offset_m, vertical_offset_m) -> cost`` of moving the drone by that offset on P.
CostFn = Callable[[float, float], float]


@dataclass(frozen=True, eq=False)
class Candidates:
    """The free windows a strategy found, plus what the paper's search saw on the way.

    Attributes
    ----------
    frame : Frame
        The frame the indices refer to.
    m_cell : (int, int)
        M, the Γ cell of the drone's projection (row, col).
    sub_rows, sub_cols : ndarray, shape (K,), int
        Top-left sub-cell (row, col) of each free 2×2 window, in row-major order.
    s_prime, s_n, b_m :
        The paper's S′ (nearest zero cell), S_n (zero cells at that least distance) and B_m
        (non-zero 8-neighbours of S′); empty for strategies that do not compute them.
    """

    frame: Frame
    m_cell: tuple[int, int]
    sub_rows: np.ndarray
    sub_cols: np.ndarray
    s_prime: tuple[int, int] | None = None
    s_n: tuple[tuple[int, int], ...] = ()
    b_m: tuple[tuple[int, int], ...] = ()
    notes: tuple[str, ...] = field(default=())

    def __len__(self) -> int:
        return int(self.sub_rows.shape[0])

    def half_steps(self) -> tuple[np.ndarray, np.ndarray]:
        """(Δrow, Δcol) from M's centre to each window centre, in half cells (integers)."""
        mr, mc = self.m_cell
        return self.sub_rows - 2 * mr, self.sub_cols - 2 * mc

    def offsets_from_m(self) -> tuple[np.ndarray, np.ndarray]:
        """(lateral, vertical) offsets from M's centre to each window centre [m] (up positive)."""
        dr, dc = self.half_steps()
        return dc * (0.5 * self.frame.cell_w), -dr * (0.5 * self.frame.cell_h)

    def centres(self, i: int | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(lateral from the left edge, altitude) of each window centre [m]; of window ``i``
        alone when it is given."""
        f = self.frame
        rows, cols = (self.sub_rows, self.sub_cols) if i is None else (
            self.sub_rows[i], self.sub_cols[i])
        return (cols + 1) * (0.5 * f.cell_w), f.h_max - (rows + 1) * (0.5 * f.cell_h)

    def distances(self) -> np.ndarray:
        """Metric distance from M's centre to each window centre [m]."""
        return np.hypot(*self.offsets_from_m())


def _tie_order(c: Candidates, score: np.ndarray) -> int:
    """Index of the best candidate: least ``score`` (tolerance `TIE_TOL`), then the module's rule."""
    best = score.min()
    tied = np.flatnonzero(score <= best + TIE_TOL)
    if tied.size == 1:
        return int(tied[0])
    dr, _ = c.half_steps()
    # Exact integer keys; np.lexsort sorts by the last key first.
    keys = (c.sub_cols[tied], c.sub_rows[tied], np.abs(dr[tied]))
    return int(tied[np.lexsort(keys)[0]])


#: An objective picks one index among the candidates; ``drone`` is (lateral, altitude) [m].
Objective = Callable[[Candidates, tuple[float, float]], int]


def nearest(c: Candidates, drone: tuple[float, float]) -> int:
    """The paper's objective: the window whose centre is nearest to M's centre (Alg. 3).

    Distances are measured from the centre of M (the cell of the drone's projection), as the
    paper does between cell centres, not from the drone's exact projection; ``drone`` is unused.
    """
    del drone
    return _tie_order(c, c.distances())


def energy_objective(cost: CostFn) -> Objective:
    """Objective `energy` (beyond the paper): the window whose detour costs least.

    Parameters
    ----------
    cost : callable
        ``cost(lateral_offset_m, vertical_offset_m) -> float``: the cost of moving the drone by
        that offset on P (e.g. `linear_detour_cost`). Offsets are measured from the drone's own
        projection (lateral positive to the right, vertical positive up) [m]. A cost that
        accepts arrays (shape (K,) in, (K,) out) is called once; otherwise once per candidate.

    Returns
    -------
    callable
        An objective for `eaoa.avoidance.decide`; ties in cost fall back to the nearest rule.
    """

    def energy(c: Candidates, drone: tuple[float, float]) -> int:
        lat, alt = c.centres()
        ds, dz = lat - drone[0], alt - drone[1]
        try:
            vals = np.asarray(cost(ds, dz), dtype=float)
        except (TypeError, ValueError):
            vals = None
        if vals is None or vals.shape != ds.shape:
            vals = np.array([cost(float(a), float(b)) for a, b in zip(ds, dz, strict=True)])
        if not np.all(np.isfinite(vals)):
            raise UserInputError("energy objective: the cost function returned a non-finite value")
        best = vals.min()
        tied = vals <= best + TIE_TOL * max(1.0, abs(best))
        d = np.where(tied, c.distances(), np.inf)
        return _tie_order(c, d)

    energy.__name__ = "energy"
    return energy


def linear_detour_cost(
    h: float, lam: float = PAPER_LINEAR["lambda"], gamma: float = PAPER_LINEAR["gamma"]
) -> CostFn:
    """The detour A → S → A″ priced by the paper's linear energy model (Eq. 12) [kJ].

    The drone leaves the track at A, reaches S on P (``h`` ahead, offset by (Δs, Δz)) and comes
    back to the track at A″, ``h`` behind P: two legs of √(h² + Δs² + Δz²) and three turns (at A,
    S and A″; Φ as in SPEC §7). The straight path (2h, no turn) costs 2λh; the returned cost is
    the full detour, λ·T + γ·ΣΦ[deg].

    Parameters
    ----------
    h : float
        Along-track distance from A to P (the cell length) [m].
    lam : float
        λ [kJ/m].
    gamma : float
        γ [kJ/deg].

    Returns
    -------
    callable
        ``cost(ds, dz)`` on scalars or arrays [kJ].
    """

    h = _check_h(h, "linear_detour_cost")

    def cost(ds, dz):
        off = np.hypot(ds, dz)
        leg = np.hypot(h, off)
        theta = np.degrees(np.arctan2(off, h))  # turn at A and at A″
        cos_s = (h * h - off * off) / (leg * leg)  # between the two legs at S
        phi_s = np.degrees(np.arccos(np.clip(cos_s, -1.0, 1.0)))
        return lam * 2.0 * leg + gamma * (2.0 * theta + phi_s)

    return cost


def _check_h(h: float, who: str) -> float:
    h = float(h)
    if not math.isfinite(h) or h <= 0.0:
        raise UserInputError(f"{who}: h must be a positive distance [m], got {h!r}")
    return h


def model_detour_cost(model: EnergyModel, h: float, speed: float, rotation_rate: float) -> CostFn:
    """The detour A → S → A″ priced by any energy model (`eaoa.energy`) [kJ].

    The polyline priced is A − h·u → A → S → A″ → A″ + h·u in the track frame (u along the
    track, S at (h, Δs, Δz) from A, A″ at 2h): the legs of the detour and the turns at A, S
    and A″ against the straight track on either side, each flown at ``speed`` [m/s] turning at
    ``rotation_rate`` [deg/s]. Under the ``linear`` model this is `linear_detour_cost` plus the
    constant 2λh of the two straight legs, so both pick the same window.

    A `SegmentModel` prices every candidate in one vectorised call; any other model (one that
    integrates a trajectory, say) is asked once per candidate through its ``breakdown``.

    Parameters
    ----------
    model : the energy model
    h : along-track distance from A to P (the cell length) [m]
    speed : v [m/s]
    rotation_rate : ω [deg/s]

    Returns
    -------
    callable
        ``cost(ds, dz)`` on scalars or arrays [kJ].
    """
    h = _check_h(h, "model_detour_cost")

    def polylines(ds, dz) -> np.ndarray:
        ds, dz = np.broadcast_arrays(np.asarray(ds, dtype=float), np.asarray(dz, dtype=float))
        pts = np.zeros((*ds.shape, 5, 3))
        pts[..., 0] = np.array([-h, 0.0, h, 2 * h, 3 * h])
        pts[..., 2, 1] = ds
        pts[..., 2, 2] = dz
        return pts

    if isinstance(model, SegmentModel):

        def cost(ds, dz):
            v = polylines(ds, dz)
            d = np.diff(v, axis=-2)
            length = lengths(d)
            legs = model.leg_kj(length, np.hypot(d[..., 0], d[..., 1]), d[..., 2], speed)
            turns = vertex_turns(v, length).sum(axis=-1)
            return legs.sum(axis=-1) + model.turn_kj(turns, rotation_rate)

        return cost

    def cost_one(ds, dz):
        v = polylines(ds, dz).reshape(-1, 5, 3)
        out = [model.breakdown(Path.from_points(p), speed, rotation_rate).total_kj for p in v]
        return np.asarray(out, dtype=float).reshape(np.shape(ds))

    return cost_one


#: Objectives selectable by name.
OBJECTIVES: dict[str, Objective] = {"nearest": nearest}


def resolve_objective(objective: str | Objective | None) -> Objective:
    """An objective from a name (`OBJECTIVES`), a callable, or None (`nearest`)."""
    if objective is None:
        return nearest
    if callable(objective):
        return objective
    if isinstance(objective, str) and objective in OBJECTIVES:
        return OBJECTIVES[objective]
    if objective == "energy":
        raise UserInputError(
            "objective 'energy' needs a cost model: pass energy_objective(cost) instead of the name"
        )
    raise UserInputError(
        f"unknown objective {objective!r}; valid choices: {', '.join([*OBJECTIVES, 'energy'])}"
    )
