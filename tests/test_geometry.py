"""`eaoa.geometry.union` keeps every input where GEOS's floating overlay drops one."""

from __future__ import annotations

import numpy as np
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from eaoa.geometry import GRID, checked_union, union, union_all

# four swaths of a planned sweep (a generated Pisa-field scene of the wide batch): GEOS 3.14's
# floating-point union_all drops the second one whole (the field's coverage fell 10 %)
SWATHS = [
    [[99.59433800716769, -117.1161221900971], [-94.89907778584288, 67.66425241220507],
     [-107.86530550537691, 79.98294405235855], [-93.51129187491571, 95.0914811323188],
     [100.98212391809486, -89.68889346998337], [113.94835163762889, -102.00758511013684]],
    [[85.2403243767065, -132.2246592700574], [-109.25309141630407, 52.55571533224479],
     [-122.2193191358381, 64.87440697239826], [-107.86530550537691, 79.98294405235852],
     [86.62811028763366, -104.79743054994366], [99.59433800716769, -117.11612219009713]],
    [[-119.00733736770943, 28.52441180072472], [-121.5199506214179, 46.23203726653149],
     [-123.33075962493572, 58.9937018709341], [-102.6974403793437, 61.92145474805373],
     [-100.18482712563522, 44.21382928224696], [-98.3740181221174, 31.45216467784435]],
    [[83.85253846577935, -159.65188799017113], [-110.64087732723124, 25.128486612131052],
     [-123.60710504676527, 37.44717825228453], [-109.25309141630407, 52.55571533224479],
     [85.24032437670651, -132.22465927005737], [98.20655209624054, -144.54335091021085]],
]


def _covers_all(u, geoms) -> bool:
    return bool(np.all(shapely.covers(u.buffer(10 * GRID), geoms)))


def test_the_swath_that_geos_drops_is_kept():
    geoms = shapely.polygons(SWATHS)
    assert not _covers_all(shapely.union_all(geoms), geoms)  # the floating union drops one
    u = union(geoms)
    assert _covers_all(u, geoms)
    assert _covers_all(checked_union(geoms), geoms)  # the check sees the dropped one
    # the iterated pairwise union is the reference area
    ref = geoms[0]
    for g in geoms[1:]:
        ref = ref.union(g)
    assert abs(u.area - ref.area) < 1e-6 * ref.area


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.floats(-200, 200), st.floats(-200, 200), st.floats(0, 180),
                          st.floats(1, 300), st.floats(0.5, 20)), min_size=1, max_size=12))
def test_every_rectangle_lies_in_the_union_and_the_area_is_bounded(rects):
    geoms = []
    for x, y, ang, length, width in rects:
        d = np.array([np.cos(np.radians(ang)), np.sin(np.radians(ang))])
        r = np.array([-d[1], d[0]])
        c = np.array([x, y])
        geoms.append(shapely.Polygon([c, c + length * d, c + length * d + width * r, c + width * r]))
    geoms = np.array(geoms)
    u = union(geoms)
    assert _covers_all(u, geoms)
    areas = shapely.area(geoms)
    snap = float(shapely.length(geoms).sum()) * GRID  # snap-rounding moves edges ≤ GRID
    assert areas.max() - snap <= u.area <= areas.sum() + snap


@settings(max_examples=120, deadline=None)
@given(n=st.integers(3, 30), parts=st.integers(1, 3), seed=st.integers(0, 2**32 - 1),
       scale=st.sampled_from([1e-3, 1.0, 1e3]))
def test_union_all_is_geos_union_all_bit_for_bit(n, parts, seed, scale):
    """`union_all` skips GEOS for a lone polygon: what GEOS returns then is a copy of it, even
    of an invalid one (a bow tie), so the shortcut must give the very same coordinates."""
    rng = np.random.default_rng(seed)
    rings = [rng.normal(size=(n, 2)) * scale + rng.normal(size=2) * scale for _ in range(parts)]
    if parts == 1:  # any ring, most of them self-crossing; or a valid polygon with a hole
        geoms = [shapely.Polygon(rings[0]) if seed % 2 else
                 shapely.Point(0, 0).buffer(scale).difference(shapely.Point(0, 0).buffer(scale / 3))]
    else:  # GEOS refuses to merge invalid polygons: their hulls
        geoms = [shapely.MultiPoint(r).convex_hull for r in rings]
    want = shapely.union_all(np.asarray(geoms, dtype=object))
    assert shapely.to_wkb(union_all(geoms)) == shapely.to_wkb(want)
