"""Phase 1 chooses by the scenario's energy model, coverage first (SPEC §18): never beaten by
`discard` — which leaves the cells it cannot reach — at equal or greater coverage."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from shapely.geometry import Polygon

from eaoa.metrics import evaluate
from eaoa.planners.context import PlanContext
from eaoa.planners.registry import run_method
from eaoa.scenario.load import parse_scenario
from eaoa.scenario.types import UAV, EnergySpec, FrameSpec, GridSpec, Scenario
from eaoa.topview.plan import plan_coverage

#: issue 19's scene: no obstacle, two no-fly zones; phase 1 flew 28.2 kJ at 83.82 % where
#: discard's grid route flew 25.0 kJ at 83.84 %
TWO_ZONES = {
    "name": "two-zones-no-obstacle",
    "area": {"polygon": [[6.608, 76.945], [13.46, 62.338], [22.865, 81.148], [25.346, 90.39],
                         [11.387, 88.98]]},
    "no_fly_zones": [
        {"polygon": [[13.29, 79.079], [20.747, 80.16], [20.308, 83.184], [12.852, 82.104]]},
        {"polygon": [[16.522, 74.426], [15.424, 74.295], [14.736, 74.864], [14.777, 76.191],
                     [15.866, 76.762], [16.933, 76.132]]}],
    "uav": {"altitude": 10.935, "clearance": 1.155, "height": 0.303, "max_altitude": 39.446,
            "rotation_rate": 89.2, "speed": 4.91, "width": 1.048},
    "camera": {"aspect": 1.186, "footprint_fov": 117.29, "front_fov": 55.59},
    "frame": {"h_max": 34.75, "h_min": 0.958, "max_growth": 4},
    "energy": {"gamma": 0.0273, "lambda": 0.0944, "model": "linear"},
    "obstacles": [],
    "extra": {"egcpp_node_budget": 20000},
    "grid": {"cell_length": 9.438, "cell_width": 3.065, "min_coverage": 0.452},
}

#: the relative energy phase 1 may exceed discard's by at equal coverage: a chain of visits
#: straightened pass by pass (`MERGE_PASSES`) ends within 2e-5 of the straight line
REL = 1e-4


def phase1_and_discard(sc: Scenario):
    ctx = PlanContext.build(sc)
    cov = plan_coverage(sc, model=ctx.energy)
    out = []
    for name in ("eaoa", "discard"):  # without obstacles eaoa flies phase 1's path
        res = run_method(ctx, cov, name)
        m = evaluate(res.path, sc, cov, model=ctx.energy)
        out.append((m.energy_kj, m.coverage))
    return out


def assert_not_beaten(phase1, discard):
    (e1, c1), (ed, cd) = phase1, discard
    if cd >= c1 - 1e-12:
        assert e1 <= ed * (1 + REL), (phase1, discard)


def test_two_zones_phase1_not_beaten_by_discard():
    sc = parse_scenario(TWO_ZONES, Path("two-zones.yaml"))
    phase1, discard = phase1_and_discard(sc)
    assert phase1[1] >= 0.8384 - 5e-5  # the coverage discard's route saw before
    assert phase1[0] <= 24.9776 * (1 + REL)  # and its energy [kJ]
    assert_not_beaten(phase1, discard)


def _star(draw, centre, radius, n_min, n_max):
    n = draw(st.integers(n_min, n_max))
    ang = np.sort(np.array(draw(st.lists(st.floats(0, 2 * np.pi), min_size=n, max_size=n,
                                         unique=True))))
    r = radius * np.array(draw(st.lists(st.floats(0.5, 1.0), min_size=n, max_size=n)))
    return Polygon(np.column_stack([centre[0] + r * np.cos(ang), centre[1] + r * np.sin(ang)]))


@st.composite
def small_fields(draw):
    area = _star(draw, (0.0, 0.0), draw(st.floats(15, 35)), 4, 7)
    zones = []
    for _ in range(draw(st.integers(1, 2))):
        c = (draw(st.floats(-10, 10)), draw(st.floats(-10, 10)))
        z = _star(draw, c, draw(st.floats(1.5, 5)), 3, 6)
        if z.is_valid:
            zones.append(z)
    cw, cl = draw(st.floats(3, 10)), draw(st.floats(3, 10))
    return Scenario(
        name="small", area=area, no_fly_zones=tuple(zones), obstacles=(),
        uav=UAV(altitude=10.0, clearance=0.5, max_altitude=30.0, speed=draw(st.floats(3, 9)),
                rotation_rate=draw(st.floats(20, 90))),
        grid=GridSpec(cell_width=cw, cell_length=cl, min_coverage=draw(st.floats(0.1, 0.5))),
        frame=FrameSpec(h_min=0.0, h_max=15.0, width=cw),
        energy=EnergySpec("linear", {"lambda": draw(st.floats(0.05, 0.15)),
                                     "gamma": draw(st.floats(0.005, 0.03))}),
    )


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(small_fields())
def test_phase1_not_beaten_by_discard_on_small_fields(sc):
    if not sc.area.is_valid:
        return
    try:
        phase1, discard = phase1_and_discard(sc)
    except Exception as err:  # a field the draw left without a kept cell
        if "no cell is kept" in str(err):
            return
        raise
    assert_not_beaten(phase1, discard)


@pytest.mark.parametrize("seed", [105, 238])
def test_phase1_not_beaten_by_discard_where_it_was(seed):
    # two fields of the same family where phase 1 flew 55.7 kJ vs discard's 51.6 kJ and
    # 11.4 kJ vs 10.9 kJ at the same coverage: visits to cells centred in a zone a little
    # off the straight way past it
    rng = np.random.default_rng(seed)

    def star(c, r0, n):
        a = np.sort(rng.uniform(0, 2 * np.pi, n))
        r = r0 * rng.uniform(0.5, 1.0, n)
        return Polygon(np.column_stack([c[0] + r * np.cos(a), c[1] + r * np.sin(a)]))

    area = star((0, 0), rng.uniform(15, 40), rng.integers(4, 8))
    zones = [z for z in (star(rng.uniform(-10, 10, 2), rng.uniform(1.5, 5), rng.integers(3, 7))
                         for _ in range(rng.integers(1, 3))) if z.is_valid]
    cw, cl = rng.uniform(3, 10), rng.uniform(3, 10)
    sc = Scenario(
        name="seeded", area=area, no_fly_zones=tuple(zones), obstacles=(),
        uav=UAV(altitude=10.0, clearance=0.5, max_altitude=30.0,
                speed=float(rng.uniform(3, 9)), rotation_rate=float(rng.uniform(20, 90))),
        grid=GridSpec(cell_width=cw, cell_length=cl, min_coverage=float(rng.uniform(0.1, 0.5))),
        frame=FrameSpec(h_min=0.0, h_max=15.0, width=cw),
        energy=EnergySpec("linear", {"lambda": float(rng.uniform(0.05, 0.15)),
                                     "gamma": float(rng.uniform(0.005, 0.03))}))
    phase1, discard = phase1_and_discard(sc)
    assert discard[1] >= phase1[1] - 1e-12  # the case the guarantee is about
    assert_not_beaten(phase1, discard)
