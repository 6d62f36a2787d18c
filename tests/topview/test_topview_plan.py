"""plan_coverage: the scenario's cell size and sweep angle (SPEC §2)."""

from __future__ import annotations

import pytest
from shapely import affinity
from shapely.geometry import box

from eaoa.energy import get_model
from eaoa.errors import ScenarioError
from eaoa.scenario.types import UAV, Camera, GridSpec, Scenario
from eaoa.topview.grid import cell_size
from eaoa.topview.plan import plan_coverage


def _energy(plan):
    return get_model("linear").breakdown(plan.path, 8.0, 30.0).total_kj


def test_cell_from_camera_when_not_given():
    sc = Scenario(name="c", area=box(0, 0, 100, 60), uav=UAV(altitude=20), camera=Camera(70, 1.3))
    plan = plan_coverage(sc)
    assert (plan.grid.cell_width, plan.grid.cell_length) == pytest.approx(cell_size(20, 70, 1.3))
    assert plan.grid.angle_deg == pytest.approx(0.0, abs=1e-9)  # the long side is east–west


def test_one_cell_size_alone_is_an_error():
    sc = Scenario(name="c", area=box(0, 0, 10, 10), grid=GridSpec(cell_width=2.0))
    with pytest.raises(ScenarioError, match=r"grid\.cell_length"):
        plan_coverage(sc)


def test_explicit_angle_and_override():
    sc = Scenario(name="c", area=box(0, 0, 100, 115),
                  grid=GridSpec(cell_width=16.667, cell_length=11.5, sweep_angle=0.0))
    assert plan_coverage(sc).grid.angle_deg == 0.0
    assert plan_coverage(sc, sweep_angle=90).grid.angle_deg == 90.0
    assert plan_coverage(sc, sweep_angle="longest").grid.angle_deg == pytest.approx(90.0)
    with pytest.raises(ScenarioError, match="sweep_angle"):
        plan_coverage(sc, sweep_angle="diagonal")


def test_auto_is_never_worse_than_the_angles_it_tries():
    area = affinity.rotate(box(0, 0, 80, 30), 30, origin=(0, 0))
    sc = Scenario(name="r", area=area, grid=GridSpec(cell_width=10, cell_length=10))
    auto = plan_coverage(sc, sweep_angle="auto")
    e_auto = _energy(auto)
    for a in (None, 0, 30, 45, 90, 120):
        assert e_auto <= _energy(plan_coverage(sc, sweep_angle=a)) + 1e-9


def test_fixed_start_from_the_scenario():
    sc = Scenario(name="s", area=box(0, 0, 100, 115),
                  grid=GridSpec(cell_width=16.667, cell_length=11.5, start="nw"))
    plan = plan_coverage(sc)
    assert plan.start_corner == "nw"
    assert plan.path.points[0, 0] < 10 and plan.path.points[0, 1] > 100
