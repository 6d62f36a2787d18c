"""``QGC WPL 110`` ``.waypoints`` export (SPEC §10, §17; the MAVLink plain-text mission format).

One line a mission item, fields separated by tabs::

    INDEX CURRENT COORD_FRAME COMMAND PARAM1 PARAM2 PARAM3 PARAM4 LAT LON ALT AUTOCONTINUE

Line 0 is home (CURRENT = 1, frame MAV_FRAME_GLOBAL (0), MAV_CMD_NAV_WAYPOINT, altitude above
mean sea level), as ArduPilot and QGroundControl expect for version 110. Then the items of
`eaoa.export.mavlink.mission_items` — the same items, in the same order and with the same
parameters (yaw included) as the ``.plan`` file. Items without a position carry their p5..p7 in
the LAT/LON/ALT columns, as MAVLink defines them (x, y, z). Lat/lon with 9 decimals, altitudes
with 3 (also for p5..p7 in those columns), parameters with 6; an unset parameter is ``nan``.
"""

from __future__ import annotations

import math
from typing import Any

from eaoa.export.common import ALT_DECIMALS, LATLON_DECIMALS, GeoMission, fixed
from eaoa.export.mavlink import MissionItem, mission_items

__all__ = ["HEADER", "render_waypoints"]

HEADER = "QGC WPL 110"
_GLOBAL, _WAYPOINT = 0, 16


def _num(v: float, decimals: int) -> str:
    return "nan" if math.isnan(float(v)) else fixed(v, decimals)


def _line(
    index: int,
    current: int,
    frame: int,
    command: int,
    params,
    lat,
    lon,
    alt,
    pos_decimals=(LATLON_DECIMALS, LATLON_DECIMALS, ALT_DECIMALS),
) -> str:
    fields = [str(index), str(current), str(frame), str(command)]
    fields += [_num(p, 6) for p in params]
    fields += [_num(v, d) for v, d in zip((lat, lon, alt), pos_decimals, strict=True)]
    fields.append("1")  # autocontinue
    return "\t".join(fields)


def _item_line(index: int, item: MissionItem) -> str:
    if item.positional:
        return _line(index, 0, item.frame, item.command, item.params, item.lat, item.lon, item.alt)
    return _line(
        index, 0, item.frame, item.command, item.params, *item.p5_p7
    )


def render_waypoints(mission: GeoMission, **_: Any) -> str:
    """The ``.waypoints`` file text."""
    lines = [
        HEADER,
        _line(
            0,
            1,
            _GLOBAL,
            _WAYPOINT,
            (0, 0, 0, 0),
            mission.home_lat,
            mission.home_lon,
            mission.home_alt,
        ),
    ]
    lines += [_item_line(k + 1, it) for k, it in enumerate(mission_items(mission))]
    return "\n".join(lines) + "\n"
