"""Obstacle solids: analytic distances, a dense-sampling oracle, contains/distance consistency,
segment distances, bounds and extents (SPEC §3)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scene_oracles import Oracle, inside, surface_samples

from eaoa.errors import ScenarioError
from eaoa.scene import Box, Cylinder, Palm, Plate, Tree
from eaoa.scene.convex import ellipse_distance

# Small solids so that the surface samples (every 5 mm) stay few; all non-trivial shapes:
# a non-convex (L-shaped) footprint, a tall crown, a flat (palm) crown, a rotated plate on posts.
SOLIDS = {
    "box-L": Box(((0, 0), (1.2, 0), (1.2, 0.5), (0.5, 0.5), (0.5, 1.0), (0, 1.0)), 0.3, 1.1),
    "box-rot": Box(((0, 0), (0.8, 0.3), (0.5, 1.1), (-0.3, 0.8)), 0.0, 0.7),
    "cylinder": Cylinder(0.2, -0.1, 0.35, 0.2, 1.3),
    "tree": Tree(0.0, 0.0, 1.6, 0.08, 0.4, 0.6),
    "palm": Palm(0.1, 0.2, 1.2, 0.05, 0.7, 1.0),
    "plate": Plate(0.0, 0.0, 1.2, 0.06, 35.0, 0.5, 1.0, (-0.4, 0.4), 0.04),
}
H = 0.005  # oracle sample spacing [m]
SEGMENT_TOL = 1e-7  # precision of Solid.segment_distance (its docstring: exact to ~1e-7 m) [m]


@pytest.fixture(scope="module")
def oracles() -> dict[str, Oracle]:
    return {k: Oracle(o, H) for k, o in SOLIDS.items()}


coord = st.floats(-1.5, 2.5, allow_nan=False, allow_subnormal=False)  # squares underflow
zc = st.floats(-0.5, 2.5, allow_nan=False, allow_subnormal=False)
point = st.tuples(coord, coord, zc)
# dyadic grid points: exactly on faces and edges, or clearly off them (a continuous float 1e-45
# off a face is rounded onto it by the edge arithmetic relative to a far vertex)
grid_c = st.integers(-1536, 2560).map(lambda i: i / 1024)
grid_point = st.tuples(grid_c, grid_c, st.integers(-512, 2560).map(lambda i: i / 1024))


# ------------------------------------------------------------------------- analytic cases


def test_point_above_box_is_the_height_gap():
    b = Box(((0, 0), (10, 0), (10, 6), (0, 6)), 0.0, 20.0)
    d = b.distance([[3.0, 2.0, 27.5], [9.9, 0.1, 20.0]])
    np.testing.assert_allclose(d, [7.5, 0.0], atol=1e-12)


def test_point_beside_box_corner_is_euclidean():
    b = Box(((0, 0), (10, 0), (10, 6), (0, 6)), 2.0, 20.0)
    np.testing.assert_allclose(b.distance([[13.0, 10.0, 1.0]]), [math.sqrt(9 + 16 + 1)])


def test_point_beside_cylinder_is_the_radial_gap():
    c = Cylinder(5.0, -2.0, 0.5, 0.0, 10.0)
    d = c.distance([[5.0 + 3.0 * math.cos(1.0), -2.0 + 3.0 * math.sin(1.0), 4.0]])
    np.testing.assert_allclose(d, [2.5], atol=1e-12)


def test_points_on_the_crown_axis_are_the_semi_axis_gap():
    t = Tree(2.0, 3.0, top=15.0, trunk_radius=0.3, crown_radius=3.0, crown_base=12.0)
    # crown centre z = 13.5, vertical semi-axis 1.5: above the top and below the crown bottom
    d = t.distance([[2.0, 3.0, 18.0], [2.0 + 7.0, 3.0, 13.5], [2.0, 3.0 - 4.0, 13.5]])
    np.testing.assert_allclose(d, [3.0, 4.0, 1.0], atol=1e-9)


def test_tall_crown_equator_and_pole():
    t = Tree(0.0, 0.0, top=10.0, trunk_radius=0.2, crown_radius=1.0, crown_base=4.0)
    # crown centre 7, semi-axes (1, 1, 3); equator point at 2.5 m from the axis: 1.5 m gap
    np.testing.assert_allclose(t.distance([[2.5, 0.0, 7.0], [0.0, 0.0, 11.0]]), [1.5, 1.0])


def test_inside_is_zero():
    for o, p in [
        (SOLIDS["box-L"], [0.2, 0.8, 0.5]),
        (SOLIDS["cylinder"], [0.2, -0.1, 1.0]),
        (SOLIDS["tree"], [0.0, 0.0, 1.1]),
        (SOLIDS["tree"], [0.0, 0.0, 0.1]),
        (SOLIDS["plate"], [0.0, 0.0, 0.7]),
    ]:
        assert o.distance([p])[0] == 0.0
        assert o.contains([p])[0]


def test_inside_the_notch_of_the_l_is_outside():
    b = SOLIDS["box-L"]
    # the notch (0.5..1.2) × (0.5..1.0) is not part of the solid; nearest is its inner corner
    p = np.array([[0.9, 0.8, 0.7]])
    assert not b.contains(p)[0]
    np.testing.assert_allclose(b.distance(p), [0.3], atol=1e-12)


def test_ellipse_newton_matches_eberly_bisection():
    rng = np.random.default_rng(7)
    n = 20000
    e0 = 10 ** rng.uniform(-1.5, 1.5, n)
    e1 = 10 ** rng.uniform(-1.5, 1.5, n)
    s = np.maximum(e0, e1)
    y0 = rng.uniform(-3, 3, n) * s * 10 ** rng.uniform(-3, 1, n)
    y1 = rng.uniform(-3, 3, n) * s * 10 ** rng.uniform(-3, 1, n)
    y0[:500] = 0.0
    y1[500:1000] = 0.0
    a = ellipse_distance(y0, y1, e0, e1)
    b = ellipse_distance(y0, y1, e0, e1, method="bisect")
    np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-9)


def test_ellipse_distance_of_a_circle_is_radial():
    y0 = np.array([3.0, 0.0, 0.3])
    y1 = np.array([4.0, 2.0, 0.4])
    np.testing.assert_allclose(ellipse_distance(y0, y1, 1.0, 1.0), [4.0, 1.0, 0.0], atol=1e-12)


def test_bounds():
    assert SOLIDS["tree"].bounds() == pytest.approx((-0.4, -0.4, 0.0, 0.4, 0.4, 1.6))
    assert SOLIDS["box-L"].bounds() == pytest.approx((0, 0, 0.3, 1.2, 1.0, 1.1))
    p = Plate(0.0, 0.0, 2.0, 0.2, 90.0, 1.0, 2.0, (0.5,), 0.05)
    assert p.bounds() == pytest.approx((-0.1, -1.0, 0.0, 0.1, 1.0, 2.0))


@pytest.mark.parametrize("name", list(SOLIDS))
def test_bounds_and_extent_hold_the_samples(name):
    o = SOLIDS[name]
    s = surface_samples(o, 0.02)
    b = o.bounds()
    assert np.all(s >= np.array(b[:3]) - 1e-9) and np.all(s <= np.array(b[3:]) + 1e-9)
    np.testing.assert_allclose(s.min(axis=0), b[:3], atol=0.02)
    np.testing.assert_allclose(s.max(axis=0), b[3:], atol=0.02)
    d = np.array([math.cos(0.7), math.sin(0.7)])
    t = (s[:, :2] - [0.3, -0.2]) @ d
    t0, t1 = o.along_extent(d, (0.3, -0.2))
    assert t0 <= t.min() + 1e-9 and t1 >= t.max() - 1e-9
    assert t.min() - t0 < 0.02 and t1 - t.max() < 0.02


@pytest.mark.parametrize("name", list(SOLIDS))
def test_footprint_contains_the_top_view_and_inflates(name):
    o = SOLIDS[name]
    s = surface_samples(o, 0.02)
    fp = o.footprint()
    import shapely

    assert np.all(shapely.intersects_xy(fp.buffer(1e-9), s[:, 0], s[:, 1]))
    big = o.footprint(inflate=0.25)
    assert big.contains(fp)
    # Minkowski sum with a disk: the area grows by at least perimeter·r (convex pieces) minus
    # the overlap; check it against the buffered polygon directly
    assert big.area == pytest.approx(fp.buffer(0.25, quad_segs=16).area, rel=2e-3)


def test_invalid_solids_raise_scenario_errors():
    with pytest.raises(ScenarioError, match="top"):
        Box(((0, 0), (1, 0), (1, 1)), 5.0, 2.0)
    with pytest.raises(ScenarioError, match="footprint"):
        Box(((0, 0), (1, 1), (1, 0), (0, 1)), 0.0, 2.0)  # bow tie
    with pytest.raises(ScenarioError, match="radius"):
        Cylinder(0, 0, -1.0, 0.0, 2.0)
    with pytest.raises(ScenarioError, match="crown_base"):
        Tree(0, 0, 5.0, 0.2, 1.0, 6.0)
    with pytest.raises(ScenarioError, match="thickness"):
        Plate(0, 0, 2.0, 0.0, 0.0, 1.0, 2.0)


# ------------------------------------------------------------------------- sampling oracle


@pytest.mark.parametrize("name", list(SOLIDS))
@settings(max_examples=40, deadline=None)
@given(pts=st.lists(point, min_size=1, max_size=8))
def test_point_distance_matches_the_sampling_oracle(oracles, name, pts):
    o = SOLIDS[name]
    p = np.array(pts)
    d = o.distance(p)
    ref = oracles[name].point(p)
    assert np.all(d <= ref + 1e-9)  # the samples lie on the solid
    assert np.all(d >= ref - oracles[name].slack)


@pytest.mark.parametrize("name", list(SOLIDS))
@settings(max_examples=40, deadline=None)
@given(pts=st.lists(grid_point, min_size=1, max_size=20))
def test_contains_iff_distance_zero_and_agrees_with_definition(name, pts):
    o = SOLIDS[name]
    p = np.array(pts)
    c = o.contains(p)
    np.testing.assert_array_equal(c, inside(o, p))
    np.testing.assert_array_equal(c, o.distance(p) == 0.0)


@pytest.mark.parametrize("name", list(SOLIDS))
def test_surface_points_are_at_distance_zero(name):
    o = SOLIDS[name]
    s = surface_samples(o, 0.05)
    assert np.max(o.distance(s)) < 1e-9


@pytest.mark.parametrize("name", list(SOLIDS))
@settings(max_examples=25, deadline=None)
@given(a=point, b=point)
def test_segment_distance_matches_the_sampling_oracle(oracles, name, a, b):
    o = SOLIDS[name]
    p0 = np.array([a])
    p1 = np.array([b])
    d = o.segment_distance(p0, p1)[0]
    ends = o.distance(np.vstack([p0, p1]))
    assert d <= ends.min() + 1e-12
    ref, seg_slack = oracles[name].segment(p0[0], p1[0], 0.004)
    assert d <= ref + SEGMENT_TOL  # the golden-section search is exact to its documented tol
    assert d >= ref - oracles[name].slack - seg_slack


def test_segment_through_the_notch_misses_the_l():
    b = SOLIDS["box-L"]
    # diagonal line through the notch, clear of the inner corner (0.5, 0.5) by 0.05·√2 in xy
    p0 = np.array([[0.6, 1.2, 0.7]])
    p1 = np.array([[1.4, 0.4, 0.7]])
    np.testing.assert_allclose(b.segment_distance(p0, p1), [0.1 / math.sqrt(2)], atol=1e-7)


def test_segment_over_a_tree_clears_the_crown_top():
    t = Tree(0.0, 0.0, top=15.0, trunk_radius=0.3, crown_radius=3.0, crown_base=12.0)
    p0 = np.array([[-20.0, 0.0, 16.0], [-20.0, 10.0, 13.5]])
    p1 = np.array([[20.0, 0.0, 16.0], [20.0, 10.0, 13.5]])
    np.testing.assert_allclose(t.segment_distance(p0, p1), [1.0, 7.0], atol=1e-7)


def test_segment_distance_is_vectorised_consistently():
    rng = np.random.default_rng(3)
    o = SOLIDS["plate"]
    p0 = rng.uniform(-1.5, 2.0, (50, 3))
    p1 = rng.uniform(-1.5, 2.0, (50, 3))
    together = o.segment_distance(p0, p1)
    one_by_one = np.array([o.segment_distance(p0[i : i + 1], p1[i : i + 1])[0] for i in range(50)])
    np.testing.assert_allclose(together, one_by_one, atol=1e-9)
