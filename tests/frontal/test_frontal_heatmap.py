"""Heatmaps rendered from obstacle silhouettes (SPEC §4; paper Eq. 3–5)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest
import shapely
from hypothesis import example, given, settings
from hypothesis import strategies as st
from PIL import Image
from shapely import affinity

from eaoa.errors import FrameError
from eaoa.frontal.frame import make_frame
from eaoa.frontal.heatmap import heatmap_from_scene, heatmap_to_image, render_silhouettes
from eaoa.frontal.image import heatmap_from_file

PAPER = make_frame(16.66, 0.0, 15.0, 0.69, 0.375)  # Γ 40 × 24
UNIT = make_frame(6.0, 0.0, 4.0, 1.0, 1.0)  # Γ 4 × 6 of 1 m cells, sub-cells 0.5 m


def shapely_oracle(frame, polygons, lateral0=0.0, factor=2):
    """Per-cell shapely.intersection area over the (factor·rows, factor·cols) grid."""
    nr, nc = factor * frame.rows, factor * frame.cols
    sw, sh = frame.width / nc, frame.height / nr
    shift = frame.width / 2 - lateral0
    u = shapely.union_all([affinity.translate(p, xoff=shift) for p in polygons])
    out = np.zeros((nr, nc))
    for i in range(nr):
        for j in range(nc):
            cell = shapely.box(j * sw, frame.h_max - (i + 1) * sh, (j + 1) * sw, frame.h_max - i * sh)
            out[i, j] = u.intersection(cell).area / (sw * sh)
    return out


def s_box(y0, z0, y1, z1, frame=UNIT):
    """A box given in frame coordinates (y from the left edge), returned in (s, z)."""
    return shapely.box(y0 - frame.width / 2, z0, y1 - frame.width / 2, z1)


def test_aligned_rectangle_gives_exact_zero_one_cells():
    hm = render_silhouettes(UNIT, [s_box(1.0, 1.0, 3.0, 3.0)])
    expected = np.zeros((4, 6))
    expected[1:3, 1:3] = 1.0  # rows 1–2 are z ∈ [1, 3]; cols 1–2 are y ∈ [1, 3]
    np.testing.assert_array_equal(hm.values, expected)
    np.testing.assert_array_equal(hm.sub, np.kron(expected, np.ones((2, 2))))


def test_aligned_rectangle_on_paper_grid_is_exactly_binary():
    f = PAPER
    y0, y1 = 5 * f.cell_w, 11 * f.cell_w
    z0, z1 = f.h_max - 30 * f.cell_h, f.h_max - 7 * f.cell_h
    hm = render_silhouettes(f, [s_box(y0, z0, y1, z1, f)])
    expected = np.zeros((40, 24))
    expected[7:30, 5:11] = 1.0
    np.testing.assert_array_equal(hm.values, expected)


def test_half_covered_cell_is_one_half():
    hm = render_silhouettes(UNIT, [s_box(2.0, 0.0, 2.5, 1.0)])  # half of cell (3, 2)
    assert hm.values[3, 2] == pytest.approx(0.5, abs=1e-12)
    assert np.count_nonzero(hm.values) == 1
    np.testing.assert_allclose(hm.sub[6:8, 4], 1.0)
    assert np.count_nonzero(hm.sub) == 2


def test_diagonal_half_cell_triangle():
    tri = shapely.Polygon([(0, 0), (1, 0), (1, 1)])
    hm = render_silhouettes(UNIT, [affinity.translate(tri, xoff=-UNIT.width / 2)])
    assert hm.values[3, 0] == pytest.approx(0.5, abs=1e-12)
    np.testing.assert_allclose(hm.sub[6:8, 0:2], [[0.0, 0.5], [0.5, 1.0]], atol=1e-12)


def test_ellipse_total_area_within_half_percent():
    f = PAPER
    ell = affinity.scale(shapely.Point(0.3, 8.0).buffer(1.0, quad_segs=64), 3.1, 2.2)
    hm = render_silhouettes(f, [ell])
    covered = hm.values.sum() * f.cell_w * f.cell_h
    assert covered == pytest.approx(ell.area, rel=0.005)
    assert hm.sub.sum() * f.cell_w * f.cell_h / 4 == pytest.approx(ell.area, rel=0.005)
    assert covered == pytest.approx(math.pi * 3.1 * 2.2, rel=0.005)


def test_lateral0_and_right_is_positive_s():
    # A silhouette at s > 0 (right of travel) lands right of the frame centre.
    hm = render_silhouettes(UNIT, [shapely.box(0.5, 0.0, 1.5, 1.0)])
    assert hm.values[3, 3] == pytest.approx(0.5) and hm.values[3, 4] == pytest.approx(0.5)
    # With the frame centred at s = 1, the same silhouette is 1 m further left.
    hm2 = render_silhouettes(UNIT, [shapely.box(0.5, 0.0, 1.5, 1.0)], lateral0=1.0)
    assert hm2.values[3, 2] == pytest.approx(0.5) and hm2.values[3, 3] == pytest.approx(0.5)


@st.composite
def polygon_sets(draw):
    polys = []
    for _ in range(draw(st.integers(1, 4))):
        s = draw(st.floats(-10.0, 10.0))
        z = draw(st.floats(-2.0, 17.0))
        kind = draw(st.sampled_from(["ellipse", "box", "rotated"]))
        a = draw(st.floats(0.05, 6.0))
        b = draw(st.floats(0.05, 6.0))
        if kind == "ellipse":
            p = affinity.scale(shapely.Point(s, z).buffer(1.0, quad_segs=8), a, b)
        else:
            p = shapely.box(s - a / 2, z - b / 2, s + a / 2, z + b / 2)
            if kind == "rotated":
                p = affinity.rotate(p, draw(st.floats(0.0, 90.0)))
        polys.append(p)
    if draw(st.booleans()):  # a hole
        polys[0] = polys[0].difference(polys[0].centroid.buffer(0.3))
    return polys


@settings(max_examples=25, deadline=None)
@given(polys=polygon_sets(), lateral0=st.floats(-3.0, 3.0))
def test_render_matches_shapely_intersection_oracle(polys, lateral0):
    hm = render_silhouettes(PAPER, polys, lateral0)
    ref = shapely_oracle(PAPER, polys, lateral0)
    np.testing.assert_allclose(hm.sub, ref, atol=1e-9)
    # Zero cells are exactly the ones the oracle leaves (practically) untouched.
    assert np.all((hm.sub == 0.0) == (ref < 1e-12))
    np.testing.assert_allclose(hm.values, shapely_oracle(PAPER, polys, lateral0, 1), atol=1e-9)


def test_sub_cells_rendered_not_copied():
    # A thin vertical pole in the left half of a cell: the right sub-cells stay zero.
    hm = render_silhouettes(UNIT, [s_box(2.1, 0.0, 2.3, 4.0)])
    assert np.all(hm.values[:, 2] == pytest.approx(0.2))
    assert np.all(hm.sub[:, 5] == 0.0) and np.all(hm.sub[:, 4] == pytest.approx(0.4))
    assert not np.array_equal(hm.sub, np.kron(hm.values, np.ones((2, 2))))


def test_overlapping_silhouettes_count_once_and_outside_is_clipped():
    a = s_box(1.0, 1.0, 3.0, 3.0)
    hm = render_silhouettes(UNIT, [a, a, s_box(2.0, 2.0, 9.0, 9.0)])
    assert hm.values.max() == 1.0
    covered = hm.values.sum()  # [1 m²] cells
    assert covered == pytest.approx(shapely.union_all([s_box(1, 1, 3, 3), s_box(2, 2, 6, 4)]).area)


def test_empty_and_invalid_inputs():
    hm = render_silhouettes(UNIT, [])
    assert hm.values.shape == (4, 6) and not hm.values.any() and hm.sub.shape == (8, 12)
    assert not render_silhouettes(UNIT, [shapely.Polygon()]).values.any()
    with pytest.raises(FrameError) as exc:
        render_silhouettes(UNIT, [shapely.LineString([(0, 0), (1, 1)])])
    assert "\n" not in str(exc.value)


# -- from the scene -----------------------------------------------------------------------------


@dataclass(frozen=True)
class StandIn:
    """A test obstacle: an upright box (footprint is a square of half-side r) or a sphere-like
    blob with an elliptic silhouette; the geometry methods follow eaoa.scene.solids."""

    x: float
    y: float
    r: float
    z0: float
    z1: float
    round: bool = False

    def along_extent(self, direction_xy, origin_xy):
        d = np.asarray(direction_xy, float)
        t = float((np.array([self.x, self.y]) - np.asarray(origin_xy, float)) @ d)
        return t - self.r, t + self.r

    def silhouette(self, direction_xy, origin_xy, inflate=0.0, span=None):
        d = np.asarray(direction_xy, float)
        right = np.array([d[1], -d[0]])
        s = float((np.array([self.x, self.y]) - np.asarray(origin_xy, float)) @ right)
        if self.round:
            zc, hz = (self.z0 + self.z1) / 2, (self.z1 - self.z0) / 2
            shape = affinity.scale(shapely.Point(s, zc).buffer(1.0, quad_segs=32), self.r, hz)
        else:
            shape = shapely.box(s - self.r, self.z0, s + self.r, self.z1)
        return shape.buffer(inflate) if inflate > 0 else shape


def test_scene_keeps_only_obstacles_overlapping_the_span():
    # Track heading north from (0, 0); P is at the origin. Right of travel is east (+x).
    near = StandIn(1.0, 5.0, 0.5, 0.0, 3.0)  # along 4.5..5.5
    far = StandIn(-1.0, 40.0, 0.5, 0.0, 3.0)  # along 39.5..40.5
    frame = UNIT
    hm = heatmap_from_scene(frame, [near, far], (0.0, 0.0), (0.0, 2.0), (-10.0, 10.0), 0.0)
    expected = render_silhouettes(frame, [shapely.box(0.5, 0.0, 1.5, 3.0)])
    np.testing.assert_array_equal(hm.values, expected.values)
    both = heatmap_from_scene(frame, [near, far], (0.0, 0.0), (0.0, 1.0), (-10.0, 50.0), 0.0)
    assert both.values.sum() > hm.values.sum()
    # Just out of the span, but within the clearance: counted.
    edge = heatmap_from_scene(frame, [far], (0.0, 0.0), (0.0, 1.0), (-10.0, 39.2), 0.5)
    assert edge.values.any()
    none = heatmap_from_scene(frame, [far], (0.0, 0.0), (0.0, 1.0), (-10.0, 39.2), 0.2)
    assert not none.values.any()


def test_scene_inflates_by_clearance():
    ob = StandIn(0.0, 3.0, 1.0, 0.0, 2.0, round=True)
    f = PAPER
    plain = heatmap_from_scene(f, [ob], (0.0, 0.0), (0.0, 1.0), (0.0, 6.0), 0.0)
    infl = heatmap_from_scene(f, [ob], (0.0, 0.0), (0.0, 1.0), (0.0, 6.0), 0.5)
    cell = f.cell_w * f.cell_h
    area = affinity.scale(shapely.Point(0, 1).buffer(1.0, quad_segs=32), 1.0, 1.0).buffer(0.5)
    clipped = area.intersection(shapely.box(-f.width / 2, 0.0, f.width / 2, 15.0)).area
    assert infl.values.sum() * cell == pytest.approx(clipped, rel=1e-9)
    assert np.all(infl.values >= plain.values)


def test_scene_direction_is_normalised_and_checked():
    ob = StandIn(3.0, 0.0, 0.5, 0.0, 3.0)
    # Heading east: right of travel is south, the obstacle straight ahead is at s = 0.
    a = heatmap_from_scene(UNIT, [ob], (0.0, 0.0), (5.0, 0.0), (0.0, 6.0), 0.0)
    b = render_silhouettes(UNIT, [shapely.box(-0.5, 0.0, 0.5, 3.0)])
    np.testing.assert_array_equal(a.values, b.values)
    with pytest.raises(FrameError):
        heatmap_from_scene(UNIT, [ob], (0.0, 0.0), (0.0, 0.0), (0.0, 6.0), 0.0)
    with pytest.raises(FrameError):
        heatmap_from_scene(UNIT, [ob], (0.0, 0.0), (1.0, 0.0), (0.0, 6.0), -1.0)


def test_heatmap_image_round_trip(tmp_path):
    ell = affinity.scale(shapely.Point(0.0, 7.0).buffer(1.0), 4.0, 3.0)
    hm = render_silhouettes(PAPER, [ell])
    img = heatmap_to_image(hm, sub=True)
    assert img.dtype == np.uint8 and img.shape == (80, 48)
    Image.fromarray(img).save(tmp_path / "h.png")
    back = heatmap_from_file(tmp_path / "h.png", PAPER)
    np.testing.assert_allclose(back.sub, hm.sub, atol=0.5 / 255 + 1e-12)
    np.testing.assert_array_equal(back.sub == 0, img == 0)


@settings(max_examples=60, deadline=None)
@given(xs=st.lists(st.tuples(st.floats(-6, 6), st.floats(-1, 8), st.integers(0, 3)),
                   min_size=1, max_size=6),
       c=st.one_of(st.just(0.0), st.floats(0.01, 1.0)), heading=st.floats(0, 2 * math.pi))
@example(xs=[(2.0, 0.0, 0), (-0.078125, 0.0, 3)], c=0.96875, heading=2.4140625)
def test_scene_heatmap_is_the_union_of_each_solids_inflated_silhouette(xs, c, heading):
    """One union of the plain pieces buffered once (the Minkowski sum distributes over the
    union) against the per-solid oracle: every solid's own inflated silhouette, merged.
    (Clearances are real ones: GEOS buffers a lone rectangle by a subnormal distance to
    nothing, which would fail the oracle, not the heatmap.)"""
    from eaoa.scene import Box, Cylinder, Palm, Tree

    def solid(x, y, k):
        if k == 0:
            return Tree(x, y, 8.0, 0.2, 2.0, 4.0)
        if k == 1:
            return Palm(x, y, 9.0, 0.25, 2.5, 1.0)
        if k == 2:
            return Cylinder(x, y, 0.3, 0.0, 7.0)
        return Box(((x, y), (x + 2, y), (x + 2, y + 1.5), (x, y + 1.5)), 0.0, 6.0)

    obstacles = [solid(*x) for x in xs]
    d = (math.cos(heading), math.sin(heading))
    args = ((0.0, 0.0), d, (0.0, 6.0), c)
    got = heatmap_from_scene(PAPER, obstacles, *args)
    want = render_silhouettes(PAPER, [ob.silhouette(d, (0.0, 0.0), c, (0.0, 6.0))
                                      for ob in obstacles])
    # Both buffers approximate the same arcs by chords (16 a quarter: under a hundredth of a
    # sub-cell), and GEOS simplifies a buffer's input by 1 % of the distance, which moves an
    # edge of the one-buffer union by up to 0.01·c across a sub-cell (1.07 % of one at
    # c = 0.97 m on the case below; the union is then the larger, never the smaller).
    sw, sh = PAPER.width / (2 * PAPER.cols), PAPER.height / (2 * PAPER.rows)
    np.testing.assert_allclose(got.sub, want.sub, atol=0.01 + 0.01 * c * math.hypot(sw, sh) / (sw * sh))
    assert got.sub.sum() == pytest.approx(want.sub.sum(), rel=1e-3, abs=1e-6)
