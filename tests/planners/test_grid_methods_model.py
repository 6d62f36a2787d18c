"""The grid methods price their routes by the scenario's energy model (SPEC §18), through
`eaoa.topview.costs.edge_costs`: what a metre flown and a degree turned cost."""

from __future__ import annotations

import numpy as np
import pytest
from planner_scenes import field, plan, rect

from eaoa.energy import get_model
from eaoa.kinematics import turn_angles
from eaoa.path import Path
from eaoa.planners.registry import get_planner
from eaoa.scenario.types import EnergySpec
from eaoa.scene.solids import Box
from eaoa.topview.costs import edge_costs

SHED = Box(rect(23, 43, 27, 47), 0.0, 20.0, name="shed")  #: on column 1, row 4


@pytest.mark.parametrize("name", ["linear", "zeng", "difranco"])
def test_edge_costs_are_exact_for_a_segment_model(name):
    model = get_model(name, {"lambda": 0.2, "gamma": 0.01} if name == "linear" else None)
    c = edge_costs(model, 6.0, 45.0)
    xy = np.array([[0, 0], [30, 0], [30, 12], [5, 40], [-3, 41]], float)
    pts = np.column_stack([xy, np.full(len(xy), 10.0)])
    path = Path.from_points(pts)
    e = model.breakdown(path, 6.0, 45.0).total_kj
    assert e == pytest.approx(c.per_m * path.length_m + c.per_deg * turn_angles(pts).sum(), rel=1e-12)


def test_edge_costs_of_the_flight_model_follow_the_vehicle():
    light = edge_costs(get_model("flight", {"vehicle": "iris-plus"}), 8.0, 30.0)
    heavy = edge_costs(get_model("flight", {"vehicle": "m100", "payload": 1.0}), 8.0, 30.0)
    assert 0 < light.per_m < heavy.per_m
    assert 0 < light.per_deg < heavy.per_deg


@pytest.mark.parametrize("spec", [EnergySpec("zeng"), EnergySpec("difranco"),
                                  EnergySpec("linear", {"lambda": 0.05, "gamma": 0.04})])
def test_egcpp_search_cost_is_the_scenario_models_energy(spec):
    # the search prices its path edge by edge; at one altitude that is the model's own energy
    ctx, cov = plan(field([SHED], energy=spec))
    ctx = type(ctx).build(ctx.scenario, options={"egcpp_node_budget": 3000})
    res = get_planner("egcpp").plan(ctx, cov)
    uav = ctx.scenario.uav
    e = ctx.energy.breakdown(res.path, uav.speed, uav.rotation_rate).total_kj
    assert res.search.cost_kj == pytest.approx(e, rel=1e-6)  # arccos of Eq. 9 near 0°: 1e-8 rad
