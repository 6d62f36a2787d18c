"""DJI WPML mission export (SPEC §17): a KMZ holding ``wpmz/template.kml`` and
``wpmz/waylines.wpml``, WPML 1.0.6 (namespace ``http://www.dji.com/wpmz/1.0.6``), as DJI's
reference (Cloud API docs, DJI WPML) and DJI Pilot 2's own 1.0.6 export write them.

- ``wpml:missionConfig`` (both files): ``flyToWaylineMode`` safely, ``finishAction`` goHome
  (autoLand when the last waypoint is over home: the whole flight's landing),
  ``exitOnRCLost`` executeLostAction with ``executeRCLostAction`` goBack,
  ``takeOffSecurityHeight`` = the first waypoint's height (within DJI's [1.2, 1500] m),
  ``globalTransitionalSpeed`` = the cruise speed, ``droneInfo`` / ``payloadInfo`` from the
  chosen enums (`DRONES`, `PAYLOADS`).
- template.kml: a ``waypoint`` template, ``waylineCoordinateSysParam`` (WGS84, the height mode —
  never ``realTimeFollowSurface``, which DJI applies to mapping templates only
  (`template_height_mode`) — GPS), one Placemark per waypoint with its own height
  (``useGlobalHeight`` 0, ``height`` and ``ellipsoidHeight``), its own speed
  (``useGlobalSpeed`` 0, ``waypointSpeed``) and its own turn (``useGlobalTurnParam`` 0).
- waylines.wpml: the executable wayline: ``executeHeightMode``, ``distance`` [m] and
  ``duration`` [s] of the wayline (the legs at their speeds, the holds and what each stop costs,
  `wayline_duration_s`), one Placemark per waypoint (``executeHeight``, ``waypointSpeed``,
  heading followWayline, its turn, ``waypointGimbalHeadingParam``) and the actions: waypoint 0
  ``gimbalRotate`` to the gimbal pitch (when set; −90° when the camera is triggered); photos
  every d metres from the start of the first survey leg to the end of the last
  (``multipleDistance`` trigger with ``takePhoto`` over those indices, when a front overlap or
  ``survey:`` is set; `eaoa.export.survey`); ``hover`` for the hold time at each waypoint.
- Turns (`waypoint_turns`): the straight runs and the gentle turns are flown through
  (``toPointAndPassWithContinuityCurvature`` with ``useStraightLine`` 1 — DJI Pilot 2's "turns
  before waypoint, flies through" — or ``coordinateTurn`` on the M300/M350), the turn starting
  at most the safe corner radius before the point (``waypointTurnDampingDist``, the radius
  whose cut keeps SPEC §8, `eaoa.export.corners`); the drone stops
  (``toPointAndStopWithDiscontinuityCurvature``) at the ends, at a hold, where no cut is safe
  and at a turn sharper than `SHARP_TURN_DEG`.

Height modes: ``relativeToStartPoint`` (heights above the take-off point, exact: the planner's z)
or ``EGM96`` (template ``height`` above the EGM96 geoid = home.alt + z, with home.alt AMSL;
waylines ``WGS84`` ellipsoid heights = that + the geoid undulation N of NGA's EGM96 15′ grid,
which the package ships: `eaoa.geoid`, offline, no PROJ grid needed). Over real ground
(``terrain:``, SPEC §16) both carry the heights over the DTM (the legs cut where the ground bends,
`eaoa.export.common`), and a third mode, ``realTimeFollowSurface`` (DJI: Mavic 3 Enterprise
M3E/M3T/M3M only), carries the height above the ground (z) for the drone's own real-time terrain
following (waylines ``executeHeightMode`` ``realTimeFollowSurface``; the waypoint template
keeps ``relativeToStartPoint`` with the heights over the DTM). ``MissionOptions.altitude`` picks
the mode too: relative → relativeToStartPoint, amsl → EGM96, terrain → realTimeFollowSurface.
"""

from __future__ import annotations

import io
import math
import zipfile
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

import numpy as np
from lxml import etree

from eaoa.errors import ExportError
from eaoa.export.common import LATLON_DECIMALS, GeoMission, fixed
from eaoa.export.mavlink import ends_over_home
from eaoa.flight.clearance import MIN_CORNER_RADIUS_M
from eaoa.flight.vehicle import load_vehicle
from eaoa.geoid import undulation_m

__all__ = [
    "DEFAULT_DRONE",
    "DRONES",
    "HEIGHT_MODES",
    "KML_NS",
    "PAYLOADS",
    "WPML_NS",
    "DjiDrone",
    "render_dji_wpml",
    "wpml_documents",
]

KML_NS = "http://www.opengis.net/kml/2.2"
WPML_NS = "http://www.dji.com/wpmz/1.0.6"
_NSMAP = {None: KML_NS, "wpml": WPML_NS}
MAX_SPEED_MPS = 15.0  #: the highest wayline speed DJI accepts (globalTransitionalSpeed [0, 15])
MAX_WAYPOINTS = 65536  #: wpml:index is in [0, 65535]
HEIGHT_MODES: tuple[str, ...] = ("relativeToStartPoint", "EGM96", "realTimeFollowSurface")
#: the drones whose waylines may follow the surface in real time (DJI's WPML reference)
FOLLOW_SURFACE_DRONES: tuple[str, ...] = ("m3e", "m3t", "m3m")
#: the height mode of each ``MissionOptions.altitude``
_MODE_OF_ALTITUDE = {"relative": "relativeToStartPoint", "amsl": "EGM96",
                     "terrain": "realTimeFollowSurface"}


@dataclass(frozen=True)
class DjiDrone:
    """A drone of DJI's WPML enum table (Common Elements, ``wpml:droneInfo``)."""

    label: str
    enum: int
    sub_enum: int
    payloads: tuple[str, ...]  #: the payloads it carries; the first is the default


#: payload name -> wpml:payloadEnumValue (DJI WPML Common Elements, ``wpml:payloadInfo``)
PAYLOADS: Mapping[str, int] = MappingProxyType(
    {
        "h20": 42,
        "h20t": 43,
        "m30": 52,
        "m30t": 53,
        "h20n": 61,
        "m3e": 66,
        "m3t": 67,
        "m3m": 68,
        "m3d": 80,
        "m3td": 81,
        "h30": 82,
        "h30t": 83,
        "psdk": 65534,
    }
)
_GIMBAL_PAYLOADS = ("h20", "h20t", "h20n", "h30", "h30t", "psdk")

#: drone name -> its enum values (DJI WPML Common Elements, ``wpml:droneInfo``)
DRONES: Mapping[str, DjiDrone] = MappingProxyType(
    {
        "m300": DjiDrone("M300 RTK", 60, 0, _GIMBAL_PAYLOADS),
        "m350": DjiDrone("M350 RTK", 89, 0, _GIMBAL_PAYLOADS),
        "m30": DjiDrone("M30", 67, 0, ("m30",)),
        "m30t": DjiDrone("M30T", 67, 1, ("m30t",)),
        "m3e": DjiDrone("Mavic 3E", 77, 0, ("m3e",)),
        "m3t": DjiDrone("Mavic 3T", 77, 1, ("m3t",)),
        "m3m": DjiDrone("Mavic 3M", 77, 2, ("m3m",)),
        "m3d": DjiDrone("Matrice 3D", 91, 0, ("m3d",)),
        "m3td": DjiDrone("Matrice 3TD", 91, 1, ("m3td",)),
    }
)
DEFAULT_DRONE = "m3e"


def resolve_drone(drone: str | None, payload: str | None) -> tuple[DjiDrone, str]:
    """The drone and payload names checked against DJI's enum tables; `ExportError` naming the
    valid choices otherwise."""
    key = (drone or DEFAULT_DRONE).strip().lower()
    if key not in DRONES:
        raise ExportError(f"--drone {drone!r} is unknown: choose one of {', '.join(DRONES)}")
    d = DRONES[key]
    if payload is None:
        return d, d.payloads[0]
    pkey = payload.strip().lower()
    if pkey not in PAYLOADS:
        raise ExportError(f"--camera {payload!r} is unknown: choose one of {', '.join(PAYLOADS)}")
    if pkey not in d.payloads:
        raise ExportError(
            f"--camera {payload!r} does not fit the {d.label}: choose {', '.join(d.payloads)}"
        )
    return d, pkey


def _check_height_mode(mode: str) -> str:
    for m in HEIGHT_MODES:
        if str(mode).strip().lower() == m.lower():
            return m
    raise ExportError(f"--height-mode {mode!r} is unknown: choose one of {', '.join(HEIGHT_MODES)}")


def height_mode(options: Any) -> str:
    """The WPML height mode of ``options``: ``height_mode``, or the one ``altitude`` names
    (`eaoa.export.common.MissionOptions`); `ExportError` when they disagree or the drone
    cannot follow the surface."""
    mode = _check_height_mode(options.height_mode)
    if options.altitude is not None:
        wanted = _MODE_OF_ALTITUDE.get(options.altitude)
        if wanted is None:
            raise ExportError(f"--altitude {options.altitude!r}: choose one of "
                              f"{', '.join(_MODE_OF_ALTITUDE)}")
        if mode != "relativeToStartPoint" and mode != wanted:
            raise ExportError(f"--height-mode {mode} contradicts --altitude {options.altitude}")
        mode = wanted
    if mode == "realTimeFollowSurface":
        drone = (options.drone or DEFAULT_DRONE).strip().lower()
        if drone not in FOLLOW_SURFACE_DRONES:
            raise ExportError(
                f"height mode realTimeFollowSurface: DJI supports it only on "
                f"{', '.join(FOLLOW_SURFACE_DRONES)} (--drone {drone})"
            )
    return mode


def geoid_undulation_m(lon: np.ndarray, lat: np.ndarray) -> np.ndarray:
    """EGM96 geoid height above the WGS84 ellipsoid N [m] at each point (`eaoa.geoid`: the
    packaged NGA 15′ grid, bilinear)."""
    return np.asarray(undulation_m(lon, lat), dtype=float)


def _num(v: float, decimals: int = 3) -> str:
    text = fixed(v, decimals).rstrip("0").rstrip(".")
    return text if text not in ("", "-") else "0"


class _Writer:
    def __init__(self) -> None:
        self.root = etree.Element(f"{{{KML_NS}}}kml", nsmap=_NSMAP)
        self.doc = etree.SubElement(self.root, f"{{{KML_NS}}}Document")

    @staticmethod
    def kml(parent, tag: str, text: str | None = None):
        el = etree.SubElement(parent, f"{{{KML_NS}}}{tag}")
        if text is not None:
            el.text = text
        return el

    @staticmethod
    def w(parent, tag: str, text: Any = None):
        el = etree.SubElement(parent, f"{{{WPML_NS}}}{tag}")
        if text is not None:
            el.text = str(text)
        return el

    def tostring(self) -> bytes:
        return etree.tostring(self.root, xml_declaration=True, encoding="UTF-8", pretty_print=True)


def _mission_config(w: _Writer, mission: GeoMission, drone: DjiDrone, payload: str) -> None:
    mc = w.w(w.doc, "missionConfig")  # (createTime/updateTime left out: not required, and the
    # same mission must give the same bytes)
    w.w(mc, "flyToWaylineMode", "safely")
    # over home at the end (the whole flight of SPEC §14): land there; else DJI's go home
    w.w(mc, "finishAction", "autoLand" if ends_over_home(mission) else "goHome")
    w.w(mc, "exitOnRCLost", "executeLostAction")
    w.w(mc, "executeRCLostAction", "goBack")
    w.w(mc, "takeOffSecurityHeight", _num(min(max(float(mission.alt_rel[0]), 1.2), 1500.0)))
    w.w(mc, "globalTransitionalSpeed", _num(mission.speed))
    di = w.w(mc, "droneInfo")
    w.w(di, "droneEnumValue", drone.enum)
    w.w(di, "droneSubEnumValue", drone.sub_enum)
    pi = w.w(mc, "payloadInfo")
    w.w(pi, "payloadEnumValue", PAYLOADS[payload])
    w.w(pi, "payloadSubEnumValue", 0)
    w.w(pi, "payloadPositionIndex", 0)


def _point(w: _Writer, pm, lon: float, lat: float) -> None:
    pt = w.kml(pm, "Point")
    coords = f"{fixed(lon, LATLON_DECIMALS)},{fixed(lat, LATLON_DECIMALS)}"
    w.kml(pt, "coordinates", f"\n            {coords}\n          ")


def _heights(mission: GeoMission, mode: str) -> tuple[np.ndarray, np.ndarray]:
    """(height in the template's mode, ellipsoid height) per waypoint [m]."""
    if mode == "relativeToStartPoint":
        # DJI Pilot 2 writes ellipsoidHeight = height in this mode (its 1.0.6 sample does).
        return mission.alt_rel, mission.alt_rel
    if mode == "realTimeFollowSurface":  # heights above the ground below
        return mission.alt_agl, mission.alt_agl
    amsl = mission.alt_amsl
    return amsl, amsl + geoid_undulation_m(mission.lon, mission.lat)


def check_options(options: Any) -> None:
    """DJI WPML's rules of `eaoa.export.common.MissionOptions` (`ExportError`): a drone and
    payload of DJI's enum tables that fit each other, a height mode that agrees with
    ``altitude`` and that the drone can fly."""
    resolve_drone(options.drone, options.payload)
    height_mode(options)


def template_height_mode(mode: str) -> str:
    """The template's ``heightMode`` for the wayline's mode: DJI applies
    ``realTimeFollowSurface`` to mapping templates only, so a ``waypoint`` template carries
    the heights above the take-off point over the DTM (``relativeToStartPoint``) and only the
    executable waylines follow the surface."""
    return "relativeToStartPoint" if mode == "realTimeFollowSurface" else mode


TURN_STOP = "toPointAndStopWithDiscontinuityCurvature"  #: straight to the point, stop there
TURN_PASS = "toPointAndPassWithContinuityCurvature"  #: with useStraightLine 1: DJI Pilot 2's
#: "turns before waypoint, flies through" (M30/M3E/M3D: the drones with useStraightLine)
TURN_COORDINATED = "coordinateTurn"  #: the pass-through turn of the M300/M350 RTK
SHARP_TURN_DEG = 90.0  #: a turn sharper than a right angle is taken stopped [deg]
#: a turn's damping distance is at most this share of either leg (DJI: a segment must be longer
#: than the two turn intercepts on it)
DAMPING_LEG_SHARE = 0.45
#: the drones that take ``useStraightLine`` (DJI's reference): they fly TURN_PASS
_STRAIGHT_LINE_DRONES = ("m30", "m30t", "m3e", "m3t", "m3m", "m3d", "m3td")


@dataclass(frozen=True)
class Turns:
    """How the wayline takes each waypoint (`waypoint_turns`).

    Attributes
    ----------
    stop : (N,) bool, the drone stops at the waypoint (``TURN_STOP``)
    mode : (N,) str, the ``waypointTurnMode`` of each waypoint
    damping_m : (N,) float, ``waypointTurnDampingDist`` (0 at a stop) [m]
    """

    stop: np.ndarray
    mode: np.ndarray
    damping_m: np.ndarray


def turn_angles_deg(xyz: np.ndarray) -> np.ndarray:
    """The 3-D turn at each waypoint (0 at the ends, and where a leg has no length) [deg]."""
    xyz = np.asarray(xyz, dtype=float)
    out = np.zeros(len(xyz))
    if len(xyz) < 3:
        return out
    d = np.diff(xyz, axis=0)
    n = np.linalg.norm(d, axis=1)
    u = d / np.maximum(n, 1e-12)[:, None]
    cos = np.clip(np.einsum("ij,ij->i", u[:-1], u[1:]), -1.0, 1.0)
    ok = (n[:-1] > 1e-9) & (n[1:] > 1e-9)
    out[1:-1] = np.where(ok, np.degrees(np.arccos(cos)), 0.0)
    return out


def waypoint_turns(mission: GeoMission, drone_name: str | None) -> Turns:
    """The turn mode of every waypoint. The rule: stop (``TURN_STOP``) at the first and the last
    waypoint, where the mission holds (``hold_s`` > 0), where no corner cut keeps SPEC §8's
    clearance (``mission.stop``, `eaoa.export.corners`), at a turn sharper than
    `SHARP_TURN_DEG`, and where the safe damping distance would be below
    `eaoa.flight.clearance.MIN_CORNER_RADIUS_M`; fly through everywhere else (``TURN_PASS`` with
    ``useStraightLine`` 1, or ``TURN_COORDINATED`` on the M300/M350) with the damping distance
    = the safe corner radius (``mission.accept_m``: a cut that starts that far before the point,
    as the MAVLink acceptance radius) capped at `DAMPING_LEG_SHARE` of either leg."""
    n = len(mission)
    legs = np.linalg.norm(np.diff(np.column_stack([mission.xyz[:, :2], mission.alt_rel]),
                                  axis=0), axis=1)
    near = np.full(n, np.inf)
    if n > 1:
        near[1:] = legs
        near[:-1] = np.minimum(near[:-1], legs)
    damping = np.minimum(np.asarray(mission.accept_m, dtype=float), DAMPING_LEG_SHARE * near)
    stop = (np.asarray(mission.hold_s) > 0) | np.asarray(mission.stop, dtype=bool)
    stop |= turn_angles_deg(mission.xyz) > SHARP_TURN_DEG
    stop |= damping < MIN_CORNER_RADIUS_M - 1e-9
    stop[[0, -1]] = True
    through = TURN_PASS if (drone_name or DEFAULT_DRONE).strip().lower() in (
        _STRAIGHT_LINE_DRONES) else TURN_COORDINATED
    mode = np.where(stop, TURN_STOP, through)
    return Turns(stop, mode, np.where(stop, 0.0, damping))


def _turn_param(w, pm, turns: Turns, i: int) -> None:
    tp = w.w(pm, "waypointTurnParam")
    w.w(tp, "waypointTurnMode", turns.mode[i])
    w.w(tp, "waypointTurnDampingDist", _num(turns.damping_m[i], 2))


def wayline_duration_s(mission: GeoMission, turns: Turns) -> float:
    """``wpml:duration`` [s]: each leg at its speed, plus every hold, plus what each stop costs
    — braking to rest and speeding up again (v_in/2a + v_out/2a beyond cruising through, at the
    vehicle profile `STOP_PROFILE`'s horizontal acceleration a) and turning on the spot to the
    next leg's heading at its yaw rate (the heading follows the wayline)."""
    legs = mission.leg_lengths_m
    if len(legs) == 0:
        return float(np.sum(mission.hold_s))
    a, yaw_rate = _stop_profile()
    v = np.asarray(mission.speeds, dtype=float)
    v_in = np.concatenate([[0.0], v[:-1]])
    v_out = v.copy()
    v_out[-1] = 0.0
    brake = (v_in + v_out) / (2.0 * a)
    yaw = np.abs((np.diff(mission.yaw_deg) + 180.0) % 360.0 - 180.0)
    spin = np.concatenate([[0.0], yaw, [0.0]])[: len(v)] / yaw_rate
    stops = np.where(turns.stop, brake + spin, 0.0)
    return float(np.sum(legs / v[:-1]) + np.sum(mission.hold_s) + np.sum(stops))


#: the vehicle profile whose acceleration and yaw rate price a stop (`eaoa.flight.vehicle`):
#: the DJI multirotor the project has fitted on flights
STOP_PROFILE = "m100"


def _stop_profile() -> tuple[float, float]:
    """(horizontal acceleration [m/s²], yaw rate [deg/s]) of `STOP_PROFILE`."""
    v = load_vehicle(STOP_PROFILE)
    return float(v.accel), float(v.yaw_rate)


def _template(mission, drone, payload, mode, heights, ellipsoid, turns) -> bytes:
    w = _Writer()
    w.w(w.doc, "author", "eaoa")
    _mission_config(w, mission, drone, payload)
    f = w.kml(w.doc, "Folder")
    w.w(f, "templateType", "waypoint")
    w.w(f, "templateId", 0)
    cs = w.w(f, "waylineCoordinateSysParam")
    w.w(cs, "coordinateMode", "WGS84")
    w.w(cs, "heightMode", template_height_mode(mode))
    w.w(cs, "positioningType", "GPS")
    w.w(f, "autoFlightSpeed", _num(mission.speed))
    w.w(f, "globalHeight", _num(heights[0]))
    w.w(f, "caliFlightEnable", 0)
    w.w(f, "gimbalPitchMode", "manual")
    gh = w.w(f, "globalWaypointHeadingParam")
    w.w(gh, "waypointHeadingMode", "followWayline")
    w.w(gh, "waypointHeadingAngle", 0)
    w.w(gh, "waypointPoiPoint", "0.000000,0.000000,0.000000")
    w.w(gh, "waypointHeadingPoiIndex", 0)
    w.w(f, "globalWaypointTurnMode", "toPointAndStopWithDiscontinuityCurvature")
    w.w(f, "globalUseStraightLine", 1)
    for i in range(len(mission)):
        pm = w.kml(f, "Placemark")
        _point(w, pm, mission.lon[i], mission.lat[i])
        w.w(pm, "index", i)
        w.w(pm, "ellipsoidHeight", _num(ellipsoid[i]))
        w.w(pm, "height", _num(heights[i]))
        w.w(pm, "waypointSpeed", _num(mission.speeds[i]))
        w.w(pm, "useGlobalHeight", 0)
        w.w(pm, "useGlobalSpeed", 0)
        w.w(pm, "useGlobalHeadingParam", 1)
        w.w(pm, "useGlobalTurnParam", 0)
        _turn_param(w, pm, turns, i)
        w.w(pm, "useStraightLine", 1)
        w.w(pm, "isRisky", 0)
    pp = w.w(f, "payloadParam")
    w.w(pp, "payloadPositionIndex", 0)
    w.w(
        pp,
        "imageFormat",
        "visible" if payload not in ("h20t", "h30t", "m30t", "m3t", "m3td") else "wide,ir",
    )
    return w.tostring()


def _action_group(
    w,
    pm,
    group_id: int,
    start: int,
    end: int,
    trigger: str,
    trigger_param: float | None,
    actions: list[tuple[str, dict]],
) -> None:
    ag = w.w(pm, "actionGroup")
    w.w(ag, "actionGroupId", group_id)
    w.w(ag, "actionGroupStartIndex", start)
    w.w(ag, "actionGroupEndIndex", end)
    w.w(ag, "actionGroupMode", "sequence")
    tr = w.w(ag, "actionTrigger")
    w.w(tr, "actionTriggerType", trigger)
    if trigger_param is not None:
        w.w(tr, "actionTriggerParam", _num(trigger_param, 2))
    for k, (func, params) in enumerate(actions):
        a = w.w(ag, "action")
        w.w(a, "actionId", k)
        w.w(a, "actionActuatorFunc", func)
        p = w.w(a, "actionActuatorFuncParam")
        for key, val in params.items():
            w.w(p, key, val)


def _gimbal_params(pitch: float) -> dict:
    return {
        "gimbalRotateMode": "absoluteAngle",
        "gimbalPitchRotateEnable": 1,
        "gimbalPitchRotateAngle": _num(pitch, 1),
        "gimbalRollRotateEnable": 0,
        "gimbalRollRotateAngle": 0,
        "gimbalYawRotateEnable": 0,
        "gimbalYawRotateAngle": 0,
        "gimbalRotateTimeEnable": 0,
        "gimbalRotateTime": 0,
        "payloadPositionIndex": 0,
    }


def _waylines(mission, drone, payload, mode, ellipsoid, turns) -> bytes:
    w = _Writer()
    _mission_config(w, mission, drone, payload)
    f = w.kml(w.doc, "Folder")
    w.w(f, "templateId", 0)
    w.w(f, "executeHeightMode", "WGS84" if mode == "EGM96" else mode)
    w.w(f, "waylineId", 0)
    legs = mission.leg_lengths_m
    w.w(f, "distance", _num(float(legs.sum())))
    w.w(f, "duration", _num(wayline_duration_s(mission, turns)))
    w.w(f, "autoFlightSpeed", _num(mission.speed))
    pitch = mission.options.gimbal_pitch_deg
    n = len(mission)
    span = mission.trigger_span()
    group = 0
    for i in range(n):
        pm = w.kml(f, "Placemark")
        _point(w, pm, mission.lon[i], mission.lat[i])
        w.w(pm, "index", i)
        w.w(pm, "executeHeight", _num(ellipsoid[i]))
        w.w(pm, "waypointSpeed", _num(mission.speeds[i]))
        hp = w.w(pm, "waypointHeadingParam")
        w.w(hp, "waypointHeadingMode", "followWayline")
        w.w(hp, "waypointHeadingAngle", 0)
        w.w(hp, "waypointPoiPoint", "0.000000,0.000000,0.000000")
        w.w(hp, "waypointHeadingAngleEnable", 0)
        w.w(hp, "waypointHeadingPoiIndex", 0)
        _turn_param(w, pm, turns, i)
        w.w(pm, "useStraightLine", 1)
        if i == 0 and pitch is not None:
            _action_group(
                w,
                pm,
                group,
                0,
                0,
                "reachPoint",
                None,
                [("gimbalRotate", _gimbal_params(float(pitch)))],
            )
            group += 1
        if span is not None and i == span[0]:  # photos from the first survey leg to the last
            _action_group(
                w,
                pm,
                group,
                span[0],
                span[1],
                "multipleDistance",
                mission.photo.trigger_distance_m,
                [
                    (
                        "takePhoto",
                        {
                            "payloadPositionIndex": 0,
                            "fileSuffix": "eaoa",
                            "useGlobalPayloadLensIndex": 1,
                        },
                    )
                ],
            )
            group += 1
        if mission.hold_s[i] > 0:
            _action_group(
                w,
                pm,
                group,
                i,
                i,
                "reachPoint",
                None,
                [("hover", {"hoverTime": _num(mission.hold_s[i], 2)})],
            )
            group += 1
        gp = w.w(pm, "waypointGimbalHeadingParam")
        w.w(gp, "waypointGimbalPitchAngle", _num(pitch if pitch is not None else 0.0, 1))
        w.w(gp, "waypointGimbalYawAngle", 0)
        w.w(pm, "isRisky", 0)
        w.w(pm, "waypointWorkType", 0)
    return w.tostring()


def wpml_documents(mission: GeoMission) -> dict[str, bytes]:
    """``{"wpmz/template.kml": bytes, "wpmz/waylines.wpml": bytes}`` (see the module doc)."""
    opts = mission.options
    drone, payload = resolve_drone(opts.drone, opts.payload)
    mode = height_mode(opts)
    fast = float(np.max(mission.speeds))
    if fast > MAX_SPEED_MPS or not math.isfinite(fast):
        raise ExportError(
            f"DJI waylines fly at most {MAX_SPEED_MPS:g} m/s; this mission asks {fast:g} m/s"
        )
    if len(mission) > MAX_WAYPOINTS:
        raise ExportError(f"a DJI wayline holds at most {MAX_WAYPOINTS} waypoints")
    heights, ellipsoid = _heights(mission, mode)
    exec_heights = ellipsoid if mode == "EGM96" else heights
    if mode == "realTimeFollowSurface":  # the template: above the take-off point (DTM's ground)
        heights = ellipsoid = mission.alt_rel
    turns = waypoint_turns(mission, opts.drone)
    return {
        "wpmz/template.kml": _template(mission, drone, payload, mode, heights, ellipsoid, turns),
        "wpmz/waylines.wpml": _waylines(mission, drone, payload, mode, exec_heights, turns),
    }


def render_dji_wpml(mission: GeoMission, **_: Any) -> bytes:
    """The KMZ (a ZIP archive) bytes: ``wpmz/template.kml`` and ``wpmz/waylines.wpml``, with
    fixed timestamps so that the same mission gives the same bytes."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        for name, data in wpml_documents(mission).items():
            info = zipfile.ZipInfo(name, date_time=(2020, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            zf.writestr(info, data)
    return buf.getvalue()
