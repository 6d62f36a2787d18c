"""The joint choice of one way past every blocked run, by dynamic programming (SPEC §18).

The runs of a coverage path are passed in path order, and the way chosen past one run moves
where the UAV stands before the next (a run chained to the one before starts where that
bypass left the UAV; two runs sharing a vertex share the turn there). A greedy choice, run by
run, is therefore not the cheapest sequence; this module chooses the whole sequence at once.

The problem, as `choose` takes it: stages k = 0 … n−1 (the runs); stage k has m_k candidates,
each with the number of cells it leaves unseen ``unseen[k][j]``; ``price[k]`` is an
(m_{k−1}, m_k) table (stage 0: (1, m_0)) whose entry [i, j] is what candidate j costs when the
previous stage took candidate i [kJ], ``inf`` where j cannot follow i (its legs from i's end
break the rules, or j belongs to another parent: a candidate made for one parent's end point).
The state of the DP is the candidate taken at the previous stage — the point where it left the
UAV — so the recursion is exact over the candidate set:

    best_k(j) = lexmin_i ( best_{k−1}(i) + (unseen_k(j), price_k(i, j)) )

with costs compared lexicographically, coverage first (fewer cells unseen), then energy
(SPEC §18: a candidate that leaves unseen a cell another covers is not taken). Lexicographic
addition is monotone, so Viterbi's recursion holds. Ties: the smaller index, at every stage
(candidates come in order of preference), so the choice is deterministic.

Cost: O(Σ m_{k−1}·m_k), vectorised per stage.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

__all__ = ["Choice", "choose"]


@dataclass(frozen=True)
class Choice:
    """The sequence chosen: one candidate index per stage, its cells unseen and its price."""

    picks: tuple[int, ...]
    unseen: int
    price: float


def choose(unseen: Sequence[np.ndarray], price: Sequence[np.ndarray]) -> Choice:
    """The sequence of least (cells unseen, price) over every stage (module doc).

    Parameters
    ----------
    unseen : per stage, (m_k,) ints: cells candidate j leaves unseen
    price : per stage, (m_{k−1}, m_k) floats (stage 0: (1, m_0)): candidate j's price after
        candidate i of the stage before; ``inf`` where j cannot follow i [kJ]

    Raises
    ------
    ValueError
        The tables do not fit together, or no sequence is feasible.
    """
    if len(unseen) != len(price):
        raise ValueError("one unseen vector and one price table per stage")
    if not unseen:
        return Choice((), 0, 0.0)
    acc_u = np.zeros(1, dtype=np.int64)
    acc_e = np.zeros(1)
    back: list[np.ndarray] = []
    for k, (u, p) in enumerate(zip(unseen, price, strict=True)):
        u = np.asarray(u, dtype=np.int64)
        p = np.asarray(p, dtype=float)
        if p.shape != (len(acc_u), len(u)):
            raise ValueError(f"stage {k}: price table {p.shape}, expected {(len(acc_u), len(u))}")
        ok = np.isfinite(p) & np.isfinite(acc_e)[:, None]
        # coverage first: per column, the least unseen count among the feasible parents
        cu = np.where(ok, acc_u[:, None], np.iinfo(np.int64).max)
        best_u = cu.min(axis=0)
        # then energy among those parents (argmin: the first of equal ones)
        ce = np.where(ok & (cu == best_u[None, :]), acc_e[:, None] + p, np.inf)
        parent = np.argmin(ce, axis=0)
        best_e = ce[parent, np.arange(len(u))]
        reached = np.isfinite(best_e)
        acc_u = np.where(reached, best_u, 0) + u
        acc_e = best_e
        back.append(parent)
    if not np.isfinite(acc_e).any():
        raise ValueError("no feasible sequence of candidates")
    feasible = np.isfinite(acc_e)
    least = acc_u[feasible].min()
    last = int(np.argmin(np.where(feasible & (acc_u == least), acc_e, np.inf)))
    picks = [last]
    for parent in reversed(back[1:]):
        picks.append(int(parent[picks[-1]]))
    picks.reverse()
    return Choice(tuple(picks), int(acc_u[last]), float(acc_e[last]))
