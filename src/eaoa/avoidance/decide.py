"""One avoidance decision on a frontal heatmap (SPEC §5; paper Alg. 1): dispatch and fallbacks.

`decide` checks its inputs, finds M, returns at once when v(M) = 0, lets the strategy build the
candidate windows and the objective pick one, and grows the frame when there is none. It never
returns a position whose 2×2 block of sub-cells is not all zero.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable

import numpy as np

from eaoa.avoidance.objective import Candidates, Objective, resolve_objective
from eaoa.avoidance.optimal import optimal_candidates
from eaoa.avoidance.paper import paper_candidates
from eaoa.avoidance.types import Decision
from eaoa.errors import FrameError, UserInputError
from eaoa.frontal.frame import grow_frame
from eaoa.frontal.types import Frame, Heatmap

__all__ = ["STRATEGIES", "check_heatmap", "decide", "solution_cell_of"]

log = logging.getLogger(__name__)


def _optimal(heatmap: Heatmap, m_cell: tuple[int, int], search: str) -> Candidates:
    del search  # the optimal strategy has no S′ search
    return optimal_candidates(heatmap, m_cell)


#: Strategies by name: ``(heatmap, m_cell, search) -> Candidates``.
STRATEGIES: dict[str, Callable[[Heatmap, tuple[int, int], str], Candidates]] = {
    "paper": paper_candidates,
    "optimal": _optimal,
}


def check_heatmap(heatmap: Heatmap) -> None:
    """Raise `FrameError` unless ``values`` is (rows, cols), ``sub`` (2·rows, 2·cols), both in [0, 1]."""
    f = heatmap.frame
    values, sub = np.asarray(heatmap.values), np.asarray(heatmap.sub)
    if values.shape != (f.rows, f.cols):
        raise FrameError(
            f"heatmap values have shape {values.shape}, the frame's grid is {(f.rows, f.cols)}"
        )
    if sub.shape != (2 * f.rows, 2 * f.cols):
        raise FrameError(
            f"heatmap sub-cells have shape {sub.shape}, expected {(2 * f.rows, 2 * f.cols)}"
        )
    for name, arr in (("values", values), ("sub-cell values", sub)):
        lo, hi = float(arr.min()), float(arr.max())
        if not (math.isfinite(lo) and math.isfinite(hi)) or lo < 0.0 or hi > 1.0:
            raise FrameError(f"heatmap {name} must lie in [0, 1], got range [{lo}, {hi}]")


def _check_drone(frame: Frame, lateral: float, altitude: float) -> tuple[float, float]:
    try:
        lat, alt = float(lateral), float(altitude)
    except (TypeError, ValueError) as err:
        raise FrameError(f"drone position must be numbers, got {lateral!r}, {altitude!r}") from err
    if not math.isfinite(lat) or not 0.0 <= lat <= frame.width:
        raise FrameError(f"drone lateral {lateral!r} m is outside the frame [0, {frame.width:g}]")
    if not math.isfinite(alt) or not frame.h_min <= alt <= frame.h_max:
        raise FrameError(
            f"drone altitude {altitude!r} m is outside the frame [{frame.h_min:g}, {frame.h_max:g}]"
        )
    return lat, alt


def solution_cell_of(sub_rc: tuple[int, int], m_cell: tuple[int, int]) -> tuple[int, int]:
    """The Γ cell holding the centre of the window whose top-left sub-cell is ``sub_rc``.

    A window at a half-cell offset has its centre on a cell edge; the cell on the far side of
    that edge from M (the direction of the move) is reported, so a blocked decision never reports
    M itself unless the window is M's own block.
    """
    out = []
    for s, m in zip(sub_rc, m_cell, strict=True):
        if s % 2 == 0:
            out.append(s // 2)
        else:
            q = (s - 1) // 2  # the window spans cells q and q + 1; its centre is their shared edge
            out.append(q if q < m else q + 1)
    return out[0], out[1]


def decide(
    heatmap: Heatmap,
    drone_lateral: float,
    drone_altitude: float,
    strategy: str = "paper",
    objective: str | Objective | None = None,
    render: Callable[[Frame], Heatmap] | None = None,
    max_growth: int = 3,
    max_altitude: float | None = None,
    search: str = "vector",
) -> Decision:
    """Where the drone moves on P to bypass the obstacle (paper Alg. 1; SPEC §5).

    Parameters
    ----------
    heatmap : Heatmap
        The frontal heatmap over Γ (``values`` and ``sub`` in [0, 1]).
    drone_lateral : float
        The drone's projection M, from the frame's left edge (as seen facing forward) [m].
    drone_altitude : float
        Its altitude, within [h_min, h_max] [m].
    strategy : {"paper", "optimal"}
        `paper`: Algorithms 1–4 (candidates inside G = B_m ∪ S_n); `optimal`: every free window.
    objective : {"nearest"} or callable, optional
        Picks S_position among the candidates; default `nearest` (to M's centre). Use
        ``energy_objective(cost)`` for the `energy` objective.
    render : callable, optional
        ``render(frame) -> Heatmap`` re-renders a grown frame. Without it (a frame read from an
        image) the frame cannot grow: no candidate means ``found=False`` at once.
    max_growth : int
        Most growth steps (`eaoa.frontal.frame.grow_frame`: h_max raised towards
        ``max_altitude``, b widened by one cell on each side).
    max_altitude : float, optional
        The UAV's ceiling [m]; None keeps h_max (the frame then only widens).
    search : {"vector", "ring"}
        Implementation of the paper's S′ search (same result).

    Returns
    -------
    Decision
        In the coordinates of the final (possibly grown) frame: ``drone`` and ``position`` are
        (lateral from that frame's left edge, altitude) [m]; ``offset`` does not depend on the
        frame. Not blocked (v(M) = 0): ``found`` True, ``position`` the drone's own,
        ``solution_cell`` = ``drone_cell``, ``solution_sub`` None. No free window:
        ``found`` False, ``position`` None.

    Raises
    ------
    FrameError
        Heatmap of the wrong shape or outside [0, 1]; drone outside the frame.
    UserInputError
        Unknown strategy, objective or search; negative ``max_growth``.
    """
    pick = _check_args(strategy, objective, max_growth)
    check_heatmap(heatmap)
    frame = heatmap.frame
    lat, alt = _check_drone(frame, drone_lateral, drone_altitude)
    obj_name = getattr(pick, "__name__", "custom")
    m = frame.cell_of(lat, alt)
    if heatmap.values[m] == 0:
        return Decision(blocked=False, found=True, frame=frame, drone=(lat, alt), drone_cell=m,
                        solution_cell=m, position=(lat, alt), heatmap=heatmap,
                        strategy=strategy, objective=obj_name)
    growth = 0
    notes: list[str] = []
    while True:
        cands = STRATEGIES[strategy](heatmap, m, search)
        if len(cands):
            return _blocked(heatmap, cands, pick(cands, (lat, alt)), m, (lat, alt), growth,
                            strategy, obj_name, notes)
        notes.extend(cands.notes)
        if growth >= max_growth:
            notes.append(f"no free window after {growth} frame growth(s)")
            break
        if render is None:
            notes.append("no free window; the frame cannot grow without a renderer (image input)")
            break
        ceiling = frame.h_max if max_altitude is None else float(max_altitude)
        grown = grow_frame(frame, ceiling)
        if grown is None:
            notes.append("no free window; the frame cannot grow any more")
            break
        lat += (grown.width - frame.width) / 2.0  # the frame stays centred on the track
        heatmap = render(grown)
        check_heatmap(heatmap)
        frame = heatmap.frame
        m = frame.cell_of(lat, alt)
        growth += 1
        log.debug("frame grown (%d): %d x %d cells, h_max %.3f m", growth, frame.rows,
                  frame.cols, frame.h_max)

    log.info("avoidance: no free position (%s)", "; ".join(dict.fromkeys(notes)))
    return _blocked(heatmap, cands, None, m, (lat, alt), growth, strategy, obj_name, notes)


def _check_args(strategy: str, objective, max_growth) -> Callable:
    """The objective's picker, once the strategy and ``max_growth`` are known good."""
    if strategy not in STRATEGIES:
        raise UserInputError(
            f"unknown strategy {strategy!r}; valid choices: {', '.join(STRATEGIES)}"
        )
    pick = resolve_objective(objective)
    if (
        isinstance(max_growth, bool)
        or not isinstance(max_growth, int | np.integer)
        or max_growth < 0
    ):
        raise UserInputError(f"max_growth must be a non-negative integer, got {max_growth!r}")
    return pick


def _blocked(heatmap: Heatmap, cands: Candidates, i: int | None, m: tuple[int, int],
             drone: tuple[float, float], growth: int, strategy: str, obj_name: str,
             notes: list[str]) -> Decision:
    """The decision where the drone's cell is blocked: candidate ``i``'s window (checked free:
    never an occupied position), or no window found (``i`` None; ``cands`` the last frame's).
    The notes keep their first occurrences (growth steps repeat the same remarks)."""
    found: dict = {}
    if i is not None:
        sr, sc = int(cands.sub_rows[i]), int(cands.sub_cols[i])
        block = heatmap.sub[sr : sr + 2, sc : sc + 2]
        if block.shape != (2, 2) or block.any():  # sub-cells are in [0, 1]: any non-zero
            raise RuntimeError(f"avoidance chose a non-free window at sub-cell {(sr, sc)}")
        lat_s, alt_s = cands.centres(i)
        found = {"solution_cell": solution_cell_of((sr, sc), m), "solution_sub": (sr, sc),
                 "position": (float(lat_s), float(alt_s))}
        notes = [*notes, *cands.notes]
    return Decision(
        blocked=True,
        found=i is not None,
        frame=heatmap.frame,
        drone=drone,
        drone_cell=m,
        heatmap=heatmap,
        s_prime=cands.s_prime,
        s_n=cands.s_n,
        b_m=cands.b_m,
        growth=growth,
        strategy=strategy,
        objective=obj_name,
        notes=tuple(dict.fromkeys(notes)),
        **found,
    )
