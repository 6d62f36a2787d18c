"""Baseline `egcpp` (SPEC §6): EG-CPP, the energy-aware grid planner of the paper's ref. [31].

EG-CPP (Cabreira, Ferreira, Di Franco & Buttazzo) extends the wavefront planner of Valente et al.
(the paper's ref. [25]): a flood-fill wavefront from a goal cell, then a recursive search that
from the current cell tries the unvisited neighbours, with the cost of a move given by an energy
function (distance and turning), several start cells, branch-and-bound pruning and an
incremental cost. Obstacle cells are removed from the grid (they stay uncovered).

What is searched here, precisely:

- Nodes are the free cells (kept and not blocked) of the largest 8-connected part of the free
  grid; a diagonal move never cuts a blocked cell's corner and no move enters a no-fly polygon.
- The cost of a path is its energy in the shape of Eq. 12, ``lam·length + gamma·Σ turn[deg]``,
  with ``lam`` and ``gamma`` the scenario's energy model's cost of a metre and of a degree
  (`eaoa.topview.costs.edge_costs`: exact for ``linear``, ``zeng``, ``difranco``, measured
  on the trajectory for ``flight``; SPEC §18), where the
  turn at a vertex is the angle between the metric directions of the moves in and out (SPEC §7).
  The path is open: it ends at its last new cell.
- From the current cell the search must move to an unvisited neighbour if there is one (every
  neighbour is a branch). Only when none is left does it jump to the nearest unvisited cells (the
  least heading-free energy; every tie is a branch) along that least-energy route over the free
  grid; the route passes only visited cells and its cost (length, its own turns and the turn
  into it) is counted.
- Branches are tried in increasing move cost, ties broken by the larger wavefront value (hop
  count from the goal, BFS, as in Valente: far cells first, so the path tends to end near the
  goal), then by the cell index.
- Branch-and-bound: a partial path is pruned when ``cost + lam·min(cell_length, cell_width)·
  remaining_cells >= best`` (each remaining cell needs at least one move of at least that
  length). The cost is kept incrementally on an explicit stack (no Python recursion).
- Start cells: by default the free cells nearest the four corners of the grid (≤ 4) plus the
  phase-1 start cell; the node budget is shared out evenly between them, what a start leaves
  unused passing to the next ones, and the best path found so far prunes every later start.
- The budget counts expanded search nodes, not seconds, so the result is deterministic. When
  every start's search ends within it, the path is optimal over this search space
  (``PlanResult.proven_optimal``).
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable, Sequence

import numpy as np
import shapely
from scipy.sparse.csgraph import connected_components, shortest_path

from eaoa.energy import get_model
from eaoa.errors import InfeasibleError, UserInputError
from eaoa.path import Path, SegmentKind
from eaoa.planners.gridgraph import (
    DIRECTIONS,
    GridGraph,
    build_grid_graph,
    direction_turn_deg,
    energy_state_graph,
    min_energy_routes,
    no_fly_geometries,
    route_cells,
)
from eaoa.planners.types import PlanResult, SearchStats
from eaoa.topview.costs import edge_costs
from eaoa.topview.types import Grid

__all__ = ["DEFAULT_NODE_BUDGET", "EgcppSearchSpace", "plan_egcpp"]

log = logging.getLogger(__name__)

#: The search's edge costs when none are given: the default energy model's (``linear``), per
#: metre [kJ/m] and per degree of turn [kJ/deg] (`eaoa.topview.costs.edge_costs`).
DEFAULT_COSTS = edge_costs(get_model(), 8.0, 30.0)
#: Expanded nodes of the default run: about 10 s on a 75-cell grid here (≈ 2 µs a node on the
#: 2-core test machine under load; SPEC §12).  Measured with 8x10 cells, one blocked.
DEFAULT_NODE_BUDGET = 5_000_000
_NO_HEADING = 8
_TIE = 1e-9
_PROGRESS_EVERY = 1 << 16


class EgcppSearchSpace:
    """The graph, move costs and jump routes that the EG-CPP search runs on.

    Built once per plan; exposed so that tests and benchmarks can enumerate the same space.

    Attributes
    ----------
    graph : the move graph over the covered free cells
    n : number of nodes
    neighbours : per node, the list of ``(node, direction, lam·length)`` moves [kJ]
    turn_kj : ``turn_kj[d_in][d_out]`` = gamma·turn [kJ]; row 8 (no heading yet) is all zero
    min_step_kj : lam·(shortest move) — the per-cell lower bound of the pruning test [kJ]
    """

    def __init__(self, grid: Grid, graph: GridGraph, lam: float, gamma: float):
        self.grid = grid
        self.graph = graph
        self.n = graph.n_nodes
        self.lam = lam
        self.gamma = gamma
        move_kj = lam * graph.length
        nbr: list[list[tuple[int, int, float]]] = [[] for _ in range(self.n)]
        for s, t, d, c in zip(
            graph.src.tolist(),
            graph.dst.tolist(),
            graph.direction.tolist(),
            move_kj.tolist(),
            strict=True,
        ):
            nbr[s].append((t, d, c))
        self.neighbours = nbr
        turn = gamma * direction_turn_deg(grid)
        self.turn_kj = [*turn.tolist(), [0.0] * 8]
        self.min_step_kj = lam * min(grid.cell_length, grid.cell_width)
        self._state_graph = None
        self._jumps: dict[int, tuple[np.ndarray, list[int], np.ndarray]] = {}
        self._lists: dict[int, tuple[list[int], list[float], list[int]]] = {}
        self._first_dir: dict[tuple[int, int], int] = {}
        self._dir_of = {step: d for d, step in enumerate(DIRECTIONS)}

    def jumps_from(self, source: int) -> tuple[np.ndarray, list[int], np.ndarray]:
        """Least-energy routes from ``source`` with no initial heading: (energy (N,) [kJ],
        last heading per node, state predecessor tree). Cached."""
        hit = self._jumps.get(source)
        if hit is None:
            if self._state_graph is None:
                self._state_graph = energy_state_graph(self.graph, self.grid, self.lam, self.gamma)
            energy, last_dir, pred = min_energy_routes(self._state_graph, self.n, source)
            hit = (energy, last_dir.tolist(), pred)
            self._jumps[source] = hit
        return hit

    def jump_lists(self, source: int) -> tuple[list[int], list[float], list[int]]:
        """For the search's hot loop: (targets by increasing energy, energy [kJ], last heading)."""
        hit = self._lists.get(source)
        if hit is None:
            energy, last_dir, _ = self.jumps_from(source)
            order = np.argsort(energy, kind="stable").tolist()
            hit = (order, energy.tolist(), last_dir)
            self._lists[source] = hit
        return hit

    def jump_route(self, source: int, target: int) -> list[int]:
        """Nodes of the jump route ``source → target`` (both included)."""
        _, last_dir, pred = self.jumps_from(source)
        return route_cells(pred, self.n, source, target, last_dir[target])

    def first_dir(self, source: int, target: int) -> int:
        """Heading of the first move of the jump route ``source → target``."""
        key = (source, target)
        d = self._first_dir.get(key)
        if d is None:
            a, b = self.jump_route(source, target)[:2]
            step = tuple((self.graph.cells[b] - self.graph.cells[a]).tolist())
            d = self._dir_of[step]
            self._first_dir[key] = d
        return d

    def wavefront(self, goal: int) -> list[int]:
        """Hop count (BFS on the 8-connected free grid) from ``goal`` to every node."""
        hops = shortest_path(self.graph.csr(), unweighted=True, indices=goal)
        hops[~np.isfinite(hops)] = -1
        return hops.astype(int).tolist()


class _Search:
    """Depth-first branch-and-bound over `EgcppSearchSpace`, sharing the incumbent across starts."""

    def __init__(self, space: EgcppSearchSpace, prune: bool, progress, budget: int):
        self.space = space
        self.prune = prune
        self.progress = progress
        self.budget = budget
        self.best = math.inf
        self.best_moves: list[tuple] | None = None
        self.best_start = -1
        self.nodes = 0

    def run(self, start: int, allowance: int, wave: list[int], first_leaf: bool = False) -> bool:
        """Search from ``start`` expanding at most ``allowance`` nodes; True if it ran to the end."""
        sp = self.space
        n = sp.n
        nbr = sp.neighbours
        turn = sp.turn_kj
        lbs = sp.min_step_kj
        prune = self.prune
        negwave = [-w for w in wave]
        vis = bytearray(n)
        progress = self.progress
        nodes0 = self.nodes

        def children(cell: int, din: int) -> list[tuple]:
            trow = turn[din]
            out = [(c + trow[d], negwave[m], m, d, -1) for m, d, c in nbr[cell] if not vis[m]]
            if out:
                out.sort()
                return out
            order, energy, last_dir = sp.jump_lists(cell)
            limit = math.inf
            for m in order:  # targets by increasing energy: the first unvisited are the nearest
                if vis[m]:
                    continue
                e = energy[m]
                if e > limit or e == math.inf:
                    break
                if limit == math.inf:
                    limit = e + _TIE * (1.0 + e)
                out.append((e + trow[sp.first_dir(cell, m)], negwave[m], m, last_dir[m], cell))
            out.sort()
            return out

        vis[start] = 1
        nvis = 1
        if n == 1:
            if 0.0 < self.best:
                self.best, self.best_moves, self.best_start = 0.0, [], start
            return True
        stack: list[list] = [[start, _NO_HEADING, 0.0, children(start, _NO_HEADING), 0]]
        moves: list[tuple] = []
        nodes = 0
        best = self.best
        finished = True
        while stack:
            top = stack[-1]
            ch = top[3]
            k = top[4]
            if k == len(ch):
                stack.pop()
                if stack:
                    moves.pop()
                    vis[top[0]] = 0
                    nvis -= 1
                continue
            c = ch[k]
            top[4] = k + 1
            cost = top[2] + c[0]
            if prune and cost + lbs * (n - nvis - 1) >= best:
                top[4] = len(ch)  # branches are sorted by cost: none of the rest can do better
                continue
            if nodes == allowance:
                finished = False
                break
            nodes += 1
            if progress is not None and nodes % _PROGRESS_EVERY == 0:
                progress(nodes0 + nodes, self.budget)
            if nvis + 1 == n:
                if cost < best:
                    best = cost
                    self.best, self.best_moves, self.best_start = cost, [*moves, c], start
                    if first_leaf:
                        break
                continue
            j = c[2]
            vis[j] = 1
            nvis += 1
            moves.append(c)
            stack.append([j, c[3], cost, children(j, c[3]), 0])
        self.nodes += nodes
        return finished


def _check(grid: Grid, free, altitude, lam, gamma, node_budget) -> np.ndarray:
    free = np.asarray(free)
    if free.shape != (grid.n_rows, grid.n_cols):
        raise UserInputError(
            f"egcpp: free has shape {free.shape}, the grid is {grid.n_rows}x{grid.n_cols}"
        )
    if not (np.isfinite(altitude) and altitude > 0):
        raise UserInputError(f"egcpp: altitude must be a positive number of metres, got {altitude}")
    if not (np.isfinite(lam) and lam > 0):
        raise UserInputError(f"egcpp: lambda must be > 0 kJ/m, got {lam}")
    if not (np.isfinite(gamma) and gamma >= 0):
        raise UserInputError(f"egcpp: gamma must be >= 0 kJ/deg, got {gamma}")
    if node_budget is not None and (int(node_budget) != node_budget or node_budget < 1):
        raise UserInputError(f"egcpp: node_budget must be a positive integer, got {node_budget}")
    return free.astype(bool)


def _corner_nodes(grid: Grid, graph: GridGraph) -> list[int]:
    """The node nearest each corner of the grid rectangle (metric), in order sw, se, nw, ne."""
    s = (graph.cells[:, 0] + 0.5) * grid.cell_length
    t = (graph.cells[:, 1] + 0.5) * grid.cell_width
    out: list[int] = []
    for cs in (0.0, grid.n_rows * grid.cell_length):
        for ct in (0.0, grid.n_cols * grid.cell_width):
            i = int(np.argmin(np.hypot(s - cs, t - ct)))
            if i not in out:
                out.append(i)
    return out


def _node(graph: GridGraph, cell, what: str) -> int:
    r, c = (int(v) for v in cell)
    if not (0 <= r < graph.node_of.shape[0] and 0 <= c < graph.node_of.shape[1]):
        raise UserInputError(f"egcpp: {what} {(r, c)} is outside the grid")
    return int(graph.node_of[r, c])


def plan_egcpp(
    grid: Grid,
    free: np.ndarray,
    altitude: float,
    *,
    start_cells: Sequence[tuple[int, int]] | None = None,
    node_budget: int | None = None,
    lam: float = DEFAULT_COSTS.per_m,
    gamma: float = DEFAULT_COSTS.per_deg,
    no_fly=None,
    blocked: np.ndarray | None = None,
    phase1_start: tuple[int, int] | None = None,
    goal_cell: tuple[int, int] | None = None,
    prune: bool = True,
    progress: Callable[[int, int], None] | None = None,
    keep_in=None,
) -> PlanResult:
    """EG-CPP over the free cells (method ``egcpp``; the paper's ref. [31]).

    Parameters
    ----------
    grid : the top-view grid
    free : (n_rows, n_cols) bool, the cells to cover (kept and not blocked)
    altitude : constant flight altitude [m]
    start_cells : (row, col) cells to start from; default the free cells nearest the grid's
        four corners plus ``phase1_start``
    node_budget : expanded search nodes over all starts (default `DEFAULT_NODE_BUDGET`)
    lam, gamma : what a metre flown [kJ/m] and a degree turned [kJ/deg] cost: the scenario's
        energy model's (`eaoa.topview.costs.edge_costs`, the method ``egcpp`` passes them);
        default the default model's (``linear``)
    no_fly : optional no-fly polygons (shapely geometry or sequence of polygons) [m]; no move
        enters one, and a free cell whose centre lies inside one is left uncovered
    blocked : (n_rows, n_cols) bool, obstacle cells whose corners a diagonal must not cut
        (default ``grid.kept & ~free``)
    phase1_start : the cell where phase 1's path starts (added to the default starts)
    goal_cell : the wavefront's goal (default: each run's start cell)
    prune : branch-and-bound pruning on (off only to check it changes nothing)
    progress : called as ``progress(nodes, budget)`` every 65 536 nodes and at the end
    keep_in : optional polygon, the fence of SPEC §14 (`eaoa.topview.fence.keep_in`); no move
        leaves it

    Returns
    -------
    PlanResult
        ``method="egcpp"``; the path at ``altitude`` through every covered cell centre, its
        segments SWEEP (moves to a new cell) or TRANSITION (jumps over visited cells);
        ``uncovered_cells`` the kept cells not covered, sorted; ``proven_optimal``; ``search``
        a `SearchStats` (nodes, node_budget, start_cell, start_cells, and ``cost_kj`` =
        λ·T + γ·ΣΦ of the path under ``lam``, ``gamma``).

    Raises
    ------
    UserInputError
        Inconsistent shapes, non-positive altitude, λ or budget, or a start cell not free.
    InfeasibleError
        No free cell to cover.
    """
    free = _check(grid, free, altitude, lam, gamma, node_budget)
    budget = DEFAULT_NODE_BUDGET if node_budget is None else int(node_budget)
    blocked = grid.kept & ~free if blocked is None else np.asarray(blocked, dtype=bool)
    passable, graph, warnings = _passable(grid, free, blocked, no_fly, keep_in)
    starts = _starts(grid, graph, start_cells, phase1_start)
    goal = None if goal_cell is None else _node(graph, goal_cell, "goal cell")
    if goal is not None and goal < 0:
        raise UserInputError(f"egcpp: goal cell {tuple(goal_cell)} is not a covered free cell")

    space = EgcppSearchSpace(grid, graph, lam, gamma)
    search = _Search(space, prune, progress, budget)
    finished = True
    for k, s in enumerate(starts):
        allowance = (budget - search.nodes) // (len(starts) - k)
        wave = space.wavefront(s if goal is None else goal)
        finished &= search.run(s, allowance, wave)
    if search.best_moves is None:
        # the budget was too small for even one complete path: finish a greedy descent
        s = starts[0]
        search.run(s, space.n, space.wavefront(s if goal is None else goal), first_leaf=True)
        finished = False
    if progress is not None:
        progress(search.nodes, budget)

    path = _emit(space, search.best_start, search.best_moves, float(altitude))
    covered = passable
    uncovered = np.argwhere(grid.kept & ~covered)
    start_rc = tuple(int(v) for v in graph.cells[search.best_start])
    return PlanResult(
        method="egcpp",
        path=path,
        uncovered_cells=tuple((int(r), int(c)) for r, c in uncovered),
        warnings=tuple(warnings),
        proven_optimal=bool(finished),
        search=SearchStats(
            nodes=int(search.nodes),
            node_budget=budget,
            start_cell=start_rc,
            start_cells=tuple(tuple(int(v) for v in graph.cells[s]) for s in starts),
            cost_kj=float(search.best),
        ),
    )


def _passable(grid: Grid, free: np.ndarray, blocked: np.ndarray, no_fly, keep_in):
    """(passable cells, their move graph, warnings): the free cells less those centred in a
    no-fly zone and those cut off from the largest free region (each said once)."""
    warnings: list[str] = []
    passable = free.copy()
    if no_fly is not None and passable.any():
        zone = shapely.union_all(no_fly_geometries(no_fly))
        rr, cc = np.nonzero(passable)
        xy = grid.centres(rr, cc)
        inside = shapely.contains_xy(zone, xy[:, 0], xy[:, 1])
        if inside.any():
            passable[rr[inside], cc[inside]] = False
            warnings.append(f"{int(inside.sum())} free cell(s) centred in a no-fly zone left "
                            "uncovered")
            log.warning("egcpp: %s", warnings[-1])  # the CLI and the page name the method
    graph = build_grid_graph(grid, passable, forbidden=blocked, no_fly=no_fly, keep_in=keep_in)
    if graph.n_nodes == 0:
        raise InfeasibleError("egcpp: no free cell to cover")
    n_comp, labels = connected_components(graph.csr(), directed=False)
    if n_comp > 1:
        cut = labels != int(np.argmax(np.bincount(labels)))
        passable[graph.cells[cut, 0], graph.cells[cut, 1]] = False
        warnings.append(f"{int(cut.sum())} free cell(s) cut off from the main free region left "
                        "uncovered")
        log.warning("egcpp: %s", warnings[-1])
        graph = build_grid_graph(grid, passable, forbidden=blocked, no_fly=no_fly,
                                 keep_in=keep_in)
    return passable, graph, warnings


def _starts(grid: Grid, graph, start_cells, phase1_start) -> list[int]:
    """The search's start nodes: the given cells (each a covered free cell), else the free
    cells nearest the grid's corners and phase 1's start."""
    if start_cells is None:
        starts = _corner_nodes(grid, graph)
        if phase1_start is not None:
            s = _node(graph, phase1_start, "phase1_start")
            if s >= 0 and s not in starts:
                starts.append(s)
        return starts
    starts = []
    for cell in start_cells:
        s = _node(graph, cell, "start cell")
        if s < 0:
            raise UserInputError(f"egcpp: start cell {tuple(cell)} is not a covered free cell")
        if s not in starts:
            starts.append(s)
    if not starts:
        raise UserInputError("egcpp: start_cells is empty")
    return starts


def _emit(space: EgcppSearchSpace, start: int, moves: list[tuple], altitude: float) -> Path:
    """The path of a move list: cell centres (jump routes expanded) at ``altitude``."""
    nodes = [start]
    kinds: list[int] = []
    cur = start
    for move in moves:
        target = move[2]
        if move[4] < 0:
            nodes.append(target)
            kinds.append(int(SegmentKind.SWEEP))
        else:
            route = space.jump_route(cur, target)
            nodes.extend(route[1:])
            kinds.extend([int(SegmentKind.TRANSITION)] * (len(route) - 1))
        cur = target
    rc = space.graph.cells[nodes]
    xy = space.grid.centres(rc[:, 0], rc[:, 1])
    pts = np.column_stack([xy, np.full(len(xy), altitude)])
    return Path(pts, np.array(kinds, dtype=np.int8))
