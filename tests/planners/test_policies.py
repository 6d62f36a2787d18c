"""The target policies of the bypassing methods (eaoa, basic, flyover) and the energy objective.

Each policy is asked directly for one blocked run of a hand-made field (`planner_scenes`).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import pytest
from planner_scenes import CELL, H, field, plan, rect

from eaoa.avoidance.objective import linear_detour_cost, model_detour_cost
from eaoa.energy import EnergyBreakdown, get_model
from eaoa.energy.parameters import PAPER_LINEAR
from eaoa.path import Path
from eaoa.planners.basic import BasicPolicy
from eaoa.planners.detour import MARGIN
from eaoa.planners.eaoa import EaoaPolicy
from eaoa.planners.flyover import FlyoverPolicy
from eaoa.planners.runs import blocked_runs, blocked_visits
from eaoa.planners.types import BlockTest
from eaoa.planners.walk import RunContext, corridor
from eaoa.scene.solids import Box

C = 0.5  #: the field's clearance [m]
W = 0.69  #: the UAV's width [m]


def _run_context(obstacles, *, mode=BlockTest.FRONTAL, ctx_energy=None, max_altitude=30.0):
    sc = field(obstacles, max_altitude=max_altitude)
    ctx, cov = plan(sc)
    if ctx_energy is not None:
        ctx = replace(ctx, energy=ctx_energy)
    runs = blocked_runs(cov, blocked_visits(cov, ctx.scene, H, C, mode=mode))
    run = runs[0]
    return RunContext(ctx, run, H, corridor(ctx.scene, run, 0.5 * CELL, C))


def test_eaoa_targets_its_decision_and_falls_back_to_the_basic_sides():
    rc = _run_context([Box(rect(33, 43, 37, 47), 0.0, 20.0)])
    p = EaoaPolicy().propose(rc)
    d = p.decision
    assert d.blocked and d.found and d.strategy == "paper" and d.objective == "nearest"
    (t,) = p.targets
    assert (t.label, t.s, t.z) == ("eaoa", pytest.approx(d.offset[0]), pytest.approx(H + d.offset[1]))
    assert abs(t.s) >= 2.0 + C  # beside the 4 m wide shed
    assert [b.label for b in p.fallback()] == [b.label for b in BasicPolicy().propose(rc).targets]


def test_eaoa_optimal_is_no_farther_than_the_paper_strategy():
    rc = _run_context([Box(rect(33, 43, 37, 47), 0.0, 20.0)])
    paper = EaoaPolicy().propose(rc).decision
    optimal = EaoaPolicy("eaoa-optimal", "optimal").propose(rc).decision
    assert np.hypot(*optimal.offset) <= np.hypot(*paper.offset) + 1e-9


def test_basic_steps_beside_the_inflated_footprint_nearer_side_first():
    rc = _run_context([Box(rect(34, 43, 38, 47), 0.0, 4.0)], mode=BlockTest.TOP_VIEW)
    assert BasicPolicy().mode is BlockTest.TOP_VIEW
    left, right = BasicPolicy().propose(rc).targets
    grow = C + 0.5 * W + MARGIN
    assert (left.label, right.label) == ("basic-left", "basic-right")
    assert left.s == pytest.approx(-1.0 - grow) and right.s == pytest.approx(3.0 + grow)
    assert left.z == right.z == H  # constant altitude: the top view only
    shifted = _run_context([Box(rect(32, 43, 36, 47), 0.0, 4.0)], mode=BlockTest.TOP_VIEW)
    first, _ = BasicPolicy().propose(shifted).targets
    assert first.label == "basic-right" and first.s == pytest.approx(1.0 + grow)


def test_flyover_climbs_to_the_top_plus_clearance_or_says_it_cannot():
    rc = _run_context([Box(rect(33, 43, 37, 47), 0.0, 20.0)])
    (t,) = FlyoverPolicy().propose(rc).targets
    assert (t.s, t.z) == (0.0, pytest.approx(20.0 + C + MARGIN))
    tall = _run_context([Box(rect(33, 43, 37, 47), 0.0, 40.0)])
    p = FlyoverPolicy().propose(tall)
    assert p.targets == () and p.notes == ("the obstacles reach 40.0 m: too tall to fly over",)


@dataclass(frozen=True)
class ClimbAverse:
    """An energy model that is no `SegmentModel`: 1 kJ per metre flown, 1000 kJ per metre climbed
    or descended, turns free — so the energy objective must never choose a vertical move."""

    name: str = "climb-averse"

    def breakdown(self, path: Path, speed: float, rotation_rate: float) -> EnergyBreakdown:
        d = np.diff(path.points, axis=0)
        total = float(np.linalg.norm(d, axis=1).sum() + 1000.0 * np.abs(d[:, 2]).sum())
        return EnergyBreakdown(total, {"sweep": total, "transition": 0.0, "detour": 0.0, "turn": 0.0})


def test_the_energy_objective_prices_with_the_context_model():
    # a wide, low board: going over it is nearest, going round it costs no climb
    board = [Box(rect(31.5, 44.8, 38.5, 45.2), 9.0, 10.6)]
    nearest = EaoaPolicy("eaoa-optimal", "optimal").propose(_run_context(board)).decision
    assert nearest.offset[1] > 0.5  # over the board
    rc = _run_context(board, ctx_energy=ClimbAverse())
    d = EaoaPolicy("eaoa-energy", "optimal", "energy").propose(rc).decision
    assert d.objective == "energy" and d.found
    # beside the board, at the window level nearest H (windows lie on a half-cell grid: the
    # least vertical move from the drone is a sixteenth of a metre here)
    assert abs(d.offset[1]) <= 0.0625 + 1e-9 and abs(d.offset[0]) > 3.5 + C


def test_model_detour_cost_is_the_linear_cost_plus_the_straight_legs():
    h = 11.5
    ds, dz = np.meshgrid(np.linspace(-4, 4, 9), np.linspace(-3, 3, 7))
    got = model_detour_cost(get_model("linear"), h, 8.0, 30.0)(ds, dz)
    want = linear_detour_cost(h)(ds, dz) + 2 * PAPER_LINEAR["lambda"] * h
    assert got.shape == ds.shape and got == pytest.approx(want, rel=1e-12)


@pytest.mark.parametrize("name", ["zeng", "difranco"])
def test_model_detour_cost_vectorised_equals_each_path_priced_alone(name):
    model, h, v, w = get_model(name), 10.0, 8.0, 30.0
    ds, dz = np.array([0.0, 1.5, -2.0, 0.7]), np.array([0.0, 2.0, -1.0, -0.3])
    got = model_detour_cost(model, h, v, w)(ds, dz)
    for k in range(len(ds)):
        pts = [[-h, 0, 0], [0, 0, 0], [h, ds[k], dz[k]], [2 * h, 0, 0], [3 * h, 0, 0]]
        assert got[k] == pytest.approx(model.breakdown(Path.from_points(pts), v, w).total_kj,
                                       rel=1e-12)
    assert got[1] > got[0] and got[2] > got[0]  # any move off the track costs
