"""The paper's Scenario 1 rebuilt (SPEC §11): its grid, its phase-1 path and the four decisions
the text describes, planned end to end on the built-in `paper-1`."""

from __future__ import annotations

import math

import numpy as np
import pytest

from eaoa.paper.reproduce import decisions_of
from eaoa.pipeline import compare
from eaoa.scenario.load import load_scenario


@pytest.fixture(scope="module")
def paper1():
    sc = load_scenario("paper-1")
    return compare(sc, ["eaoa", "eaoa-optimal", "basic"])


@pytest.fixture(scope="module")
def decisions(paper1):
    return {d["obstacle"]: d for d in decisions_of(paper1, "eaoa")}


def test_grid_is_the_papers(paper1):
    grid = paper1.coverage.grid
    assert (grid.n_rows, grid.n_cols) == (10, 6)
    assert grid.cell_width == pytest.approx(16.666667)
    assert grid.cell_length == pytest.approx(11.5)
    assert int(grid.kept.sum()) == 40


def test_phase1_path_length_and_turns(paper1):
    """34 in-line spans of 11.5 m, 3 straight and 2 one-row-diagonal transitions, 5 U-turns."""
    from eaoa.metrics import turn_angles

    path = paper1.coverage.path.merged()
    expected = 34 * 11.5 + 3 * 16.666667 + 2 * math.hypot(16.666667, 11.5)
    assert path.length_m == pytest.approx(expected, abs=1e-4)
    assert turn_angles(path.points).sum() == pytest.approx(900.0, abs=1e-4)


def test_four_runs_one_per_obstacle(decisions):
    assert set(decisions) == {"palm", "signboard", "tree", "building"}


def test_palm_passes_below_the_crown_beside_the_trunk(paper1, decisions):
    d = decisions["palm"]
    sc = paper1.scenario
    palm = next(o for o in sc.obstacles if o.name == "palm")
    z = sc.uav.altitude + d["vertical_m"]
    assert 1.0 <= abs(d["lateral_m"]) <= 1.6  # the text: about 1.3 m off
    assert abs(d["vertical_m"]) < 0.3
    assert z + sc.uav.clearance <= palm.crown_base  # below the crown
    assert abs(d["lateral_m"]) >= palm.trunk_radius + sc.uav.clearance  # beside the trunk
    assert d["leg_m"] == pytest.approx(11.5744, abs=0.05)


def test_signboard_is_climbed_over(paper1, decisions):
    d = decisions["signboard"]
    sc = paper1.scenario
    board = next(o for o in sc.obstacles if o.name == "signboard")
    assert d["vertical_m"] > 0
    assert sc.uav.altitude + d["vertical_m"] >= board.top + sc.uav.clearance
    assert abs(d["lateral_m"]) < 0.5
    assert d["angle_deg"] == pytest.approx(16.0, abs=1.0)  # the text: 16 deg up
    assert d["leg_m"] == pytest.approx(11.985, abs=0.06)


def test_tree_needs_only_a_small_offset(decisions):
    d = decisions["tree"]
    assert 0.3 <= d["offset_m"] <= 0.7  # the text: 2 deg aside and 2 deg up
    assert d["vertical_m"] > 0
    assert d["leg_m"] == pytest.approx(11.506, abs=0.01)


def test_building_is_passed_sideways_past_its_edge(paper1, decisions):
    d = decisions["building"]
    assert 5.8 <= abs(d["lateral_m"]) <= 6.8  # the text: about 6.2 m, 28 deg
    assert abs(d["vertical_m"]) < 0.3
    assert d["angle_deg"] == pytest.approx(28.0, abs=1.5)
    # towards the building's west edge, the nearer one: the bypass point lies west of it
    outcome = paper1.outcomes["eaoa"]
    building = next(o for o in paper1.scenario.obstacles if o.name == "building")
    x_west = min(x for x, _ in building.footprint_xy)
    pts = _densify(outcome.result.path.points, 0.1)
    in_span = (pts[:, 1] > 24.75) & (pts[:, 1] < 32.75) & (pts[:, 0] > 45) & (pts[:, 0] < 70)
    assert in_span.any()
    assert np.all(pts[in_span, 0] <= x_west - paper1.scenario.uav.clearance)


def _densify(points: np.ndarray, step: float) -> np.ndarray:
    seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    t = np.arange(0.0, s[-1], step)
    return np.column_stack([np.interp(t, s, points[:, k]) for k in range(3)])


def test_eaoa_beats_basic_on_paper1(paper1):
    e = paper1.outcomes["eaoa"].metrics
    b = paper1.outcomes["basic"].metrics
    assert e.energy_kj < b.energy_kj
    assert e.time_s < b.time_s
    assert e.turn_deg < b.turn_deg


def test_paper2_trees_block_only_the_top_view():
    """At 10 m the UAV passes 6 m above the trees: EAOA keeps the coverage path; the top-view
    methods see the crowns (basic steps aside, discard drops the cells)."""
    sc = load_scenario("paper-2")
    cmp = compare(sc, ["eaoa", "basic", "discard"], with_coverage=False)
    assert cmp.outcomes["eaoa"].result.blocked_cells == 0
    np.testing.assert_allclose(
        cmp.outcomes["eaoa"].result.path.points, cmp.coverage.path.merged().points
    )
    assert cmp.outcomes["basic"].result.blocked_cells > 0
    assert len(cmp.outcomes["discard"].result.uncovered_cells) > 0
