"""`eaoa.check.check_plan` must catch each kind of SPEC §8 violation, and pass what is clean."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import Polygon

from eaoa.check import check_plan
from eaoa.path import Path, SegmentKind
from eaoa.scenario.types import UAV, FrameSpec, Scenario
from eaoa.scene.solids import Box, Tree

FIELD = Polygon([(0, 0), (100, 0), (100, 60), (0, 60)])
ZONE = Polygon([(40, 40), (60, 40), (60, 55), (40, 55)])
BOX = Box(((45, 5), (55, 5), (55, 15), (45, 15)), 0.0, 20.0, name="shed")
TREE = Tree(20.0, 30.0, 12.0, 0.3, 3.0, 5.0, name="oak")
SC = Scenario(name="checked", area=FIELD, no_fly_zones=(ZONE,), obstacles=(BOX, TREE),
              uav=UAV(altitude=10.0, clearance=0.5, max_altitude=30.0), frame=FrameSpec(h_min=0.0))


def _path(*pts):
    return Path.from_points(np.array(pts, dtype=float), SegmentKind.SWEEP)


def test_a_clean_path_passes():
    # along y = 25 at 10 m: 4.7 m from the crown's edge at its widest, far from the box and zone
    assert check_plan(SC, _path((0, 22, 10), (100, 22, 10))) == []


def test_through_a_box_is_caught_by_both_the_exact_and_the_sampled_test():
    problems = check_plan(SC, _path((0, 10, 10), (100, 10, 10)))
    assert any("from box 'shed'" in p and p.startswith("segment 0") for p in problems)
    assert any(p.startswith("sample") and "shed" in p for p in problems)
    inside = _path((48, 8, 10), (52, 12, 10))  # wholly inside the box
    assert any("(inside)" in p for p in check_plan(SC, inside))


def test_within_clearance_but_outside_is_caught():
    # 0.3 m from the box's west face, clearance 0.5
    problems = check_plan(SC, _path((44.7, 0, 10), (44.7, 20, 10)))
    assert problems and all("shed" in p for p in problems)


def test_grazing_a_crown_from_above_is_caught():
    # the crown's top is at 12 m; 12.2 m is within 0.5 m of it
    assert any("oak" in p for p in check_plan(SC, _path((20, 20, 12.2), (20, 40, 12.2))))


def test_crossing_a_no_fly_zone_is_caught_but_following_its_edge_is_not():
    assert any("enters no-fly zone 0" in p for p in check_plan(SC, _path((30, 50, 10), (70, 50, 10))))
    assert check_plan(SC, _path((30, 40, 10), (70, 40, 10))) == []  # along its boundary


def test_altitude_band_and_degenerate_paths():
    assert any("outside [0.0, 30.0]" in p for p in check_plan(SC, _path((0, 22, 10), (5, 22, 31))))
    assert check_plan(SC, _path((0, 22, 10))) == []  # a hover: its point keeps every rule
    assert any("shed" in p for p in check_plan(SC, _path((50, 10, 10))))  # a hover in the box
    assert check_plan(SC, np.zeros((0, 3))) == ["path has no point"]
    assert check_plan(SC, np.array([[0, 22, 10], [np.nan, 0, 0]])) == [
        "path has non-finite coordinates"]


@settings(max_examples=150, deadline=None)
@given(st.lists(st.tuples(st.floats(-20, 120), st.floats(-20, 80), st.floats(0, 30)),
                min_size=2, max_size=6))
def test_the_bounds_prefilter_never_hides_a_violation(points):
    # oracle: every obstacle's exact segment distance on every segment, no prefilter
    pts = np.array(points, dtype=float)
    c = SC.uav.clearance
    exact = min(float(np.min(ob.segment_distance(pts[:-1], pts[1:]))) for ob in SC.obstacles)
    hits = [p for p in check_plan(SC, _path(*pts)) if "shed" in p or "oak" in p]
    assert bool(hits) == (exact < c - 1e-6) or (abs(exact - c) < 1e-4)
