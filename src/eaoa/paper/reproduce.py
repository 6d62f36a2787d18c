"""The paper's two scenarios and tables, reproduced (paper §4.2, Tables 1–2; SPEC §10–11).

Scenario 1 compares EAOA with the paper's 2-D basic approach (`basic`), Scenario 2 with ref.
[31] (`egcpp`). The paper's rows are quoted as printed; ours come from planning the built-in
scenarios `paper-1` and `paper-2`. Gains are (baseline − eaoa) / baseline × 100.

Beside the paper's linear figures (Eq. 11–12), ``flight_model`` prices the same coverage paths
with the real-flight model of SPEC §13 (`eaoa.flight`): each path flown from rest to rest
through its waypoints at ``uav.speed`` (capped by the vehicle) by every vehicle of
`FLIGHT_VEHICLES`, and says which method wins there.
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
           "scenario_report"]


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
    baseline: str  #: the method EAOA is compared with
    table: str
    rows: dict[str, PaperRow]
    decisions: tuple[dict, ...] = ()  #: what the text says of each obstacle


#: The paper's tables (v = 8 m/s, ω = 30 deg/s) and per-obstacle decisions of Scenario 1.
PAPER: dict[str, PaperScenario] = {
    "scenario-1": PaperScenario(
        "scenario-1", "paper-1", "basic", "Table 1",
        {"basic": PaperRow(507.003, 1476.0, 112.575, 84.551),
         "eaoa": PaperRow(486.514, 1107.0, 97.714, 75.782)},
        (
            {"obstacle": "palm", "paper": "passes below the crown, 3 deg aside and 3 deg down",
             "leg_m": 11.5744},
            {"obstacle": "signboard", "paper": "climbs over it, 16 deg up", "leg_m": 11.985},
            {"obstacle": "tree", "paper": "small offset, 2 deg aside and 2 deg up", "leg_m": 11.506},
            {"obstacle": "building", "paper": "sideways past its edge, 28 deg", "leg_m": 13.07},
        ),
    ),
    "scenario-2": PaperScenario(
        "scenario-2", "paper-2", "egcpp", "Table 2",
        {"egcpp": PaperRow(1075.5555, 2025.0, 201.944, 160.229),
         "eaoa": PaperRow(1033.702, 1260.0, 171.212, 142.122)},
        ({"obstacle": "two trees of at most 4 m",
          "paper": "EAOA covers the obstacle cell; [31] discards it", "leg_m": None},),
    ),
}


def gains(baseline: dict, eaoa: dict) -> dict:
    """{"energy_pct", "time_pct"} = (baseline − eaoa) / baseline × 100 [%]."""
    return {
        "energy_pct": 100.0 * (baseline["energy_kj"] - eaoa["energy_kj"]) / baseline["energy_kj"],
        "time_pct": 100.0 * (baseline["time_s"] - eaoa["time_s"]) / baseline["time_s"],
    }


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
    linear = {m: o.summary() for m, o in comparison.outcomes.items()}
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
        "path": "coverage path, rest to rest, at uav.speed capped by the vehicle",
        "speed_m_s": speed,
        "vehicles": per_vehicle,
        "winner": winners,
    }


def _row(summary: dict) -> dict:
    return {k: summary[k] for k in ("length_m", "turn_deg", "time_s", "energy_kj", "coverage",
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
    comparison = compare(sc, [spec.baseline, "eaoa"], progress=progress, partial=False)
    ours = {m: _row(o.summary()) for m, o in comparison.outcomes.items()}
    paper = {m: row.as_json() for m, row in spec.rows.items()}
    doc = {
        "scenario": spec.builtin,
        "table": spec.table,
        "baseline": spec.baseline,
        "paper": paper,
        "ours": ours,
        "gain": gains(ours[spec.baseline], ours["eaoa"]),
        "paper_gain": gains(paper[spec.baseline], paper["eaoa"]),
        "decisions": {"paper": list(spec.decisions), "ours": decisions_of(comparison)},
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
