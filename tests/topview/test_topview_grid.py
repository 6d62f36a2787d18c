"""Phase-1 grid: cell size, sweep angle, tiling and coverage fractions (SPEC §2)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from _topview_helpers import scenes
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely import affinity
from shapely.geometry import Polygon, box

from eaoa.errors import ScenarioError
from eaoa.topview.grid import build_grid, cell_size, free_region, sweep_angle_longest_side


def test_cell_size_analytic():
    # fov 90° at 10 m: r = 10; k = 1: a square of side 2r/√2
    w, ln = cell_size(10.0, 90.0, 1.0)
    assert w == pytest.approx(20 / math.sqrt(2)) and ln == pytest.approx(20 / math.sqrt(2))


@given(st.floats(1, 200), st.floats(5, 170), st.floats(0.2, 5))
def test_cell_size_inscribed_in_footprint(h, fov, k):
    w, ln = cell_size(h, fov, k)
    r = h * math.tan(math.radians(fov) / 2)
    assert math.hypot(w, ln) == pytest.approx(2 * r, rel=1e-12)  # diagonal = footprint diameter
    assert w / ln == pytest.approx(k, rel=1e-12)


@pytest.mark.parametrize("args", [(0, 62, 1.45), (10, 0, 1.45), (10, 180, 1.45), (10, 62, -1)])
def test_cell_size_rejects(args):
    with pytest.raises(ScenarioError):
        cell_size(*args)


def test_longest_side_paper_rectangle():
    # 100 m across, 115 m along the track: the track is north (90°)
    assert sweep_angle_longest_side(box(0, 0, 100, 115)) == pytest.approx(90.0)
    assert sweep_angle_longest_side(box(0, 0, 115, 100)) == pytest.approx(0.0, abs=1e-9)


@given(st.floats(0, 179.5), st.floats(20, 100), st.floats(1.2, 3))
def test_longest_side_rotated_rectangle(theta, short, ratio):
    rect = affinity.rotate(box(0, 0, short * ratio, short), theta, origin=(0, 0))
    got = sweep_angle_longest_side(rect)
    assert 0 <= got < 180
    d = abs(got - theta) % 180
    assert min(d, 180 - d) < 1e-6


def test_longest_side_concave_uses_min_rotated_rectangle():
    # an L whose bounding rectangle is 50 × 120 (long side north)
    ell = Polygon([(0, 0), (50, 0), (50, 20), (20, 20), (20, 120), (0, 120)])
    assert sweep_angle_longest_side(ell) == pytest.approx(90.0)


def test_paper_1_grid():
    g = build_grid(box(0, 0, 100, 115), (), 16.667, 11.5, 90.0, 0.1)
    assert (g.n_rows, g.n_cols) == (10, 6)
    assert g.kept.all()
    # anchored at the (min u, min w) corner: u = north, w = west → the south-east corner
    assert np.allclose(g.origin, [100, 0], atol=1e-9)
    # the last column sticks 0.002 m out of the area
    last = (100 - 5 * 16.667) / 16.667
    assert np.allclose(g.coverage[:, :5], 1.0) and np.allclose(g.coverage[:, 5], last)


def _oracle_coverage(g, area, nfz):
    free = free_region(area, nfz)
    out = np.zeros((g.n_rows, g.n_cols))
    for r in range(g.n_rows):
        for c in range(g.n_cols):
            cell = Polygon(g.cell_corners(r, c))
            out[r, c] = cell.intersection(free).area / cell.area
    return out


@settings(max_examples=40, deadline=None)
@given(scenes(), st.floats(0.0, 0.6))
def test_coverage_matches_per_cell_oracle(scene, min_cov):
    area, nfz, cw, cl, angle = scene
    g = build_grid(area, nfz, cw, cl, angle, min_cov)
    oracle = _oracle_coverage(g, area, nfz)
    assert np.allclose(g.coverage, oracle, atol=1e-9)
    expected = (oracle >= min_cov) & (oracle > 0)
    clear = (np.abs(oracle - min_cov) > 1e-9) & (oracle > 1e-9)  # away from the threshold
    assert np.array_equal(g.kept[clear], expected[clear])
    # the cells tile a rectangle holding the whole area: their free parts sum to the free area
    free_area = free_region(area, nfz).area
    assert g.coverage.sum() * cw * cl == pytest.approx(free_area, rel=1e-9)
    # the grid is the area's bounding rectangle in the track frame, no extra row or column
    pts = shapely.get_coordinates(area.exterior) - g.origin
    pu, pw = pts @ g.u, pts @ g.w
    assert pu.min() == pytest.approx(0, abs=1e-7) and pw.min() == pytest.approx(0, abs=1e-7)
    assert (g.n_rows - 1) * cl < pu.max() + 1e-7 <= g.n_rows * cl + 2e-7
    assert (g.n_cols - 1) * cw < pw.max() + 1e-7 <= g.n_cols * cw + 2e-7


def test_holes_and_concave_area():
    outer = [(0, 0), (60, 0), (60, 60), (0, 60)]
    hole = [(20, 20), (40, 20), (40, 40), (20, 40)]
    g = build_grid(Polygon(outer, [hole]), (), 10, 10, 0.0, 0.1)
    assert (g.n_rows, g.n_cols) == (6, 6)
    # cells in the hole have no coverage and are dropped (rows/cols 2–3)
    assert not g.kept[2:4, 2:4].any() and g.kept.sum() == 32


def test_min_coverage_zero_keeps_only_cells_touching_the_free_area():
    tri = Polygon([(0, 0), (40, 0), (0, 40)])
    g = build_grid(tri, (), 10, 10, 0.0, 0.0)
    assert np.array_equal(g.kept, g.coverage > 0)
    assert not g.kept.all()  # the far corner cell of the bounding square is outside


@pytest.mark.parametrize(
    "kwargs",
    [dict(cell_width=0), dict(cell_length=-1), dict(min_coverage=1.5), dict(angle_deg=math.nan)],
)
def test_build_grid_rejects(kwargs):
    args = dict(cell_width=5.0, cell_length=5.0, angle_deg=0.0, min_coverage=0.1) | kwargs
    with pytest.raises(ScenarioError):
        build_grid(box(0, 0, 10, 10), (), **args)


def test_build_grid_rejects_empty_area():
    with pytest.raises(ScenarioError, match="area"):
        build_grid(Polygon(), (), 1, 1, 0, 0.1)
