"""The order phase 1 flies its sweep-line pieces in, optimised under the energy model (SPEC §18).

A *piece* is a maximal run of consecutive kept cells of one column. The boustrophedon flies the
columns one after the other, crossing a column's gaps (a bay of a concave field, a hole, a
no-fly zone) inside the column; an optimised order may leave a piece's end for any other
piece, in either direction — Fields2Cover's route optimisation over swaths with OR-tools, here
priced by the scenario's energy model through its edge costs (`eaoa.topview.costs`).

The search is a generalised travelling-salesman problem over the 2P oriented pieces (each
piece once, in one of its two directions):

- a link from the exit of piece i (heading ±u) to the entry of piece j (heading ±u) costs
  λ·d + γ·(turn into the link + turn out of it), d the straight distance, or the length of the
  route round the no-fly zones (and inside the fence) when the straight link is not flyable,
  its turns then those at its ends only (a lower bound of the route's own);
- with a home, the first link starts at it and the last one ends at it (the transit legs of
  the whole flight, SPEC §14); without, the route is open;
- a one-cell piece has one orientation that matters for nothing but its turns: both are
  offered.

`solve_order` is exact (Held–Karp dynamic programming over subsets) up to `EXACT_MAX_PIECES`
pieces, and OR-tools' routing solver (optional extra ``route``; a deterministic local search
to its local optimum, no time limit) above, None without it. The order found is only a
candidate: `eaoa.topview.ordered` builds its path and keeps it only when the whole flight's
energy under the model itself is less than every boustrophedon's.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "EXACT_MAX_PIECES",
    "ORTOOLS_MAX_PIECES",
    "OrderProblem",
    "Piece",
    "brute_force_order",
    "column_pieces",
    "order_cost",
    "solve_order",
]

#: Up to this many pieces the order is found exactly (2^P·(2P)² work).
EXACT_MAX_PIECES = 8

#: Above this many pieces no optimised order is searched (the boustrophedon stays).
ORTOOLS_MAX_PIECES = 400

#: OR-tools works on integers: costs are scaled by this (kJ → mJ).
_SCALE = 1e6

#: What OR-tools is told an unflyable link costs (more than any real link) [kJ]; an order
#: that takes one is refused.
_UNFLYABLE_KJ = 1e4


@dataclass(frozen=True)
class Piece:
    """Rows ``r0 … r1`` (inclusive, r0 ≤ r1) of column ``col``, all kept."""

    col: int
    r0: int
    r1: int


def column_pieces(kept: np.ndarray) -> list[Piece]:
    """The maximal runs of consecutive kept cells of each column, by column then row."""
    kept = np.asarray(kept, dtype=bool)
    out = []
    for c in np.flatnonzero(kept.any(axis=0)).tolist():
        col = np.r_[False, kept[:, c], False].astype(np.int8)
        d = np.diff(col)
        starts, ends = np.flatnonzero(d == 1), np.flatnonzero(d == -1) - 1
        out.extend(Piece(c, int(a), int(b)) for a, b in zip(starts, ends, strict=True))
    return out


@dataclass(frozen=True, eq=False)
class OrderProblem:
    """The link costs of one order search [kJ].

    Oriented piece ``2i`` flies piece i along +u (rows up), ``2i + 1`` against it.

    Attributes
    ----------
    link : (2P, 2P) cost from the exit of one oriented piece to the entry of another
    first : (2P,) cost from the start (home, or nothing: 0) to each oriented piece's entry
    last : (2P,) cost from each oriented piece's exit to the end (home, or nothing: 0)
    """

    link: np.ndarray
    first: np.ndarray
    last: np.ndarray

    @property
    def n_pieces(self) -> int:
        return len(self.first) // 2


def order_cost(problem: OrderProblem, order) -> float:
    """The cost [kJ] of visiting the oriented pieces ``order`` (each piece once)."""
    order = [int(k) for k in order]
    if not order:
        return 0.0
    total = problem.first[order[0]] + problem.last[order[-1]]
    total += sum(problem.link[a, b] for a, b in itertools.pairwise(order))
    return float(total)


def brute_force_order(problem: OrderProblem) -> list[int]:
    """Every order and orientation tried (the oracle of the tests; P ≤ 6)."""
    p = problem.n_pieces
    best, best_c = None, math.inf
    for perm in itertools.permutations(range(p)):
        for bits in itertools.product((0, 1), repeat=p):
            order = [2 * i + b for i, b in zip(perm, bits, strict=True)]
            c = order_cost(problem, order)
            if c < best_c - 1e-12:
                best, best_c = order, c
    return best or []


def _held_karp(problem: OrderProblem) -> list[int]:
    """Exact least-cost order by dynamic programming over the subsets of pieces."""
    p = problem.n_pieces
    n = 2 * p
    piece = np.arange(n) // 2
    full = (1 << p) - 1
    # cost[mask, k]: least cost of a start visiting exactly the pieces of mask, ending at k
    cost = np.full((1 << p, n), np.inf)
    pred = np.full((1 << p, n), -1, dtype=np.int64)
    bit = 1 << piece
    cost[bit, np.arange(n)] = problem.first
    masks = np.arange(1 << p)
    pop = np.array([bin(m).count("1") for m in masks])
    for size in range(1, p):
        for m in masks[pop == size].tolist():
            row = cost[m]
            if not np.isfinite(row).any():
                continue
            # extend by any oriented piece whose piece is not yet in m
            cand = row[:, None] + problem.link  # (from, to)
            free = (m & bit) == 0
            frm = np.argmin(cand, axis=0)
            val = cand[frm, np.arange(n)]
            ks = np.flatnonzero(free & np.isfinite(val))
            m2 = m | bit[ks]
            better = val[ks] < cost[m2, ks] - 1e-15
            ks, m2 = ks[better], m2[better]
            cost[m2, ks] = val[ks]
            pred[m2, ks] = frm[ks]
    total = cost[full] + problem.last
    k = int(np.argmin(total))
    if not np.isfinite(total[k]):
        return []
    order, m = [k], full
    while pred[m, k] >= 0:
        k2 = int(pred[m, k])
        m ^= int(bit[k])
        k = k2
        order.append(k)
    return order[::-1]


def _ortools(problem: OrderProblem) -> list[int] | None:
    """OR-tools' routing solver on the generalised problem: node 0 the start and end, nodes
    1 … 2P the oriented pieces, each pair a disjunction of which exactly one is visited."""
    try:
        from ortools.constraint_solver import pywrapcp, routing_enums_pb2
    except ImportError:  # the optional extra `route` is not installed
        return None
    n = 2 * problem.n_pieces
    m = np.zeros((n + 1, n + 1))
    m[0, 1:] = problem.first
    m[1:, 0] = problem.last
    m[1:, 1:] = problem.link
    finite = np.isfinite(m)
    if not finite[0, 1:].any() or not finite[1:, 0].any():
        return None  # no way from or back to the start
    m = np.where(finite, m, _UNFLYABLE_KJ)  # a link no order can take
    mat = np.rint(m * _SCALE).astype(np.int64).tolist()
    manager = pywrapcp.RoutingIndexManager(n + 1, 1, 0)
    routing = pywrapcp.RoutingModel(manager)

    routing.SetArcCostEvaluatorOfAllVehicles(routing.RegisterTransitMatrix(mat))
    penalty = int(min(10.0 * float(np.abs(m).sum()) * _SCALE, 2.0**62))
    for i in range(problem.n_pieces):
        routing.AddDisjunction([manager.NodeToIndex(2 * i + 1), manager.NodeToIndex(2 * i + 2)],
                               penalty, 1)
    params = pywrapcp.DefaultRoutingSearchParameters()
    params.first_solution_strategy = routing_enums_pb2.FirstSolutionStrategy.PATH_CHEAPEST_ARC
    params.local_search_metaheuristic = (
        routing_enums_pb2.LocalSearchMetaheuristic.GREEDY_DESCENT)  # deterministic, ends
    sol = routing.SolveWithParameters(params)
    if sol is None:
        return None
    order, idx = [], routing.Start(0)
    while not routing.IsEnd(idx):
        node = manager.IndexToNode(idx)
        if node:
            order.append(node - 1)
        idx = sol.Value(routing.NextVar(idx))
    if sorted(k // 2 for k in order) != list(range(problem.n_pieces)):
        return None
    if not math.isfinite(order_cost(problem, order)):
        return None
    return order


def solve_order(problem: OrderProblem) -> list[int] | None:
    """The least-cost order of the oriented pieces (exact up to `EXACT_MAX_PIECES`, OR-tools'
    local optimum above, None when neither applies)."""
    p = problem.n_pieces
    if p == 0:
        return []
    if p <= EXACT_MAX_PIECES:
        return _held_karp(problem) or None
    if p > ORTOOLS_MAX_PIECES:
        return None
    return _ortools(problem)
