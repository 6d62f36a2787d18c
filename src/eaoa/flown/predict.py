"""A plan flown: the adapters from a planned scenario (its `eaoa.pipeline.Outcome`, whole
flight or coverage path) to the flight model of `eaoa.flight` (SPEC §13, §14).

`planned_flight` is what ``eaoa plan`` shows as the predicted flight and ``eaoa fly SCENARIO``
flies; `flight_mission` the mission ``eaoa export`` writes by default; `flown_trajectory` the
polyline the vehicle flies, which SPEC §15's ``check_ok`` judges. They sit above the planners
(they take their plans and their SPEC §8 checker, `eaoa.rules.PathChecker`) and below the
pipeline and the exporters; `eaoa.flight` below them knows nothing of scenarios or plans.
"""

from __future__ import annotations

import functools
from dataclasses import replace

import numpy as np

from eaoa.flight.clearance import MIN_CORNER_RADIUS_M, STOP_HOLD_S, safe_corner_radii
from eaoa.flight.fly import FlightReport, fly_mission, predict_path
from eaoa.flight.mission import Mission, mission_from_flight
from eaoa.flight.trajectory import build_route, flown_path, path_route
from eaoa.flight.vehicle import Vehicle, load_vehicle
from eaoa.flown.mission import FlownMission, FlyOptions, flown_mission
from eaoa.rules import scenario_checker

__all__ = [
    "CHECK_VEHICLE",
    "flight_mission",
    "flown_trajectory",
    "fly_flown",
    "planned_flight",
    "planned_mission",
    "scenario_flight",
    "scenario_vehicle",
]


def scenario_vehicle(scenario, vehicle: Vehicle | str | None = None,
                     payload_kg: float | None = None) -> tuple[Vehicle, float] | None:
    """The vehicle profile and payload [kg] that fly `scenario`: `vehicle` when given, else the
    scenario's own ``energy: {model: flight, vehicle, payload}``; None when neither names one.
    The payload is `payload_kg`, else the scenario's (with ``model: flight``), else 0."""
    params = scenario.energy.params if scenario.energy.model == "flight" else {}
    name = vehicle if vehicle is not None else params.get("vehicle")
    if name is None:
        return None
    payload = float(params.get("payload", 0.0)) if payload_kg is None else float(payload_kg)
    return load_vehicle(name), payload


def scenario_flight(scenario, path, vehicle: Vehicle | str | None = None,
                    payload_kg: float | None = None) -> FlightReport | None:
    """The flight of a planned coverage `path` of `scenario` (take-off at its home, the path at
    its speed, RTL), for `vehicle` — by default the scenario's own ``energy: {model: flight,
    vehicle, payload}``; None when neither names a vehicle. `planned_flight` flies the whole
    planned flight instead (its transit and return legs routed round the obstacles)."""
    chosen = scenario_vehicle(scenario, vehicle, payload_kg)
    if chosen is None:
        return None
    v, payload = chosen
    points = path.merged().points if hasattr(path, "merged") else np.asarray(path, dtype=float)
    return predict_path(points, vehicle=v, home_xy=scenario.home_xy, speed=scenario.uav.speed,
                        payload_kg=payload)


def planned_flight(scenario, outcome, vehicle: Vehicle | str | None = None,
                   payload_kg: float | None = None) -> FlightReport | None:
    """The predicted flight of one method's plan (`eaoa.pipeline.Outcome`) of `scenario`: the
    whole flight of SPEC §14 (``outcome.flight``: take-off at home, transit, coverage, return,
    landing straight down at home — the mission `eaoa export` writes) at ``uav.speed``; a plan
    without a whole flight (no home) flies its coverage path from ``home_xy`` with RTL. The
    vehicle as in `scenario_vehicle`; None when none is named. What ``eaoa plan`` shows as the
    predicted flight time and battery share, and what ``eaoa fly SCENARIO`` flies (with the
    acceptance radii and stops that keep the flown path clear, `flight_mission`)."""
    chosen = scenario_vehicle(scenario, vehicle, payload_kg)
    if chosen is None:
        return None
    v, payload = chosen
    flight = getattr(outcome, "flight", None)
    if flight is None:
        rep = scenario_flight(scenario, outcome.result.path, v, payload)
        note = ("predicted flight: no whole flight planned, so the coverage path flown from home "
                "with RTL (its transit and return legs unchecked)")
        return replace(rep, warnings=(*rep.warnings, note))
    return fly_flown(planned_mission(scenario, flight), v, payload)


def fly_flown(flown: FlownMission, vehicle: Vehicle | str, payload_kg: float = 0.0) -> FlightReport:
    """The predicted flight of a flown mission (`eaoa.flown.mission.FlownMission`): what a
    mission file written from it flies (`eaoa fly FILE`)."""
    return fly_mission(flown.mission(), vehicle, payload_kg)


def flight_mission(scenario, flight, method: str = "", *, clear_corners: bool = True,
                   checker=None) -> Mission:
    """The mission of a planned whole flight (`eaoa.planners.whole_flight.Flight`) of
    `scenario`: the item table of its flown mission (`planned_mission`), what `eaoa export`
    writes by default (``.plan``/``.waypoints``, PX4). With `clear_corners` every waypoint's
    acceptance radius is the largest whose corner cut keeps SPEC §8, with a stop where none does
    (`eaoa.flight.clearance`); over real ground (``terrain:``, SPEC §16) the legs follow the
    ground, so its climbs and descents are priced."""
    return planned_mission(scenario, flight, method, clear_corners=clear_corners,
                           checker=checker).mission()


def planned_mission(scenario, flight, method: str = "", *, clear_corners: bool = True,
                    checker=None) -> FlownMission:
    """The flown mission (`eaoa.flown.mission.flown_mission`, default options) of a planned
    whole flight's airborne part: the one ``eaoa plan`` prices and ``eaoa export`` writes."""
    name = f"{scenario.name} ({method})" if method else scenario.name
    return flown_mission(scenario, flight.airborne, FlyOptions(corners=clear_corners),
                         source=name, checker=checker)


def _safe_radii(scenario, pts: np.ndarray, checker=None) -> np.ndarray:
    """The largest safe corner radius per vertex of `pts` (0: stop), from the scenario's own
    SPEC §8 checker (`eaoa.flight.clearance.safe_corner_radii`; ``checker``: its
    `eaoa.rules.PathChecker` when already built)."""
    if checker is None:
        checker = scenario_checker(scenario)
    return safe_corner_radii(pts, checker.segments_ok)


def _hold_radius(r: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(hold [s], acceptance radius [m]) per vertex of the safe radii `r`: a stop of
    `STOP_HOLD_S` where no radius is safe."""
    stop = r <= 0.0
    return np.where(stop, STOP_HOLD_S, 0.0), np.where(stop, MIN_CORNER_RADIUS_M, r)


#: The vehicle that flies a plan whose scenario names none (``energy: {model: flight}``) when
#: the flown trajectory is checked: the Iris+ passes its waypoints with ArduCopter's 2 m corner
#: radius, so its trajectory leaves the polyline at every corner (the M100 stops at each).
CHECK_VEHICLE = "iris-plus"


@functools.cache
def _check_vehicle() -> Vehicle:
    """`CHECK_VEHICLE`'s profile, read once (a YAML parse costs more than checking a flight)."""
    return load_vehicle(CHECK_VEHICLE)


def flown_trajectory(scenario, flight=None, path=None, vehicle: Vehicle | str | None = None,
                     checker=None) -> np.ndarray:
    """The polyline (M, 3) [m] the vehicle flies (SPEC §13: pass-through corners cut inside
    their acceptance radius, stops and holds kept), in the scenario's own frame (over real
    ground the ground-following one, as the planner and `eaoa.check` see it), for SPEC §15's
    ``check_ok``.

    ``flight`` (a whole flight: `eaoa.planners.whole_flight.Flight` or its `Path`, a sortie's
    flight) is flown as `eaoa export` writes its mission: home → take-off → the waypoints with their safe acceptance radii and
    stops → landing at home. Without one, ``path`` (the coverage path, a `Path` or (N, 3)) is
    flown from rest at its first vertex to rest at its last through the same safe radii. The
    vehicle: ``vehicle``, else the scenario's own (`scenario_vehicle`), else `CHECK_VEHICLE`.
    ``checker``: the scenario's `eaoa.rules.PathChecker` when already built.
    """
    chosen = scenario_vehicle(scenario, vehicle)
    v = chosen[0] if chosen is not None else _check_vehicle()
    if flight is not None:
        pts = getattr(flight, "path", flight).merged().points
        hold, radius = _hold_radius(_safe_radii(scenario, pts, checker))
        mission = mission_from_flight(pts, speed=scenario.uav.speed, hold_s=hold,
                                      radius_m=radius, source=scenario.name)
        return flown_path(build_route(mission, v)) + np.array([pts[0, 0], pts[0, 1], 0.0])
    if path is None:
        raise ValueError("flown_trajectory needs a flight or a path")
    pts = np.asarray(path.merged().points if hasattr(path, "merged") else path, dtype=float)
    if len(pts) < 3:
        return pts.copy()
    hold, radius = _hold_radius(_safe_radii(scenario, pts, checker))
    route = path_route(pts, scenario.uav.speed, v)
    stop = route.stop | (hold > 0)
    route = replace(route, stop=stop, hold=np.maximum(route.hold, hold),
                    radius=np.where(stop, route.radius, radius))
    return flown_path(route)
