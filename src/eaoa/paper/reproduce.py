"""The paper's two scenarios and tables, reproduced (paper §4.2, Tables 1–2; SPEC §10–11).

Scenario 1 compares EAOA with the paper's basic approach: its gains are against `basic-edge`,
the baseline Table 1 prints (it detours at the cell's edge, paper §3.1 and Figure 1's Ob1: its
length on `paper-1` is Table 1's within 0.3 %), and against `basic` (the 2-D detour round the
obstacle) beside them, in ``gain_vs``. Scenario 2 compares EAOA with ref. [31] (`egcpp`) on
[31]'s own grid (`paper-2-grid31`, the cells of its real missions; `paper-2` is the grid the
text's 172.2 m / 8 rows give). The paper's rows are quoted as printed; ours come from planning
the built-in scenarios. Gains are (baseline − eaoa) / baseline × 100.

The per-obstacle decisions of Scenario 1 are the text's *by construction*: `paper-1` places and
sizes its obstacles, where the text is silent, so that EAOA makes each decision the text
describes (``decisions.note``).

Beside the paper's linear figures (Eq. 11–12), ``flight_model`` prices the same coverage paths
with the real-flight model of SPEC §13 (`eaoa.flight`): each path flown from rest to rest
through its waypoints, asked ``uav.speed`` (each vehicle slows for its corners, or stops at its
waypoints, as its profile says), by every vehicle of `FLIGHT_VEHICLES`, and says which method
wins there.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from eaoa.energy.parameters import PAPER_LINEAR
from eaoa.kinematics import completion_time
from eaoa.pipeline import Comparison, compare
from eaoa.scenario.load import load_scenario

__all__ = ["FLIGHT_VEHICLES", "PAPER", "PaperScenario", "flight_model_report", "gains", "reproduce",
           "scenario_report", "vs_paper"]


@dataclass(frozen=True)
class PaperRow:
    """One column of the paper's table, as printed."""

    length_m: float
    turn_deg: float
    time_s: float
    energy_kj: float

    def as_json(self) -> dict:
        return {"length_m": self.length_m, "turn_deg": self.turn_deg, "time_s": self.time_s,
                "energy_kj": self.energy_kj}


@dataclass(frozen=True)
class PaperScenario:
    key: str  #: "scenario-1"
    builtin: str  #: the built-in scenario that rebuilds it
    baseline: str  #: the method that rebuilds the table's baseline column; ``gain`` is against it
    table: str
    #: the table's columns by method; a column under more than one name (Table 1's "basic
    #: approach" is ``basic`` as it is labelled and ``basic-edge`` as it is rebuilt) is one row
    rows: dict[str, PaperRow]
    decisions: tuple[dict, ...] = ()  #: what the text says of each obstacle
    beside: tuple[str, ...] = ()  #: other baselines planned beside; their gains in ``gain_vs``
    also: tuple[str, ...] = ()  #: other built-ins that rebuild the scenario (another grid)
    decisions_note: str | None = None  #: how far the decisions are the scene's, not the text's

    @property
    def builtins(self) -> tuple[str, ...]:
        return (self.builtin, *self.also)

    @property
    def methods(self) -> list[str]:
        """The methods planned: the baseline, those beside it, EAOA."""
        return [self.baseline, *self.beside, "eaoa"]


#: Table 1's baseline column, "Basic Approach": the detour at the cell's edge (§3.1), `basic-edge`
_TABLE_1_BASIC = PaperRow(507.003, 1476.0, 112.575, 84.551)

#: The paper's tables (v = 8 m/s, ω = 30 deg/s) and per-obstacle decisions of Scenario 1.
PAPER: dict[str, PaperScenario] = {
    "scenario-1": PaperScenario(
        "scenario-1", "paper-1", "basic-edge", "Table 1",
        {"basic": _TABLE_1_BASIC, "basic-edge": _TABLE_1_BASIC,
         "eaoa": PaperRow(486.514, 1107.0, 97.714, 75.782)},
        (
            {"obstacle": "palm", "paper": "passes below the crown, 3 deg aside and 3 deg down",
             "leg_m": 11.5744},
            {"obstacle": "signboard", "paper": "climbs over it, 16 deg up", "leg_m": 11.985},
            {"obstacle": "tree", "paper": "small offset, 2 deg aside and 2 deg up", "leg_m": 11.506},
            {"obstacle": "building", "paper": "sideways past its edge, 28 deg", "leg_m": 13.07},
        ),
        beside=("basic",),
        decisions_note=(
            "tuned to the text, not found: paper-1 places and sizes the obstacles where the text "
            "is silent so that EAOA makes each decision the text describes (its notes say which "
            "choice moves which decision)"),
    ),
    "scenario-2": PaperScenario(
        "scenario-2", "paper-2-grid31", "egcpp", "Table 2",
        {"egcpp": PaperRow(1075.5555, 2025.0, 201.944, 160.229),
         "eaoa": PaperRow(1033.702, 1260.0, 171.212, 142.122)},
        ({"obstacle": "two trees of at most 4 m",
          "paper": "EAOA covers the obstacle cell; [31] discards it", "leg_m": None},),
        also=("paper-2",),
        decisions_note=("the trees' positions are not given: paper2_trees.geojson places them "
                        "in [31]'s obstacle region"),
    ),
}


def gains(baseline: dict, eaoa: dict) -> dict:
    """{"energy_pct", "time_pct"} = (baseline − eaoa) / baseline × 100 [%]."""
    return {
        "energy_pct": 100.0 * (baseline["energy_kj"] - eaoa["energy_kj"]) / baseline["energy_kj"],
        "time_pct": 100.0 * (baseline["time_s"] - eaoa["time_s"]) / baseline["time_s"],
    }


def vs_paper(ours: dict, paper: dict) -> dict:
    """{"length_m", "turn_deg", "time_s", "energy_kj"}: (ours − paper) / paper × 100 [%]."""
    return {k: 100.0 * (ours[k] - paper[k]) / paper[k]
            for k in ("length_m", "turn_deg", "time_s", "energy_kj")}


#: The vehicles whose flight model prices the paper's paths (SPEC §13): the 3DR Iris+ flew the
#: paper's Scenario 2 field (ref. [31], `../shared/data/flights`), the DJI M100 is a heavier
#: vehicle that stops at every waypoint.
FLIGHT_VEHICLES: tuple[str, ...] = ("iris-plus", "m100")


def _winner(rows: dict, key: str) -> str:
    """The method with the least ``rows[m][key]`` (ties: the first)."""
    return min(rows, key=lambda m: rows[m][key])


def flight_model_report(comparison: Comparison, baseline: str,
                        vehicles: tuple[str, ...] = FLIGHT_VEHICLES) -> dict:
    """The methods' coverage paths of `comparison` under the real-flight model, per vehicle:
    ``{"path", "speed_m_s", "vehicles": {vehicle: {"ours": {method: {"time_s", "energy_kj",
    "battery_pct"}}, "gain": {"energy_pct", "time_pct"}, "winner": {"energy", "time"}}},
    "winner": {"scenario_model": {"energy", "time"}, vehicle: {...}}}`` — the same paths as
    the linear figures (no take-off or return: the paper's tables have none), [s], [kJ], [%]."""
    from eaoa.flight.fly import fly_path
    from eaoa.flight.vehicle import load_vehicle

    speed = float(comparison.scenario.uav.speed)
    linear = {m: o.metric_values() for m, o in comparison.outcomes.items()}
    winners = {"scenario_model": {"energy": _winner(linear, "energy_kj"),
                                  "time": _winner(linear, "time_s")}}
    per_vehicle = {}
    for name in vehicles:
        v = load_vehicle(name)
        rows = {}
        for m, o in comparison.outcomes.items():
            tr = fly_path(o.result.path.merged().points, v, speed)
            rows[m] = {"time_s": tr.time_s, "energy_kj": tr.energy_kj,
                       "battery_pct": 100.0 * tr.energy_kj / v.usable_energy_kj}
        win = {"energy": _winner(rows, "energy_kj"), "time": _winner(rows, "time_s")}
        per_vehicle[v.name] = {"ours": rows, "gain": gains(rows[baseline], rows["eaoa"]),
                               "winner": win}
        winners[v.name] = win
    return {
        "path": "coverage path, rest to rest, asked uav.speed (each vehicle slows for corners "
                "or stops at waypoints as its profile says)",
        "speed_m_s": speed,
        "vehicles": per_vehicle,
        "winner": winners,
    }


def _row(values: dict) -> dict:
    return {k: values[k] for k in ("length_m", "turn_deg", "time_s", "energy_kj", "coverage",
                                    "uncovered_cells")}


def decisions_of(comparison: Comparison, method: str = "eaoa") -> list[dict]:
    """Per blocked run of ``method``: the obstacle, the bypass shape, its offsets, the first leg
    (A to the first bypass point) and the turn into it."""
    outcome = comparison.outcomes[method]
    grid = comparison.coverage.grid
    H = comparison.scenario.uav.altitude
    out = []
    for run in outcome.result.runs:
        entry = {
            "obstacle": run.label,
            "cells": [list(c) for c in run.cells],
            "shape": str(run.shape),
            "lateral_m": run.lateral_m,
            "vertical_m": None if run.altitude_m is None else run.altitude_m - H,
        }
        if run.lateral_m is not None:
            off = float(np.hypot(run.lateral_m, entry["vertical_m"]))
            entry["offset_m"] = off
            entry["leg_m"] = float(np.hypot(grid.cell_length, off)) if run.shape == "direct" else None
            entry["angle_deg"] = float(np.degrees(np.arctan2(off, grid.cell_length)))
        out.append(entry)
    return out


def scenario_report(
    key: str, *, progress: Callable[[str, int, int], None] | None = None
) -> dict:
    """The paper's table beside ours for one scenario ("scenario-1" or "scenario-2")."""
    spec = PAPER[key]
    sc = load_scenario(spec.builtin)
    comparison = compare(sc, spec.methods, progress=progress, partial=False)
    ours = {m: _row(o.metric_values()) for m, o in comparison.outcomes.items()}
    paper = {m: row.as_json() for m, row in spec.rows.items()}
    decisions = {"paper": list(spec.decisions), "ours": decisions_of(comparison)}
    if spec.decisions_note:
        decisions["note"] = spec.decisions_note
    doc = {
        "scenario": spec.builtin,
        "table": spec.table,
        "baseline": spec.baseline,
        "paper": paper,
        "ours": ours,
        "gain": gains(ours[spec.baseline], ours["eaoa"]),
        # against the other baselines planned beside (Scenario 1: the 2-D detour `basic`)
        "gain_vs": {m: gains(ours[m], ours["eaoa"]) for m in spec.beside},
        "paper_gain": gains(paper[spec.baseline], paper["eaoa"]),
        # how far each of our rows is from the paper's column of that method [%]
        "vs_paper_pct": {m: vs_paper(ours[m], paper[m]) for m in ours if m in paper},
        "decisions": decisions,
        "flight_model": flight_model_report(comparison, spec.baseline),
    }
    proven = comparison.outcomes[spec.baseline].result.proven_optimal
    if proven is not None:
        doc["baseline_proven_optimal"] = bool(proven)
    return doc


def reproduce(which: str = "all", *, progress=None) -> dict:
    """`eaoa reproduce --json`: {"scenario-1": {...}, "scenario-2": {...}} (SPEC §10)."""
    keys = list(PAPER) if which == "all" else [f"scenario-{which}"]
    return {k: scenario_report(k, progress=progress) for k in keys}


def paper_row_check(row: PaperRow, speed: float = 8.0, rate: float = 30.0) -> tuple[float, float]:
    """τ (Eq. 11) and E (Eq. 12) recomputed from a printed row's T and ΣΦ [s], [kJ]."""
    tau = completion_time(row.length_m, row.turn_deg, speed, rate)
    return tau, PAPER_LINEAR["lambda"] * row.length_m + PAPER_LINEAR["gamma"] * row.turn_deg
