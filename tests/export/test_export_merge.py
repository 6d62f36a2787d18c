"""Waypoints on straight runs merged: the merged mission flies the same line, keeps every turn,
height change and change of segment kind, and a 2 ha field needs a few dozen waypoints."""

from __future__ import annotations

import itertools

import numpy as np
from export_fixtures import make_path
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import Polygon

from eaoa.export.merge import MERGE_TOLERANCE_M, merge_straight_runs, straight_run_mask
from eaoa.path import Path, SegmentKind


def _distance_to_polyline(p: np.ndarray, poly: np.ndarray) -> float:
    a, b = poly[:-1], poly[1:]
    ab = b - a
    denom = np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300)
    t = np.clip(np.einsum("ij,ij->i", p - a, ab) / denom, 0, 1)
    return float(np.min(np.linalg.norm(p - (a + t[:, None] * ab), axis=1)))


def _turn_deg(pts: np.ndarray, i: int) -> float:
    u, v = pts[i] - pts[i - 1], pts[i + 1] - pts[i]
    c = np.dot(u, v) / (np.linalg.norm(u) * np.linalg.norm(v))
    return float(np.degrees(np.arccos(np.clip(c, -1, 1))))


def _check_invariants(path: Path) -> Path:
    merged = merge_straight_runs(path)
    src = path.merged()
    keep = straight_run_mask(src)
    # a subsequence of the vertices, first and last kept
    np.testing.assert_array_equal(merged.points, src.points[keep])
    assert keep[0] and keep[-1]
    # every dropped vertex lies on the merged leg that replaces it, of its own kind
    idx = np.flatnonzero(keep)
    for k, (a, b) in enumerate(itertools.pairwise(idx)):
        assert np.all(src.kinds[a:b] == merged.kinds[k])
        for i in range(a + 1, b):
            d = _distance_to_polyline(src.points[i][None], src.points[[a, b]])
            assert d <= MERGE_TOLERANCE_M + 1e-9
    # turns, height changes and kind changes are kept
    for i in range(1, len(src) - 1):
        if src.kinds[i - 1] != src.kinds[i]:
            assert keep[i], f"kind change at {i} dropped"
        if abs(src.points[i, 2] - src.points[i - 1, 2]) > MERGE_TOLERANCE_M:
            assert keep[i] and keep[i - 1], f"height change at {i} dropped"
        if _turn_deg(src.points, i) > 1.0:
            assert keep[i], f"turn at {i} dropped"
    assert merged.length_m == np.float64(merged.length_m)
    assert abs(merged.length_m - src.length_m) <= 1e-6 * max(src.length_m, 1.0) + 1e-6
    return merged


def test_the_fixture_path_keeps_its_turns_and_detours():
    path = make_path()
    merged = _check_invariants(path)
    assert len(merged) < len(path)
    # the detour vertices (kinds 2 around indices 7..10 and 19..22) are all still there
    for i in (7, 8, 9, 10, 19, 20, 21, 22):
        assert any(np.allclose(path.points[i], q) for q in merged.points), i


def test_a_slow_curve_is_not_straightened():
    """Each triple is within tolerance, the whole chain is not: the run is kept."""
    t = np.linspace(0, 0.2, 60)
    r = 200.0
    pts = np.column_stack([r * np.sin(t), r * (1 - np.cos(t)), np.full_like(t, 10.0)])
    merged = _check_invariants(Path.from_points(pts))
    assert len(merged) > 2


@settings(max_examples=60, deadline=None)
@given(
    steps=st.lists(
        st.tuples(
            st.sampled_from([(1, 0), (0, 1), (-1, 0), (0, -1), (1, 1)]),
            st.integers(1, 6),  # straight cells in this direction
            st.sampled_from([10.0, 10.0, 10.0, 14.5]),  # height of the run
            st.sampled_from([0, 0, 1, 2]),  # segment kind of the run
        ),
        min_size=1,
        max_size=12,
    )
)
def test_merge_invariants_on_random_grid_walks(steps):
    pts, kinds = [np.array([0.0, 0.0, 10.0])], []
    for (dx, dy), n, z, kind in steps:
        for _ in range(n):
            p = pts[-1] + np.array([dx * 11.5, dy * 16.667, 0.0])
            p[2] = z
            pts.append(p)
            kinds.append(kind)
    _check_invariants(Path(np.array(pts), np.array(kinds, dtype=np.int8)))


def test_a_2ha_field_needs_few_waypoints():
    """A real coverage plan of a 2 ha field: hundreds of vertices, a few dozen waypoints."""
    from eaoa.pipeline import compare
    from eaoa.scenario.types import UAV, Scenario

    field = Polygon([(0, 0), (160, 0), (160, 125), (0, 125)])  # 2.0 ha
    sc = Scenario(name="2ha", area=field, uav=UAV(altitude=4.0, speed=5.0))
    path = compare(sc, ["basic"]).outcomes["basic"].result.path
    merged = _check_invariants(path)
    assert len(path) >= 200
    assert len(merged) <= 0.25 * len(path)
    assert set(np.unique(merged.kinds)) <= {int(k) for k in SegmentKind}
