"""The fence of SPEC §14: the coverage path never leaves the area plus half a cell (h = half the
cell's diagonal, `eaoa.topview.fence`) except on transit legs.

Before the fence, on seeds 0–39 of the random-scene generator, 71 of 320 paths left the area by
more than h (up to 2.8 h: `discard`'s grid routes through the bounding rectangle, phase 1's
transitions across a concave field's bay, detours stepping aside beyond the field's edge).

The oracle here is not the checker's fence polygon: the distance from the area (shapely's
exact point-to-polygon distance) of points every 0.25 m along each segment that is not a
whole-flight leg must stay ≤ h + 1 cm (1-Lipschitz: the samples miss at most 0.125 m), and the
checker (`eaoa.check.check_plan`) must agree.
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path as FsPath

import numpy as np
import pytest
import shapely
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from shapely.geometry import Polygon

sys.path.insert(0, str(FsPath(__file__).resolve().parents[1]))
sys.path.insert(0, str(FsPath(__file__).resolve().parent))
from test_random_scenarios import _plan_all, random_scenario

from checkers import check_plan
from eaoa.check import LEG_KINDS
from eaoa.errors import InfeasibleError
from eaoa.export.pathio import read_path_csv
from eaoa.path import Path, SegmentKind
from eaoa.planners.context import PlanContext
from eaoa.planners.registry import run_method
from eaoa.scenario.types import UAV, GridSpec, Scenario
from eaoa.topview.fence import fence_half_width, keep_in
from eaoa.topview.grid import build_grid
from eaoa.topview.plan import plan_coverage, scenario_fence_half_width
from eaoa.topview.sweep import plan_boustrophedon

SAMPLE = 0.25  #: oracle's sampling step [m]


def farthest_outside(area: Polygon, path: Path) -> float:
    """The largest distance [m] from the area of a point of the path's coverage segments (the
    whole flight's legs left out), sampled every `SAMPLE` m (brute force)."""
    pts = np.asarray(path.points, dtype=float)[:, :2]
    kinds = np.asarray(path.kinds)
    worst = 0.0
    for i in np.flatnonzero(~np.isin(kinds, list(LEG_KINDS))):
        a, b = pts[i], pts[i + 1]
        n = max(2, math.ceil(float(np.linalg.norm(b - a)) / SAMPLE) + 1)
        t = np.linspace(0.0, 1.0, n)[:, None]
        worst = max(worst, float(shapely.distance(area, shapely.points(a + t * (b - a))).max()))
    return worst


def _assert_fenced(sc: Scenario, results: dict) -> None:
    h = scenario_fence_half_width(sc)
    for method, res in results.items():
        if isinstance(res, InfeasibleError):
            continue
        d = farthest_outside(sc.area, res.path)
        assert d <= h + 0.01, f"{sc.name}/{method}: {d:.2f} m from the area, half a cell is {h:.2f} m"
        assert check_plan(sc, res.path) == [], f"{sc.name}/{method}"


@settings(max_examples=12, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 2**32 - 1))
def test_random_fields_stay_within_the_area_plus_half_a_cell(seed):
    sc = random_scenario(seed)
    _assert_fenced(sc, _plan_all(sc))


#: seeds whose paths left the area most before the fence: discard (1, 24, 29, 14, 39), basic (5),
#: every bypassing method (8, 15: a detour stepping aside beyond the field's edge)
LEFT_BEFORE = (1, 5, 8, 14, 15, 24, 29, 39)


@pytest.mark.parametrize("seed", LEFT_BEFORE)
def test_seeds_that_left_the_area_stay_inside_now(seed):
    sc = random_scenario(seed, auto=False)
    _assert_fenced(sc, _plan_all(sc))


def _u_field() -> Polygon:
    """A U-shaped field 120 m × 100 m whose bay (x 40…80, y 20…100) is 40 m wide."""
    return Polygon([(0, 0), (120, 0), (120, 100), (80, 100), (80, 20), (40, 20), (40, 100),
                    (0, 100)])


def test_phase_1_transition_goes_round_a_concave_bay_inside_the_fence():
    """Sweep lines along x (angle 0°) in a U: a line above the bay's floor is split in two by
    the bay; the transition between its pieces crossed the bay straight (20 m from the area in
    its middle) without a fence; with it, it goes round the bay's floor inside."""
    area = _u_field()
    W, L = 10.0, 8.0
    h = fence_half_width(W, L)
    grid = build_grid(area, (), W, L, 0.0)
    open_plan = plan_boustrophedon(grid, 10.0)
    assert farthest_outside(area, open_plan.path) > h + 1.0  # the test can fail
    fenced = plan_boustrophedon(grid, 10.0, keep_in=keep_in(area, h))
    assert farthest_outside(area, fenced.path) <= h + 0.01
    # the same cells in the same order: only the transitions changed
    assert np.array_equal(fenced.cells, open_plan.cells)
    assert fenced.path.length_m >= open_plan.path.length_m


def test_the_checker_flags_a_coverage_segment_leaving_but_not_a_transit_leg():
    sc = Scenario(name="u", area=_u_field(), uav=UAV(altitude=10.0, max_altitude=30.0),
                  grid=GridSpec(cell_width=10.0, cell_length=8.0, sweep_angle=0.0))
    h = scenario_fence_half_width(sc)
    across = np.array([[20.0, 95.0, 10.0], [100.0, 95.0, 10.0]])  # straight over the bay
    problems = check_plan(sc, Path.from_points(across))
    assert any("leaves the area plus half a cell" in p for p in problems), problems
    assert check_plan(sc, across) != []  # no kinds: every segment is a coverage one
    assert check_plan(sc, Path.from_points(across, SegmentKind.TRANSIT)) == []
    assert check_plan(sc, Path.from_points(across), fence=False) == []
    # just inside and just outside area + h, beside the east edge
    inside = np.array([[120.0 + h - 0.02, 10.0, 10.0], [120.0 + h - 0.02, 90.0, 10.0]])
    outside = inside + np.array([0.05 + 2e-3 * h, 0.0, 0.0])
    assert check_plan(sc, Path.from_points(inside)) == []
    assert check_plan(sc, Path.from_points(outside)) != []


def _fence_doc(**extra) -> dict:
    doc = {"name": "u-field", "extra": {"egcpp_node_budget": 2000}, "area": {"polygon": [list(p) for p in _u_field().exterior.coords[:-1]]},
           "uav": {"altitude": 10, "max_altitude": 30, "clearance": 0.5},
           "grid": {"cell_width": 10, "cell_length": 8, "sweep_angle": 0},
           "obstacles": [
               # across the field's south edge, on its first line: the nearer side is outside
               {"type": "box", "name": "shed", "base": 0, "top": 20,
                "footprint": [[60, -8], [68, -8], [68, 8], [60, 8]]},
               {"type": "tree", "name": "oak", "x": 5, "y": 60, "top": 16, "trunk_radius": 0.4,
                "crown_radius": 4, "crown_base": 6},
           ]}
    doc.update(extra)
    return doc


def test_plan_out_every_method_stays_inside_through_the_cli(tmp_path, capsys):
    """`eaoa plan --out`: every method's coverage CSV, read back, stays within the area plus
    half a cell (obstacles at the field's edge, a concave bay)."""
    from eaoa.cli.main import main

    f = tmp_path / "u.yaml"
    f.write_text(yaml.safe_dump(_fence_doc()), encoding="utf-8")
    out = tmp_path / "out"
    with pytest.raises(SystemExit) as ex:
        main(["plan", str(f), "-m", "all", "--out", str(out), "--json"])
    assert ex.value.code == 0
    doc = json.loads(capsys.readouterr().out)
    area = _u_field()
    h = fence_half_width(10, 8)
    assert set(doc["methods"]) == {"eaoa", "eaoa-optimal", "basic", "discard", "egcpp", "flyover"}
    for method in doc["methods"]:
        path = read_path_csv(out / f"{method}.csv")
        assert farthest_outside(area, path) <= h + 0.01, method


def test_a_zone_cutting_the_field_in_two_is_crossed_as_a_transit_leg(tmp_path, capsys):
    """A no-fly strip across the whole field and beyond its fence: no way between the two parts
    exists inside the area plus half a cell. The path goes round the strip's end as a transit
    leg (the only kind allowed outside), and the plan says so."""
    from eaoa.cli.main import main

    doc = {"name": "split", "area": {"polygon": [[0, 0], [100, 0], [100, 60], [0, 60]]},
           "uav": {"altitude": 10, "max_altitude": 30},
           "grid": {"cell_width": 12, "cell_length": 10, "sweep_angle": 0},
           "no_fly_zones": [{"polygon": [[45, -40], [55, -40], [55, 100], [45, 100]]}]}
    f = tmp_path / "split.yaml"
    f.write_text(yaml.safe_dump(doc), encoding="utf-8")
    with pytest.raises(SystemExit) as ex:
        main(["plan", str(f), "-m", "eaoa", "-m", "basic", "-m", "discard", "--json"])
    assert ex.value.code == 0
    out = json.loads(capsys.readouterr().out)
    assert any("leave the area plus half a cell" in w for w in out["methods"]["eaoa"]["warnings"])
    from eaoa.scenario.load import load_scenario

    sc = load_scenario(f)
    cov = plan_coverage(sc)
    assert (cov.path.kinds == SegmentKind.TRANSIT).any()
    ctx = PlanContext.build(sc)
    h = scenario_fence_half_width(sc)
    for method in ("eaoa", "basic", "discard"):
        res = run_method(ctx, cov, method)
        assert check_plan(sc, res.path) == [], method
        assert farthest_outside(sc.area, res.path) <= h + 0.01, method  # legs left out
        if method != "discard":  # discard's grid moves stay inside: it leaves the far part
            assert (res.path.kinds == SegmentKind.TRANSIT).any(), method


def test_a_bypass_beside_the_field_edge_stays_inside():
    """Seed 8: with the fence lifted from the planners' checker (as before), `basic` and `eaoa`
    route a bypass 1.9 half-cells beyond the area; with it, they stay inside, and the phase-1
    path they start from is the same."""
    from dataclasses import replace

    sc = random_scenario(8, auto=False)
    h = scenario_fence_half_width(sc)
    cov = plan_coverage(sc)
    ctx = PlanContext.build(sc)
    free = replace(ctx, checker=ctx.checker.unfenced)
    for method in ("basic", "eaoa"):
        assert farthest_outside(sc.area, run_method(free, cov, method).path) > 1.5 * h, method
        res = run_method(ctx, cov, method)
        assert farthest_outside(sc.area, res.path) <= h + 0.01, method
        assert check_plan(sc, res.path) == [], method
