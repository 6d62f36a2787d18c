"""`grid.anchor`: a given point becomes a cell centre, and the grid still covers the area."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import Polygon

from eaoa.topview.grid import build_grid

AREA = Polygon([(0, 0), (130, 10), (120, 95), (-5, 80)])


@settings(max_examples=60, deadline=None)
@given(ax=st.floats(-300, 300), ay=st.floats(-300, 300), angle=st.floats(0, 180),
       w=st.floats(5, 30), length=st.floats(5, 30))
def test_the_anchor_is_a_cell_centre_and_the_area_stays_covered(ax, ay, angle, w, length):
    g = build_grid(AREA, (), w, length, angle, 0.1, anchor=(ax, ay))
    u, v = np.asarray(g.u), np.asarray(g.w)
    rel = np.array([ax, ay]) - np.asarray(g.origin)
    fu, fw = rel @ u / length - 0.5, rel @ v / w - 0.5
    assert abs(fu - round(fu)) < 1e-6 and abs(fw - round(fw)) < 1e-6
    plain = build_grid(AREA, (), w, length, angle, 0.1)
    # shifted back by less than one cell from the bounding rectangle's corner ...
    shift = np.asarray(plain.origin) - np.asarray(g.origin)
    assert -1e-6 <= shift @ u < length + 1e-6 and -1e-6 <= shift @ v < w + 1e-6
    # ... and every kept cell of the area is still there: the same covered area
    kept_area = lambda grid: float((grid.coverage * grid.kept).sum()) * w * length  # noqa: E731
    total = lambda grid: float(grid.coverage.sum()) * w * length  # noqa: E731
    assert math.isclose(total(g), AREA.area, rel_tol=1e-6)
    assert kept_area(g) <= AREA.area + 1e-6


def test_an_anchor_on_the_corner_cell_centre_changes_nothing():
    plain = build_grid(AREA, (), 12.0, 10.0, 0.0, 0.1)
    centre = np.asarray(plain.origin) + 5.0 * np.asarray(plain.u) + 6.0 * np.asarray(plain.w)
    g = build_grid(AREA, (), 12.0, 10.0, 0.0, 0.1, anchor=tuple(centre))
    np.testing.assert_allclose(g.origin, plain.origin, atol=1e-9)
    assert g.kept.shape == plain.kept.shape and (g.kept == plain.kept).all()
