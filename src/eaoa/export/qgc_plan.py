"""QGroundControl ``.plan`` (JSON) export (SPEC §10).

The layout follows QGroundControl's Plan file format (fileType ``Plan``, version 1; mission
version 2; geoFence and rallyPoints version 2) and the keys its loader checks: ``mission`` needs
``plannedHomePosition`` [lat, lon, alt], ``items`` and ``firmwareType``; each ``SimpleItem`` needs
``type``, ``frame``, ``command``, ``params`` (exactly 7, the first four numbers or null),
``autoContinue``; an item that sets an altitude carries ``AltitudeMode``, ``Altitude`` and
``AMSLAltAboveTerrain`` together; a fence polygon needs ``version`` 1, ``inclusion`` and
``polygon`` [[lat, lon], ...] (open ring). JSON has no NaN: an unset value (yaw, terrain
altitude) is ``null``, as QGroundControl itself writes it.

Mission: takeoff (MAV_CMD_NAV_TAKEOFF, 22) at home, climbing to the first waypoint's relative
altitude; one MAV_CMD_NAV_WAYPOINT (16) per path vertex, in order, frame
MAV_FRAME_GLOBAL_RELATIVE_ALT (3), altitude = height above home; MAV_CMD_NAV_RETURN_TO_LAUNCH
(20). Each no-fly zone becomes an exclusion polygon of the geofence (its exterior ring: a fence
polygon has no holes, so a zone with a hole is excluded whole — the safe side).
"""

from __future__ import annotations

from typing import Any

from eaoa.export.common import (
    ALT_DECIMALS,
    LATLON_DECIMALS,
    GeoMission,
    JsonNumber,
    dumps_json,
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

MAV_CMD_NAV_WAYPOINT = 16
MAV_CMD_NAV_RETURN_TO_LAUNCH = 20
MAV_CMD_NAV_TAKEOFF = 22
MAV_FRAME_MISSION = 2  #: frame of items without a position (QGroundControl writes RTL so)
MAV_FRAME_GLOBAL_RELATIVE_ALT = 3
FIRMWARE_PX4 = 12  #: MAV_AUTOPILOT_PX4 — QGroundControl's reference firmware
MAV_TYPE_QUADROTOR = 2  #: the paper's UAV is a multirotor
ALTITUDE_MODE_RELATIVE = 1  #: QGroundControl's AltitudeModeRelative (altitude above home)
GROUND_STATION = "eaoa"  #: the writer's name; QGroundControl only requires a string here


def _lat(v: float) -> JsonNumber:
    return JsonNumber.of(v, LATLON_DECIMALS)


def _alt(v: float) -> JsonNumber:
    return JsonNumber.of(v, ALT_DECIMALS)


def _nav_item(command: int, jump_id: int, lat: float, lon: float, alt_rel: float) -> dict:
    alt = _alt(alt_rel)
    return {
        "AMSLAltAboveTerrain": None,
        "Altitude": alt,
        "AltitudeMode": ALTITUDE_MODE_RELATIVE,
        "autoContinue": True,
        "command": command,
        "doJumpId": jump_id,
        "frame": MAV_FRAME_GLOBAL_RELATIVE_ALT,
        # hold [s], acceptance radius [m], pass radius [m], yaw [deg] (null = unchanged)
        "params": [0, 0, 0, None, _lat(lat), _lat(lon), alt],
        "type": "SimpleItem",
    }


def plan_document(
    mission: GeoMission,
    *,
    firmware_type: int = FIRMWARE_PX4,
    vehicle_type: int = MAV_TYPE_QUADROTOR,
) -> dict[str, Any]:
    """The ``.plan`` content as a dict (numbers as `JsonNumber`; see the module docstring)."""
    items = [
        _nav_item(
            MAV_CMD_NAV_TAKEOFF, 1, mission.home_lat, mission.home_lon, float(mission.alt_rel[0])
        )
    ]
    for i in range(len(mission)):
        items.append(
            _nav_item(
                MAV_CMD_NAV_WAYPOINT,
                i + 2,
                float(mission.lat[i]),
                float(mission.lon[i]),
                float(mission.alt_rel[i]),
            )
        )
    items.append(
        {
            "autoContinue": True,
            "command": MAV_CMD_NAV_RETURN_TO_LAUNCH,
            "doJumpId": len(items) + 1,
            "frame": MAV_FRAME_MISSION,
            "params": [0, 0, 0, 0, 0, 0, 0],
            "type": "SimpleItem",
        }
    )
    polygons = [
        {
            "inclusion": False,
            "polygon": [[_lat(lat), _lat(lon)] for lon, lat in rings[0]],
            "version": 1,
        }
        for rings in mission.no_fly_zones
    ]
    speed = JsonNumber.of(mission.speed, 3)
    return {
        "fileType": "Plan",
        "geoFence": {"circles": [], "polygons": polygons, "version": 2},
        "groundStation": GROUND_STATION,
        "mission": {
            "cruiseSpeed": speed,
            "firmwareType": firmware_type,
            "globalPlanAltitudeMode": ALTITUDE_MODE_RELATIVE,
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
