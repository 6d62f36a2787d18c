"""The MAVLink mission items of a mission, shared by the ``.plan`` and ``.waypoints`` writers
(SPEC §10, §17) so that both files hold the same items with the same parameters.

Order::

    NAV_TAKEOFF (22)            at home, to the first waypoint's height; yaw = heading to it
    DO_CHANGE_SPEED (178)       p1 = 1 (ground speed), p2 = the first leg's speed [m/s], p3 = -1
    gimbal pitch                ArduPilot: DO_MOUNT_CONTROL (205) p1 = pitch [deg], p7 = 2
                                (MAV_MOUNT_MODE_MAVLINK_TARGETING); PX4:
                                DO_GIMBAL_MANAGER_PITCHYAW (1000) p1 = pitch, p2 = 0 (ahead),
                                p3 = p4 = NaN (no rates), p5 = 0, p7 = 0 (primary gimbal)
    NAV_WAYPOINT (16) × N       p1 = hold [s], p2 = acceptance radius [m], p3 = 0, p4 = yaw
                                [deg] (the heading of the leg leaving it: the same number in
                                both files). p2 is the largest corner radius whose cut keeps
                                SPEC §8 (`eaoa.export.corners`; 0 = the autopilot's default
                                when not computed); p1 is at least 1 s where the vehicle must
                                stop (no safe cut; ArduPilot: also where the safe radius is
                                below its 2 m WPNAV_RADIUS, as it ignores p2)
      after the waypoint where the first survey leg starts:
                                DO_SET_CAM_TRIGG_DIST (206) p1 = d [m], p3 = 1 (one photo now)
      after the waypoint where the last survey leg ends:
                                DO_SET_CAM_TRIGG_DIST p1 = 0 (stop): no photo over take-off,
                                transit or return (`GeoMission.trigger_span`)
      after waypoint i:         DO_CHANGE_SPEED when leg i → i+1 flies another speed than leg
                                i−1 → i (the speed flown, not only the plan's cruiseSpeed)
    NAV_RETURN_TO_LAUNCH (20)   or NAV_LAND (21) at home when the last waypoint is over home
                                (the whole flight of SPEC §14 ends there: landing straight down
                                flies it exactly, where RTL would first climb to RTL altitude)

Positional items are in MAV_FRAME_GLOBAL_RELATIVE_ALT (3), altitude = height above home; the
others in MAV_FRAME_MISSION (2) with lat = lon = alt = 0. Over real ground (SPEC §16,
``MissionOptions.altitude``): ``relative`` keeps frame 3 with the heights above home from the DTM
(legs cut where the ground bends, `eaoa.export.common`), ``amsl`` uses MAV_FRAME_GLOBAL (0) with
``home.alt`` + those, ``terrain`` MAV_FRAME_GLOBAL_TERRAIN_ALT (10) with the height above the
ground (ArduPilot only: PX4 missions refuse frame 10, so it is refused here). The landing at home
stays in frame 3 at 0 m. DO_GIMBAL_MANAGER_PITCHYAW is what
PX4 (v1.13+) executes in missions; ArduPilot executes DO_MOUNT_CONTROL (all versions).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pyproj import Geod

from eaoa.errors import ExportError
from eaoa.export.common import GeoMission
from eaoa.export.corners import waypoint_hold_radius

__all__ = [
    "FIRMWARES",
    "MAV_AUTOPILOT",
    "MAV_CMD_DO_CHANGE_SPEED",
    "MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW",
    "MAV_CMD_DO_MOUNT_CONTROL",
    "MAV_CMD_DO_SET_CAM_TRIGG_DIST",
    "MAV_CMD_NAV_LAND",
    "MAV_CMD_NAV_RETURN_TO_LAUNCH",
    "MAV_CMD_NAV_TAKEOFF",
    "MAV_CMD_NAV_WAYPOINT",
    "MissionItem",
    "altitude_frame",
    "check_firmware",
    "ends_over_home",
    "mission_items",
]

MAV_CMD_NAV_WAYPOINT = 16
MAV_CMD_NAV_RETURN_TO_LAUNCH = 20
MAV_CMD_NAV_LAND = 21
MAV_CMD_NAV_TAKEOFF = 22
MAV_CMD_DO_CHANGE_SPEED = 178
MAV_CMD_DO_MOUNT_CONTROL = 205
MAV_CMD_DO_SET_CAM_TRIGG_DIST = 206
MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW = 1000
MAV_FRAME_GLOBAL = 0
MAV_FRAME_MISSION = 2
MAV_FRAME_GLOBAL_RELATIVE_ALT = 3
MAV_FRAME_GLOBAL_TERRAIN_ALT = 10
MAV_MOUNT_MODE_MAVLINK_TARGETING = 2
SPEED_TYPE_GROUND = 1

#: MAV_AUTOPILOT of each firmware (the ``firmwareType`` of a ``.plan``).
MAV_AUTOPILOT = {"ardupilot": 3, "px4": 12}
FIRMWARES: tuple[str, ...] = tuple(MAV_AUTOPILOT)

_GEOD = Geod(ellps="WGS84")


@dataclass(frozen=True)
class MissionItem:
    """One MAVLink mission item. ``params`` are p1..p4 (NaN = unset); lat/lon [deg], alt [m]
    relative to home (zeros for items without a position)."""

    command: int
    frame: int
    params: tuple[float, float, float, float]
    lat: float = 0.0
    lon: float = 0.0
    alt: float = 0.0
    positional: bool = False
    p5_p7: tuple[float, float, float] | None = None  #: p5..p7 of non-positional items


def check_firmware(firmware: str) -> str:
    """The firmware name, lower case; `ExportError` naming the choices when unknown."""
    key = str(firmware).strip().lower()
    if key not in MAV_AUTOPILOT:
        raise ExportError(
            f"--firmware {firmware!r} is unknown: choose one of {', '.join(FIRMWARES)}"
        )
    return key


def _do(command: int, p1=0.0, p2=0.0, p3=0.0, p4=0.0, p5=0.0, p6=0.0, p7=0.0) -> MissionItem:
    return MissionItem(command, MAV_FRAME_MISSION, (p1, p2, p3, p4), p5_p7=(p5, p6, p7))


def _speed(v: float) -> MissionItem:
    return _do(MAV_CMD_DO_CHANGE_SPEED, SPEED_TYPE_GROUND, float(v), -1.0, 0.0)


def _gimbal(firmware: str, pitch: float) -> MissionItem:
    if not (math.isfinite(pitch) and -180.0 <= pitch <= 180.0):
        raise ExportError(f"--gimbal-pitch {pitch!r}: must be an angle in [-180, 180] deg")
    if firmware == "ardupilot":
        return _do(MAV_CMD_DO_MOUNT_CONTROL, pitch, 0.0, 0.0, p7=MAV_MOUNT_MODE_MAVLINK_TARGETING)
    return _do(MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW, pitch, 0.0, math.nan, math.nan)


def check_options(options) -> None:
    """The MAVLink formats' rules of `eaoa.export.common.MissionOptions` (`ExportError`): a
    known firmware, and the terrain frame for ArduPilot only."""
    check_firmware(options.firmware)
    if options.altitude == "terrain" and str(options.firmware).strip().lower() != "ardupilot":
        raise ExportError(
            "--altitude terrain (MAV_FRAME_GLOBAL_TERRAIN_ALT) is for --firmware ardupilot: "
            "PX4 missions do not accept the terrain frame; use --altitude relative or amsl"
        )


def altitude_frame(mission: GeoMission) -> tuple[int, np.ndarray]:
    """(MAV_FRAME, altitude per waypoint [m]) of the mission's ``options.altitude``."""
    mode = mission.options.altitude or "relative"
    if mode == "amsl":
        return MAV_FRAME_GLOBAL, mission.alt_amsl
    if mode == "terrain":
        check_options(mission.options)
        return MAV_FRAME_GLOBAL_TERRAIN_ALT, mission.alt_agl
    return MAV_FRAME_GLOBAL_RELATIVE_ALT, mission.alt_rel


def _nav(command: int, lat, lon, alt, hold=0.0, yaw=0.0,
         frame: int = MAV_FRAME_GLOBAL_RELATIVE_ALT, radius=0.0) -> MissionItem:
    return MissionItem(
        command,
        frame,
        (float(hold), float(radius), 0.0, float(yaw)),
        float(lat),
        float(lon),
        float(alt),
        positional=True,
    )


def _takeoff_yaw(mission: GeoMission) -> float:
    az, _, dist = _GEOD.inv(mission.home_lon, mission.home_lat, mission.lon[0], mission.lat[0])
    if dist < 1e-3:
        return float(mission.yaw_deg[0])
    return float(np.mod(round(float(az), 6), 360.0))


OVER_HOME_M = 0.5  #: a last waypoint this close to home (horizontally) ends over home [m]


def ends_over_home(mission: GeoMission) -> bool:
    """True when the mission's last waypoint is over home (within `OVER_HOME_M`)."""
    _, _, dist = _GEOD.inv(mission.home_lon, mission.home_lat, mission.lon[-1], mission.lat[-1])
    return bool(dist <= OVER_HOME_M)


def mission_items(mission: GeoMission) -> list[MissionItem]:
    """The mission's items in flight order (see the module docstring)."""
    opts = mission.options
    firmware = check_firmware(opts.firmware)
    frame, alt = altitude_frame(mission)
    n = len(mission)
    items = [
        _nav(
            MAV_CMD_NAV_TAKEOFF,
            mission.home_lat,
            mission.home_lon,
            alt[0],
            yaw=_takeoff_yaw(mission),
            frame=frame,
        ),
        _speed(mission.speeds[0]),
    ]
    if opts.gimbal_pitch_deg is not None:
        items.append(_gimbal(firmware, float(opts.gimbal_pitch_deg)))
    current = float(mission.speeds[0])
    span = mission.trigger_span()
    for i in range(n):
        hold, radius = waypoint_hold_radius(mission, i, firmware)
        items.append(
            _nav(
                MAV_CMD_NAV_WAYPOINT,
                mission.lat[i],
                mission.lon[i],
                alt[i],
                hold=hold,
                yaw=mission.yaw_deg[i],
                frame=frame,
                radius=radius,
            )
        )
        if span is not None and i == span[0]:  # the first survey leg starts here
            items.append(_do(MAV_CMD_DO_SET_CAM_TRIGG_DIST, mission.photo.trigger_distance_m, 0, 1))
        if span is not None and i == span[1]:  # the last survey leg ends here
            items.append(_do(MAV_CMD_DO_SET_CAM_TRIGG_DIST, 0.0, 0.0, 0.0))
        if i < n - 1 and not math.isclose(float(mission.speeds[i]), current, abs_tol=1e-9):
            current = float(mission.speeds[i])
            items.append(_speed(current))
    if ends_over_home(mission):
        # p1 abort altitude 0 (default), p2 land mode 0 (normal), p4 yaw: the last heading
        items.append(
            _nav(MAV_CMD_NAV_LAND, mission.home_lat, mission.home_lon, 0.0, yaw=mission.yaw_deg[-1])
        )
    else:
        items.append(_do(MAV_CMD_NAV_RETURN_TO_LAUNCH))
    return items
