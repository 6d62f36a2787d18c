"""The whole job on one scenario: phase 1 once, then each method, then its metrics (SPEC §10).

This is the thin orchestrator behind `eaoa plan`, `eaoa reproduce` and the benchmarks; it builds
the `PlanContext` once and only delegates to phase 1 (`eaoa.topview`), the planners
(`eaoa.planners`) and `eaoa.metrics`, handing each the context or the parts of it they need.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from types import MappingProxyType
from typing import Any

from eaoa.errors import InfeasibleError
from eaoa.methods import known_methods
from eaoa.metrics import Metrics, evaluate
from eaoa.planners.context import PlanContext, Progress
from eaoa.planners.registry import ALL_METHODS, get_planner, run_method
from eaoa.planners.types import PlanResult
from eaoa.planners.whole_flight import (
    Flight,
    FlightFigures,
    check_home,
    flight_figures,
    plan_flight,
)
from eaoa.scenario.sanity import waypoint_warnings
from eaoa.scenario.types import Scenario
from eaoa.survey import photo_positions, scenario_survey
from eaoa.topview.plan import plan_coverage
from eaoa.topview.types import CoveragePlan

__all__ = ["Comparison", "Outcome", "Prepared", "compare", "measure", "no_plan_reason",
           "plan_one", "prepare", "resolve_methods"]


@dataclass(frozen=True, eq=False)
class Outcome:
    """One method's mission and its figures."""

    result: PlanResult
    metrics: Metrics
    min_clearance_m: float | None  #: least distance to any obstacle; None without obstacles [m]
    #: the whole flight home → coverage → home (SPEC §14); None when the scenario has no home
    flight: Flight | None = None
    flight_figures: FlightFigures | None = None  #: of ``flight`` (None without one)

    def metric_values(self) -> dict[str, float | int | None]:
        """The value of each of `METRIC_COLUMNS` (its key → the metric; coverage as a ratio,
        the uncovered cells by their count): what the tables show (`shown_metrics`)."""
        m = self.metrics
        return {
            "length_m": m.length_m,
            "turn_deg": m.turn_deg,
            "time_s": m.time_s,
            "energy_kj": m.energy_kj,
            "coverage": m.coverage,
            "min_clearance_m": self.min_clearance_m,
            "uncovered_cells": len(self.result.uncovered_cells),
        }

    def summary(self) -> dict:
        """The per-method object of `eaoa plan --json` (SPEC §10), plus a few extra keys."""
        m = self.metrics
        r = self.result
        out = {
            **self.metric_values(),
            "flight": None if self.flight_figures is None else self.flight_figures.as_json(),
            # beyond SPEC §10
            "uncovered": [list(c) for c in r.uncovered_cells],
            "cells_covered_ratio": m.cells_covered_ratio,
            "waypoints": m.waypoints,
            "energy_model": m.energy_model,
            "energy_by_kind_kj": dict(m.energy_by_kind),
            "warnings": list(r.warnings),
        }
        if r.proven_optimal is not None:
            out["proven_optimal"] = bool(r.proven_optimal)
        if r.runs:  # SPEC §18: per blocked run, the ways priced and the one taken
            out["decisions"] = [_decision_json(run) for run in r.runs]
        return out


def _decision_json(run) -> dict:
    """One blocked run in `eaoa plan --json` ``decisions`` (SPEC §18): its cells, obstacles, the
    shape flown, the way taken (the choosing method's label, else the target's, else the shape)
    and the candidates a choosing method priced (``eaoa-energy``; empty for the others)."""
    taken = next((c.label for c in run.choices if c.taken), None)
    if taken is None:
        taken = run.target.label if run.target is not None else str(run.shape)
    return {
        "cells": [list(c) for c in run.cells],
        "obstacles": run.label,
        "shape": str(run.shape),
        "taken": taken,
        "candidates": [c.as_json() for c in run.choices],
    }


@dataclass(frozen=True, eq=False)
class Comparison:
    """Every method's outcome on one scenario, over one phase-1 plan.

    ``outcomes`` holds the methods that planned; ``no_plan`` the others, each with the reason
    it has none (SPEC §14: one method without a plan never costs the others theirs);
    ``context`` the planning context they were planned in, for whatever measures or plans
    more on the same scene (a given path, a flight online) instead of building it again.
    """

    scenario: Scenario
    coverage: CoveragePlan
    outcomes: dict[str, Outcome]
    no_plan: Mapping[str, str] = field(default_factory=dict)  #: method -> reason (one line)
    order: tuple[str, ...] = ()  #: the methods in the order asked (empty: outcomes, no_plan)
    context: PlanContext | None = None

    @property
    def methods(self) -> list[str]:
        """Every method of the comparison, planned or not, in the order asked."""
        known = [*self.outcomes, *self.no_plan]
        return [*(m for m in self.order if m in known), *(m for m in known if m not in self.order)]

    def as_json(self) -> dict:
        """`eaoa plan --json` (SPEC §10): a method without a plan is ``{"no_plan": reason}``,
        without metric keys (SPEC §14)."""
        methods = {}
        for name in self.methods:
            if name in self.outcomes:
                methods[name] = self.outcomes[name].summary()
            else:
                methods[name] = {"no_plan": self.no_plan[name]}
        doc = {
            "scenario": self.scenario.name,
            "methods": methods,
            "warnings": list(self.scenario.warnings),  # the scenario's own (SPEC §14)
            # per OSM source: how many buildings each height rule gave (beyond SPEC §10)
            "building_heights": [b.as_json() for b in self.scenario.building_heights],
        }
        survey = scenario_survey(self.scenario)
        if survey is not None:  # SPEC §17; the photos of phase 1's survey legs
            path = self.coverage.path
            photos = len(photo_positions(path.points, path.kinds, survey.trigger_m)[0])
            doc["survey"] = survey.as_json(photos)
        return doc


def resolve_methods(methods: Sequence[str] | None) -> list[str]:
    """Method names from the command line: none → ["eaoa"], "all" → every SPEC §6 method."""
    fast = known_methods(methods)
    if fast is not None:
        return fast
    out: list[str] = []
    for m in methods:
        names = list(ALL_METHODS) if m == "all" else [m]
        for name in names:
            get_planner(name)  # validates
            if name not in out:
                out.append(name)
    return out


@dataclass(frozen=True, eq=False)
class Prepared:
    """What every method of one scenario shares: the context, the phase-1 plan and the whole
    flight's transit/return legs routed so far (filled as methods run; the same legs whoever
    routes them first)."""

    context: PlanContext
    coverage: CoveragePlan
    legs: dict = field(default_factory=dict)

    def with_options(self, options: Mapping[str, Any]) -> Prepared:
        """The same scenario and phase 1 under other method options (e.g. egcpp's node budget);
        the legs stay shared (they do not depend on them)."""
        if not options:
            return self
        ctx = self.context
        merged = MappingProxyType({**ctx.options, **options})
        return replace(self, context=replace(ctx, options=merged))


def prepare(
    scenario: Scenario,
    *,
    progress: Progress | None = None,
    options: Mapping[str, Any] | None = None,
) -> Prepared:
    """The context and phase 1 of ``scenario``, once for all its methods (`compare`, and the
    batch's workers that plan one method per task)."""
    ctx = PlanContext.build(scenario, options=options, progress=progress)
    if scenario.home is not None:  # SPEC §14: no plan from a home no take-off can leave
        check_home(scenario, ctx.checker)
    if progress is not None:
        progress("phase 1", 0, 1)
    coverage = plan_coverage(scenario, model=ctx.energy)
    if progress is not None:
        progress("phase 1", 1, 1)
    return Prepared(ctx, coverage)


def plan_one(prepared: Prepared, name: str, *, with_coverage: bool = True) -> Outcome:
    """One method over a prepared scenario: its plan, its figures and its whole flight."""
    ctx, coverage = prepared.context, prepared.coverage
    scenario = ctx.scenario
    result = run_method(ctx, coverage, name)
    if extra := waypoint_warnings(len(result.path)):  # SPEC §14: what a station can load
        result = replace(result, warnings=(*result.warnings, *extra))
    outcome = measure(ctx, coverage, result, with_coverage=with_coverage)
    if scenario.home is None:
        return outcome

    def whole_flight():
        # the whole flight (SPEC §14); a home shut in by obstacles and no-fly zones is refused
        # (ScenarioError, one line: the origin has to move)
        flight = plan_flight(scenario, result.path, ctx.checker, prepared.legs, model=ctx.energy)
        return flight, flight_figures(flight, scenario, ctx.scene, ctx.energy,
                                      coverage_clearance=outcome.min_clearance_m)

    # a path another method planned too flies the same whole flight (the legs home are shared)
    flight, figures = ctx.memo(("flight", *_path_key(result.path)), (prepared.legs,), whole_flight)
    return replace(outcome, flight=flight, flight_figures=figures)


def _path_key(path) -> tuple[bytes, bytes]:
    """A path by value, for `PlanContext.memo`: methods of one scenario often plan the same
    path (``eaoa`` and ``eaoa-optimal`` where the nearest window is the only one, ``basic`` and
    ``flyover`` past nothing), and its figures are a function of the path alone."""
    return path.points.tobytes(), path.kinds.tobytes()


def compare(
    scenario: Scenario,
    methods: Sequence[str] | None = None,
    *,
    with_coverage: bool = True,
    progress: Progress | None = None,
    options: Mapping[str, Any] | None = None,
    partial: bool = True,
) -> Comparison:
    """Plan ``scenario`` with each method and measure the results.

    A method that admits no plan (`InfeasibleError`) goes to ``no_plan`` with its reason and
    the others are kept (SPEC §14); only when no method has a plan is an `InfeasibleError`
    raised, naming each method's reason on one line (with ``partial=False``: as soon as one
    has none, its own error).

    ``progress(task, done, total)`` hears of phase 1 ("phase 1", 0|1, 1), the methods
    ("methods", k, n), each walk's blocked runs ("runs (eaoa)", k, n) and the long searches
    (e.g. "egcpp", nodes, budget); ``options`` override the scenario's method options
    (`eaoa.planners.context.METHOD_OPTIONS`, e.g. ``{"egcpp_node_budget": 20_000}``).
    """
    names = resolve_methods(methods)
    prepared = prepare(scenario, progress=progress, options=options)
    outcomes: dict[str, Outcome] = {}
    no_plan: dict[str, str] = {}
    for k, name in enumerate(names):
        if progress is not None:
            progress("methods", k, len(names))
        try:
            outcomes[name] = plan_one(prepared, name, with_coverage=with_coverage)
        except InfeasibleError as err:
            if not partial:
                raise
            no_plan[name] = no_plan_reason(name, err)
    if progress is not None:
        progress("methods", len(names), len(names))
    if not outcomes:
        raise InfeasibleError("; ".join(f"{m}: {why}" for m, why in no_plan.items()))
    return Comparison(scenario, prepared.coverage, outcomes, no_plan, tuple(names),
                      prepared.context)


def no_plan_reason(method: str, err: Exception) -> str:
    """The one-line reason ``method`` has no plan: the error's message without the method's
    name in front (the row or key already names it)."""
    line = " ".join(str(err).split())
    return line.removeprefix(f"{method}: ") or "no admissible path"


def measure(ctx: PlanContext, coverage: CoveragePlan, result: PlanResult, *,
            with_coverage: bool = True) -> Outcome:
    """A mission's figures: the metrics under the context's energy model and its least
    clearance from the scene."""
    path, scene = result.path, ctx.scene

    def measured():
        metrics = evaluate(path, ctx.scenario, coverage, with_coverage=with_coverage,
                           model=ctx.energy)
        return metrics, scene.path_clearance(path.points) if len(scene) else None

    metrics, clearance = ctx.memo(("measure", with_coverage, *_path_key(path)), (coverage,),
                                  measured)
    return Outcome(result, metrics, clearance)
