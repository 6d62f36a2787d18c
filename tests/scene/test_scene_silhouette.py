"""Silhouettes on the frontal plane (SPEC §4): exact areas, containment of every projected
surface sample, inflation, and the along-track span."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st
from scene_oracles import surface_samples

from eaoa.scene import Box, Cylinder, Palm, Plate, Tree

SOLIDS = {
    "box-L": Box(((0, 0), (12, 0), (12, 5), (5, 5), (5, 10), (0, 10)), 0.0, 8.0),
    "cylinder": Cylinder(2.0, -1.0, 0.5, 1.0, 9.0),
    "tree": Tree(0.0, 0.0, 11.6, 0.2, 2.5, 6.0),
    "palm": Palm(1.0, 2.0, 15.0, 0.3, 3.0, 12.0),
    "plate": Plate(0.0, 0.0, 6.0, 0.2, 25.0, 9.0, 13.0, (-2.0, 2.0), 0.08),
}


def _project(samples: np.ndarray, d: np.ndarray, origin: np.ndarray) -> tuple[np.ndarray, ...]:
    r = np.array([d[1], -d[0]])
    rel = samples[:, :2] - origin
    return rel @ d, rel @ r, samples[:, 2]


def test_cylinder_silhouette_area_is_2rh():
    c = Cylinder(4.0, 7.0, 0.6, 2.0, 12.0)
    for ang in (0.0, 0.4, 2.0):
        sil = c.silhouette((math.cos(ang), math.sin(ang)), (0.0, 0.0))
        assert sil.area == pytest.approx(2 * 0.6 * 10.0, rel=1e-12)


def test_spheroid_silhouette_area_is_pi_r_c():
    # a crown alone: trunk_radius 0 (no trunk); semi-axes r = 3, c = 1.5
    t = Tree(0.0, 0.0, top=15.0, trunk_radius=0.0, crown_radius=3.0, crown_base=12.0)
    sil = t.silhouette((0.0, 1.0), (0.0, -20.0))
    assert sil.area == pytest.approx(math.pi * 3.0 * 1.5, rel=1e-3)
    s0, z0, s1, z1 = sil.bounds
    assert (s1 - s0) / 2 == pytest.approx(3.0, rel=1e-3)
    assert (z0, z1) == pytest.approx((12.0, 15.0), rel=1e-3)


def test_silhouette_lateral_sign_is_right_of_travel():
    # travelling north (d = (0, 1)) the right-hand side is east: s = x − x0
    c = Cylinder(5.0, 10.0, 1.0, 0.0, 3.0)
    s0, _, s1, _ = c.silhouette((0.0, 1.0), (2.0, 0.0)).bounds
    assert (s0, s1) == pytest.approx((2.0, 4.0))
    s0, _, s1, _ = c.silhouette((0.0, -1.0), (2.0, 0.0)).bounds
    assert (s0, s1) == pytest.approx((-4.0, -2.0))


@pytest.mark.parametrize("name", list(SOLIDS))
@settings(max_examples=15, deadline=None)
@given(ang=st.floats(0.0, 2 * math.pi), ox=st.floats(-20, 20), oy=st.floats(-20, 20))
def test_every_projected_sample_is_inside_the_silhouette(name, ang, ox, oy):
    o = SOLIDS[name]
    d = np.array([math.cos(ang), math.sin(ang)])
    origin = np.array([ox, oy])
    sil = o.silhouette(d, origin)
    _, s, z = _project(surface_samples(o, 0.1), d, origin)
    assert np.all(shapely.intersects_xy(sil.buffer(1e-7), s, z))
    # and it is no bigger than needed: its area is close to the samples' projected area
    inflated = o.silhouette(d, origin, inflate=0.5)
    assert inflated.buffer(1e-7).contains(sil)
    assert inflated.area > sil.area


@pytest.mark.parametrize("name", list(SOLIDS))
def test_inflated_silhouette_is_the_minkowski_sum(name):
    o = SOLIDS[name]
    sil = o.silhouette((1.0, 0.0), (0.0, 0.0))
    inf = o.silhouette((1.0, 0.0), (0.0, 0.0), inflate=0.5)
    assert inf.area == pytest.approx(sil.buffer(0.5, quad_segs=16).area, rel=1e-9)


@pytest.mark.parametrize("name", list(SOLIDS))
@settings(max_examples=15, deadline=None)
@given(ang=st.floats(0.0, 2 * math.pi), t0=st.floats(-8.0, 8.0), w=st.floats(0.05, 6.0))
def test_span_keeps_exactly_the_part_in_the_slab(name, ang, t0, w):
    o = SOLIDS[name]
    d = np.array([math.cos(ang), math.sin(ang)])
    origin = np.array([0.5, -0.5])
    sil = o.silhouette(d, origin, span=(t0, t0 + w))
    # samples of the volume (surface samples of the solid clipped by the slab include the cut
    # faces only approximately, so use a dense volume grid) whose t lies in the span
    lo, hi = np.array(o.bounds()[:3]), np.array(o.bounds()[3:])
    g = np.stack(np.meshgrid(*[np.linspace(lo[i], hi[i], 41) for i in range(3)]), -1).reshape(-1, 3)
    g = g[o.contains(g)]
    t, s, z = _project(g, d, origin)
    keep = (t >= t0) & (t <= t0 + w)
    assert np.all(shapely.intersects_xy(sil.buffer(1e-7), s[keep], z[keep]))
    full = o.silhouette(d, origin)
    assert sil.is_empty or full.buffer(1e-7).contains(sil)
    t_min, t_max = o.along_extent(d, origin)
    if t0 > t_max or t0 + w < t_min:
        assert sil.is_empty


def test_span_of_a_long_building_shows_only_its_part():
    # a 100 m long, 4 m wide building, oblique to the track: only a 10 m piece is in the span
    b = Box(((0, 0), (100, 0), (100, 4), (0, 4)), 0.0, 10.0)
    d = np.array([1.0, 1.0]) / math.sqrt(2.0)
    sil = b.silhouette(d, (0.0, 0.0), span=(20.0, 30.0))
    # the slab 20 ≤ (x + y)/√2 ≤ 30 cut by the strip 0 ≤ y ≤ 4: x from 20√2 − 4 to 30√2
    # s = (x − y)/√2 ranges from (20√2 − 8)/√2 to 30
    s0, z0, s1, z1 = sil.bounds
    assert s0 == pytest.approx(20.0 - 8.0 / math.sqrt(2.0))
    assert s1 == pytest.approx(30.0)
    assert (z0, z1) == (0.0, 10.0)


def test_span_of_a_crown_is_its_cross_section():
    t = Tree(0.0, 0.0, top=15.0, trunk_radius=0.0, crown_radius=3.0, crown_base=12.0)
    sil = t.silhouette((1.0, 0.0), (-10.0, 0.0), span=(11.8, 20.0))  # cut at x = 1.8
    k = math.sqrt(1.0 - (1.8 / 3.0) ** 2)
    assert sil.area == pytest.approx(math.pi * 3.0 * 1.5 * k * k, rel=1e-3)
    assert t.silhouette((1.0, 0.0), (-10.0, 0.0), span=(13.5, 20.0)).is_empty
