"""Missions in: QGC WPL 110 files (also with Mission Planner's comma decimals), QGC ``.plan``
files, or a planned path (SPEC §13).

Every source becomes a `Mission`: a home position and a tuple of `MissionItem` whose
positions are local east/north/up metres from home (``z`` above home). Items honoured:

=====  =================  =======================================================
code   name               meaning here
=====  =================  =======================================================
16     NAV_WAYPOINT       fly to (x, y, z); p1 hold [s]; p2 acceptance radius [m]
19     NAV_LOITER_TIME    fly to (x, y, z) and hold p1 [s]
20     NAV_RTL            climb to the RTL altitude, fly home, land
21     NAV_LAND           fly to (x, y) (if given) and land
22     NAV_TAKEOFF        climb vertically to z
178    DO_CHANGE_SPEED    p2 speed [m/s] for the legs that follow
=====  =================  =======================================================

Any other item is reported in `Mission.warnings` and skipped.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path as FsPath

import numpy as np

from eaoa.errors import UserInputError

__all__ = [
    "DO_CHANGE_SPEED",
    "NAV_LAND",
    "NAV_LOITER_TIME",
    "NAV_RTL",
    "NAV_TAKEOFF",
    "NAV_WAYPOINT",
    "Mission",
    "MissionItem",
    "lonlat_to_local",
    "mission_from_path",
    "read_mission",
]

NAV_WAYPOINT = 16
NAV_LOITER_TIME = 19
NAV_RTL = 20
NAV_LAND = 21
NAV_TAKEOFF = 22
DO_CHANGE_SPEED = 178
KNOWN = {NAV_WAYPOINT: "NAV_WAYPOINT", NAV_LOITER_TIME: "NAV_LOITER_TIME", NAV_RTL: "NAV_RTL",
         NAV_LAND: "NAV_LAND", NAV_TAKEOFF: "NAV_TAKEOFF", DO_CHANGE_SPEED: "DO_CHANGE_SPEED"}
_NAV = {NAV_WAYPOINT, NAV_LOITER_TIME}
_EARTH_R = 6_371_008.8  #: mean Earth radius [m]


@dataclass(frozen=True)
class MissionItem:
    """One mission item; x, y, z [m] east/north/up of home (NaN where the item has no position)."""

    seq: int
    command: int
    p1: float = 0.0
    p2: float = 0.0
    x: float = math.nan
    y: float = math.nan
    z: float = math.nan


@dataclass(frozen=True)
class Mission:
    """A mission: home (lat/lon [deg], NaN for a local path) and its items in flight order."""

    items: tuple[MissionItem, ...]
    home_lat: float = math.nan
    home_lon: float = math.nan
    warnings: tuple[str, ...] = ()
    source: str = ""

    @property
    def waypoints(self) -> tuple[MissionItem, ...]:
        return tuple(i for i in self.items if i.command in _NAV)


def lonlat_to_local(lat, lon, lat0: float, lon0: float) -> tuple[np.ndarray, np.ndarray]:
    """East/north metres of (lat, lon) [deg] from (lat0, lon0): local tangent plane."""
    lat = np.asarray(lat, dtype=float)
    lon = np.asarray(lon, dtype=float)
    x = np.radians(lon - lon0) * _EARTH_R * math.cos(math.radians(lat0))
    y = np.radians(lat - lat0) * _EARTH_R
    return x, y


@dataclass(frozen=True)
class _Raw:
    seq: int
    frame: int
    command: int
    params: tuple[float, float, float, float]
    lat: float
    lon: float
    alt: float


def _num(text: str, where: str) -> float:
    try:
        return float(text.replace(",", "."))
    except ValueError:
        raise UserInputError(f"{where}: {text!r} is not a number") from None


def _parse_wpl(text: str, where: str) -> tuple[list[_Raw], _Raw | None]:
    lines = [ln for ln in text.splitlines() if ln.strip()]
    if not lines or not lines[0].startswith("QGC WPL"):
        raise UserInputError(f"{where}: not a QGC WPL mission (first line must be 'QGC WPL 110')")
    rows: list[_Raw] = []
    home = None
    for n, ln in enumerate(lines[1:], start=2):
        f = ln.split("\t") if "\t" in ln else ln.split()
        if len(f) < 12:
            raise UserInputError(f"{where}:{n}: a WPL item has 12 tab-separated fields, got {len(f)}")
        w = f"{where}:{n}"
        try:
            seq, current, frame, cmd = int(f[0]), int(f[1]), int(f[2]), int(f[3])
        except ValueError:
            raise UserInputError(f"{w}: index, current, frame and command must be integers") from None
        p = tuple(_num(v, w) for v in f[4:8])
        lat, lon, alt = (_num(v, w) for v in f[8:11])
        raw = _Raw(seq, frame, cmd, p, lat, lon, alt)  # type: ignore[arg-type]
        if seq == 0 and (current == 1 or cmd == NAV_WAYPOINT) and home is None and not rows:
            home = raw  # Mission Planner writes home as item 0
            continue
        rows.append(raw)
    return rows, home


def _parse_plan(text: str, where: str) -> tuple[list[_Raw], _Raw | None]:
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as exc:
        raise UserInputError(f"{where}: not valid JSON ({exc.msg}, line {exc.lineno})") from None
    mission = doc.get("mission") if isinstance(doc, dict) else None
    if not isinstance(mission, dict) or not isinstance(mission.get("items"), list):
        raise UserInputError(f"{where}: a QGC .plan needs mission.items")
    rows: list[_Raw] = []

    def add(item: dict) -> None:
        params = list(item.get("params") or []) + [0.0] * 7
        vals = [0.0 if v is None else float(v) for v in params[:7]]
        rows.append(_Raw(int(item.get("doJumpId", len(rows) + 1)), int(item.get("frame", 3)),
                         int(item.get("command", 0)), tuple(vals[:4]),  # type: ignore[arg-type]
                         vals[4], vals[5], vals[6]))

    for item in mission["items"]:
        if not isinstance(item, dict):
            continue
        if item.get("type") == "ComplexItem":
            inner = (item.get("TransectStyleComplexItem") or {}).get("Items") or []
            for sub in inner:
                if isinstance(sub, dict) and sub.get("type") == "SimpleItem":
                    add(sub)
        else:
            add(item)
    home = None
    hp = mission.get("plannedHomePosition")
    if isinstance(hp, list) and len(hp) >= 2:
        home = _Raw(0, 0, NAV_WAYPOINT, (0.0, 0.0, 0.0, 0.0), float(hp[0]), float(hp[1]),
                    float(hp[2]) if len(hp) > 2 and hp[2] is not None else 0.0)
    return rows, home


def _to_mission(rows: list[_Raw], home: _Raw | None, where: str) -> Mission:
    warnings: list[str] = []
    if home is None or (home.lat == 0 and home.lon == 0):
        cand = [r for r in rows if r.command in (*_NAV, NAV_TAKEOFF) and (r.lat or r.lon)]
        if not cand:
            raise UserInputError(f"{where}: the mission has no waypoints")
        home = cand[0]
        warnings.append(f"no home position: home taken at item {home.seq}")
    lat0, lon0, alt0 = home.lat, home.lon, home.alt
    items: list[MissionItem] = []
    for r in rows:
        if r.command not in KNOWN:
            warnings.append(f"item {r.seq}: command {r.command} is not modelled, skipped")
            continue
        x = y = z = math.nan
        if r.lat or r.lon:
            xs, ys = lonlat_to_local(r.lat, r.lon, lat0, lon0)
            x, y = float(xs), float(ys)
        if r.command in (*_NAV, NAV_TAKEOFF, NAV_LAND):
            if r.frame in (0, 5):  # global (MSL) altitude
                z = r.alt - alt0
            else:
                if r.frame not in (3, 6):
                    warnings.append(f"item {r.seq}: frame {r.frame} read as relative altitude")
                z = r.alt
        items.append(MissionItem(r.seq, r.command, r.params[0], r.params[1], x, y, z))
    if not any(i.command in _NAV for i in items):
        raise UserInputError(f"{where}: the mission has no waypoints")
    return Mission(tuple(items), lat0, lon0, tuple(warnings), where)


def read_mission(path: str | FsPath) -> Mission:
    """Read a QGC WPL 110 file (tab or space separated, '.' or ',' decimals) or a QGC .plan.

    Raises
    ------
    UserInputError
        Unreadable or malformed file, or a mission without any waypoint.
    """
    p = FsPath(path)
    try:
        text = p.read_text("utf-8", errors="replace")
    except OSError as exc:
        raise UserInputError(f"{path}: cannot read the mission ({exc.strerror})") from None
    if text.lstrip().startswith("{"):
        rows, home = _parse_plan(text, str(path))
    else:
        rows, home = _parse_wpl(text, str(path))
    return _to_mission(rows, home, str(path))


def mission_from_path(points, *, home=(0.0, 0.0), speed: float | None = None,
                      hold_s: float = 0.0, rtl: bool = True, source: str = "path") -> Mission:
    """The mission that flies a planned path: take-off at `home` [m] to the first point's
    height, every point a NAV_WAYPOINT (hold `hold_s` [s]), then RTL (or nothing).

    `points` (N, 3) [m] are in the same local frame as `home` (x, y). The whole flight of a
    scenario (home → take-off → transit → coverage → return) is one such path; a coverage path
    alone gets the take-off and the return added here.
    """
    pts = np.asarray(points, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 3 or len(pts) == 0:
        raise UserInputError(f"{source}: the path has no waypoints")
    if not np.all(np.isfinite(pts)):
        raise UserInputError(f"{source}: the path has non-finite coordinates")
    hx, hy = float(home[0]), float(home[1])
    items = [MissionItem(1, NAV_TAKEOFF, 0.0, 0.0, math.nan, math.nan, float(max(pts[0, 2], 1.0)))]
    if speed is not None:
        items.append(MissionItem(2, DO_CHANGE_SPEED, 1.0, float(speed)))
    seq0 = len(items) + 1
    items.extend(MissionItem(seq0 + i, NAV_WAYPOINT, float(hold_s), 0.0,
                             float(p[0] - hx), float(p[1] - hy), float(p[2]))
                 for i, p in enumerate(pts))
    if rtl:
        items.append(MissionItem(seq0 + len(pts), NAV_RTL))
    return Mission(tuple(items), source=source)

