"""The recipes of docs/extending.md work as written: a new export format (and, below, a new
energy model and planner method) is one file plus one registry entry, and the command line
picks it up. Each recipe's file is written into a temporary module here, as a newcomer would."""

from __future__ import annotations

import importlib
import sys
import textwrap
from types import MappingProxyType

import pytest
from typer.testing import CliRunner

from eaoa.cli.main import app

runner = CliRunner()


@pytest.fixture
def module_dir(tmp_path, monkeypatch):
    """A folder on sys.path for the recipe's one file."""
    monkeypatch.syspath_prepend(str(tmp_path))
    yield tmp_path
    for name in [m for m in sys.modules if m.startswith("toy_")]:
        del sys.modules[name]


def _write(folder, name: str, text: str):
    (folder / f"{name}.py").write_text(textwrap.dedent(text))
    return importlib.import_module(name)


def test_export_format_recipe(module_dir, monkeypatch, tmp_path):
    toy = _write(module_dir, "toy_format", '''
        """A toy mission format: one "lat lon alt" line per waypoint."""

        def render_toy(mission, *, method, metrics):
            lines = [f"# {method}: {len(mission.lat)} waypoints"]
            lines += [f"{la:.7f} {lo:.7f} {al:.2f}"
                      for la, lo, al in zip(mission.lat, mission.lon, mission.alt_amsl)]
            return "\\n".join(lines) + "\\n"
    ''')
    import eaoa.app.export_job  # noqa: F401 - loaded before the registry grows, as in a session
    import eaoa.export as export

    # the registry line of the recipe: ExportFormat("toy", ".toy", "Toy text", render_toy)
    entry = export.ExportFormat("toy", ".toy", "Toy text", toy.render_toy)
    monkeypatch.setattr(export, "EXPORT_FORMATS",
                        MappingProxyType({**export.EXPORT_FORMATS, "toy": entry}))
    out = tmp_path / "mission.toy"  # the format found from the suffix
    res = runner.invoke(app, ["export", "paper-1", "--out", str(out), "--every-vertex", "-q"])
    assert res.exit_code == 0, res.output
    lines = out.read_text().splitlines()
    n = int(lines[0].split()[2])
    assert lines[0].startswith("# eaoa: ") and len(lines) == n + 1 > 10
    lat, lon, _ = map(float, lines[1].split())
    assert abs(lat - 43.716) < 0.01 and abs(lon - 10.4613) < 0.01  # paper-1's origin is near Pisa


def test_energy_model_recipe(module_dir, monkeypatch):
    toy = _write(module_dir, "toy_energy", '''
        from dataclasses import dataclass
        from types import MappingProxyType
        from typing import ClassVar

        import numpy as np

        from eaoa.energy.base import SegmentModel, model_params


        @dataclass(frozen=True)
        class DragModel(SegmentModel):
            """Constant power P [W] at cruise, turns hovering at P_h [W]."""

            power_w: float = 200.0
            hover_w: float = 170.0
            name: ClassVar[str] = "drag"
            DEFAULTS: ClassVar = MappingProxyType({"power_w": 200.0, "hover_w": 170.0})

            @classmethod
            def from_params(cls, params=None):
                return cls(**model_params(cls.name, cls.DEFAULTS, params))

            def leg_kj(self, length, horizontal, dz, speed):  # [m], [m], [m], [m/s] -> [kJ]
                return self.power_w * np.asarray(length) / speed / 1000.0

            def turn_kj(self, turn_deg, rotation_rate):  # [deg], [deg/s] -> [kJ]
                return self.hover_w * np.asarray(turn_deg) / rotation_rate / 1000.0
    ''')
    import dataclasses

    import eaoa.energy as energy
    from eaoa.pipeline import compare
    from eaoa.scenario.load import load_scenario
    from eaoa.scenario.types import EnergySpec

    # the registry line of the recipe: "drag": DragModel, in MODELS
    monkeypatch.setattr(energy, "MODELS", MappingProxyType({**energy.MODELS, "drag": toy.DragModel}))
    sc = load_scenario("paper-1")
    sc = dataclasses.replace(sc, energy=EnergySpec("drag", {"power_w": 180.0}))
    m = compare(sc, ["eaoa"], with_coverage=False).outcomes["eaoa"].metrics
    assert m.energy_model == "drag"
    v, w = sc.uav.speed, sc.uav.rotation_rate
    assert m.energy_kj == pytest.approx((180.0 * m.length_m / v + 170.0 * m.turn_deg / w) / 1e3,
                                        rel=1e-9)
    with pytest.raises(Exception, match="power_w"):  # unknown keys are refused, valid ones named
        energy.get_model("drag", {"powr_w": 1.0})


def test_planner_method_recipe(module_dir, monkeypatch):
    toy = _write(module_dir, "toy_planner", '''
        from dataclasses import dataclass

        from eaoa.planners.types import BlockTest, Target
        from eaoa.planners.walk import Proposal, RunContext


        @dataclass(frozen=True)
        class HugPolicy:
            name: str = "hug"
            mode: BlockTest = BlockTest.FRONTAL

            def propose(self, ctx: RunContext) -> Proposal:
                return Proposal((Target("hug-right", 4.0, ctx.altitude),
                                 Target("hug-left", -4.0, ctx.altitude)))
    ''')
    import json

    from eaoa.planners import registry

    # the registry line of the recipe: "hug": WalkPlanner(HugPolicy()), in EXTRA_METHODS
    monkeypatch.setitem(registry.EXTRA_METHODS, "hug", registry.WalkPlanner(toy.HugPolicy()))
    res = runner.invoke(app, ["plan", "paper-1", "--method", "hug", "--method", "eaoa", "--json"])
    assert res.exit_code == 0, res.output
    methods = json.loads(res.stdout)["methods"]
    assert set(methods) == {"hug", "eaoa"}
    hug = methods["hug"]
    assert hug["min_clearance_m"] >= 0.5  # checked and mended like every method (SPEC §8)
    assert hug["length_m"] != methods["eaoa"]["length_m"]
