"""Exported MAVLink missions that keep the flown path clear (SPEC §13 "Flown clearance").

An autopilot cuts a pass-through waypoint's corner inside its acceptance radius, so the flown
path leaves the checked polyline exactly where a detour bends round an obstacle. The flown
mission (`eaoa.flown.mission.flown_mission`, with ``corners``) gives every waypoint the largest
acceptance radius whose corner cut keeps SPEC §8 under the scenario's own checker
(`eaoa.flight.clearance`), and a stop where even `MIN_CORNER_RADIUS_M` would not — and, for
ArduPilot, whose copters take every pass-through waypoint with their own WPNAV_RADIUS and ignore
p2, at every waypoint whose safe radius is below the 2 m default. The MAVLink writer
(`eaoa.export.mavlink`) writes the radius as NAV_WAYPOINT p2 and the hold (at least
`STOP_HOLD_S` at the stops) as p1: the numbers the mission was priced with.

DJI WPML missions use the same radii as their turns' damping distances and stop where
``stop`` says (`eaoa.export.dji_wpml.waypoint_turns`). Litchi missions need none of this: they
stop at every waypoint (curve size 0), so the planned polyline is what they fly.
"""

from __future__ import annotations

from eaoa.export.common import GeoMission
from eaoa.flight.clearance import DEFAULT_CORNER_RADIUS_M, STOP_HOLD_S

__all__ = ["DEFAULT_CORNER_RADIUS_M", "STOP_HOLD_S", "waypoint_hold_radius"]


def waypoint_hold_radius(mission: GeoMission, i: int, firmware: str | None = None) -> tuple[float, float]:
    """(p1 hold [s], p2 acceptance radius [m]) of waypoint ``i``'s NAV_WAYPOINT, as the flown
    mission has them: the mission's hold, at least `STOP_HOLD_S` where the vehicle must stop
    (``mission.stop``, for ArduPilot also where the safe radius is below its default corner
    radius: `eaoa.flown.mission`). ``firmware`` is the mission's own, given to the flown mission."""
    hold = float(mission.hold_s[i])
    if bool(mission.stop[i]):
        hold = max(hold, STOP_HOLD_S)
    return hold, float(mission.accept_m[i])
