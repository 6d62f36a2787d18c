"""SPEC §1: lon/lat <-> local metres (azimuthal equidistant), round trip < 1 cm."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from pyproj import Geod

from eaoa.geo import LocalProjection

centres = st.tuples(st.floats(-70, 70), st.floats(-179, 179))
offsets = st.tuples(st.floats(-5000, 5000), st.floats(-5000, 5000))


@settings(max_examples=60, deadline=None)
@given(centre=centres, xy=st.lists(offsets, min_size=1, max_size=20))
def test_round_trip_under_one_centimetre(centre, xy):
    proj = LocalProjection(*centre)
    x, y = np.array(xy, dtype=float).T
    lon, lat = proj.to_lonlat(x, y)
    x2, y2 = proj.to_local(lon, lat)
    assert np.max(np.hypot(x2 - x, y2 - y)) < 0.01


@settings(max_examples=40, deadline=None)
@given(centre=centres, az=st.floats(0, 360), dist=st.floats(1, 5000))
def test_distance_and_azimuth_from_the_centre_are_geodesic(centre, az, dist):
    # An azimuthal equidistant projection keeps distance and direction from its centre: the
    # point `dist` metres away on azimuth `az` (WGS84 geodesic, an independent oracle) maps to
    # dist·(sin az, cos az) (x east, y north).
    lat0, lon0 = centre
    lon, lat, _ = Geod(ellps="WGS84").fwd(lon0, lat0, az, dist)
    x, y = LocalProjection(lat0, lon0).to_local(lon, lat)
    a = np.radians(az)
    assert np.hypot(x - dist * np.sin(a), y - dist * np.cos(a)) < 0.01


@settings(max_examples=20, deadline=None)
@given(centre=centres, xy=st.lists(offsets, min_size=1, max_size=10))
def test_the_pipeline_matches_pyproj_crs_transformer(centre, xy):
    # the projection as pyproj builds it from the CRS database (the slow way) is the oracle
    from pyproj import CRS, Transformer

    lat0, lon0 = centre
    crs = CRS.from_proj4(f"+proj=aeqd +lat_0={lat0!r} +lon_0={lon0!r} +x_0=0 +y_0=0 "
                         "+ellps=WGS84 +units=m +no_defs")
    ref = Transformer.from_crs("EPSG:4326", crs, always_xy=True)
    proj = LocalProjection(lat0, lon0)
    x, y = np.array(xy, dtype=float).T
    lon, lat = proj.to_lonlat(x, y)
    rx, ry = ref.transform(lon, lat)
    # 1 mm: the CRS route rounds a centre like lon 1e-9 deg to 0 (0.1 mm at the equator)
    np.testing.assert_allclose(proj.to_local(lon, lat), (rx, ry), atol=1e-3)
