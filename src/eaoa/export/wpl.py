"""``QGC WPL 110`` ``.waypoints`` export (SPEC §10; the MAVLink plain-text mission format).

One line a mission item, fields separated by tabs::

    INDEX CURRENT COORD_FRAME COMMAND PARAM1 PARAM2 PARAM3 PARAM4 LAT LON ALT AUTOCONTINUE

Line 0 is home (CURRENT = 1, frame MAV_FRAME_GLOBAL (0), MAV_CMD_NAV_WAYPOINT, altitude above
mean sea level), as ArduPilot and QGroundControl expect for version 110. Then the takeoff
(MAV_CMD_NAV_TAKEOFF, 22) at home to the first waypoint's relative altitude, one
MAV_CMD_NAV_WAYPOINT (16) per path vertex in frame MAV_FRAME_GLOBAL_RELATIVE_ALT (3), and
MAV_CMD_NAV_RETURN_TO_LAUNCH (20). Lat/lon with 9 decimals, altitudes with 3.
"""

from __future__ import annotations

from typing import Any

from eaoa.export.common import ALT_DECIMALS, LATLON_DECIMALS, GeoMission, fixed

__all__ = ["HEADER", "render_waypoints"]

HEADER = "QGC WPL 110"
_GLOBAL, _RELATIVE = 0, 3
_WAYPOINT, _RTL, _TAKEOFF = 16, 20, 22


def _line(index: int, current: int, frame: int, command: int, lat, lon, alt) -> str:
    fields = [
        str(index),
        str(current),
        str(frame),
        str(command),
        "0",  # param1: hold time [s] / takeoff pitch
        "0",  # param2: acceptance radius [m]
        "0",  # param3: pass radius [m]
        "0",  # param4: yaw [deg]
        fixed(lat, LATLON_DECIMALS),
        fixed(lon, LATLON_DECIMALS),
        fixed(alt, ALT_DECIMALS),
        "1",  # autocontinue
    ]
    return "\t".join(fields)


def render_waypoints(mission: GeoMission, **_: Any) -> str:
    """The ``.waypoints`` file text."""
    lines = [
        HEADER,
        _line(0, 1, _GLOBAL, _WAYPOINT, mission.home_lat, mission.home_lon, mission.home_alt),
        _line(1, 0, _RELATIVE, _TAKEOFF, mission.home_lat, mission.home_lon, mission.alt_rel[0]),
    ]
    for i in range(len(mission)):
        lines.append(
            _line(
                i + 2, 0, _RELATIVE, _WAYPOINT, mission.lat[i], mission.lon[i], mission.alt_rel[i]
            )
        )
    lines.append(_line(len(mission) + 2, 0, _RELATIVE, _RTL, 0.0, 0.0, 0.0))
    return "\n".join(lines) + "\n"
