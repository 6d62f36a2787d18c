"""Sorties (SPEC §14) priced as they are flown: each sortie a whole flight whose flown mission —
the one its file holds — a vehicle's flight model (SPEC §13) flies within its usable battery less
the reserve. The split itself is `eaoa.planners.sorties.split_sorties`."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from eaoa.flight.vehicle import load_vehicle
from eaoa.flown.mission import FlyOptions, flown_mission
from eaoa.flown.predict import fly_flown
from eaoa.path import Path
from eaoa.planners.context import PlanContext
from eaoa.planners.sorties import Sortie, split_sorties, whole_flight_planner

__all__ = ["PricedSortie", "vehicle_sorties"]


@dataclass(frozen=True)
class PricedSortie:
    """A sortie with the mission it flies (`eaoa.flown.mission.FlownMission`, what its files
    hold) and that mission's predicted flight (`eaoa.flight.fly.FlightReport`)."""

    sortie: Sortie
    flown: object
    report: object


def vehicle_sorties(scenario, coverage: Path, vehicle, payload_kg: float = 0.0, options=None, *,
                    budget_kj: float | None = None, fly=None, ctx=None,
                    check=None) -> tuple[list[PricedSortie], float]:
    """The coverage path split into sorties each of which is a whole flight (`fly`, by default
    `whole_flight_planner`) whose flown mission (`eaoa.flown.mission.flown_mission` under the
    `FlyOptions` `options` — what the sortie's file holds) the vehicle (built-in name, file or
    profile) flies with `payload_kg` [kg] within the budget: `budget_kj`, else the usable battery
    energy less the reserve; `check` (whole flight -> problems) checks each sortie's flight
    again (`split_sorties`). Returns the sorties and the budget [kJ]. Each mission is built
    once and priced as it is written.

    Raises
    ------
    InfeasibleError
        A battery too small for one leg and back (`split_sorties`).
    """
    v = load_vehicle(vehicle)
    budget = (float(v.usable_energy_kj) * (1.0 - float(v.reserve_fraction))
              if budget_kj is None else float(budget_kj))
    ctx = ctx or PlanContext.build(scenario)
    fly = fly or whole_flight_planner(scenario, ctx)
    options = options or FlyOptions()
    built: dict[bytes, tuple] = {}

    def priced(flight: Path) -> tuple:
        key = np.ascontiguousarray(flight.points).tobytes()
        if key not in built:
            air = Path(flight.points[1:-1], flight.kinds[1:-1])
            fm = flown_mission(scenario, air, options, checker=ctx.checker)
            built[key] = (fm, fly_flown(fm, v, payload_kg))
        return built[key]

    home = (float(scenario.home_xy[0]), float(scenario.home_xy[1]), 0.0)
    sorties = split_sorties(coverage, home, lambda f: priced(f)[1].energy_kj, budget, fly=fly,
                            check=check)
    out = []
    for s in sorties:
        fm, rep = priced(s.path)
        out.append(PricedSortie(s, replace(fm, sortie=s.index, source=f"{fm.source} sortie {s.index}"), rep))
    return out, budget
