"""Baseline `egcpp` (EG-CPP, the paper's ref. [31]): coverage, safety, determinism, optimality."""

from __future__ import annotations

import heapq
import itertools
import math

import numpy as np
import pytest
import shapely

from eaoa.energy.parameters import PAPER_LINEAR
from eaoa.errors import InfeasibleError, UserInputError
from eaoa.path import SegmentKind
from eaoa.planners.egcpp import EgcppSearchSpace, plan_egcpp
from eaoa.planners.gridgraph import build_grid_graph
from eaoa.topview.types import Grid

L, W, H = 11.5, 16.667, 10.0
LAM, GAM = PAPER_LINEAR["lambda"], PAPER_LINEAR["gamma"]


def make_grid(n_rows, n_cols, kept=None, angle=90.0, cell=(W, L)) -> Grid:
    kept = np.ones((n_rows, n_cols), bool) if kept is None else np.asarray(kept, bool)
    return Grid(np.zeros(2), angle, cell[0], cell[1], kept.astype(float), kept)


def energy(points, lam=LAM, gamma=GAM) -> float:
    """SPEC §7 / Eq. 12: λ·T + γ·ΣΦ, zero-length segments merged.

    Φ = π − arccos(law of cosines) is the angle between consecutive segments; it is computed here
    as atan2(|v1 × v2|, v1 · v2), which is exact near 0° where arccos loses ~1e-8 rad.
    """
    p = np.asarray(points, float)
    if p.shape[1] == 2:
        p = np.column_stack([p, np.zeros(len(p))])
    seg = np.linalg.norm(np.diff(p, axis=0), axis=1)
    p = p[np.concatenate([[True], seg > 1e-9])]
    v = np.diff(p, axis=0)
    total = lam * np.linalg.norm(v, axis=1).sum()
    if len(v) >= 2:
        cross = np.linalg.norm(np.cross(v[:-1], v[1:]), axis=1)
        dot = np.einsum("ij,ij->i", v[:-1], v[1:])
        total += gamma * np.degrees(np.arctan2(cross, dot)).sum()
    return float(total)


def blocked_union(grid, blocked):
    return shapely.union_all(
        [shapely.Polygon(grid.cell_corners(r, c)) for r, c in np.argwhere(blocked)]
    )


def check_plan(grid, free, blocked, res):
    pts = res.path.points
    np.testing.assert_allclose(pts[:, 2], H)
    # every free cell centre is a vertex of the path
    centres = grid.centres(*np.nonzero(free))
    d = np.linalg.norm(centres[:, None, :] - pts[None, :, :2], axis=2).min(axis=1)
    assert d.max() < 1e-6
    # every vertex is a free cell centre, and every move joins 8-adjacent cells
    all_c = grid.centres().reshape(-1, 2)
    idx = np.linalg.norm(pts[:, None, :2] - all_c[None], axis=2).argmin(axis=1)
    rc = np.column_stack(np.unravel_index(idx, free.shape))
    assert free[rc[:, 0], rc[:, 1]].all()
    assert np.abs(np.diff(rc, axis=0)).max() <= 1
    if blocked.any():
        line = shapely.LineString(pts[:, :2])
        assert line.distance(blocked_union(grid, blocked)) > 1e-6
    assert set(res.uncovered_cells) == {tuple(map(int, c)) for c in np.argwhere(grid.kept & ~free)}
    assert res.search.cost_kj == pytest.approx(energy(pts), rel=1e-12, abs=1e-12)


# --- independent oracle pieces -------------------------------------------------------------


def legal(a, b, free, blocked):
    (r1, c1), (r2, c2) = a, b
    if max(abs(r1 - r2), abs(c1 - c2)) != 1 or not (free[a] and free[b]):
        return False
    if r1 != r2 and c1 != c2:
        return not (blocked[r1, c2] or blocked[r2, c1])
    return True


def step_vec(a, b):
    return np.array([(b[0] - a[0]) * L, (b[1] - a[1]) * W])


def turn_deg(v1, v2):
    c = np.dot(v1, v2) / (np.linalg.norm(v1) * np.linalg.norm(v2))
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


def heading_free_energy(src, free, blocked):
    """Dijkstra over (cell, last step) in pure Python: least λ·length + γ·turns to every cell."""
    cells = [tuple(map(int, c)) for c in np.argwhere(free)]
    best = {c: math.inf for c in cells}
    best[src] = 0.0
    heap = [(0.0, src, None)]
    seen = set()
    while heap:
        e, c, v = heapq.heappop(heap)
        if (c, v) in seen:
            continue
        seen.add((c, v))
        best[c] = min(best[c], e)
        for dr, dc in itertools.product((-1, 0, 1), repeat=2):
            n = (c[0] + dr, c[1] + dc)
            if (dr or dc) and n in best and legal(c, n, free, blocked):
                w = step_vec(c, n)
                cost = LAM * np.linalg.norm(w) + (
                    0.0 if v is None else GAM * turn_deg(np.array(v), w)
                )
                heapq.heappush(heap, (e + cost, n, (float(w[0]), float(w[1]))))
    return best


def brute_force(grid, free, blocked, starts):
    """Least energy over every visit order allowed by the search's move rule (≤ 7 cells)."""
    graph = build_grid_graph(grid, free, forbidden=blocked)
    space = EgcppSearchSpace(grid, graph, LAM, GAM)
    cells = [tuple(map(int, c)) for c in np.argwhere(free)]
    node = {c: i for i, c in enumerate(map(tuple, graph.cells.tolist()))}
    ef = {c: heading_free_energy(c, free, blocked) for c in cells}
    best = math.inf
    for perm in itertools.permutations(cells):
        if perm[0] not in starts:
            continue
        visited = {perm[0]}
        poly = [perm[0]]
        ok = True
        for cur, nxt in itertools.pairwise(perm):
            nbrs = [c for c in cells if c not in visited and legal(cur, c, free, blocked)]
            if nbrs:
                if nxt not in nbrs:
                    ok = False
                    break
                poly.append(nxt)
            else:
                e_min = min(ef[cur][c] for c in cells if c not in visited)
                if ef[cur][nxt] > e_min + 1e-9 * (1 + e_min):
                    ok = False
                    break
                route = [tuple(graph.cells[k]) for k in space.jump_route(node[cur], node[nxt])]
                assert all(c in visited for c in route[1:-1])
                poly.extend(route[1:])
            visited.add(nxt)
        if ok:
            rc = np.array(poly)
            best = min(best, energy(grid.centres(rc[:, 0], rc[:, 1])))
    return best


# --- tests ----------------------------------------------------------------------------------


def test_rectangle_with_blocked_cells_covers_every_free_cell():
    grid = make_grid(10, 6)
    blocked = np.zeros((10, 6), bool)
    blocked[[4, 5, 2, 8], [2, 2, 4, 0]] = True
    free = grid.kept & ~blocked
    res = plan_egcpp(grid, free, H, node_budget=20_000)
    assert res.method == "egcpp"
    check_plan(grid, free, blocked, res)
    assert res.search.nodes <= 20_000
    assert res.proven_optimal is False


def test_deterministic():
    grid = make_grid(10, 6)
    blocked = np.zeros((10, 6), bool)
    blocked[[4, 7], [3, 1]] = True
    free = grid.kept & ~blocked
    a = plan_egcpp(grid, free, H, node_budget=5_000)
    b = plan_egcpp(grid, free, H, node_budget=5_000)
    np.testing.assert_array_equal(a.path.points, b.path.points)
    np.testing.assert_array_equal(a.path.kinds, b.path.kinds)
    assert a.search == b.search and a.proven_optimal == b.proven_optimal


def test_l_shape_and_hole():
    kept = np.ones((8, 6), bool)
    kept[4:, 3:] = False  # L-shape
    grid = make_grid(8, 6, kept, angle=20.0)
    blocked = np.zeros((8, 6), bool)
    blocked[2, 2] = True
    free = kept & ~blocked
    check_plan(grid, free, blocked, plan_egcpp(grid, free, H, node_budget=5_000))

    kept = np.ones((7, 7), bool)
    kept[2:5, 2:5] = False  # a hole: not an obstacle, diagonals may cut its corners
    grid = make_grid(7, 7, kept)
    blocked = np.zeros((7, 7), bool)
    blocked[0, 3] = True
    free = kept & ~blocked
    check_plan(grid, free, blocked, plan_egcpp(grid, free, H, node_budget=5_000))


@pytest.mark.parametrize(
    "shape, blocked_cells, kept_off",
    [
        ((3, 3), [(1, 1), (0, 2)], []),  # 7 free cells round a blocked centre
        ((2, 3), [], []),  # 6 free cells
        ((3, 3), [(1, 0)], [(2, 2)]),  # 7 free cells, one not kept
        ((1, 7), [], []),  # a single line
    ],
)
def test_optimum_matches_brute_force(shape, blocked_cells, kept_off):
    kept = np.ones(shape, bool)
    for c in kept_off:
        kept[c] = False
    grid = make_grid(*shape, kept)
    blocked = np.zeros(shape, bool)
    for c in blocked_cells:
        blocked[c] = True
    free = kept & ~blocked
    res = plan_egcpp(grid, free, H, node_budget=200_000)
    assert res.proven_optimal is True
    check_plan(grid, free, blocked, res)
    starts = set(res.search.start_cells)
    assert res.search.cost_kj == pytest.approx(brute_force(grid, free, blocked, starts), rel=1e-12)


def test_all_start_cells_brute_force_and_jumps():
    # a U-shaped region where dead ends force jumps over visited cells
    kept = np.array([[1, 0, 1], [1, 0, 1], [1, 1, 1]], bool)
    grid = make_grid(3, 3, kept)
    blocked = np.zeros((3, 3), bool)
    free = kept.copy()
    starts = [tuple(map(int, c)) for c in np.argwhere(free)]
    res = plan_egcpp(grid, free, H, start_cells=starts, node_budget=100_000)
    assert res.proven_optimal is True
    check_plan(grid, free, blocked, res)
    assert res.search.cost_kj == pytest.approx(
        brute_force(grid, free, blocked, set(starts)), rel=1e-12
    )


def test_jump_energies_match_independent_dijkstra():
    kept = np.ones((5, 5), bool)
    kept[1:3, 1:4] = False
    grid = make_grid(5, 5, kept)
    blocked = np.zeros((5, 5), bool)
    blocked[3, 2] = True
    free = kept & ~blocked
    graph = build_grid_graph(grid, free, forbidden=blocked)
    space = EgcppSearchSpace(grid, graph, LAM, GAM)
    for i, src in enumerate(map(tuple, graph.cells.tolist())):
        oracle = heading_free_energy(src, free, blocked)
        e, _, _ = space.jumps_from(i)
        expect = np.array([oracle[tuple(c)] for c in graph.cells.tolist()])
        np.testing.assert_allclose(e, expect, rtol=1e-12)
        # the route's own energy is the least energy
        for j in range(0, graph.n_nodes, 3):
            rc = graph.cells[space.jump_route(i, j)]
            assert energy(grid.centres(rc[:, 0], rc[:, 1])) == pytest.approx(e[j], rel=1e-12)


@pytest.mark.parametrize(
    "shape, blocked_cells", [((3, 3), []), ((2, 4), [(0, 1)]), ((3, 3), [(1, 1)])]
)
def test_pruning_changes_nothing(shape, blocked_cells):
    grid = make_grid(*shape)
    blocked = np.zeros(shape, bool)
    for c in blocked_cells:
        blocked[c] = True
    free = grid.kept & ~blocked
    a = plan_egcpp(grid, free, H, node_budget=10**7)
    b = plan_egcpp(grid, free, H, node_budget=10**7, prune=False)
    assert a.proven_optimal and b.proven_optimal
    assert a.search.cost_kj == b.search.cost_kj
    np.testing.assert_array_equal(a.path.points, b.path.points)
    assert a.search.nodes < b.search.nodes


def test_bigger_budget_never_worse():
    grid = make_grid(8, 6)
    blocked = np.zeros((8, 6), bool)
    blocked[[3, 5], [2, 4]] = True
    free = grid.kept & ~blocked
    costs = [
        plan_egcpp(grid, free, H, node_budget=b).search.cost_kj
        for b in (5, 60, 400, 3_000, 20_000)
    ]
    assert all(b <= a for a, b in itertools.pairwise(costs))


def test_tiny_budget_still_gives_a_complete_path():
    grid = make_grid(6, 5)
    free = grid.kept.copy()
    res = plan_egcpp(grid, free, H, node_budget=1)
    assert res.proven_optimal is False
    check_plan(grid, free, np.zeros_like(free), res)


def test_no_fly_zone_never_entered():
    grid = make_grid(6, 6)
    # a zone round the corner shared by cells (2,2),(2,3),(3,2),(3,3): no diagonal across it
    corner = grid.origin + 3 * W * grid.w + 3 * L * grid.u
    zone = shapely.Point(corner).buffer(2.0)
    free = grid.kept.copy()
    res = plan_egcpp(grid, free, H, node_budget=5_000, no_fly=[zone])
    check_plan(grid, free, np.zeros_like(free), res)
    assert not shapely.LineString(res.path.points[:, :2]).intersects(zone)


def test_disconnected_cells_reported_and_progress_called():
    grid = make_grid(5, 5)
    blocked = np.zeros((5, 5), bool)
    blocked[:, 3] = True  # column 4 cut off
    free = grid.kept & ~blocked
    calls = []
    res = plan_egcpp(grid, free, H, node_budget=3_000, progress=lambda n, b: calls.append((n, b)))
    assert res.warnings
    assert set(res.uncovered_cells) == {(r, c) for r in range(5) for c in (3, 4)}
    assert calls[-1] == (res.search.nodes, 3_000)
    kinds = set(res.path.kinds.tolist())
    assert kinds <= {int(SegmentKind.SWEEP), int(SegmentKind.TRANSITION)}


def test_phase1_start_added_to_default_starts():
    grid = make_grid(4, 4)
    free = grid.kept.copy()
    res = plan_egcpp(grid, free, H, node_budget=500, phase1_start=(1, 2))
    assert res.search.start_cells == ((0, 0), (0, 3), (3, 0), (3, 3), (1, 2))


def test_bad_inputs():
    grid = make_grid(4, 4)
    free = grid.kept.copy()
    free[1, 1] = False
    with pytest.raises(UserInputError, match="free has shape"):
        plan_egcpp(grid, free[:3], H)
    with pytest.raises(UserInputError, match="start cell"):
        plan_egcpp(grid, free, H, start_cells=[(1, 1)])
    with pytest.raises(UserInputError, match="node_budget"):
        plan_egcpp(grid, free, H, node_budget=0)
    with pytest.raises(UserInputError, match="altitude"):
        plan_egcpp(grid, free, 0.0)
    with pytest.raises(InfeasibleError):
        plan_egcpp(grid, np.zeros_like(free), H)
