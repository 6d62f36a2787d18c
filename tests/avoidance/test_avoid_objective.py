"""Objectives: `nearest` tie rule, `energy` = least cost among the same candidates, linear cost."""

from __future__ import annotations

import math

import numpy as np
import pytest
from avoid_oracles import FIG7, all_windows, grid_frame, heatmap_from_sub, scenes
from hypothesis import given, settings

from eaoa.avoidance import decide, energy_objective, linear_detour_cost
from eaoa.errors import UserInputError

W, L = 0.69, 0.375


def test_linear_detour_cost_golden_signboard():
    # Straight ahead: two legs of h, no turn.
    cost = linear_detour_cost(11.5, lam=0.1164, gamma=0.0173)
    assert cost(0.0, 0.0) == pytest.approx(0.1164 * 23.0)
    # Figure 12: 3.375 m up -> legs 11.985 m, turns 16.36° at A and A″ and 32.71° at S.
    theta = math.degrees(math.atan2(3.375, 11.5))
    expected = 0.1164 * 2 * 11.98502 + 0.0173 * 4 * theta
    assert cost(0.0, 3.375) == pytest.approx(expected, abs=1e-5)
    # Vectorised and symmetric.
    ds, dz = np.array([1.0, -1.0, 0.0]), np.array([0.0, 0.0, -1.0])
    assert np.allclose(cost(ds, dz), [cost(1.0, 0.0)] * 3)


def test_linear_detour_cost_rejects_bad_h():
    with pytest.raises(UserInputError, match="h must be a positive"):
        linear_detour_cost(0.0)


def test_energy_objective_prefers_the_lateral_window_when_climbs_are_dear():
    f = grid_frame(3, 3, W, L)
    hm = heatmap_from_sub(f, FIG7)
    drone = f.centre_of(1, 1)
    near = decide(hm, *drone, strategy="optimal")
    dear = decide(
        hm,
        *drone,
        strategy="optimal",
        objective=energy_objective(lambda s, z: abs(s) + 10 * abs(z)),
    )
    assert near.solution_sub == (4, 2) and near.offset == pytest.approx((0.0, -L))
    assert dear.solution_sub == (2, 0) and dear.offset == pytest.approx((-W, 0.0))
    assert dear.objective == "energy" and near.objective == "nearest"


@settings(max_examples=120, deadline=None)
@given(scenes())
def test_energy_objective_is_the_least_cost_candidate(scene):
    hm, lat, alt = scene
    cost = linear_detour_cost(11.5)
    calls = []

    def scalar_cost(ds: float, dz: float) -> float:  # a scalar-only callable also works
        calls.append(1)
        return float(cost(float(ds), float(dz)))

    for strategy in ("paper", "optimal"):
        d = decide(hm, lat, alt, strategy=strategy, objective=energy_objective(scalar_cost))
        if not d.blocked or not d.found:
            continue
        f = hm.frame
        if strategy == "optimal":
            windows = all_windows(hm)
        else:
            g = set(d.s_n) | set(d.b_m)
            windows = all_windows(hm, g)
        costs = [
            float(cost((sc + 1) * f.cell_w / 2 - lat, f.h_max - (sr + 1) * f.cell_h / 2 - alt))
            for sr, sc in windows
        ]
        assert float(cost(d.offset[0], d.offset[1])) == pytest.approx(min(costs), abs=1e-9)


def test_energy_objective_rejects_non_finite_costs():
    f = grid_frame(2, 2, 1.0, 1.0)
    sub = np.zeros((4, 4))
    sub[2:, 2:] = 1.0
    hm = heatmap_from_sub(f, sub)
    with pytest.raises(UserInputError, match="non-finite"):
        decide(hm, *f.centre_of(1, 1), objective=energy_objective(lambda s, z: float("nan")))


def test_objective_names():
    f = grid_frame(2, 2, 1.0, 1.0)
    hm = heatmap_from_sub(f, np.ones((4, 4)))
    with pytest.raises(UserInputError, match="valid choices: nearest, energy"):
        decide(hm, 0.5, 0.5, objective="fastest")
    with pytest.raises(UserInputError, match="needs a cost model"):
        decide(hm, 0.5, 0.5, objective="energy")
    assert decide(hm, 0.5, 0.5, objective="nearest").found is False
