"""The onboard heatmap's growth by the clearance (`eaoa.online.onboard.grow`) against the
dilation it replaces: `scipy.ndimage.binary_dilation` by the structuring element written out."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import ndimage

from eaoa.online.onboard import grow


def _dilation(grid, sub_h, sub_w, reach):
    mi, mj = math.ceil(reach / sub_h) + 1, math.ceil(reach / sub_w) + 1
    di, dj = np.arange(-mi - 1, mi + 2), np.arange(-mj - 1, mj + 2)
    gi = np.maximum(np.abs(di) - 1, 0)[:, None] * sub_h
    gj = np.maximum(np.abs(dj) - 1, 0)[None, :] * sub_w
    return ndimage.binary_dilation(grid, structure=np.hypot(gi, gj) < reach)


@settings(max_examples=150, deadline=None)
@given(st.integers(0, 2**32 - 1), st.floats(0.03, 0.5), st.floats(0.03, 0.6), st.floats(0.05, 2.0),
       st.integers(1, 60), st.integers(1, 90), st.floats(0.0, 0.2))
def test_grow_is_the_dilation_by_its_element(seed, sub_h, sub_w, reach, rows, cols, density):
    grid = np.random.default_rng(seed).random((rows, cols)) < density
    np.testing.assert_array_equal(grow(grid, sub_h, sub_w, reach),
                                  _dilation(grid, sub_h, sub_w, reach))


def test_a_cell_exactly_at_the_reach_is_not_grown_over():
    grid = np.zeros((1, 9), dtype=bool)
    grid[0, 4] = True
    # one sub-cell of box, then the disc: 4 − 1 = 3 cells of 0.25 m = 0.75 m, not < 0.75 m
    out = grow(grid, 0.25, 0.25, 0.75)
    assert out.tolist() == [[False, True, True, True, True, True, True, True, False]]
    assert out.tolist() == _dilation(grid, 0.25, 0.25, 0.75).tolist()
