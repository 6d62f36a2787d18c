"""Exported MAVLink missions that keep the flown path clear (SPEC §13 "Flown clearance").

An autopilot cuts a pass-through waypoint's corner inside its acceptance radius, so the flown
path leaves the checked polyline exactly where a detour bends round an obstacle.
`with_flown_clearance` gives every waypoint of a mission the largest acceptance radius whose
corner cut keeps SPEC §8 under the scenario's own checker (`eaoa.flight.clearance`), and marks
the waypoints where even `MIN_CORNER_RADIUS_M` would not: the vehicle stops there. The MAVLink
writer (`eaoa.export.mavlink`) writes the radius as NAV_WAYPOINT p2 and a hold of `STOP_HOLD_S`
at the stops — and, for ArduPilot, whose copters take every pass-through waypoint with their own
WPNAV_RADIUS and ignore p2, at every waypoint whose safe radius is below the 2 m default.

DJI WPML missions use the same radii as their turns' damping distances and stop where
``stop`` says (`eaoa.export.dji_wpml.waypoint_turns`). Litchi missions need none of this: they
stop at every waypoint (curve size 0), so the planned polyline is what they fly.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from eaoa.export.common import GeoMission
from eaoa.flight.clearance import (
    DEFAULT_CORNER_RADIUS_M,
    MIN_CORNER_RADIUS_M,
    STOP_HOLD_S,
    safe_corner_radii,
)
from eaoa.scenario.types import Scenario

__all__ = ["DEFAULT_CORNER_RADIUS_M", "STOP_HOLD_S", "waypoint_hold_radius", "with_flown_clearance"]


def with_flown_clearance(mission: GeoMission, scenario: Scenario) -> GeoMission:
    """`mission` with ``accept_m`` (the largest safe corner radius per waypoint [m]) and ``stop``
    (no radius down to `MIN_CORNER_RADIUS_M` is safe) set from the scenario's SPEC §8 checker
    (the planners' own `PathChecker`: obstacle clearance, no-fly zones, altitude band)."""
    from eaoa.planners.context import PlanContext

    checker = PlanContext.build(scenario).checker
    radius = safe_corner_radii(mission.xyz, checker.segments_ok)
    stop = radius <= 0.0
    return replace(mission, accept_m=np.where(stop, MIN_CORNER_RADIUS_M, radius), stop=stop)


def waypoint_hold_radius(mission: GeoMission, i: int, firmware: str) -> tuple[float, float]:
    """(p1 hold [s], p2 acceptance radius [m]) of waypoint ``i``'s NAV_WAYPOINT: the mission's
    hold, at least `STOP_HOLD_S` where the vehicle must stop (for ArduPilot also where the safe
    radius is below its default corner radius, which it would cut with)."""
    hold = float(mission.hold_s[i])
    radius = float(mission.accept_m[i])
    stop = bool(mission.stop[i])
    if firmware == "ardupilot" and 0.0 < radius < DEFAULT_CORNER_RADIUS_M - 1e-9:
        stop = True
    if stop:
        hold = max(hold, STOP_HOLD_S)
    return hold, radius
