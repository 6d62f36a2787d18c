"""Method `basic-edge`: the basic approach stepping to the cell's edge (the paper's Figure 1)."""

from __future__ import annotations

import pytest
from planner_scenes import CELL, check_plan, field, plan, rect

from eaoa.pipeline import compare
from eaoa.planners.registry import run_method
from eaoa.scenario.load import load_scenario
from eaoa.scene.solids import Box, Tree


def test_paper_1_comes_near_table_1s_basic_row():
    """Table 1 basic: 507.003 m, 1 476° (the cell edge: atan(8.333 / 11.5) = 35.9° × 4 a detour)."""
    sc = load_scenario("paper-1")
    cmp = compare(sc, ["basic-edge", "eaoa"], with_coverage=False)
    m = cmp.outcomes["basic-edge"].metrics
    assert m.length_m == pytest.approx(507.003, rel=0.01)
    assert m.turn_deg == pytest.approx(1476.0, rel=0.05)
    assert cmp.outcomes["eaoa"].metrics.energy_kj < m.energy_kj
    half = 0.5 * sc.grid.cell_width
    runs = cmp.outcomes["basic-edge"].result.runs
    edge_runs = [r for r in runs if r.target is not None and r.target.label.startswith("edge")]
    assert len(edge_runs) >= 3  # palm, signboard, tree; the building is wider than its cell
    assert all(abs(abs(r.target.s) - half) < 1e-9 and r.target.z == sc.uav.altitude
               for r in edge_runs)
    assert check_plan(sc, cmp.outcomes["basic-edge"].result.path) == []


def test_a_small_tree_is_passed_at_the_cell_edge_on_the_nearer_side():
    tree = Tree(36.0, 45.0, 14.0, 0.3, 2.0, 5.0, name="oak")  # just east of column 0's line
    sc = field((tree,))
    ctx, cov = plan(sc)
    res = run_method(ctx, cov, "basic-edge")
    (run,) = res.runs
    assert run.target.label == "edge-left" and run.target.s == pytest.approx(-0.5 * CELL)
    assert check_plan(sc, res.path) == []


def test_an_obstacle_wider_than_the_cell_falls_back_to_basics_side():
    barn = Box(rect(28.0, 42.0, 44.0, 48.0), 0.0, 20.0, name="barn")  # past both cell edges
    sc = field((barn,))
    ctx, cov = plan(sc)
    res = run_method(ctx, cov, "basic-edge")
    first = res.runs[0]
    assert first.target is not None and first.target.label.startswith("basic-")
    assert check_plan(sc, res.path) == []
