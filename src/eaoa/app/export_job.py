"""`eaoa export` as one call (SPEC §10, §14, §17): a request validated before anything is planned,
then the plan, the mission (or its sorties) written all or nothing, and a report of what was done.

The command parses its options into an `ExportRequest`, `export_job` checks every option that
needs no scenario (so a bad one costs no planning), `ExportJob.run` checks the rest against the
scenario, plans the method, writes the files and returns an `ExportReport` whose lines the
command prints.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path as FsPath
from typing import IO, Any

import numpy as np

from eaoa.check import check_flight, check_plan
from eaoa.errors import ExportError, InfeasibleError, UserInputError
from eaoa.export import (
    ExportFormat,
    MissionOptions,
    export_mission,
    mission_parts,
    resolve_format,
    sortie_files,
    validate_options,
)
from eaoa.export.common import atomic_write_many, fly_options
from eaoa.flight.vehicle import load_vehicle
from eaoa.flown.predict import flown_trajectory, scenario_vehicle
from eaoa.flown.sorties import vehicle_sorties
from eaoa.path import Path
from eaoa.pipeline import Outcome, compare
from eaoa.planners.context import PlanContext
from eaoa.planners.sorties import scenario_energy, split_sorties, whole_flight_planner
from eaoa.scenario.sanity import missing_home_reason
from eaoa.scenario.types import Scenario

__all__ = ["EXPORT_METRIC_KEYS", "ExportJob", "ExportReport", "ExportRequest", "export_job"]

#: The per-method metrics recorded in the exported file (SPEC §10 `eaoa plan --json` keys).
EXPORT_METRIC_KEYS = (
    "length_m",
    "turn_deg",
    "time_s",
    "energy_kj",
    "coverage",
    "min_clearance_m",
    "uncovered_cells",
)


@dataclass(frozen=True)
class ExportRequest:
    """What `eaoa export` is asked (its options, parsed).

    Attributes
    ----------
    method : the planner method (a known name)
    format : the export format, or None for the one ``out``'s suffix names
    out : the file to write, ``-`` for stdout (one file, no sorties)
    options : what the mission carries beyond the path (`eaoa.export.MissionOptions`)
    battery_kj : the usable energy of one battery [kJ]: split into sorties that each fit it
    vehicle : a vehicle profile (built-in name or file): sorties that fit its battery less
        reserve, priced by its flight model (``battery_kj`` overrides the budget)
    payload_kg : with ``vehicle``, the payload it carries [kg] (None: the scenario's, else 0)
    """

    method: str = "eaoa"
    format: str | None = None
    out: str = "-"
    options: MissionOptions = field(default_factory=MissionOptions)
    battery_kj: float | None = None
    vehicle: str | None = None
    payload_kg: float | None = None

    @property
    def sorties(self) -> bool:
        """Whether the mission is split into sorties (a battery or a vehicle given)."""
        return self.battery_kj is not None or self.vehicle is not None


@dataclass(frozen=True)
class ExportReport:
    """What an export did: the files written and the lines that say so.

    Attributes
    ----------
    scenario, method, format : what was exported
    written : the files written (empty for stdout)
    lines : what the command says on success, one line each (empty when asked to be quiet)
    warnings : the method's warnings, each prefixed with its name
    to_stdout : the mission went to stdout (so ``lines`` go to stderr: a pipe gets the file)
    """

    scenario: Scenario
    method: str
    format: ExportFormat
    written: tuple[FsPath, ...]
    lines: tuple[str, ...]
    warnings: tuple[str, ...]
    to_stdout: bool = False


def export_job(request: ExportRequest) -> ExportJob:
    """The request checked in everything that needs no scenario — format, mission options,
    vehicle, payload, battery, sorties to a file — so that a bad option costs no planning
    (`UserInputError`, one line)."""
    spec = resolve_format(request.format, request.out)
    validate_options(spec.name, request.options)
    if request.vehicle is not None:
        load_vehicle(request.vehicle)  # an unknown vehicle is refused before planning
    kg = request.payload_kg
    if kg is not None:
        if request.vehicle is None:
            raise UserInputError("--payload-kg needs --vehicle (the vehicle that carries it)")
        if not (math.isfinite(kg) and kg >= 0):
            raise UserInputError(f"--payload-kg: must be a finite number >= 0 kg, got {kg!r}")
    if request.sorties and request.out == "-":
        raise UserInputError("sorties are one file each: give --out a file name, not '-'")
    if request.battery_kj is not None and not request.battery_kj > 0:
        raise UserInputError(f"--battery-kj {request.battery_kj:g}: must be a positive energy [kJ]")
    return ExportJob(request, spec)


@dataclass(frozen=True)
class ExportJob:
    """A checked `ExportRequest` and its format (`export_job`)."""

    request: ExportRequest
    format: ExportFormat

    def run(self, scenario: Scenario, *, progress=None, stream: IO | None = None,
            quiet: bool = False) -> ExportReport:
        """Check the request against ``scenario`` (an origin and home, the side overlap its
        grid gives), plan the method (``progress`` its ticks), write the mission — to
        ``stream`` when ``out`` is ``-`` — or its sorties, all files or none, and report."""
        req, key = self.request, self.format.name
        if (reason := missing_home_reason(scenario)) is not None:
            raise ExportError(reason)
        validate_options(key, req.options, scenario)
        comparison = compare(scenario, [req.method], progress=progress)
        outcome = comparison.outcomes[req.method]
        if req.sorties:
            written, lines = self._sorties(scenario, outcome, comparison.context, quiet)
        else:
            written, lines = self._mission(scenario, outcome, stream, quiet)
        return ExportReport(
            scenario, req.method, self.format, tuple(written), tuple(lines),
            tuple(f"{req.method}: {w}" for w in outcome.result.warnings),
            to_stdout=req.out == "-")

    def _mission(self, sc: Scenario, outcome: Outcome, stream,
                 quiet: bool) -> tuple[list, list[str]]:
        """One mission: the whole flight (SPEC §14: from above home through transit, coverage
        and return to above home; take-off and landing are the formats' own items) when the
        pipeline plans one, else the coverage path. The files written, and (unless ``quiet``)
        the line that says so."""
        req, spec = self.request, self.format
        name, options = req.method, req.options
        metrics = _metrics(outcome)
        path = outcome.flight.airborne if outcome.flight is not None else outcome.result.path
        if req.out == "-":
            export_mission(path, sc, spec.name, stream, method=name, metrics=metrics,
                           options=options)
            stream.flush()
            written = []
        else:
            written = export_mission(path, sc, spec.name, req.out, method=name, metrics=metrics,
                                     options=options)
        if quiet:
            return written, []
        parts = mission_parts(path, sc, spec.name, options=options)
        n_wp = sum(len(p) for p in parts) - (len(parts) - 1)
        target = "stdout" if req.out == "-" else ", ".join(str(w) for w in written)
        split = ""
        if len(parts) > 1:  # the user's --max-waypoints, the app's or the autopilot's limit
            limit = options.max_waypoints or spec.max_waypoints or max(len(p) for p in parts)
            split = f", split into {len(parts)} files of at most {limit} waypoints"
        line = (f"{sc.name}: {name} mission, {n_wp} waypoints ({len(path)} path vertices), "
                f"{metrics['length_m']:.1f} m, {metrics['energy_kj']:.2f} kJ{split} -> {target} "
                f"({spec.description})")
        return written, [line]

    def _sorties(self, sc: Scenario, outcome: Outcome, ctx: PlanContext,
                 quiet: bool) -> tuple[list, list[str]]:
        """The mission split into sorties (SPEC §14), all files or none. With a vehicle each
        sortie is a whole flight (take-off, transit, its part, return, landing) whose flown
        mission — the one its file holds — the vehicle's flight model prices within its usable
        battery less reserve (`vehicle_sorties`); else the scenario's energy model prices
        home → climb → part → level → home (or the whole flight, when the pipeline plans one).
        ``ctx`` is the plan's context (its checker and model fly the sorties' legs)."""
        req, key = self.request, self.format.name
        flight = outcome.flight
        coverage = flight.coverage if flight is not None else outcome.result.path
        home = (float(sc.home_xy[0]), float(sc.home_xy[1]), 0.0)
        check = _whole_flight_check(sc, home, req.vehicle)
        payload = None
        try:
            if req.vehicle is not None:
                v, payload = scenario_vehicle(sc, req.vehicle, req.payload_kg)
                priced, budget = vehicle_sorties(sc, coverage, v, payload,
                                                 fly_options(req.options, self.format),
                                                 budget_kj=req.battery_kj, ctx=ctx, check=check)
                sorties: list = priced
                shown = [p.sortie for p in priced]
            else:
                budget = float(req.battery_kj)
                if flight is not None:  # each sortie the whole flight of its part, checked
                    sorties = split_sorties(coverage, home, scenario_energy(sc), budget,
                                            fly=whole_flight_planner(sc, ctx), check=check)
                else:
                    sorties = split_sorties(coverage, home, scenario_energy(sc), budget,
                                            check=lambda p: check_plan(sc, p))
                shown = sorties
        except InfeasibleError as e:
            raise ExportError(str(e)) from None
        files = sortie_files(sorties, sc, key, req.out, method=req.method, budget_kj=budget,
                             options=req.options, vehicle=req.vehicle, payload_kg=payload)
        atomic_write_many(files)
        names = list(files)
        if quiet:
            return names, []
        model = (f"vehicle {req.vehicle}, payload {payload:g} kg" if req.vehicle is not None
                 else "the scenario's energy model")
        plural = "sorties" if len(shown) > 1 else "sortie"
        lines = [f"{sc.name}: {req.method} mission in {len(shown)} {plural} of at most "
                 f"{budget:.1f} kJ each ({model}) -> {', '.join(str(n) for n in names[:-1])}; "
                 f"resume points in {names[-1]}"]
        for s in shown:
            x, y, z = np.asarray(s.resume_xyz, dtype=float)
            lines.append(f"  sortie {s.index}: coverage vertices {s.start}-{s.stop}, "
                         f"{s.energy_kj:.1f} kJ, resumes at x={x:.1f} y={y:.1f} z={z:.1f} m")
        return names, lines


def _metrics(outcome: Outcome) -> dict[str, Any]:
    """The metrics the mission files record (`EXPORT_METRIC_KEYS` of the JSON summary)."""
    summary = outcome.summary()
    return {k: summary[k] for k in EXPORT_METRIC_KEYS if k in summary}


def _whole_flight_check(sc: Scenario, home, vehicle) -> Callable[[Path], list[str]]:
    """SPEC §8 and §14 on a sortie's whole flight — its legs to and from home included — as
    planned and as flown (its mission's corner cuts, stops), by the independent checker."""

    def check(flight: Path) -> list[str]:
        problems = check_flight(sc, flight, home[:2])
        flown = flown_trajectory(sc, flight=flight, vehicle=vehicle)
        return problems + [f"flown: {p}" for p in check_plan(sc, flown, ground_ends=True,
                                                            fence=False)]

    return check
