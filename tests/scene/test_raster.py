"""Raster prisms (eaoa.scene.raster): exact distances against brute-force oracles."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from eaoa.frontal.frame import make_frame
from eaoa.frontal.heatmap import heatmap_from_scene
from eaoa.scene import Box, Scene
from eaoa.scene.raster import (
    HeightGrid,
    RasterPrisms,
    point_box_distance,
    segment_box_distance,
)

coord = st.floats(-20, 20, allow_nan=False, allow_infinity=False)
size = st.floats(0.05, 10, allow_nan=False, allow_infinity=False)


def _sampled(a, b, lo, hi, n=4001):
    """Least distance over n points along a → b to the box [lo, hi] (an upper bound of the true
    least distance, within half a step of it): the point-to-box distance is the norm of the
    point minus its clamp into the box."""
    t = np.linspace(0.0, 1.0, n)[:, None]
    p = a + t * (b - a)
    return float(np.min(np.linalg.norm(p - np.clip(p, lo, hi), axis=1))), np.linalg.norm(b - a) / (
        n - 1
    )


@settings(max_examples=300, deadline=None)
@given(
    a=st.tuples(coord, coord, coord),
    b=st.tuples(coord, coord, coord),
    lo=st.tuples(coord, coord, coord),
    ext=st.tuples(size, size, size),
)
def test_segment_box_distance_matches_dense_sampling(a, b, lo, ext):
    a, b, lo = np.array(a), np.array(b), np.array(lo)
    hi = lo + np.array(ext)
    d = segment_box_distance(a[None], b[None], lo[None], hi[None])[0]
    ref, step = _sampled(a, b, lo, hi)
    # exact: never above any sampled point's distance, never below it by more than half a step
    assert d <= ref + 1e-9
    assert d >= ref - step / 2 - 1e-9


grid_coord = st.integers(-1280, 1280).map(lambda v: v / 64)  # no underflow when squared


@settings(max_examples=200, deadline=None)
@given(p=st.tuples(grid_coord, grid_coord, grid_coord),
       lo=st.tuples(grid_coord, grid_coord, grid_coord), ext=st.tuples(size, size, size))
def test_point_box_distance_is_the_degenerate_segment(p, lo, ext):
    p, lo = np.array(p)[None], np.array(lo)[None]
    hi = lo + np.array(ext)[None]
    d = point_box_distance(p, lo, hi)[0]
    assert segment_box_distance(p, p, lo, hi)[0] == pytest.approx(d, abs=1e-12)
    inside = bool(np.all((p >= lo) & (p <= hi)))
    assert (d == 0.0) == inside


def _grid(seed: int, ny=24, nx=30, res=0.5, flat=True) -> HeightGrid:
    rng = np.random.default_rng(seed)
    top = rng.uniform(0, 12, (ny, nx))
    top[rng.uniform(size=(ny, nx)) < 0.5] = np.nan
    base = 0.0 if flat else rng.uniform(-1, 1, (ny, nx))
    return HeightGrid(top, base, -3.0, 2.0, res)


def _brute(grid: HeightGrid, a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(least sampled distance, half step) of each segment over EVERY obstacle cell of the
    grid, by dense sampling (independent of the blocks, the index and the closed form)."""
    lo, hi = grid.cell_boxes()
    out = np.empty(len(a))
    half = np.empty(len(a))
    for k in range(len(a)):
        t = np.linspace(0.0, 1.0, 801)[:, None]
        p = a[k] + t * (b[k] - a[k])
        q = np.clip(p[:, None, :], lo[None], hi[None])
        out[k] = np.min(np.linalg.norm(p[:, None, :] - q, axis=2))
        half[k] = np.linalg.norm(b[k] - a[k]) / 800 / 2
    return out, half


@pytest.mark.parametrize("flat", [True, False])
def test_scene_clearance_over_blocks_matches_brute_force(flat):
    g = _grid(1, flat=flat)
    rp = RasterPrisms(g, "dsm", block_cells=5)
    scene = Scene(rp.blocks)
    rng = np.random.default_rng(7)
    x0, y0, x1, y1 = g.extent
    a = rng.uniform([x0 - 3, y0 - 3, -1], [x1 + 3, y1 + 3, 15], (60, 3))
    b = rng.uniform([x0 - 3, y0 - 3, -1], [x1 + 3, y1 + 3, 15], (60, 3))
    got = scene.segment_clearance(a, b)
    ref, half = _brute(g, a, b)
    assert np.all(got <= ref + 1e-9)
    assert np.all(got >= ref - half - 1e-9)
    # within max_distance: the same values, inf beyond
    near = scene.segment_clearance(a, b, max_distance=1.0)
    assert np.all(np.isinf(near[got > 1.0]))
    np.testing.assert_allclose(near[got <= 1.0], got[got <= 1.0], atol=1e-12)
    # points, and one block by its own method
    pts = rng.uniform([x0, y0, 0], [x1, y1, 14], (200, 3))
    lo, hi = g.cell_boxes()
    brute_p = np.min(np.linalg.norm(pts[:, None] - np.clip(pts[:, None], lo, hi), axis=2), axis=1)
    np.testing.assert_allclose(scene.point_clearance(pts), brute_p, atol=1e-12)


def test_blocks_partition_the_obstacle_cells():
    g = _grid(3)
    rp = RasterPrisms(g, "dsm", block_cells=4)
    mask = g.obstacle_mask()
    assert len(rp.lo) == mask.sum()
    counts = [b.cell_count for b in rp.blocks]
    assert sum(counts) == mask.sum() and max(counts) <= 16
    cells = {(int(i), int(j)) for i, j in zip(rp.cell_i, rp.cell_j, strict=True)}
    assert len(cells) == mask.sum()
    for blk in rp.blocks:
        lo, hi = blk._cells
        b = np.array(blk.bounds())
        assert np.all(lo >= b[:3] - 1e-12) and np.all(hi <= b[3:] + 1e-12)
        assert blk.footprint().area == pytest.approx(blk.cell_count * g.res**2)


def test_no_obstacle_cell_means_no_block():
    g = HeightGrid(np.full((4, 4), np.nan), 0.0, 0.0, 0.0, 1.0)
    assert len(RasterPrisms(g)) == 0


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), angle=st.floats(0, 360), t0=st.floats(-5, 10),
       width=st.floats(0.1, 8))
def test_silhouette_equals_the_union_of_clipped_cells(seed, angle, t0, width):
    g = _grid(seed, ny=8, nx=9, res=1.0)
    rp = RasterPrisms(g, block_cells=16)
    d = np.array([np.cos(np.radians(angle)), np.sin(np.radians(angle))])
    r = np.array([d[1], -d[0]])
    o = np.array([-4.0, 1.0])
    t1 = t0 + width
    slab = shapely.Polygon([o + t0 * d - 50 * r, o + t1 * d - 50 * r, o + t1 * d + 50 * r,
                            o + t0 * d + 50 * r])
    for blk in rp.blocks:
        lo, hi = blk._cells
        rects = []
        for k in range(len(lo)):
            # the span is closed: a cell that only touches it along an edge is in the silhouette
            # (conservative), so the reference keeps edge contacts too
            sq = shapely.box(lo[k, 0], lo[k, 1], hi[k, 0], hi[k, 1]).intersection(slab)
            if sq.is_empty:
                continue
            s = (shapely.get_coordinates(sq) - o) @ r
            if s.max() > s.min():
                rects.append(shapely.box(s.min(), lo[k, 2], s.max(), hi[k, 2]))
        ref = shapely.union_all(rects) if rects else shapely.Polygon()
        got = blk.silhouette(d, o, inflate=0.0, span=(t0, t1))
        assert got.symmetric_difference(ref).area <= 1e-9 * max(1.0, ref.area)


def test_heatmap_from_raster_matches_analytic_boxes():
    """The frontal heatmap of raster prisms equals that of the same cells typed as boxes."""
    g = _grid(5, ny=10, nx=10, res=1.0)
    rp = RasterPrisms(g, block_cells=3)
    lo, hi = g.cell_boxes()
    boxes = [Box(((a[0], a[1]), (b[0], a[1]), (b[0], b[1]), (a[0], b[1])), 0.0, b[2])
             for a, b in zip(lo, hi, strict=True)]
    frame = make_frame(12.0, 0.0, 15.0, 0.69, 0.375)
    args = dict(origin_xy=(2.0, 5.0), direction_xy=(0.6, 0.8), span=(-1.0, 6.0), clearance=0.5)
    h_r = heatmap_from_scene(frame, rp.blocks, **args)
    h_b = heatmap_from_scene(frame, boxes, **args)
    assert h_r.values.max() > 0
    np.testing.assert_allclose(h_r.sub, h_b.sub, atol=2e-3)


def test_block_point_distance_is_exact_over_every_cell():
    """The pruned point distance of a block equals the distance to its nearest cell, every cell
    tried, for points near, far, above and inside the block."""
    g = _grid(11, ny=32, nx=32, res=0.5)
    rp = RasterPrisms(g, block_cells=16)
    rng = np.random.default_rng(2)
    for blk in rp.blocks:
        lo, hi = blk._cells
        b = np.array(blk.bounds())
        pts = np.vstack([
            rng.uniform(b[:3] - 30, b[3:] + 30, (300, 3)),
            rng.uniform(b[:3] - 1, b[3:] + 1, (300, 3)),
            rng.uniform([b[0], b[1], b[5] + 0.5], [b[3], b[4], b[5] + 15], (100, 3)),
        ])
        ref = np.min(np.linalg.norm(pts[:, None] - np.clip(pts[:, None], lo, hi), axis=2), axis=1)
        np.testing.assert_allclose(blk.distance(pts), ref, rtol=0, atol=1e-12)
        assert np.array_equal(blk.contains(pts), ref == 0.0)


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 10_000), z=st.floats(-1, 14), c=st.floats(0, 2))
def test_a_level_route_avoids_only_the_cells_that_reach_its_band(seed, z, c):
    """`level_footprint` of a raster block: the union of the squares of the cells whose prism
    meets [z - c - MARGIN, z + c + MARGIN] (brute force over the cells), inflated — low cells
    below the flight are not in the way."""
    from eaoa.planners.detour import MARGIN, level_footprint

    g = _grid(seed, ny=8, nx=9, res=1.0, flat=False)
    rp = RasterPrisms(g, block_cells=16)
    lo_z, hi_z = z - c - MARGIN, z + c + MARGIN
    for blk in rp.blocks:
        lo, hi = blk._cells
        meet = (lo[:, 2] <= hi_z) & (hi[:, 2] >= lo_z)
        ref = shapely.union_all([shapely.box(*lo[k, :2], *hi[k, :2]) for k in np.flatnonzero(meet)])
        got = level_footprint(blk, z, c, grow=0.0)
        assert got.symmetric_difference(ref).area <= 1e-9 * max(1.0, ref.area)
        grown = level_footprint(blk, z, c)
        assert grown.contains(ref) or ref.is_empty
        if not meet.all():
            assert got.area < blk.footprint().area
