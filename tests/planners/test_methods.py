"""Every method on the built-in scenarios against SPEC §8, through the library and the CLI.

Checks: the independent checker of SPEC §8.1–8.3 (`tests/checkers.py`), determinism (§8.4:
planning twice gives byte-identical CSV), coverage(eaoa) ≥ coverage(discard) (§8.5),
energy(eaoa) ≤ energy(basic) × 1.01, and `eaoa plan X -m all --json --out DIR` writing
DIR/<method>.csv whose read-back length equals the JSON's ``length_m``.
"""

from __future__ import annotations

import io
import json
import sys
from functools import cache
from pathlib import Path as FsPath

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

sys.path.insert(0, str(FsPath(__file__).resolve().parents[1]))
from checkers import assert_flight_ok, assert_plan_ok, check_plan, csv_bytes, csv_length
from eaoa.export.pathio import read_path_csv
from eaoa.metrics import evaluate
from eaoa.planners.context import PlanContext
from eaoa.planners.registry import run_method
from eaoa.planners.whole_flight import plan_flight
from eaoa.scenario.builtin import builtin_path
from eaoa.scenario.load import load_scenario
from eaoa.topview.plan import plan_coverage

SCENARIOS = ("demo", "paper-1", "paper-2")
METHODS = ("eaoa", "eaoa-optimal", "eaoa-energy", "basic", "discard", "egcpp", "flyover")
BUDGET = 20000  #: egcpp node budget: small, so the tests stay fast (the result is still a plan)


@cache
def _setup(name: str):
    sc = load_scenario(name)
    return sc, plan_coverage(sc)


@cache
def _context(name: str) -> PlanContext:
    return PlanContext.build(_setup(name)[0], options={"egcpp_node_budget": BUDGET})


def _plan(name: str, method: str):
    return run_method(_context(name), _setup(name)[1], method)


@cache
def _result(name: str, method: str):
    return _plan(name, method)


@cache
def _metrics(name: str, method: str):
    sc, cov = _setup(name)
    return evaluate(_result(name, method).path, sc, cov)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("name", SCENARIOS)
def test_plan_keeps_spec_8(name, method):
    sc, _ = _setup(name)
    result = _result(name, method)
    assert_plan_ok(sc, result.path, label=f"{name}/{method}")
    assert len(result.path.kinds) == len(result.path.points) - 1


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("name", SCENARIOS)
def test_whole_flight_keeps_spec_8(name, method):
    """Home → take-off → transit → coverage → return → landing (SPEC §14), every segment."""
    sc, _ = _setup(name)
    assert sc.home is not None
    result = _result(name, method)
    flight = plan_flight(sc, result.path, _context(name).checker)
    assert_flight_ok(sc, flight.path, sc.home_xy, label=f"{name}/{method} flight")
    np.testing.assert_array_equal(flight.coverage.points, result.path.merged().points)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("name", SCENARIOS)
def test_plan_is_deterministic(name, method):
    first = csv_bytes(_result(name, method).path)
    again = csv_bytes(_plan(name, method).path)
    assert first == again


@pytest.mark.parametrize("name", SCENARIOS)
def test_eaoa_covers_at_least_as_much_as_discard(name):
    assert _metrics(name, "eaoa").coverage >= _metrics(name, "discard").coverage - 1e-12


@pytest.mark.parametrize("name", SCENARIOS)
def test_eaoa_energy_not_above_basic(name):
    assert _metrics(name, "eaoa").energy_kj <= _metrics(name, "basic").energy_kj * 1.01


@pytest.mark.parametrize("name", SCENARIOS)
def test_every_run_names_the_obstacles_it_is_about(name):
    result = _result(name, "eaoa")
    assert len(result.decision_runs) == len(result.decisions) == len(result.runs)
    if name != "paper-2":  # paper-2's trees (≤ 4 m) stand below the 10 m flight
        assert [d for d in result.decisions if d.blocked]
    obstacles = _setup(name)[0].obstacles
    for run in result.runs:
        assert run.obstacles, run.cells
        for ref in run.obstacles:
            ob = obstacles[ref.index]
            assert (ref.kind, ref.name) == (ob.kind, ob.name)
            assert ref.label == (ob.name or ob.kind) and ref.label in run.label


def _scenario_copy(name: str, tmp: FsPath) -> FsPath:
    """The built-in scenario as a file in ``tmp`` with a small egcpp budget; relative file
    names made absolute so it resolves the same data."""
    src = builtin_path(name)
    doc = yaml.safe_load(src.read_text(encoding="utf-8"))

    def absolute(node):
        if isinstance(node, dict):
            return {k: (str((src.parent / v).resolve()) if k == "file" and isinstance(v, str)
                        else absolute(v)) for k, v in node.items()}
        if isinstance(node, list):
            return [absolute(v) for v in node]
        return node

    doc = absolute(doc)
    doc["name"] = name
    doc["extra"] = {**(doc.get("extra") or {}), "egcpp_node_budget": BUDGET}
    out = tmp / f"{name}.yaml"
    out.write_text(yaml.safe_dump(doc), encoding="utf-8")
    return out


def test_loader_maps_extra_budget(tmp_path):
    sc = load_scenario(_scenario_copy("demo", tmp_path))
    assert sc.extra["egcpp_node_budget"] == BUDGET


@pytest.mark.parametrize("name", SCENARIOS)
def test_cli_plan_all_writes_csv_matching_json(name, tmp_path):
    from eaoa.cli.main import app

    scenario = _scenario_copy(name, tmp_path)
    out = tmp_path / "out"
    res = CliRunner().invoke(
        app, ["plan", str(scenario), "-m", "all", "--json", "--out", str(out), "--no-pictures"]
    )
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["scenario"] == name
    methods = doc["methods"]
    assert set(methods) == {"eaoa", "eaoa-optimal", "basic", "discard", "egcpp", "flyover"}
    sc = load_scenario(scenario)
    for method, figures in methods.items():
        text = (out / f"{method}.csv").read_text(encoding="utf-8")
        assert text.startswith("x,y,z\n")
        n = text.count("\n") - 1
        # the CSV holds 6 decimals: each vertex moves by at most √3·5e-7 m
        assert csv_length(text) == pytest.approx(figures["length_m"], abs=2e-6 * n)
        # the path as written keeps SPEC §8 too
        assert check_plan(sc, read_path_csv(io.StringIO(text)), tol=1e-5) == []
