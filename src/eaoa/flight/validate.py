"""Grouped validation of a fitted profile (SPEC §13, "a model that generalises").

Leave-one-out keeps every other flight of a condition in the fit, so it measures how well the
model *remembers* a condition. `group_validate` instead holds out a whole condition at a time —
every flight of one day, one commanded speed, one payload or one altitude — fits on the others
and predicts the held-out ones, so a held-out error says how the model does on a condition it
never saw. A condition that takes a single value over the flights cannot be held out and is
reported as such.

`repeat_floor` measures what no model of the mission can beat: the error of a model that knew
the true mean time and energy of each configuration (the same conditions over the same route),
estimated from the flights' *repeats*. Where repeats differ among themselves, a held-out error
below this floor is not to be expected.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from eaoa.flight.calibrate import CaseResult, FlightCase, fit, predict_case
from eaoa.flight.mission import DO_CHANGE_SPEED, NAV_WAYPOINT
from eaoa.flight.vehicle import Vehicle

__all__ = ["CONDITIONS", "GroupResult", "all_held_out", "conditions", "group_summary", "group_validate",
           "repeat_floor"]

#: Two routes are the same when their horizontal lengths differ by at most this fraction (the
#: missions of one route rebuilt from each flight's log differ by a few metres).
SAME_ROUTE = 0.05

#: the conditions a grouped validation holds out, in this order
CONDITIONS: tuple[str, ...] = ("day", "speed", "payload", "altitude")


@dataclass(frozen=True)
class GroupResult:
    """The held-out predictions of one condition's value (``condition`` = ``value``)."""

    condition: str
    value: str
    results: tuple[CaseResult, ...]


def _day(case: FlightCase) -> str:
    m = re.search(r"(\d{4}-\d{2}-\d{2})", case.name)
    return m.group(1) if m else ""


def _speed(case: FlightCase) -> str:
    t = case.mission.table
    spd = t[(t[:, 1] == DO_CHANGE_SPEED) & (t[:, 3] > 0), 3]
    return f"{float(np.max(spd)):.0f} m/s" if len(spd) else "cruise"


def _altitude(case: FlightCase) -> str:
    t = case.mission.table
    z = t[t[:, 1] == NAV_WAYPOINT, 6]
    z = z[np.isfinite(z)]
    return f"{float(np.max(z)):.0f} m" if len(z) else ""


def conditions(case: FlightCase) -> dict[str, str]:
    """The case's value of every condition in `CONDITIONS` ('' where the case does not say)."""
    return {"day": _day(case), "speed": _speed(case), "payload": f"{case.payload_kg:g} kg",
            "altitude": _altitude(case)}


def group_validate(cases: Sequence[FlightCase], v: Vehicle, *,
                   progress: Callable[[str, str], None] | None = None,
                   **fit_kw) -> tuple[list[GroupResult], list[str]]:
    """Hold out every value of every condition that varies over `cases`; returns the groups'
    held-out predictions and the conditions that could not be held out (one value only)."""
    conds = [conditions(c) for c in cases]
    groups: list[GroupResult] = []
    skipped: list[str] = []
    for name in CONDITIONS:
        values = sorted({c[name] for c in conds if c[name]})
        if len(values) < 2:
            skipped.append(name)
            continue
        for value in values:
            held = [i for i, c in enumerate(conds) if c[name] == value]
            train = [cases[i] for i in range(len(cases)) if i not in set(held)]
            if not train:
                continue
            if progress:
                progress(name, value)
            fitted = fit(train, v, **fit_kw)
            groups.append(GroupResult(name, value, tuple(predict_case(cases[i], fitted) for i in held)))
    return groups, skipped


def group_summary(group: GroupResult) -> dict[str, float]:
    """Mean signed and worst |error| [%] of time and energy over a group's held-out flights."""
    t = np.array([r.time_err for r in group.results]) * 100
    e = np.array([r.energy_err for r in group.results]) * 100
    return {"flights": float(len(t)), "time_mean_pct": float(t.mean()),
            "time_max_pct": float(np.abs(t).max()), "energy_mean_pct": float(e.mean()),
            "energy_max_pct": float(np.abs(e).max())}


def all_held_out(groups: Sequence[GroupResult]) -> list[CaseResult]:
    """Every held-out prediction of the groups (a flight appears once per condition)."""
    return [r for g in groups for r in g.results]


def _route_m(case: FlightCase) -> float:
    """Horizontal length [m] of the mission's positioned items, in flight order."""
    t = case.mission.table
    xy = t[np.isfinite(t[:, 4]) & np.isfinite(t[:, 5])][:, 4:6]
    return float(np.linalg.norm(np.diff(xy, axis=0), axis=1).sum()) if len(xy) > 1 else 0.0


def repeat_floor(cases: Sequence[FlightCase]) -> list[CaseResult]:
    """Each flight that has repeats (same `conditions`, route length within `SAME_ROUTE`)
    "predicted" as a model that knew its configuration's true mean would be: the mean m of its
    n − 1 repeats' measured time and energy, moved towards the flight's own value x by
    √((n − 1)/n), i.e. x + (m − x)·√((n − 1)/n). (m is itself off the true mean by σ/√(n − 1),
    so x − m spreads by σ·√(n/(n − 1)), where a perfect model's error spreads by σ.) Flights
    without a repeat are left out (empty: none has)."""
    conds = [tuple(conditions(c).values()) for c in cases]
    length = np.array([_route_m(c) for c in cases])
    out = []
    for i, case in enumerate(cases):
        rep = [j for j in range(len(cases)) if j != i and conds[j] == conds[i]
               and abs(length[j] - length[i]) <= SAME_ROUTE * max(length[i], 1e-9)]
        if not rep:
            continue
        shrink = math.sqrt(len(rep) / (len(rep) + 1))
        t, e = case.measured.time_s, case.measured.energy_kj
        out.append(CaseResult(
            case.name, case.window, case.payload_kg,
            t + (float(np.mean([cases[j].measured.time_s for j in rep])) - t) * shrink, t,
            e + (float(np.mean([cases[j].measured.energy_kj for j in rep])) - e) * shrink, e))
    return out
