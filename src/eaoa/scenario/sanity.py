"""Sanity checks of what a user gives (SPEC §14): geographic input, waypoint counts, home.

Pure functions that return the problem as text (or nothing); the loader turns a geographic
problem into a `ScenarioError` naming the key, the pipeline and the exports attach the waypoint
warnings to a plan.

Geographic rules (the loader applies them to every lon/lat input):

- A latitude outside [-90, 90] is refused by the readers; when the longitude of the same
  position is within [-90, 90] the message says the order looks swapped.
- With a reference point (``origin:``, else the home row of a ``.waypoints`` area), every vertex
  of the area must lie within `MAX_ORIGIN_DISTANCE_M` (50 km, SPEC §14) of it, measured on the
  WGS84 ellipsoid. When it does not, the positions are read the other way round (lat for lon);
  if that reading lies within the limit, the coordinates *look swapped* and the message says so,
  else the area is refused as too far from its origin.
- No-fly zones and obstacle files in lon/lat are held to the same test against the home, or the
  area's centre when there is no home: a swapped reading is refused; one merely far away is left
  to the "wholly outside the area" warning.
- What cannot be told: without any home, a field whose swapped reading is also a valid place
  (|lon| ≤ 90) is planned as given — nothing in the file says which reading is meant; and a
  field near the diagonal lat ≈ lon (|lat − lon| below about 0.5°) reads nearly the same both
  ways round, so the distance test cannot tell the two apart.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from pyproj import Geod

__all__ = [
    "MAX_ORIGIN_DISTANCE_M",
    "PLAN_TARGETS",
    "WAYPOINT_LIMITS",
    "WaypointLimit",
    "far_or_swapped",
    "farthest_distance_m",
    "missing_home_reason",
    "origin_or_file_swapped",
    "waypoint_warnings",
]

#: Farthest an area may lie from its origin (home) [m] (SPEC §14).
MAX_ORIGIN_DISTANCE_M = 50_000.0

_GEOD = Geod(ellps="WGS84")


def farthest_distance_m(lon0: float, lat0: float, lon: Sequence[float], lat: Sequence[float]) -> float:
    """Largest geodesic (WGS84) distance from (lon0, lat0) [deg] to the points (lon, lat) [m]."""
    lon_a = np.asarray(lon, dtype=float)
    lat_a = np.asarray(lat, dtype=float)
    if lon_a.size == 0:
        return 0.0
    _, _, d = _GEOD.inv(np.full_like(lon_a, lon0), np.full_like(lat_a, lat0), lon_a, lat_a)
    return float(np.max(d))


def _km(d_m: float) -> str:
    return f"{d_m / 1000:,.0f} km".replace(",", " ") if d_m >= 10_000 else f"{d_m / 1000:.1f} km"


def far_or_swapped(
    lon: Sequence[float],
    lat: Sequence[float],
    ref_lonlat: tuple[float, float],
    *,
    what: str,
    ref_name: str,
    order: str,
    other: str = "",
    limit_m: float = MAX_ORIGIN_DISTANCE_M,
) -> tuple[str, str] | None:
    """Whether the points (lon, lat) [deg] lie within ``limit_m`` of ``ref_lonlat``.

    Returns None when every point does, else ``(kind, message)`` with ``kind`` ``"swapped"``
    (the positions read as (lat, lon) lie within the limit) or ``"far"``. ``what`` names the
    points in the message ("the area"), ``ref_name`` the reference ("origin"), ``order`` the
    file's own order of the two numbers ("[lon, lat]"); ``other`` replaces the closing hint
    "or check the lat and lon of <ref_name>" (the reference itself may be the swapped one).
    """
    lon_a = np.asarray(lon, dtype=float)
    lat_a = np.asarray(lat, dtype=float)
    given = farthest_distance_m(*ref_lonlat, lon_a, lat_a)
    if given <= limit_m:
        return None
    if np.all(np.abs(lon_a) <= 90.0):
        swapped = farthest_distance_m(*ref_lonlat, lat_a, lon_a)
        if swapped <= limit_m:
            return (
                "swapped",
                f"the coordinates look swapped: read as {order} {what} lies {_km(given)} from "
                f"{ref_name}, read the other way round {_km(swapped)}; write each position as "
                f"{order} ({other or f'or check the lat and lon of {ref_name}'})",
            )
    return (
        "far",
        f"{what} lies {_km(given)} from {ref_name}, more than {_km(limit_m)}: check {ref_name} "
        "and the coordinates",
    )


def origin_or_file_swapped(
    lat0: float, lon0: float, lon: Sequence[float], lat: Sequence[float], *, what: str,
    order: str,
) -> str:
    """The one-line problem of an area file ``what`` and an ``origin`` (``lat0``, ``lon0``)
    that agree only with lat and lon exchanged in one of them, either one (both readings lie
    near: the numbers cannot tell which), so both fixes are given, the origin's first: a
    hand-typed origin is the likelier slip than a file a program wrote in its format's
    ``order``."""
    given = farthest_distance_m(lon0, lat0, lon, lat)
    swapped = farthest_distance_m(lon0, lat0, lat, lon)
    return (
        f"the coordinates of one look swapped: read as {order} {what} lies {_km(given)} from "
        f"origin, read the other way round {_km(swapped)}; write origin: {{lat: {lon0:g}, lon: "
        f"{lat0:g}}} if {what} is right, else each position of {what} as {order}"
    )


# --------------------------------------------------------------------------- home


def missing_home_reason(scenario) -> str | None:
    """Why ``scenario`` cannot be flown from a home (exports need one), or None when it can.

    A local-metre scenario needs ``origin:``; a lon/lat one has its frame but still needs a home
    (``origin:``, or a ``.waypoints`` area file whose first row is home).
    """
    if scenario.projection_origin is not None and scenario.home is not None:
        return None
    if scenario.projection_origin is None:
        return (
            f"scenario '{scenario.name}' is in local metres without origin: add "
            "origin: {lat, lon, alt} (home, alt above mean sea level) to export it"
        )
    return (
        f"scenario '{scenario.name}' is in lon/lat but has no home: add origin: {{lat, lon, alt}} "
        "(home, alt above mean sea level), or give the area as a .waypoints file whose first row "
        "is home, to export it"
    )


# --------------------------------------------------------------------------- waypoint counts


@dataclass(frozen=True)
class WaypointLimit:
    """The most mission items a ground station or autopilot takes in one mission."""

    target: str  #: who loads the mission
    max_items: int  #: mission items it holds
    source: str  #: where the number comes from


#: Limits that a plain mission (one item per waypoint) meets, tightest first. The plan warns past
#: the tightest autopilot (ArduPilot); a format's exporter may check its own with ``targets=``.
WAYPOINT_LIMITS: dict[str, WaypointLimit] = {
    "litchi": WaypointLimit(
        "Litchi / DJI Mobile SDK waypoint mission",
        99,
        "DJI Mobile SDK DJIWaypointMission: 2 to 99 waypoints (Litchi chains 99-point missions)",
    ),
    "ardupilot": WaypointLimit(
        "ArduPilot (mission in the board's FRAM)",
        700,
        "AP_Mission keeps 15-byte commands in the storage area of a 16 kB FRAM (Pixhawk, Cube): "
        "about 700-724 items; more only with the mission on the SD card (BRD_SD_MISSION)",
    ),
    "px4": WaypointLimit(
        "PX4 (NuttX boards)",
        2000,
        "PX4 navigator: NUM_MISSIONS_SUPPORTED = 2000 in the dataman file on the SD card",
    ),
    "dji-wpml": WaypointLimit(
        "DJI WPML (Pilot 2, FlightHub 2)",
        65536,
        "DJI WPML reference: wpml:index in [0, 65535]",
    ),
    "mavlink": WaypointLimit(
        "any MAVLink ground station (QGroundControl, Mission Planner)",
        65535,
        "MAVLink MISSION_COUNT.count is a uint16",
    ),
}

#: Targets whose limit the plan itself is checked against (Litchi splits into chained missions).
PLAN_TARGETS: tuple[str, ...] = ("ardupilot", "px4", "mavlink")


def waypoint_warnings(n_waypoints: int, targets: Sequence[str] = PLAN_TARGETS) -> tuple[str, ...]:
    """One warning naming every target among ``targets`` that cannot load ``n_waypoints``
    mission items in one mission, or ``()`` when all of them can."""
    over = [WAYPOINT_LIMITS[t] for t in targets if n_waypoints > WAYPOINT_LIMITS[t].max_items]
    if not over:
        return ()
    names = "; ".join(f"{lim.target} holds {lim.max_items:,}".replace(",", " ") for lim in over)
    return (
        f"{n_waypoints:,} waypoints".replace(",", " ")
        + f" are more than a ground station can load in one mission ({names}): split the "
        "mission into sorties, or merge the waypoints of straight runs",
    )
