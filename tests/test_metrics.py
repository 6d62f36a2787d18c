"""Metrics (SPEC §7): Eq. 9–12 against an independent implementation, the paper's table rows,
and the coverage rate."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import box

from eaoa.energy import LinearModel
from eaoa.errors import UserInputError
from eaoa.metrics import (
    completion_time,
    coverage_report,
    evaluate,
    footprint_region,
    turn_angles,
)
from eaoa.path import Path
from eaoa.scenario.types import UAV, GridSpec, Scenario
from eaoa.topview.grid import build_grid
from eaoa.topview.plan import plan_coverage

#: (T [m], ΣΦ [deg], τ [s], E [kJ]) of the paper's Tables 1 and 2 (SPEC §7).
PAPER_ROWS = [
    (507.003, 1476, 112.575, 84.551),
    (486.514, 1107, 97.714, 75.782),
    (1075.5555, 2025, 201.944, 160.229),
    (1033.702, 1260, 171.212, 142.122),
]


def turns_by_atan2(points) -> np.ndarray:
    """Independent oracle: heading change from the vectors' cross and dot products. [deg]"""
    p = np.asarray(points, float)
    keep = [0]
    for i in range(1, len(p)):
        if np.linalg.norm(p[i] - p[keep[-1]]) > 1e-9:
            keep.append(i)
    p = p[keep]
    out = []
    for i in range(1, len(p) - 1):
        a, b = p[i] - p[i - 1], p[i + 1] - p[i]
        out.append(math.degrees(math.atan2(np.linalg.norm(np.cross(a, b)), np.dot(a, b))))
    return np.array(out)


def polyline_with(total_length: float, n_turns: int, turn_deg: float) -> np.ndarray:
    """A planar polyline of the given length with `n_turns` turns of `turn_deg` each."""
    seg = total_length / (n_turns + 1)
    heading = np.radians(turn_deg) * np.arange(n_turns + 1)
    steps = seg * np.column_stack([np.cos(heading), np.sin(heading), np.zeros(n_turns + 1)])
    start = np.array([0, 0, 10.0])
    return np.vstack([start, start + np.cumsum(steps, axis=0)])


@pytest.mark.parametrize("row", PAPER_ROWS)
def test_paper_rows_from_t_and_turns(row):
    t, phi, tau, e = row
    assert completion_time(t, phi, 8.0, 30.0) == pytest.approx(tau, abs=1e-3)
    assert 0.1164 * t + 0.0173 * phi == pytest.approx(e, abs=5e-3)


# ΣΦ of each row as n equal turns: 12 × 123°, 9 × 123°, 15 × 135°, 14 × 90°
@pytest.mark.parametrize("row, n", list(zip(PAPER_ROWS, [12, 9, 15, 14], strict=True)))
def test_paper_rows_from_a_polyline(row, n):
    t, phi, tau, e = row
    pts = polyline_with(t, n, phi / n)
    path = Path.from_points(pts)
    turns = turn_angles(pts)
    assert len(turns) == n and turns == pytest.approx(np.full(n, phi / n), abs=1e-6)
    assert completion_time(path.length_m, turns.sum(), 8, 30) == pytest.approx(tau, abs=1e-3)
    assert LinearModel().breakdown(path, 8, 30).total_kj == pytest.approx(e, abs=5e-3)


def test_turn_angles_analytic():
    assert turn_angles([[0, 0, 0], [1, 0, 0], [2, 0, 0]]) == pytest.approx([0], abs=1e-6)
    assert turn_angles([[0, 0, 0], [1, 0, 0], [1, 1, 0]]) == pytest.approx([90])
    assert turn_angles([[0, 0, 0], [1, 0, 0], [0, 0, 0]]) == pytest.approx([180])
    assert turn_angles([[0, 0, 0], [1, 0, 0], [1, 0, 1]]) == pytest.approx([90])  # vertical
    assert turn_angles([[0, 0, 0], [1, 0, 0], [2, 0, 1]]) == pytest.approx([45])
    # zero-length segments are merged first
    assert turn_angles([[0, 0, 0], [1, 0, 0], [1, 0, 0], [1, 1, 0], [1, 1, 0]]) == pytest.approx([90])
    assert turn_angles([[0, 0, 0], [1, 0, 0]]).shape == (0,)


coords = st.floats(-100, 100).map(lambda v: round(v, 2))


@settings(max_examples=100, deadline=None)
@given(st.lists(st.tuples(coords, coords, coords), min_size=2, max_size=15))
def test_turn_angles_match_atan2_oracle(pts):
    got, expected = turn_angles(pts), turns_by_atan2(pts)
    assert got.shape == expected.shape
    assert np.allclose(got, expected, atol=2e-3)
    assert np.all((got >= 0) & (got <= 180))


def test_completion_time_rejects_bad_motion():
    with pytest.raises(UserInputError, match="speed"):
        completion_time(10, 0, 0, 30)
    with pytest.raises(UserInputError, match="rotation_rate"):
        completion_time(10, 0, 8, -1)


# ---------------------------------------------------------------------------------- coverage

def _scenario(area, nfz=(), cw=10.0, cl=10.0, altitude=10.0, **kw):
    return Scenario(name="t", area=area, no_fly_zones=nfz, uav=UAV(altitude=altitude),
                    grid=GridSpec(cell_width=cw, cell_length=cl, **kw))


def test_exactly_tiled_rectangle_is_fully_covered():
    sc = _scenario(box(0, 0, 40, 60), cw=10, cl=12)
    plan = plan_coverage(sc)
    rep = coverage_report(plan.path, sc, plan.grid)
    assert rep.rate == pytest.approx(1.0, abs=1e-12)
    assert rep.cells_covered_ratio == 1.0 and len(rep.uncovered_cells) == 0


def test_half_the_columns_cover_half():
    sc = _scenario(box(0, 0, 40, 60), cw=10, cl=10)
    g = build_grid(sc.area, (), 10, 10, 0.0, 0.1)  # track east: 4 rows along x, 6 columns in y
    # fly the two southern sweep lines only (y = 5 and y = 15): the strip y in [0, 20] is seen
    path = Path.from_points([[5, 5, 10], [35, 5, 10], [35, 15, 10], [5, 15, 10]])
    rep = coverage_report(path, sc, g)
    assert rep.rate == pytest.approx(20 * 40 / (40 * 60))
    assert rep.cells_covered_ratio == pytest.approx(8 / 24)


def test_footprint_scales_with_altitude():
    # a straight 20 m leg at 2H sees (20 + 2·L) × 2·W
    region = footprint_region(Path.from_points([[0, 0, 20], [20, 0, 20]]), 4.0, 3.0, 10.0)
    assert region.area == pytest.approx((20 + 6) * 8)
    assert region.bounds == pytest.approx((-3, -4, 23, 4))


def test_sloped_leg_region_is_the_limit_of_dense_sampling():
    path = Path.from_points([[0, 0, 5], [30, 10, 15]])
    exact = footprint_region(path, 6.0, 4.0, 10.0)
    # independent: footprints every 0.1 m along the leg
    t = np.linspace(0, 1, 317)
    p = np.array([0, 0, 5]) + t[:, None] * np.array([30, 10, 10])
    d = np.array([30, 10]) / math.hypot(30, 10)
    n = np.array([-d[1], d[0]])
    rects = []
    for x, y, z in p:
        s = z / 10.0
        c = np.array([x, y])
        rects.append(shapely.Polygon([c + a * 2 * s * d + b * 3 * s * n
                                      for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1))]))
    sampled = shapely.union_all(rects)
    assert sampled.difference(exact).area < 1e-6  # sampled ⊂ exact
    assert exact.area - sampled.area < 0.01 * exact.area


def test_evaluate_fields():
    sc = _scenario(box(0, 0, 100, 115), cw=16.667, cl=11.5, altitude=10.5)
    plan = plan_coverage(sc)
    m = evaluate(plan.path, sc, plan)
    assert m.length_m == pytest.approx(6 * 9 * 11.5 + 5 * 16.667)
    assert m.turn_deg == pytest.approx(900, abs=1e-4)
    assert m.time_s == pytest.approx(m.length_m / 8 + m.turn_deg / 30)
    assert m.energy_kj == pytest.approx(0.1164 * m.length_m + 0.0173 * m.turn_deg)
    assert m.energy_by_kind["turn"] == pytest.approx(0.0173 * m.turn_deg)
    assert m.waypoints == 60 and m.coverage == pytest.approx(1.0) and m.cells_covered_ratio == 1.0
    assert m.min_altitude_m == m.max_altitude_m == 10.5
    # without a plan, phase 1 is planned for the grid
    m2 = evaluate(plan.path, sc)
    assert m2.coverage == pytest.approx(m.coverage)


def test_no_fly_zone_area_does_not_count():
    nfz = (box(0, 0, 20, 60),)
    sc = _scenario(box(0, 0, 40, 60), nfz=nfz, cw=10, cl=10)
    plan = plan_coverage(sc)
    rep = coverage_report(plan.path, sc, plan.grid)
    assert rep.rate == pytest.approx(1.0)  # the free half is all seen
    assert plan.grid.kept.sum() == 12  # the 12 cells under the no-fly zone are dropped


def _turns_by_three_norms(v: np.ndarray) -> np.ndarray:
    """Eq. 9–10 written out: e12, e23 and e13 each from its own difference (the oracle of
    `vertex_turns`, which takes e12 and e23 from the segments' lengths)."""
    e12 = np.linalg.norm(v[..., 1:-1, :] - v[..., :-2, :], axis=-1)
    e23 = np.linalg.norm(v[..., 2:, :] - v[..., 1:-1, :], axis=-1)
    e13 = np.linalg.norm(v[..., 2:, :] - v[..., :-2, :], axis=-1)
    cos = np.clip((e12**2 + e23**2 - e13**2) / (2 * e12 * e23), -1.0, 1.0)
    return np.degrees(np.pi - np.arccos(cos))


@settings(max_examples=60, deadline=None)
@given(batch=st.integers(1, 6), n=st.integers(3, 9), seed=st.integers(0, 2**32 - 1),
       scale=st.sampled_from([1e-3, 1.0, 250.0]))
def test_vertex_turns_from_the_segments_lengths_are_eq_9_10_bit_for_bit(batch, n, seed, scale):
    from eaoa.kinematics import vertex_turns

    v = np.random.default_rng(seed).normal(size=(batch, n, 3)) * scale
    want = _turns_by_three_norms(v)
    assert vertex_turns(v).tobytes() == want.tobytes()
    lengths = np.linalg.norm(np.diff(v, axis=-2), axis=-1)
    assert vertex_turns(v, lengths).tobytes() == want.tobytes()
    assert vertex_turns(v[0]).tobytes() == want[0].tobytes()  # one polyline, unbatched


@settings(max_examples=80, deadline=None)
@given(shape=st.lists(st.integers(0, 7), min_size=0, max_size=3), seed=st.integers(0, 2**32 - 1),
       scale=st.sampled_from([1e-300, 1e-3, 1.0, 250.0, 1e150, 1e300]), special=st.booleans())
def test_lengths_are_numpys_norm_bit_for_bit(shape, seed, scale, special):
    from eaoa.kinematics import lengths

    rng = np.random.default_rng(seed)
    v = rng.normal(size=(*shape, 3)) * scale
    if special and v.size:  # overflow, NaN and signed zeros take the same way through both
        flat = v.reshape(-1)
        flat[rng.integers(0, flat.size, 3)] = rng.choice([np.inf, -np.inf, np.nan, 0.0, -0.0], 3)
    want = np.linalg.norm(v, axis=-1)
    got = lengths(v)
    assert got.shape == want.shape
    assert got.tobytes() == want.tobytes()
    assert lengths(v[..., :2]).tobytes() == np.linalg.norm(v[..., :2], axis=-1).tobytes()
