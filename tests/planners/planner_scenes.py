"""Small hand-made scenes for the planner unit tests (walk, detour, runs, policies).

The field is 40 m (east) × 100 m (north), cells 10 m × 10 m, sweep lines along north
(``sweep_angle=90``): 4 columns × 10 rows, the UAV at H = 10 m with 0.5 m clearance. Phase 1
flies column 0 (x = 35) north from (35, 5), then column 1 (x = 25) south, and so on: column c's
centre line is x = 35 − 10·c, row r's centre y = 5 + 10·r.
"""

from __future__ import annotations

import sys
from pathlib import Path as FsPath

from shapely.geometry import Polygon

from eaoa.planners.context import PlanContext
from eaoa.scenario.types import UAV, EnergySpec, FrameSpec, GridSpec, Scenario
from eaoa.topview.plan import plan_coverage

sys.path.insert(0, str(FsPath(__file__).resolve().parents[1]))
from checkers import check_plan

__all__ = ["CELL", "H", "check_plan", "field", "plan", "rect"]

H = 10.0  #: flight altitude [m]
CELL = 10.0  #: cell size, both ways [m]


def rect(x0: float, y0: float, x1: float, y1: float) -> tuple[tuple[float, float], ...]:
    return ((x0, y0), (x1, y0), (x1, y1), (x0, y1))


def field(obstacles=(), no_fly_zones=(), *, energy: EnergySpec | None = None,
          max_altitude: float = 30.0, width: float = 40.0) -> Scenario:
    """The 4 × 10-cell field with the given obstacles (and no-fly zones)."""
    return Scenario(
        name="unit-field",
        area=Polygon(rect(0.0, 0.0, width, 100.0)),
        no_fly_zones=tuple(no_fly_zones),
        obstacles=tuple(obstacles),
        uav=UAV(altitude=H, clearance=0.5, max_altitude=max_altitude),
        grid=GridSpec(cell_width=CELL, cell_length=CELL, sweep_angle=90.0),
        frame=FrameSpec(h_min=0.0, h_max=15.0, width=CELL),
        energy=energy or EnergySpec(),
    )


def plan(scenario: Scenario):
    """(context, phase-1 coverage plan) of a scenario."""
    ctx = PlanContext.build(scenario)
    return ctx, plan_coverage(scenario, model=ctx.energy)


def plan_cli_json(tmp_path, capsys, doc: dict, methods) -> dict:
    """`eaoa plan FILE --json --out DIR -m ...` on the scenario document ``doc`` written as
    YAML; asserts exit 0 and returns the printed JSON."""
    import json

    import pytest
    import yaml

    from eaoa.cli.main import main

    f = tmp_path / f"{doc['name']}.yaml"
    f.write_text(yaml.safe_dump(doc), encoding="utf-8")
    args = ["plan", str(f), "--json", "--out", str(tmp_path / "out")]
    for m in methods:
        args += ["-m", m]
    with pytest.raises(SystemExit) as ex:
        main(args)
    captured = capsys.readouterr()
    assert ex.value.code == 0, captured.err
    return json.loads(captured.out)
