"""The whole job on one scenario: phase 1 once, then each method, then its metrics (SPEC §10).

This is the thin orchestrator behind `eaoa plan`, `eaoa reproduce` and the benchmarks; it only
delegates to phase 1 (`eaoa.topview`), the planners (`eaoa.planners`) and `eaoa.metrics`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

from eaoa.metrics import Metrics, evaluate
from eaoa.planners.base import PlanResult
from eaoa.planners.registry import ALL_METHODS, get_planner, run_method
from eaoa.planners.walk import scene_of
from eaoa.planners.whole_flight import Flight, flight_checker, flight_figures, plan_flight
from eaoa.scenario.sanity import waypoint_warnings
from eaoa.scenario.types import Scenario
from eaoa.topview.plan import plan_coverage
from eaoa.topview.types import CoveragePlan

__all__ = ["Comparison", "Outcome", "compare", "resolve_methods"]


@dataclass(frozen=True, eq=False)
class Outcome:
    """One method's mission and its figures."""

    result: PlanResult
    metrics: Metrics
    min_clearance_m: float | None  #: least distance to any obstacle; None without obstacles [m]
    #: the whole flight home → coverage → home (SPEC §14); None when the scenario has no home
    flight: Flight | None = None
    flight_figures: dict | None = None  #: `flight_figures` of ``flight`` (None without one)

    def summary(self) -> dict:
        """The per-method object of `eaoa plan --json` (SPEC §10), plus a few extra keys."""
        m = self.metrics
        r = self.result
        out = {
            "length_m": m.length_m,
            "turn_deg": m.turn_deg,
            "time_s": m.time_s,
            "energy_kj": m.energy_kj,
            "coverage": m.coverage,
            "min_clearance_m": self.min_clearance_m,
            "uncovered_cells": len(r.uncovered_cells),
            "flight": None if self.flight_figures is None else dict(self.flight_figures),
            # beyond SPEC §10
            "uncovered": [list(c) for c in r.uncovered_cells],
            "cells_covered_ratio": m.cells_covered_ratio,
            "waypoints": m.waypoints,
            "energy_model": m.energy_model,
            "energy_by_kind_kj": dict(m.energy_by_kind),
            "warnings": list(r.warnings),
        }
        if "proven_optimal" in r.info:
            out["proven_optimal"] = bool(r.info["proven_optimal"])
        return out


@dataclass(frozen=True, eq=False)
class Comparison:
    """Every method's outcome on one scenario, over one phase-1 plan."""

    scenario: Scenario
    coverage: CoveragePlan
    outcomes: dict[str, Outcome]

    def as_json(self) -> dict:
        return {
            "scenario": self.scenario.name,
            "methods": {name: o.summary() for name, o in self.outcomes.items()},
            "warnings": list(self.scenario.warnings),  # the scenario's own (SPEC §14)
        }


def resolve_methods(methods: Sequence[str] | None) -> list[str]:
    """Method names from the command line: none → ["eaoa"], "all" → every SPEC §6 method."""
    if not methods:
        return ["eaoa"]
    out: list[str] = []
    for m in methods:
        names = list(ALL_METHODS) if m == "all" else [m]
        for name in names:
            get_planner(name)  # validates
            if name not in out:
                out.append(name)
    return out


def compare(
    scenario: Scenario,
    methods: Sequence[str] | None = None,
    *,
    with_coverage: bool = True,
    progress: Callable[[str, int, int], None] | None = None,
) -> Comparison:
    """Plan ``scenario`` with each method and measure the results."""
    names = resolve_methods(methods)
    coverage = plan_coverage(scenario)
    scene = scene_of(scenario)
    checker = flight_checker(scenario, scene) if scenario.home is not None else None
    legs: dict = {}  # transit/return legs routed, shared by the methods
    outcomes: dict[str, Outcome] = {}
    for k, name in enumerate(names):
        if progress is not None:
            progress("methods", k, len(names))
        kwargs = {}
        if progress is not None and name == "egcpp":
            kwargs["progress"] = lambda done, total, _n=name: progress(_n, done, total)
        result = run_method(scenario, coverage, name, **kwargs)
        if extra := waypoint_warnings(len(result.path)):  # SPEC §14: what a station can load
            result = replace(result, warnings=(*result.warnings, *extra))
        metrics = evaluate(result.path, scenario, coverage, with_coverage=with_coverage)
        clearance = scene.path_clearance(result.path.points) if len(scene) else None
        flight = figures = None
        if checker is not None:
            flight = plan_flight(scenario, result.path, checker, legs)
            figures = flight_figures(flight, scenario, scene)
        outcomes[name] = Outcome(result, metrics, clearance, flight, figures)
    if progress is not None:
        progress("methods", len(names), len(names))
    return Comparison(scenario, coverage, outcomes)
