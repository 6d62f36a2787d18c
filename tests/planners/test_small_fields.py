"""Two classes of issue #10's random scenes, rebuilt on purpose (SPEC §8.5, §14):

- a field of one cell (or one cell wide): `eaoa`/`flyover` planned it as a single waypoint of
  length 0 while `basic` flew the cell. A plan covers what it claims: its reported coverage is
  the coverage of its path's swath (an independent oracle here, the camera footprint sampled
  every 0.5 m along the path), its ``uncovered_cells`` agree with that swath, and a one-cell
  field is flown across its cell along the track (a single waypoint has no heading for the
  camera, no length, no energy);
- two small no-fly zones and no obstacle: EAOA covered less than `discard` (0.83822 vs
  0.83844, an extra vertex round a small zone). Without obstacles every bypassing method flies
  phase 1's path, and coverage(eaoa) ≥ coverage(discard) (discard drops a cell whose centre
  lies in a zone: its grid node has no move out).
"""

from __future__ import annotations

import itertools
import math
import sys
from pathlib import Path as FsPath

import numpy as np
import pytest
import shapely
from shapely.geometry import Polygon

sys.path.insert(0, str(FsPath(__file__).resolve().parents[1]))
sys.path.insert(0, str(FsPath(__file__).resolve().parent))
from planner_scenes import plan_cli_json

from checkers import check_plan
from eaoa.export.pathio import read_path_csv
from eaoa.pipeline import compare
from eaoa.scenario.load import load_scenario
from eaoa.scenario.types import UAV, GridSpec, Scenario

ALL = ("eaoa", "eaoa-optimal", "basic", "discard", "egcpp", "flyover")


def swath(points: np.ndarray, cell_width: float, cell_length: float, altitude: float):
    """The ground the downward camera sees along a polyline (brute force): the footprint — the
    cell's rectangle, ``cell_length`` along the heading, scaled by z/H — at points every 0.5 m
    of every segment, heading along the segment (a vertical or zero-length one keeps the
    heading before it; a path with no horizontal move at all has none: east)."""
    pts = np.asarray(points, dtype=float)
    heading = np.array([1.0, 0.0])
    feet = []
    if len(pts) == 1:
        pts = np.vstack([pts, pts])
    for a, b in itertools.pairwise(pts):
        d = b[:2] - a[:2]
        if np.hypot(*d) > 1e-9:
            heading = d / np.hypot(*d)
        n = max(2, math.ceil(float(np.linalg.norm(b - a)) / 0.5) + 1)
        side = np.array([-heading[1], heading[0]])
        for t in np.linspace(0.0, 1.0, n):
            p = a + t * (b - a)
            s = max(p[2], 0.0) / altitude
            hl, hw = 0.5 * cell_length * s * heading, 0.5 * cell_width * s * side
            c = p[:2]
            feet.append(Polygon([c - hl - hw, c + hl - hw, c + hl + hw, c - hl + hw]))
    return shapely.union_all(feet)


def swath_coverage(sc: Scenario, points, width: float, length: float) -> float:
    free = sc.area
    if sc.no_fly_zones:
        free = free.difference(shapely.union_all(list(sc.no_fly_zones)))
    seen = swath(points, width, length, sc.uav.altitude)
    return float(shapely.intersection(seen, free).area / free.area)


def _plan_cli(tmp_path, capsys, doc: dict, methods=ALL) -> dict:
    return plan_cli_json(tmp_path, capsys, doc, methods)


def _one_cell_doc(angle: float, extra_obstacles=()) -> dict:
    return {"name": "one-cell", "area": {"polygon": [[0, 0], [10, 0], [10, 8], [0, 8]]},
            "uav": {"altitude": 10, "max_altitude": 30},
            "grid": {"cell_width": 14, "cell_length": 12, "sweep_angle": angle},
            "obstacles": list(extra_obstacles)}


@pytest.mark.parametrize("angle", [0.0, 30.0, 90.0, 137.0])
def test_a_one_cell_field_is_flown_across_its_cell_and_covers_what_it_claims(tmp_path, capsys,
                                                                             angle):
    doc = _one_cell_doc(angle)
    out = _plan_cli(tmp_path, capsys, doc)
    sc = load_scenario(tmp_path / "one-cell.yaml")
    for method, figures in out["methods"].items():
        path = read_path_csv(tmp_path / "out" / f"{method}.csv")
        assert len(path) >= 2 and figures["length_m"] > 0 and figures["energy_kj"] > 0, method
        assert check_plan(sc, path, tol=1e-5) == [], method
        oracle = swath_coverage(sc, path.points, 14.0, 12.0)
        assert figures["coverage"] == pytest.approx(oracle, abs=1e-6), method
        assert oracle == pytest.approx(1.0, abs=1e-9), method  # the one cell is seen whole
        assert figures["uncovered_cells"] == 0 and figures["cells_covered_ratio"] == 1.0, method
        # flown along the track: the heading of every segment is the sweep angle
        d = np.diff(path.points[:, :2], axis=0)
        ang = np.degrees(np.arctan2(d[:, 1], d[:, 0])) % 180.0
        assert np.allclose(np.minimum(np.abs(ang - angle % 180), 180 - np.abs(ang - angle % 180)),
                           0.0, atol=1e-3), method  # CSV digits: 1e-6 m


def test_a_one_cell_wide_field_covers_what_it_claims(tmp_path, capsys):
    """A strip one cell wide with a tree on it: each method's reported coverage is that of its
    swath, and every cell its swath sees less than half of is counted uncovered."""
    doc = {"name": "strip", "area": {"polygon": [[0, 0], [100, 0], [100, 8], [0, 8]]},
           "uav": {"altitude": 10, "max_altitude": 30},
           "grid": {"cell_width": 12, "cell_length": 10, "sweep_angle": 0},
           "extra": {"egcpp_node_budget": 2000},
           "obstacles": [{"type": "tree", "name": "oak", "x": 50, "y": 4, "top": 14,
                          "trunk_radius": 0.3, "crown_radius": 3, "crown_base": 5}]}
    out = _plan_cli(tmp_path, capsys, doc)
    sc = load_scenario(tmp_path / "strip.yaml")
    cov = compare(sc, ["eaoa"]).coverage
    rows, cols = np.nonzero(cov.grid.kept)
    from eaoa.topview.grid import cell_polygons

    cells = cell_polygons(cov.grid, rows, cols)
    for method, figures in out["methods"].items():
        path = read_path_csv(tmp_path / "out" / f"{method}.csv")
        assert check_plan(sc, path, tol=1e-5) == [], method
        seen = swath(path.points, 12.0, 10.0, sc.uav.altitude)
        oracle = float(shapely.intersection(seen, sc.area).area / sc.area.area)
        assert figures["coverage"] == pytest.approx(oracle, abs=2e-3), method
        # what it claims seen: every cell less than half seen is counted uncovered (the rule
        # of SPEC §14 the walk applies; a cell seen in part is reported in the coverage rate)
        free = shapely.intersection(cells, sc.area)
        frac = shapely.area(shapely.intersection(free, seen)) / shapely.area(free)
        assert figures["uncovered_cells"] >= int((frac < 0.5).sum()), (method, frac.round(3))


def _square(x: float, y: float, w: float, h: float) -> Polygon:
    return Polygon([(x, y), (x + w, y), (x + w, y + h), (x, y + h)])


def test_eaoa_covers_at_least_discard_with_two_tiny_zones_and_no_obstacle():
    """Found by a hypothesis search over fields with two small zones and no obstacle (68 × 56 m,
    two 2 m zones by a corner, 20 × 10 m cells at 155°): a cell whose centre lies in a zone was
    visited at the nearest free point, reached by a last 0.25 m leg off the route round the
    zone's corner; that leg's heading turned the camera footprint, and EAOA (phase 1's path)
    saw 0.997186 where discard, which drops the cell, saw 0.997215. Phase 1 now visits such a
    cell at the route's vertex (`eaoa.topview.assemble._snap_visits`)."""
    sc = Scenario(name="two-tiny-zones", area=_square(0, 0, 68, 56),
                  no_fly_zones=(_square(2, 2, 2, 2), _square(10, 4, 2, 2)),
                  uav=UAV(altitude=10.0, max_altitude=30.0),
                  grid=GridSpec(cell_width=20.0, cell_length=10.0, sweep_angle=155.0))
    cmp = compare(sc, ["eaoa", "discard"])
    cover = {m: o.metrics.coverage for m, o in cmp.outcomes.items()}
    assert cover["eaoa"] >= cover["discard"], cover
    assert check_plan(sc, cmp.outcomes["eaoa"].result.path) == []
    # no leg shorter than the snap distance is left in phase 1's path
    legs = np.linalg.norm(np.diff(cmp.coverage.path.points[:, :2], axis=0), axis=1)
    assert legs.min() >= 0.05 * 10.0 - 1e-9


@pytest.mark.parametrize("angle", [0.0, 30.0, 90.0])
def test_eaoa_flies_phase_1_and_covers_at_least_discard_with_small_zones(angle):
    """Two small zones on sweep lines, no obstacle: every bypassing method flies phase 1's path
    and EAOA covers at least what discard does."""
    sc = Scenario(name="two-zones", area=_square(0, 0, 100, 60),
                  no_fly_zones=(_square(28, 16, 4, 4), _square(66, 39, 10, 6)),
                  uav=UAV(altitude=10.0, max_altitude=30.0),
                  grid=GridSpec(cell_width=12.0, cell_length=10.0, sweep_angle=angle))
    cmp = compare(sc, ["eaoa", "discard", "basic", "flyover"])
    cover = {m: o.metrics.coverage for m, o in cmp.outcomes.items()}
    assert cover["eaoa"] >= cover["discard"] - 1e-12, cover
    base = cmp.coverage.path.merged().points
    for m in ("eaoa", "basic", "flyover"):  # nothing to bypass: phase 1's path
        np.testing.assert_allclose(cmp.outcomes[m].result.path.merged().points, base, atol=1e-9)
        assert check_plan(sc, cmp.outcomes[m].result.path) == [], m


def test_two_small_zones_on_sweep_lines_through_the_cli(tmp_path, capsys):
    """Two small zones straddling sweep lines (phase 1 routes round them with extra vertices):
    EAOA's coverage is discard's, and each equals its swath's."""
    doc = {"name": "two-zones", "area": {"polygon": [[0, 0], [100, 0], [100, 60], [0, 60]]},
           "uav": {"altitude": 10, "max_altitude": 30},
           "grid": {"cell_width": 12, "cell_length": 10, "sweep_angle": 0},
           "no_fly_zones": [{"polygon": [[28, 16], [32, 16], [32, 20], [28, 20]]},
                            {"polygon": [[66, 39], [76, 39], [76, 45], [66, 45]]}]}
    out = _plan_cli(tmp_path, capsys, doc, ("eaoa", "discard", "basic"))
    sc = load_scenario(tmp_path / "two-zones.yaml")
    m = out["methods"]
    assert m["eaoa"]["coverage"] >= m["discard"]["coverage"]
    for method, figures in m.items():
        path = read_path_csv(tmp_path / "out" / f"{method}.csv")
        assert len(path) > 12  # routed round the zones
        assert figures["coverage"] == pytest.approx(swath_coverage(sc, path.points, 12, 10),
                                                    abs=2e-3), method
