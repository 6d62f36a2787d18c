"""Baseline `discard`: obstacle cells removed, the sweep routed round them (SPEC §6)."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from eaoa.errors import UserInputError
from eaoa.path import Path, SegmentKind
from eaoa.planners.discard import plan_discard
from eaoa.topview.types import CoveragePlan, Grid

L, W, H = 11.5, 16.667, 10.5


def make_grid(n_rows: int, n_cols: int, kept=None, angle: float = 90.0, origin=(0.0, 0.0)) -> Grid:
    kept = np.ones((n_rows, n_cols), dtype=bool) if kept is None else np.asarray(kept, dtype=bool)
    return Grid(np.array(origin, dtype=float), angle, W, L, kept.astype(float), kept)


def boustrophedon(grid: Grid, altitude: float = H) -> CoveragePlan:
    """Column after column through the kept cells, alternating direction (a phase-1 stand-in)."""
    cells, lines, kinds = [], [], []
    line = 0
    for c in range(grid.n_cols):
        rows = np.flatnonzero(grid.kept[:, c])
        if rows.size == 0:
            continue
        if line % 2:
            rows = rows[::-1]
        for i, r in enumerate(rows):
            if cells:
                kinds.append(int(SegmentKind.SWEEP if i else SegmentKind.TRANSITION))
            cells.append((r, c))
            lines.append(line)
        line += 1
    cells = np.array(cells, dtype=int)
    xy = grid.centres(cells[:, 0], cells[:, 1])
    path = Path(np.column_stack([xy, np.full(len(xy), altitude)]), np.array(kinds, dtype=np.int8))
    return CoveragePlan(grid, path, cells, np.arange(len(cells)), np.array(lines))


def blocked_union(grid: Grid, blocked: np.ndarray):
    return shapely.union_all(
        [shapely.Polygon(grid.cell_corners(r, c)) for r, c in np.argwhere(blocked)]
    )


def crosses_blocked(path: Path, grid: Grid, blocked: np.ndarray) -> bool:
    if not blocked.any():
        return False
    # touching counts: a path through a blocked cell's corner grazes the inflated obstacle
    return bool(
        shapely.LineString(path.points[:, :2]).distance(blocked_union(grid, blocked)) < 1e-6
    )


def visits_in_order(path: Path, centres: np.ndarray) -> bool:
    """Each centre is a path vertex, at increasing vertex indices."""
    pos = -1
    for p in centres:
        hits = np.flatnonzero(np.linalg.norm(path.points[pos + 1 :, :2] - p, axis=1) < 1e-6)
        if hits.size == 0:
            return False
        pos += 1 + int(hits[0])
    return True


def check_invariants(grid: Grid, blocked: np.ndarray, res) -> None:
    cov = boustrophedon(grid)
    assert res.method == "discard"
    assert not crosses_blocked(res.path, grid, blocked)
    np.testing.assert_allclose(res.path.points[:, 2], H)
    keep = ~blocked[cov.cells[:, 0], cov.cells[:, 1]]
    kept_cells = {(int(r), int(c)) for r, c in cov.cells[keep]}
    uncovered = set(res.uncovered_cells)
    remaining = [rc for rc in map(tuple, cov.cells[keep].tolist()) if rc not in uncovered]
    assert visits_in_order(res.path, grid.centres(*np.array(remaining).T))
    # every uncovered cell is either blocked or was reported as cut off
    assert uncovered >= {(int(r), int(c)) for r, c in np.argwhere(blocked & grid.kept)}
    assert (uncovered - {(int(r), int(c)) for r, c in np.argwhere(blocked)}) <= kept_cells
    if not res.warnings:
        assert uncovered == {(int(r), int(c)) for r, c in np.argwhere(blocked & grid.kept)}


def test_no_obstacle_keeps_phase1_path():
    grid = make_grid(10, 6)
    cov = boustrophedon(grid)
    res = plan_discard(cov, np.zeros((10, 6), bool), H)
    np.testing.assert_allclose(res.path.points, cov.path.points)
    np.testing.assert_array_equal(res.path.kinds, cov.path.kinds)
    assert res.uncovered_cells == ()


def test_single_blocked_cell_detour_is_two_cell_widths_longer():
    # 3 columns x 5 rows, cell (2, 1) blocked, mid-sweep: the link (1,1) -> (3,1) (2L) becomes
    # W + 2L + W (the diagonals would cut the blocked cell's corners), every other link unchanged.
    grid = make_grid(5, 3)
    blocked = np.zeros((5, 3), bool)
    blocked[2, 1] = True
    cov = boustrophedon(grid)
    res = plan_discard(cov, blocked, H)
    check_invariants(grid, blocked, res)
    assert res.path.length_m == pytest.approx(cov.path.length_m + 2 * W, abs=1e-9)
    assert res.uncovered_cells == ((2, 1),)
    assert SegmentKind.DETOUR in res.path.kinds
    # the detour's collinear points are simplified: (1,1) (1,c) (3,c) (3,1)
    assert np.count_nonzero(res.path.kinds == SegmentKind.DETOUR) == 3


def test_rectangle_with_blocked_cells():
    grid = make_grid(10, 6)
    blocked = np.zeros((10, 6), bool)
    blocked[[4, 5, 7, 0, 9], [2, 2, 4, 3, 5]] = True
    res = plan_discard(boustrophedon(grid), blocked, H)
    check_invariants(grid, blocked, res)
    assert set(res.uncovered_cells) == {(4, 2), (5, 2), (7, 4), (0, 3), (9, 5)}


def test_rotated_grid_l_shape():
    kept = np.ones((10, 6), bool)
    kept[5:, 3:] = False  # L-shape
    grid = make_grid(10, 6, kept, angle=33.0, origin=(120.0, -40.0))
    blocked = np.zeros((10, 6), bool)
    blocked[[4, 2, 6, 8], [2, 4, 1, 0]] = True
    res = plan_discard(boustrophedon(grid), blocked, H)
    check_invariants(grid, blocked, res)


def test_hole_may_be_flown_over():
    kept = np.ones((8, 6), bool)
    kept[3:5, 2:4] = False  # a hole in the area (no obstacle)
    grid = make_grid(8, 6, kept)
    blocked = np.zeros((8, 6), bool)
    blocked[[2, 5], [2, 3]] = True
    res = plan_discard(boustrophedon(grid), blocked, H)
    check_invariants(grid, blocked, res)


def test_diagonal_link_through_blocked_corner_is_rerouted():
    # 4 rows x 3 cols, (3, 0) blocked: the shortened link (2, 0) -> (3, 1) would be the diagonal
    # through the blocked cell's corner; the detour (2,0) -> (2,1) -> (3,1) (W + L) replaces the
    # phase-1 link (2,0) -> (3,0) -> (3,1) (L + W), so the length is unchanged.
    grid = make_grid(4, 3)
    blocked = np.zeros((4, 3), bool)
    blocked[3, 0] = True
    cov = boustrophedon(grid)
    res = plan_discard(cov, blocked, H)
    check_invariants(grid, blocked, res)
    assert res.path.length_m == pytest.approx(cov.path.length_m, abs=1e-9)
    assert np.count_nonzero(res.path.kinds == SegmentKind.DETOUR) == 2


def test_wall_cuts_off_cells_with_warning():
    # a full-height wall in column 3 of 5: columns 0-2 (18 cells) stay, column 4 (6) is cut off
    grid = make_grid(6, 5)
    blocked = np.zeros((6, 5), bool)
    blocked[:, 3] = True
    res = plan_discard(boustrophedon(grid), blocked, H)
    assert res.warnings
    check_invariants(grid, blocked, res)
    assert set(res.uncovered_cells) == {(r, c) for r in range(6) for c in (3, 4)}
    cols = np.round((res.path.points[:, 0] + W / 2) / -W).astype(int)  # angle 90: x = -(c+.5)W
    assert set(cols.tolist()) == {0, 1, 2}


def test_no_fly_zone_respected_by_detour():
    grid = make_grid(5, 3)
    blocked = np.zeros((5, 3), bool)
    blocked[2, 1] = True
    # a no-fly zone over the right column's middle: the detour must go left
    c = grid.centres([2], [2])[0]
    zone = shapely.box(c[0] - 3, c[1] - 3, c[0] + 3, c[1] + 3)
    res = plan_discard(boustrophedon(grid), blocked, H, no_fly=[zone])
    check_invariants(grid, blocked, res)
    line = shapely.LineString(res.path.points[:, :2])
    assert not line.intersects(zone)


def test_bad_inputs():
    grid = make_grid(4, 3)
    cov = boustrophedon(grid)
    with pytest.raises(UserInputError, match="blocked has shape"):
        plan_discard(cov, np.zeros((3, 3), bool), H)
    with pytest.raises(UserInputError, match="altitude"):
        plan_discard(cov, np.zeros((4, 3), bool), -1.0)


@settings(max_examples=40, deadline=None)
@given(
    mask=st.lists(st.booleans(), min_size=60, max_size=60),
    angle=st.sampled_from([0.0, 90.0, 17.0]),
)
def test_random_blocked_masks(mask, angle):
    blocked = np.array(mask).reshape(10, 6) & (np.arange(60).reshape(10, 6) % 3 == 0)
    grid = make_grid(10, 6, angle=angle)
    cov = boustrophedon(grid)
    if blocked[cov.cells[:, 0], cov.cells[:, 1]].all():
        return
    res = plan_discard(cov, blocked, H)
    check_invariants(grid, blocked, res)
