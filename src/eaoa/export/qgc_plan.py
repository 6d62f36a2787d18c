"""QGroundControl ``.plan`` (JSON) export (SPEC §10, §17).

The layout follows QGroundControl's Plan file format (fileType ``Plan``, version 1; mission
version 2; geoFence and rallyPoints version 2) and the keys its loader checks: ``mission`` needs
``plannedHomePosition`` [lat, lon, alt], ``items`` and ``firmwareType``; each ``SimpleItem`` needs
``type``, ``frame``, ``command``, ``params`` (exactly 7, the first four numbers or null),
``autoContinue``; an item that sets an altitude carries ``AltitudeMode``, ``Altitude`` and
``AMSLAltAboveTerrain`` together; a fence polygon needs ``version`` 1, ``inclusion`` and
``polygon`` [[lat, lon], ...] (open ring). JSON has no NaN: an unset value is ``null``, as
QGroundControl itself writes it.

Mission items: `eaoa.export.mavlink.mission_items` (takeoff, DO_CHANGE_SPEED at every speed
change, gimbal pitch as the firmware supports it, camera triggering by distance, one
NAV_WAYPOINT per mission waypoint, return to launch), the same items as the ``.waypoints`` file.
``firmwareType`` is MAV_AUTOPILOT_PX4 (12) or MAV_AUTOPILOT_ARDUPILOTMEGA (3).

Altitudes (``MissionOptions.altitude``, SPEC §16): AltitudeMode 1 (relative, frame 3), 2
(absolute AMSL, frame 0) or 4 (terrain frame, frame 10) per positional item, and the waypoints'
mode as ``globalPlanAltitudeMode``.

Geofence: the area of interest as an inclusion polygon (its exterior ring; its holes as exclusion
polygons) and every no-fly zone as an exclusion polygon (its exterior ring: a fence polygon has
no holes, so a zone with a hole is excluded whole — the safe side).
"""

from __future__ import annotations

import math
from typing import Any

from eaoa.export.common import (
    ALT_DECIMALS,
    LATLON_DECIMALS,
    GeoMission,
    JsonNumber,
    dumps_json,
)
from eaoa.export.mavlink import (
    MAV_AUTOPILOT,
    MAV_CMD_NAV_RETURN_TO_LAUNCH,
    MAV_CMD_NAV_TAKEOFF,
    MAV_CMD_NAV_WAYPOINT,
    MAV_FRAME_GLOBAL_RELATIVE_ALT,
    MAV_FRAME_MISSION,
    MissionItem,
    altitude_frame,
    check_firmware,
    mission_items,
)

__all__ = [
    "FIRMWARE_PX4",
    "MAV_CMD_NAV_RETURN_TO_LAUNCH",
    "MAV_CMD_NAV_TAKEOFF",
    "MAV_CMD_NAV_WAYPOINT",
    "MAV_FRAME_GLOBAL_RELATIVE_ALT",
    "MAV_FRAME_MISSION",
    "MAV_TYPE_QUADROTOR",
    "plan_document",
    "render_plan",
]

FIRMWARE_PX4 = 12  #: MAV_AUTOPILOT_PX4 — QGroundControl's reference firmware
MAV_TYPE_QUADROTOR = 2  #: the paper's UAV is a multirotor
ALTITUDE_MODE_RELATIVE = 1  #: QGroundControl's AltitudeModeRelative (altitude above home)
ALTITUDE_MODE_ABSOLUTE = 2  #: QGroundControl's AltitudeModeAbsolute (AMSL, MAV_FRAME_GLOBAL)
ALTITUDE_MODE_TERRAIN_FRAME = 4  #: AltitudeModeTerrainFrame (MAV_FRAME_GLOBAL_TERRAIN_ALT)
#: QGroundControl's AltitudeMode of each MAV_FRAME a positional item uses
_ALTITUDE_MODE = {3: ALTITUDE_MODE_RELATIVE, 0: ALTITUDE_MODE_ABSOLUTE,
                  10: ALTITUDE_MODE_TERRAIN_FRAME}
GROUND_STATION = "eaoa"  #: the writer's name; QGroundControl only requires a string here


def _lat(v: float) -> JsonNumber:
    return JsonNumber.of(v, LATLON_DECIMALS)


def _alt(v: float) -> JsonNumber:
    return JsonNumber.of(v, ALT_DECIMALS)


def _param(v: float) -> JsonNumber | None:
    return None if math.isnan(float(v)) else JsonNumber.of(float(v), 6)


def _simple_item(item: MissionItem, jump_id: int) -> dict:
    p = [_param(v) for v in item.params]
    if item.positional:
        alt = _alt(item.alt)
        return {
            "AMSLAltAboveTerrain": None,
            "Altitude": alt,
            "AltitudeMode": _ALTITUDE_MODE[item.frame],
            "autoContinue": True,
            "command": item.command,
            "doJumpId": jump_id,
            "frame": item.frame,
            "params": [*p, _lat(item.lat), _lat(item.lon), alt],
            "type": "SimpleItem",
        }
    return {
        "autoContinue": True,
        "command": item.command,
        "doJumpId": jump_id,
        "frame": item.frame,
        "params": [*p, *[_param(v) for v in item.p5_p7]],
        "type": "SimpleItem",
    }


def _fence(rings, inclusion: bool) -> dict:
    return {
        "inclusion": inclusion,
        "polygon": [[_lat(lat), _lat(lon)] for lon, lat in rings],
        "version": 1,
    }


def plan_document(mission: GeoMission, *, vehicle_type: int = MAV_TYPE_QUADROTOR) -> dict[str, Any]:
    """The ``.plan`` content as a dict (numbers as `JsonNumber`; see the module docstring)."""
    firmware = check_firmware(mission.options.firmware)
    items = [_simple_item(it, k + 1) for k, it in enumerate(mission_items(mission))]
    plan_mode = _ALTITUDE_MODE[altitude_frame(mission)[0]]
    polygons = [_fence(mission.area[0], True)]
    polygons += [_fence(hole, False) for hole in mission.area[1:]]
    polygons += [_fence(rings[0], False) for rings in mission.no_fly_zones]
    speed = JsonNumber.of(mission.speed, 3)
    return {
        "fileType": "Plan",
        "geoFence": {"circles": [], "polygons": polygons, "version": 2},
        "groundStation": GROUND_STATION,
        "mission": {
            "cruiseSpeed": speed,
            "firmwareType": MAV_AUTOPILOT[firmware],
            "globalPlanAltitudeMode": plan_mode,
            "hoverSpeed": speed,
            "items": items,
            "plannedHomePosition": [
                _lat(mission.home_lat),
                _lat(mission.home_lon),
                _alt(mission.home_alt),
            ],
            "vehicleType": vehicle_type,
            "version": 2,
        },
        "rallyPoints": {"points": [], "version": 2},
        "version": 1,
    }


def render_plan(mission: GeoMission, **_: Any) -> str:
    """The ``.plan`` file text (deterministic JSON, keys sorted as QGroundControl writes them)."""
    return dumps_json(plan_document(mission))
