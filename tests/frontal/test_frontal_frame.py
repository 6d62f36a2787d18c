"""Frame F and grid Γ (paper Eq. 1–2, §3.3; SPEC §4–5)."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from eaoa.errors import FrameError
from eaoa.frontal.frame import GROWTH_HEIGHT_FRACTION, frame_width, grow_frame, make_frame


@pytest.mark.parametrize("h", [0.5, 11.5, 20.0])
@pytest.mark.parametrize("fov", [10.0, 62.0, 90.0, 120.0])
def test_frame_width_matches_eq_1_2_and_closed_form(h, fov):
    half = math.radians(fov) / 2
    r = h / math.cos(half)  # Eq. 1
    assert frame_width(h, fov) == pytest.approx(2 * r * math.sin(half), rel=1e-14)  # Eq. 2
    assert frame_width(h, fov) == pytest.approx(2 * h * math.tan(half), rel=1e-14)


def test_frame_width_90_degrees_is_twice_the_distance():
    assert frame_width(7.0, 90.0) == pytest.approx(14.0, rel=1e-14)


@pytest.mark.parametrize("h, fov", [(0.0, 62), (-1.0, 62), (5.0, 0.0), (5.0, 180.0), (5.0, float("nan"))])
def test_frame_width_rejects_bad_input(h, fov):
    with pytest.raises(FrameError) as exc:
        frame_width(h, fov)
    assert "\n" not in str(exc.value)


def test_paper_scenario_1_grid_is_40_rows_by_24_cols():
    f = make_frame(16.66, 0.0, 15.0, 0.69, 0.375)
    assert (f.rows, f.cols) == (40, 24)
    assert f.cell_h == pytest.approx(0.375)
    assert f.cell_w == pytest.approx(16.66 / 24)
    assert f.cell_w >= f.uav_w and f.cell_h >= f.uav_h


def test_paper_scenario_1_drone_cell_zero_based():
    # The paper's "(12, 13)": 0-based this convention gives row 12, column 12.
    f = make_frame(16.66, 0.0, 15.0, 0.69, 0.375)
    assert f.cell_of(f.width / 2, 10.5) == (12, 12)


def test_exact_quotients_do_not_round_down():
    # 0.3 / 0.1 = 2.9999999999999996 in floating point.
    f = make_frame(0.3, 0.0, 0.3, 0.1, 0.1)
    assert (f.rows, f.cols) == (3, 3)


@settings(max_examples=60, deadline=None)
@given(
    b=st.floats(0.5, 50.0),
    a=st.floats(0.5, 50.0),
    w=st.floats(0.05, 2.0),
    lh=st.floats(0.05, 2.0),
)
def test_grid_dims_are_floors_and_cells_not_smaller_than_uav(b, a, w, lh):
    if b < w or a < lh:
        with pytest.raises(FrameError):
            make_frame(b, 1.0, 1.0 + a, w, lh)
        return
    f = make_frame(b, 1.0, 1.0 + a, w, lh)
    assert f.cols == math.floor(b / w + 1e-9)
    assert f.rows == math.floor(a / lh + 1e-9)
    assert f.cell_w * f.cols == pytest.approx(b)
    assert f.cell_h * f.rows == pytest.approx(a)
    assert f.cell_w >= w * (1 - 1e-9) and f.cell_h >= lh * (1 - 1e-9)


@pytest.mark.parametrize(
    "args",
    [
        (0.0, 0.0, 15.0, 0.69, 0.375),
        (16.0, 15.0, 15.0, 0.69, 0.375),
        (16.0, 15.0, 10.0, 0.69, 0.375),
        (16.0, 0.0, 15.0, 0.0, 0.375),
        (16.0, 0.0, 15.0, 0.69, -1.0),
        (0.5, 0.0, 15.0, 0.69, 0.375),  # narrower than one UAV
        (16.0, 0.0, 0.2, 0.69, 0.375),  # lower than one UAV
        (float("inf"), 0.0, 15.0, 0.69, 0.375),
        ("wide", 0.0, 15.0, 0.69, 0.375),
    ],
)
def test_make_frame_rejects_bad_sizes_with_one_line(args):
    with pytest.raises(FrameError) as exc:
        make_frame(*args)
    assert "\n" not in str(exc.value) and str(exc.value)


def test_grow_frame_raises_top_and_widens_one_cell_each_side():
    f = make_frame(16.66, 0.0, 15.0, 0.69, 0.375)
    g = grow_frame(f, 30.0)
    assert g.h_min == f.h_min
    assert g.h_max == pytest.approx(15.0 + GROWTH_HEIGHT_FRACTION * 15.0)
    assert g.width == pytest.approx(f.width + 2 * f.cell_w)
    assert g.rows >= f.rows and g.cols >= f.cols + 2


def test_grow_frame_caps_at_max_altitude_then_only_widens():
    f = make_frame(16.66, 0.0, 15.0, 0.69, 0.375)
    g = grow_frame(f, 16.0)
    assert g.h_max == pytest.approx(16.0)
    g2 = grow_frame(g, 16.0)
    assert g2.h_max == pytest.approx(16.0) and g2.width > g.width


def test_grow_frame_none_when_nothing_can_grow():
    f = make_frame(16.66, 0.0, 15.0, 0.69, 0.375)
    assert grow_frame(f, 15.0, max_width=f.width) is None
    assert grow_frame(f, 10.0, max_width=f.width) is None  # ceiling below the frame: no shrink
    g = grow_frame(f, 15.0, max_width=f.width + 0.1)
    assert g.width == pytest.approx(f.width + 0.1) and g.h_max == f.h_max
