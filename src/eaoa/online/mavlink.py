"""A flown track as a live MAVLink 2 vehicle, so that a ground station can watch it (SPEC §19,
``eaoa sim --mavlink URL``).

`stream` plays a `StreamTrack` — plain arrays: times, local metres of the scenario's frame, the
geographic reference, the times the mission waypoints are reached, the energy used — to a
pymavlink URL such as ``udpout:127.0.0.1:14550`` (QGroundControl and MAVProxy listen there by
default), in real time or ``speed`` times faster. What the simulated vehicle sends:

=====================  ==================================================================
HEARTBEAT              once per second of the track and at least 1 Hz of wall time;
                       a quadrotor, armed in AUTO/mission mode while it flies
GLOBAL_POSITION_INT    every tick (``rate_hz`` per second of the track): lat/lon [degE7]
                       from the scenario's projection (`eaoa.geo.LocalProjection`, as every
                       export), alt AMSL = home.alt + height above home [mm], NED velocity
GLOBAL_POSITION_INT    [cm/s], heading [cdeg]
ATTITUDE               every tick: yaw = the course over ground (held while hovering), roll
                       and pitch from the horizontal acceleration over ``ACCEL_S`` (a
                       multirotor tilts into it: tan θ = a/g, at most 35°); drag tilt at
                       constant speed is not modelled
MISSION_CURRENT        every tick: the sequence number of the mission item flown to (the
                       next waypoint not yet reached; the last waypoint once all are)
MISSION_ITEM_REACHED   once per waypoint, when it is reached
SYS_STATUS             every tick: battery remaining [%] = 100·(1 − energy used / capacity)
BATTERY_STATUS         with the heartbeat: the same remaining share, energy used [hJ]
HOME_POSITION,         with the heartbeat
GPS_RAW_INT
=====================  ==================================================================

It answers a ground station's mission download (MISSION_REQUEST_LIST → MISSION_COUNT,
MISSION_REQUEST_INT / MISSION_REQUEST → MISSION_ITEM_INT / MISSION_ITEM) with the items of
`eaoa.export.mavlink.mission_items` when given (those of the ``.plan`` export), else a
take-off, one NAV_WAYPOINT per waypoint and a landing at home; an upload is refused
(MISSION_ACK DENIED: the vehicle flies its track). With ``firmware="ardupilot"`` item 0 is
home, as ArduPilot serves it. Capability requests get AUTOPILOT_VERSION (MISSION_INT, MAVLink 2);
other commands are acknowledged as unsupported. Geofence and rally lists are empty.

Everything a tick sends is computed up front and vectorised (`telemetry`); the loop only paces
and sends. pymavlink's global dialect and ``MAVLINK20`` setting are left alone: the connection
gets its own MAVLink 2 ``ardupilotmega`` encoder (common included).
"""

from __future__ import annotations

import math
import re
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from eaoa.errors import UserInputError
from eaoa.export.mavlink import (
    MAV_AUTOPILOT,
    MAV_CMD_NAV_LAND,
    MAV_CMD_NAV_TAKEOFF,
    MAV_CMD_NAV_WAYPOINT,
    MAV_FRAME_GLOBAL,
    MAV_FRAME_GLOBAL_RELATIVE_ALT,
    MissionItem,
    check_firmware,
)
from eaoa.extras import require
from eaoa.geo import LocalProjection

__all__ = [
    "MavlinkURLError",
    "StreamReport",
    "StreamTrack",
    "check_url",
    "default_items",
    "served_items",
    "stream",
    "telemetry",
    "track_from_scenario",
    "track_from_trajectory",
    "waypoint_times",
]

G = 9.80665  #: standard gravity [m/s²]
MAX_TILT_RAD = math.radians(35.0)  #: roll and pitch are clipped to this [rad]
MOVING_M_S = 0.2  #: below this horizontal speed the heading is held [m/s]
#: windows of the central differences: velocity from positions, acceleration from velocities
#: (the tilt: a corner passed at speed is a turn of this length, not a jump) [s]
VELOCITY_S, ACCEL_S = 0.2, 0.5
UINT16_MAX, INT16_MAX = 65535, 32767
MAV_TYPE_QUADROTOR = 2
MAV_STATE_STANDBY, MAV_STATE_ACTIVE = 3, 4
#: base_mode: custom mode enabled | auto | guided | stabilize; + safety armed while flying
BASE_MODE, SAFETY_ARMED = 0x01 | 0x04 | 0x08 | 0x10, 0x80
#: custom_mode of the AUTO/mission flight mode per firmware (ArduCopter AUTO = 3; PX4
#: main mode AUTO = 4, sub mode MISSION = 4)
CUSTOM_MODE_AUTO = {"ardupilot": 3, "px4": (4 << 16) | (4 << 24)}
MISSION_STATE_ACTIVE, MISSION_STATE_COMPLETE = 3, 5
MAV_MISSION_ACCEPTED, MAV_MISSION_DENIED, MAV_MISSION_INVALID_SEQUENCE = 0, 14, 13
MAV_RESULT_ACCEPTED, MAV_RESULT_UNSUPPORTED = 0, 3
MAV_CMD_REQUEST_MESSAGE, MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES = 512, 520
MSG_AUTOPILOT_VERSION = 148
#: MAV_PROTOCOL_CAPABILITY_MISSION_INT | MAV_PROTOCOL_CAPABILITY_MAVLINK2
CAPABILITIES = (1 << 2) | (1 << 13)
#: MAV_SYS_STATUS_SENSOR 3D gyro | accel | mag | abs pressure | GPS | motor outputs | battery
SENSORS = 0x1 | 0x2 | 0x4 | 0x8 | 0x20 | 0x8000 | 0x2000000
_URL = re.compile(r"^(udpout|udpin|udp|udpbcast|tcp|tcpin):([^:\s]+):(\d+)$")


class MavlinkURLError(UserInputError):
    """A ``--mavlink`` URL that is not ``udpout|udpin|udp|udpbcast|tcp|tcpin:HOST:PORT``."""


def check_url(url: str) -> str:
    """``url`` stripped when it is a pymavlink network URL (``udpout:127.0.0.1:14550``), else
    `MavlinkURLError` naming the form (pymavlink would take any other string for a file); and
    pymavlink importable, else `eaoa.extras.MissingExtraError` naming the ``flight`` extra. A
    command calls it before it flies, so that nothing runs for a stream that cannot start."""
    text = str(url).strip()
    m = _URL.match(text)
    if m is None or not 0 < int(m.group(3)) < 65536:
        raise MavlinkURLError(
            f"--mavlink {url!r}: expected udpout|udpin|udp|udpbcast|tcp|tcpin:HOST:PORT "
            "(port 1-65535), e.g. udpout:127.0.0.1:14550"
        )
    require("pymavlink.mavutil", "flight", "--mavlink (a live MAVLink stream)")
    return text


@dataclass(frozen=True)
class StreamTrack:
    """What `stream` plays, as plain arrays (no planner types).

    Parameters
    ----------
    t_s : ndarray, shape (N,)
        Sample times, non-decreasing (repeated times keep their first sample). ``time_boot_ms``
        of every message counts from ``t_s[0]``. [s]
    xyz : ndarray, shape (N, 3)
        Local frame of the scenario: x east, y north, z up: the height above home, or with
        ``ground_m`` the height above the ground below (SPEC §1, as the planner's z over a
        DTM). [m]
    origin_lat, origin_lon : float
        The projection centre of the scenario (``scenario.projection_origin``), where local
        (0, 0) is. [deg]
    home_alt_m : float
        Altitude of home above mean sea level (``scenario.home.alt``). [m]
    home_xy : (float, float)
        Home in the local frame (``scenario.home_xy``). [m]
    waypoint_t_s : ndarray, shape (K,)
        Time each mission waypoint is reached, non-decreasing (``t_s[idx]`` from sample
        indices; `waypoint_times` from positions). [s]
    energy_kj : ndarray, shape (N,), optional
        Energy used since lift-off at each sample. [kJ]
    battery_kj : float, optional
        Battery capacity (usable energy). Without it or ``energy_kj`` the battery is unknown
        (remaining −1). [kJ]
    battery_v : float, optional
        Nominal battery voltage, reported as is; the current is the power over it. [V]
    ground_m : ndarray, shape (N,), optional
        Height of the ground below each sample above the ground at home (over a DTM,
        ``scenario.terrain.height(x, y)``); the height above home is ``z + ground_m``. [m]
    items : sequence of `eaoa.export.mavlink.MissionItem`, optional
        The mission served to a ground station; its k-th NAV_WAYPOINT is waypoint k (so there
        must be K of them). Default: `default_items`.
    firmware : str
        ``px4`` (default) or ``ardupilot``: the autopilot the heartbeat names and ArduPilot's
        home at mission item 0.
    """

    t_s: np.ndarray
    xyz: np.ndarray
    origin_lat: float
    origin_lon: float
    home_alt_m: float = 0.0
    home_xy: tuple[float, float] = (0.0, 0.0)
    waypoint_t_s: np.ndarray = field(default_factory=lambda: np.zeros(0))
    energy_kj: np.ndarray | None = None
    battery_kj: float | None = None
    battery_v: float | None = None
    ground_m: np.ndarray | None = None
    items: Sequence[MissionItem] | None = None
    firmware: str = "px4"

    def __post_init__(self) -> None:
        t = np.asarray(self.t_s, dtype=float).reshape(-1)
        xyz = np.asarray(self.xyz, dtype=float)
        if xyz.ndim != 2 or xyz.shape != (len(t), 3) or len(t) == 0:
            raise ValueError(f"xyz must be (N, 3) with N = len(t_s) >= 1, got {xyz.shape} "
                             f"for {len(t)} times")
        if not (np.isfinite(t).all() and np.isfinite(xyz).all()):
            raise ValueError("t_s and xyz must be finite")
        if (np.diff(t) < 0).any():
            raise ValueError("t_s must be non-decreasing")
        wp = np.asarray(self.waypoint_t_s, dtype=float).reshape(-1)
        if not np.isfinite(wp).all() or (np.diff(wp) < 0).any():
            raise ValueError("waypoint_t_s must be finite and non-decreasing")
        for name in ("energy_kj", "ground_m"):
            a = getattr(self, name)
            if a is not None:
                a = np.asarray(a, dtype=float).reshape(-1)
                if len(a) != len(t) or not np.isfinite(a).all():
                    raise ValueError(f"{name} must be finite, one value per sample ({len(t)})")
                object.__setattr__(self, name, a)
        for name in ("battery_kj", "battery_v"):
            v = getattr(self, name)
            if v is not None and not (math.isfinite(float(v)) and float(v) > 0):
                raise ValueError(f"{name} must be > 0, got {v!r}")
        object.__setattr__(self, "firmware", check_firmware(self.firmware))
        object.__setattr__(self, "t_s", t)
        object.__setattr__(self, "xyz", xyz)
        object.__setattr__(self, "waypoint_t_s", wp)
        if self.items is not None:
            n_wp = sum(1 for it in self.items if it.command == MAV_CMD_NAV_WAYPOINT)
            if n_wp != len(wp):
                raise ValueError(f"items hold {n_wp} NAV_WAYPOINT items for {len(wp)} waypoint "
                                 "times")
            object.__setattr__(self, "items", tuple(self.items))

    @property
    def projection(self) -> LocalProjection:
        return LocalProjection(float(self.origin_lat), float(self.origin_lon))

    def height_above_home(self) -> np.ndarray:
        """Height of every sample above home, (N,). [m]"""
        z = self.xyz[:, 2]
        return z if self.ground_m is None else z + self.ground_m


def track_from_scenario(scenario, t_s, xyz, waypoint_t_s, **kwargs) -> StreamTrack:
    """A `StreamTrack` with the geographic reference of ``scenario`` (its projection origin,
    home and DTM); ``kwargs`` are the other `StreamTrack` fields. A scenario without ``origin``
    raises `UserInputError` (there is no latitude to send)."""
    origin, home = scenario.projection_origin, scenario.home
    if origin is None or home is None:
        raise UserInputError(f"scenario '{scenario.name}' has no origin: add origin: "
                             "{lat, lon, alt} to stream it as MAVLink")
    xyz = np.asarray(xyz, dtype=float)
    if not scenario.ground.flat and "ground_m" not in kwargs and xyz.ndim == 2:
        kwargs["ground_m"] = scenario.ground.height(xyz[:, 0], xyz[:, 1])
    return StreamTrack(t_s=t_s, xyz=xyz, origin_lat=float(origin.lat),
                       origin_lon=float(origin.lon), home_alt_m=float(home.alt),
                       home_xy=tuple(float(v) for v in scenario.home_xy),
                       waypoint_t_s=waypoint_t_s, **kwargs)


def track_from_trajectory(scenario, trajectory, *, dt: float = 0.1, **kwargs) -> StreamTrack:
    """A `StreamTrack` of a flight-model trajectory (`eaoa.flight.trajectory.Trajectory`, SPEC
    §13; e.g. ``planned_flight(scenario, outcome).trajectory``): its samples every ``dt`` [s]
    (positions relative to home moved to the scenario's frame; z the height above home), the
    energy integrated from their power, the battery capacity of its vehicle (the whole pack, as
    an autopilot reports it) and the times its NAV_WAYPOINT vertices are reached. ``kwargs``:
    the other `StreamTrack` fields (``items``: `eaoa.export.mavlink.mission_items` of the same
    flown mission, one NAV_WAYPOINT per waypoint vertex)."""
    s = trajectory.samples(dt)
    hx, hy = (float(v) for v in scenario.home_xy)
    xyz = np.column_stack([s["x"] + hx, s["y"] + hy, s["z"]])
    t = s["t"]
    order = np.argsort(t, kind="stable")
    t, xyz, power = t[order], xyz[order], s["power"][order]
    energy = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(t))])
    vertex_t = np.concatenate([trajectory.t_start[:1],
                               trajectory.t_start + trajectory.t_move])
    waypoint_t = vertex_t[np.asarray(trajectory.route.waypoint, dtype=bool)]
    kwargs.setdefault("energy_kj", energy / 1000.0)
    kwargs.setdefault("battery_kj", float(trajectory.vehicle.battery_capacity) * 3.6)
    kwargs.setdefault("ground_m", np.zeros(len(t)))  # z is already the height above home
    return track_from_scenario(scenario, t, xyz, np.maximum.accumulate(waypoint_t), **kwargs)


def waypoint_times(t_s, xyz, waypoints, *, tol_m: float = 1.0) -> np.ndarray:
    """The time each of ``waypoints`` (K, 2 or 3) [m] is reached along a flown track (``t_s``
    (N,) [s], ``xyz`` (N, 3) [m]), in order: the first sample within ``tol_m`` [m] of it after
    the previous waypoint's, else (a waypoint the flight left out, a detour around it) the
    sample closest to it after the previous one. Non-decreasing, shape (K,). [s]"""
    t = np.asarray(t_s, dtype=float).reshape(-1)
    p = np.asarray(xyz, dtype=float)
    w = np.asarray(waypoints, dtype=float)
    d = min(p.shape[1], w.shape[1]) if w.ndim == 2 and p.ndim == 2 else 0
    if d < 2 or len(p) != len(t) or len(t) == 0:
        raise ValueError(f"waypoints (K, 2 or 3) and xyz (N, 3) with N = len(t_s) >= 1, got "
                         f"{w.shape} and {p.shape}")
    out = np.empty(len(w))
    at = 0
    for k in range(len(w)):  # a pointer walk: each search starts where the last one ended
        hit, size = None, 256
        while hit is None and at < len(t):
            gap = np.linalg.norm(p[at:at + size, :d] - w[k, :d], axis=1)
            near = np.flatnonzero(gap <= tol_m)
            if len(near):
                hit = at + int(near[0])
            elif at + size >= len(t):
                break
            else:
                size *= 4
        if hit is None:
            hit = at + int(np.argmin(np.linalg.norm(p[at:, :d] - w[k, :d], axis=1)))
        out[k], at = t[hit], hit
    return out


def _unique_times(track: StreamTrack) -> tuple[np.ndarray, np.ndarray]:
    keep = np.concatenate([[True], np.diff(track.t_s) > 0])
    return track.t_s[keep], keep


def default_items(track: StreamTrack) -> list[MissionItem]:
    """Take-off at home, one NAV_WAYPOINT at the track's position at each waypoint time, and a
    landing at home when the track ends within 0.5 m of it (else nothing after). Relative
    altitudes (MAV_FRAME_GLOBAL_RELATIVE_ALT)."""
    t, keep = _unique_times(track)
    xyz, alt = track.xyz[keep], track.height_above_home()[keep]
    wt = track.waypoint_t_s
    x, y = (np.interp(wt, t, xyz[:, i]) for i in (0, 1))
    a = np.interp(wt, t, alt)
    lon, lat = track.projection.to_lonlat(x, y)
    hlon, hlat = track.projection.to_lonlat(*track.home_xy)

    def nav(cmd, la, lo, h) -> MissionItem:
        return MissionItem(cmd, MAV_FRAME_GLOBAL_RELATIVE_ALT, (0.0, 0.0, 0.0, 0.0),
                           float(la), float(lo), float(h), positional=True)

    items = [nav(MAV_CMD_NAV_TAKEOFF, hlat, hlon, a[0] if len(a) else 0.0)]
    items += [nav(MAV_CMD_NAV_WAYPOINT, la, lo, h)
              for la, lo, h in zip(np.atleast_1d(lat), np.atleast_1d(lon), a, strict=True)]
    if math.dist(track.xyz[-1, :2], track.home_xy) <= 0.5:
        items.append(nav(MAV_CMD_NAV_LAND, hlat, hlon, 0.0))
    return items


def served_items(track: StreamTrack) -> tuple[list[MissionItem], np.ndarray]:
    """The items a ground station reads (ArduPilot: home first), and the sequence number of
    every waypoint's NAV_WAYPOINT among them, shape (K,)."""
    items = list(track.items) if track.items is not None else default_items(track)
    if track.firmware == "ardupilot":
        hlon, hlat = track.projection.to_lonlat(*track.home_xy)
        home = MissionItem(MAV_CMD_NAV_WAYPOINT, MAV_FRAME_GLOBAL, (0.0, 0.0, 0.0, 0.0),
                           float(hlat), float(hlon), float(track.home_alt_m), positional=True)
        items = [home, *items]
    first = 1 if track.firmware == "ardupilot" else 0
    seqs = np.array([k for k, it in enumerate(items)
                     if it.command == MAV_CMD_NAV_WAYPOINT and k >= first], dtype=int)
    return items, seqs


def _central(f: Callable[[np.ndarray], np.ndarray], at_t: np.ndarray, span: float, lo: float,
             hi: float) -> np.ndarray:
    """d f / dt at ``at_t``: (f(t + span/2) − f(t − span/2)) / span, the window clipped to
    [lo, hi] (zero where it is empty)."""
    a, b = np.maximum(at_t - span / 2, lo), np.minimum(at_t + span / 2, hi)
    width = (b - a)[:, None]
    diff = f(b) - f(a)
    return np.divide(diff, width, out=np.zeros_like(diff), where=width > 0)


def telemetry(track: StreamTrack, rate_hz: float = 10.0) -> dict[str, np.ndarray]:
    """Every tick's telemetry, vectorised: ticks every ``1 / rate_hz`` s of the track from its
    first to its last time (the last included).

    Returns arrays (M,): ``t`` [s], ``time_boot_ms``, ``lat``, ``lon`` [degE7], ``alt`` (AMSL),
    ``relative_alt`` [mm], ``vx``, ``vy``, ``vz`` (north, east, down) [cm/s], ``hdg`` [cdeg],
    ``roll``, ``pitch``, ``yaw`` [rad] and their rates [rad/s], ``battery`` [%] (−1 unknown),
    ``current`` [cA] (−1 unknown), ``energy_hj`` the energy used [hJ] (only with
    ``energy_kj``), ``seq`` (the mission item flown to), ``reached`` (the waypoints reached
    since the tick before, a count), ``reached_total`` and ``x``, ``y``, ``z`` [m].
    """
    if not (math.isfinite(float(rate_hz)) and float(rate_hz) > 0):
        raise ValueError(f"rate_hz must be > 0, got {rate_hz!r}")
    t, keep = _unique_times(track)
    xyz, h = track.xyz[keep], track.height_above_home()[keep]
    n_tick = math.floor((t[-1] - t[0]) * rate_hz + 1e-9) + 1
    tt = t[0] + np.arange(n_tick) / float(rate_hz)
    if tt[-1] < t[-1]:
        tt = np.append(tt, t[-1])
    p = np.column_stack([np.interp(tt, t, xyz[:, i]) for i in range(3)])
    hh = np.interp(tt, t, h)
    enu = np.column_stack([xyz[:, :2], h])

    def velocity(at_t: np.ndarray) -> np.ndarray:  # central difference over VELOCITY_S
        return _central(lambda q: np.column_stack([np.interp(q, t, enu[:, i]) for i in range(3)]),
                        at_t, VELOCITY_S, t[0], t[-1])

    vt = velocity(tt)
    at = _central(velocity, tt, ACCEL_S, t[0], t[-1])[:, :2]
    # heading [rad, clockwise from north], held while hovering
    vh = np.hypot(vt[:, 0], vt[:, 1])
    moving = vh > MOVING_M_S
    psi = np.arctan2(vt[:, 0], vt[:, 1])  # atan2(east, north)
    idx = np.maximum.accumulate(np.where(moving, np.arange(len(tt)), -1))
    first = int(np.flatnonzero(moving)[0]) if moving.any() else 0
    idx[idx < 0] = first
    psi = psi[idx] if moving.any() else np.zeros(len(tt))
    psi = np.mod(psi, 2 * np.pi)
    a_fwd = at[:, 1] * np.cos(psi) + at[:, 0] * np.sin(psi)  # north·cos + east·sin
    a_right = -at[:, 1] * np.sin(psi) + at[:, 0] * np.cos(psi)
    pitch = np.clip(-np.arctan2(a_fwd, G), -MAX_TILT_RAD, MAX_TILT_RAD)
    roll = np.clip(np.arctan2(a_right, G), -MAX_TILT_RAD, MAX_TILT_RAD)
    wrap = np.unwrap(psi)
    grad = (lambda a: np.gradient(a, tt)) if len(tt) > 1 else (lambda a: np.zeros_like(a))
    lon, lat = track.projection.to_lonlat(p[:, 0], p[:, 1])
    boot_ms = np.round((tt - t[0]) * 1000.0).astype(np.int64)
    # battery
    battery = np.full(len(tt), -1, dtype=int)
    current = np.full(len(tt), -1, dtype=int)
    if track.energy_kj is not None:
        e = np.interp(tt, t, track.energy_kj[keep])
        energy_hj = np.round(e * 10.0).astype(np.int64)  # [hJ]
        if track.battery_kj is not None:
            battery = np.clip(np.round(100.0 * (1.0 - e / float(track.battery_kj))), 0, 100)
            battery = battery.astype(int)
        if track.battery_v is not None and len(tt) > 1:
            power_w = np.maximum(grad(e) * 1000.0, 0.0)
            current = np.round(power_w / float(track.battery_v) * 100.0).astype(int)
            current = np.minimum(current, 32767)
    # mission progress: the waypoint flown to = the first not reached yet (clipped to the last)
    _, seqs = served_items(track)
    reached = np.searchsorted(track.waypoint_t_s, tt, side="right")  # waypoints reached by tt
    if len(seqs):
        seq = seqs[np.minimum(reached, len(seqs) - 1)]
    else:
        seq = np.zeros(len(tt), dtype=int)
    extra = {} if track.energy_kj is None else {"energy_hj": energy_hj}
    return {
        **extra,
        "t": tt,
        "time_boot_ms": boot_ms,
        "x": p[:, 0], "y": p[:, 1], "z": p[:, 2],
        "lat": np.round(np.atleast_1d(lat) * 1e7).astype(np.int64),
        "lon": np.round(np.atleast_1d(lon) * 1e7).astype(np.int64),
        "alt": np.round((float(track.home_alt_m) + hh) * 1000.0).astype(np.int64),
        "relative_alt": np.round(hh * 1000.0).astype(np.int64),
        "vx": np.round(vt[:, 1] * 100.0).astype(int),
        "vy": np.round(vt[:, 0] * 100.0).astype(int),
        "vz": np.round(-vt[:, 2] * 100.0).astype(int),
        "hdg": np.mod(np.round(np.degrees(psi) * 100.0), 36000).astype(int),
        "roll": roll, "pitch": pitch, "yaw": np.where(psi > np.pi, psi - 2 * np.pi, psi),
        "rollspeed": grad(roll), "pitchspeed": grad(pitch), "yawspeed": grad(wrap),
        "battery": battery,
        "current": current,
        "seq": seq.astype(int),
        "reached": np.diff(np.concatenate([[0], reached])).astype(int),
        "reached_total": reached.astype(int),
    }


@dataclass
class StreamReport:
    """What `stream` did: ticks sent, heartbeats, mission items served, wall time [s]."""

    ticks: int = 0
    heartbeats: int = 0
    items_served: int = 0
    mission_lists: int = 0
    wall_s: float = 0.0


def _connect(url: str, sysid: int, compid: int):
    from pymavlink import mavutil
    from pymavlink.dialects.v20 import ardupilotmega as mavlink2

    try:
        conn = mavutil.mavlink_connection(url, source_system=sysid, source_component=compid)
    except OSError as err:  # an unknown host, a port in use, nobody on a TCP port
        raise MavlinkURLError(f"--mavlink {url!r}: cannot open it: {err}") from None
    # a MAVLink 2 encoder of our own, not pymavlink's process-wide dialect switch
    conn.mav = mavlink2.MAVLink(conn, srcSystem=sysid, srcComponent=compid)
    conn.WIRE_PROTOCOL_VERSION = "2.0"
    conn.first_byte = False
    return conn


class _Vehicle:
    """The sending side: one connection, the served mission, the state of the last tick."""

    def __init__(self, conn, track: StreamTrack, tel: dict[str, np.ndarray],
                 report: StreamReport) -> None:
        self.conn, self.mav, self.track, self.tel, self.report = conn, conn.mav, track, tel, report
        self.items, self.wp_seqs = served_items(track)
        self.i = 0
        self.armed = True
        hlon, hlat = track.projection.to_lonlat(*track.home_xy)
        self.home = (round(float(hlat) * 1e7), round(float(hlon) * 1e7),
                     round(float(track.home_alt_m) * 1000.0))

    # --- what the vehicle says -------------------------------------------------------------
    def heartbeat(self) -> None:
        fw = self.track.firmware
        self.mav.heartbeat_send(
            MAV_TYPE_QUADROTOR, MAV_AUTOPILOT[fw], BASE_MODE | (SAFETY_ARMED if self.armed else 0),
            CUSTOM_MODE_AUTO[fw], MAV_STATE_ACTIVE if self.armed else MAV_STATE_STANDBY)
        tel, i = self.tel, self.i
        lat, lon, alt = self.home
        self.mav.home_position_send(lat, lon, alt, float(self.track.home_xy[1]),
                                    float(self.track.home_xy[0]), 0.0, [1.0, 0.0, 0.0, 0.0],
                                    0.0, 0.0, 0.0)
        vel = int(min(math.hypot(tel["vx"][i], tel["vy"][i]), UINT16_MAX - 1))
        self.mav.gps_raw_int_send(int(tel["time_boot_ms"][i]) * 1000, 3, int(tel["lat"][i]),
                                  int(tel["lon"][i]), int(tel["alt"][i]), 80, 120, vel,
                                  int(tel["hdg"][i]), 12)
        volt = UINT16_MAX if self.track.battery_v is None else int(self.track.battery_v * 1000)
        used = -1 if "energy_hj" not in tel else int(min(tel["energy_hj"][i], 2**31 - 1))
        self.mav.battery_status_send(0, 1, 0, INT16_MAX, [volt] + [UINT16_MAX] * 9,
                                     int(tel["current"][i]), -1, used, int(tel["battery"][i]))
        self.report.heartbeats += 1

    def tick(self, i: int) -> None:
        self.i = i
        tel, mav = self.tel, self.mav
        ms = int(tel["time_boot_ms"][i])
        mav.global_position_int_send(ms, int(tel["lat"][i]), int(tel["lon"][i]),
                                     int(tel["alt"][i]), int(tel["relative_alt"][i]),
                                     int(tel["vx"][i]), int(tel["vy"][i]), int(tel["vz"][i]),
                                     int(tel["hdg"][i]))
        mav.attitude_send(ms, *(float(tel[k][i]) for k in
                                ("roll", "pitch", "yaw", "rollspeed", "pitchspeed", "yawspeed")))
        done = int(tel["reached_total"][i]) >= len(self.wp_seqs)
        for k in range(int(tel["reached_total"][i]) - int(tel["reached"][i]),
                       int(tel["reached_total"][i])):
            if k < len(self.wp_seqs):
                mav.mission_item_reached_send(int(self.wp_seqs[k]))
        mav.mission_current_send(int(tel["seq"][i]), len(self.items),
                                 MISSION_STATE_COMPLETE if done else MISSION_STATE_ACTIVE)
        volt = UINT16_MAX if self.track.battery_v is None else int(self.track.battery_v * 1000)
        mav.sys_status_send(SENSORS, SENSORS, SENSORS, 200, volt, int(tel["current"][i]),
                            int(tel["battery"][i]), 0, 0, 0, 0, 0, 0)
        self.report.ticks += 1

    # --- what the vehicle answers ----------------------------------------------------------
    def answer(self, msg) -> None:
        kind = msg.get_type()
        src, comp = msg.get_srcSystem(), msg.get_srcComponent()
        mission_type = int(getattr(msg, "mission_type", 0) or 0)
        if kind == "MISSION_REQUEST_LIST":
            self.mav.mission_count_send(src, comp, len(self.items) if mission_type == 0 else 0,
                                        mission_type)
            self.report.mission_lists += 1
        elif kind in ("MISSION_REQUEST_INT", "MISSION_REQUEST"):
            self._item(msg, src, comp, mission_type, integer=kind == "MISSION_REQUEST_INT")
        elif kind in ("MISSION_COUNT", "MISSION_CLEAR_ALL", "MISSION_ITEM_INT", "MISSION_ITEM"):
            self.mav.mission_ack_send(src, comp, MAV_MISSION_DENIED, mission_type)
        elif kind in ("COMMAND_LONG", "COMMAND_INT"):
            cmd = int(msg.command)
            asks_version = cmd == MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES or (
                cmd == MAV_CMD_REQUEST_MESSAGE and int(msg.param1) == MSG_AUTOPILOT_VERSION)
            if asks_version:
                self.mav.autopilot_version_send(CAPABILITIES, 0, 0, 0, 0, [0] * 8, [0] * 8,
                                                [0] * 8, 0, 0, 0)
            self.mav.command_ack_send(cmd, MAV_RESULT_ACCEPTED if asks_version
                                      else MAV_RESULT_UNSUPPORTED, 0, 0, src, comp)

    def _item(self, msg, src: int, comp: int, mission_type: int, *, integer: bool) -> None:
        seq = int(msg.seq)
        if mission_type != 0 or not 0 <= seq < len(self.items):
            self.mav.mission_ack_send(src, comp, MAV_MISSION_INVALID_SEQUENCE, mission_type)
            return
        it = self.items[seq]
        current = int(seq == int(self.tel["seq"][self.i]))
        if it.positional:
            xyz = (it.lat, it.lon, it.alt)
        else:
            xyz = it.p5_p7 if it.p5_p7 is not None else (0.0, 0.0, 0.0)
        if integer:
            x, y = ((round(v * 1e7) for v in xyz[:2]) if it.positional
                    else (int(xyz[0]), int(xyz[1])))
            self.mav.mission_item_int_send(src, comp, seq, it.frame, it.command, current, 1,
                                           *map(float, it.params), x, y, float(xyz[2]), 0)
        else:
            self.mav.mission_item_send(src, comp, seq, it.frame, it.command, current, 1,
                                       *map(float, it.params), *map(float, xyz), 0)
        self.report.items_served += 1

    def serve(self) -> None:
        while (msg := self.conn.recv_msg()) is not None:
            if msg.get_type() != "BAD_DATA":
                self.answer(msg)


def stream(
    track: StreamTrack,
    url: str,
    *,
    speed: float = 1.0,
    rate_hz: float = 10.0,
    hold_s: float = 0.0,
    sysid: int = 1,
    compid: int = 1,
    clock: Callable[[], float] = time.monotonic,
    stop: Callable[[], bool] | None = None,
) -> StreamReport:
    """Stream ``track`` as a simulated MAVLink 2 vehicle to ``url`` and return when it has
    landed (plus ``hold_s``).

    Parameters
    ----------
    track : StreamTrack
        The flown track (see `track_from_scenario` to build one from a scenario).
    url : str
        A pymavlink network URL: ``udpout:HOST:PORT`` to send to a ground station listening
        there (QGroundControl and MAVProxy listen on UDP 14550), ``tcp:HOST:PORT``, ...
        (`check_url`; `MavlinkURLError` otherwise).
    speed : float
        Playback speed: 1 = real time, 10 = ten times faster; ``math.inf`` as fast as possible.
    rate_hz : float
        Telemetry ticks per second of the track (GLOBAL_POSITION_INT, ATTITUDE,
        MISSION_CURRENT, SYS_STATUS). [Hz]
    hold_s : float
        Wall time to stay on the link after the track's end, landed and disarmed, with
        heartbeats and answers to mission downloads. [s]
    sysid, compid : int
        The vehicle's MAVLink system and component ids.
    clock : callable
        The wall clock [s] (a test may pass its own).
    stop : callable, optional
        Asked between sends; True ends the stream there (e.g. ``threading.Event().is_set``).

    Returns
    -------
    StreamReport
    """
    url = check_url(url)
    if not (float(speed) > 0 and not math.isnan(float(speed))):
        raise ValueError(f"speed must be > 0, got {speed!r}")
    if not (math.isfinite(float(hold_s)) and float(hold_s) >= 0):
        raise ValueError(f"hold_s must be >= 0, got {hold_s!r}")
    for name, ident in (("sysid", sysid), ("compid", compid)):
        if not (int(ident) == ident and 1 <= int(ident) <= 255):
            raise ValueError(f"{name} must be a MAVLink id in 1-255, got {ident!r}")
    tel = telemetry(track, rate_hz)
    report = StreamReport()
    conn = _connect(url, int(sysid), int(compid))
    try:
        v = _Vehicle(conn, track, tel, report)
        t, n = tel["t"], len(tel["t"])
        start = clock()
        next_beat_wall, next_beat_sim = start, t[0]

        def stopped() -> bool:
            return stop is not None and bool(stop())

        def wait_until(due: float) -> None:
            nonlocal next_beat_wall
            while not stopped():
                v.serve()
                now = clock()
                if now >= next_beat_wall:
                    v.heartbeat()
                    next_beat_wall = now + 1.0
                if now >= due:
                    return
                conn.select(min(due - now, next_beat_wall - now, 0.05))

        for i in range(n):
            if stopped():
                break
            due = start + (t[i] - t[0]) / float(speed) if math.isfinite(speed) else -math.inf
            wait_until(due)
            v.tick(i)
            if t[i] >= next_beat_sim or i == n - 1:
                if i == n - 1:
                    v.armed = False  # touch-down
                v.heartbeat()
                next_beat_wall, next_beat_sim = clock() + 1.0, t[i] + 1.0
        wait_until(clock() + float(hold_s))
        report.wall_s = clock() - start
    finally:
        conn.close()
    return report
