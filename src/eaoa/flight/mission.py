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
from functools import cached_property
from pathlib import Path as FsPath
from typing import NamedTuple

import numpy as np

from eaoa.errors import UserInputError
from eaoa.safeio import WPL_FIELDS, first_non_finite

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
    "mission_from_flight",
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


class MissionItem(NamedTuple):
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
    """A mission: home (lat/lon [deg], NaN for a local path) and its items in flight order, as
    a table (n, 7) with the columns of `MissionItem` (seq, command, p1, p2, x, y, z)."""

    table: np.ndarray
    home_lat: float = math.nan
    home_lon: float = math.nan
    warnings: tuple[str, ...] = ()
    source: str = ""

    @classmethod
    def of_items(cls, items, **kw) -> Mission:
        table = np.array([tuple(i) for i in items], dtype=float).reshape(-1, 7)
        return cls(table, **kw)

    @property
    def commands(self) -> np.ndarray:
        return self.table[:, 1].astype(int)

    @cached_property
    def items(self) -> tuple[MissionItem, ...]:
        rows = self.table.tolist()
        return tuple(MissionItem(int(r[0]), int(r[1]), r[2], r[3], r[4], r[5], r[6]) for r in rows)

    def item(self, k: int) -> MissionItem:
        r = self.table[k].tolist()
        return MissionItem(int(r[0]), int(r[1]), r[2], r[3], r[4], r[5], r[6])

    @property
    def waypoints(self) -> tuple[MissionItem, ...]:
        return tuple(self.item(k) for k in np.flatnonzero(np.isin(self.commands, list(_NAV))))


def lonlat_to_local(lat, lon, lat0: float, lon0: float) -> tuple[np.ndarray, np.ndarray]:
    """East/north metres of (lat, lon) [deg] from (lat0, lon0): local tangent plane."""
    lat = np.asarray(lat, dtype=float)
    lon = np.asarray(lon, dtype=float)
    x = np.radians(lon - lon0) * _EARTH_R * math.cos(math.radians(lat0))
    y = np.radians(lat - lat0) * _EARTH_R
    return x, y


#: columns of the raw item table the parsers produce
_SEQ, _FRAME, _CMD, _P1, _P2, _P3, _P4, _LAT, _LON, _ALT = range(10)


def _num(text: str, where: str) -> float:
    try:
        return float(text.replace(",", "."))
    except ValueError:
        raise UserInputError(f"{where}: {text!r} is not a number") from None


def _wpl_rows_slow(lines: list[str], where: str) -> np.ndarray:
    """Line by line, naming the first malformed line. Fields are separated by tabs or any
    other whitespace (a run of it is one separator), as `_wpl_table_fast` reads them."""
    rows = []
    for n, ln in enumerate(lines, start=2):
        f = ln.split()
        if len(f) < 12:
            raise UserInputError(f"{where}:{n}: a WPL item has 12 tab-separated fields, got {len(f)}")
        w = f"{where}:{n}"
        vals = [_num(v, w) for v in f[:12]]
        if not all(math.isfinite(v) and v % 1 == 0 for v in vals[:4]):
            raise UserInputError(f"{w}: index, current, frame and command must be integers")
        rows.append(vals)
    return np.asarray(rows, dtype=float).reshape(-1, 12)


def _tab_table(data: str) -> np.ndarray | None:
    """The (n, 12) float table of tab-separated lines in one multi-column C parse (pyarrow's
    CSV reader, ~5× numpy's whitespace parse), or None: pyarrow missing, or a line it does not
    read as 12 plain numbers (no quoting, no null spellings, no empty field)."""
    try:
        import pyarrow as pa
        import pyarrow.csv as pcsv
    except ImportError:
        return None
    names = [f"c{i}" for i in range(12)]
    try:
        tb = pcsv.read_csv(
            pa.py_buffer(data.encode()),
            read_options=pcsv.ReadOptions(column_names=names, use_threads=False),
            parse_options=pcsv.ParseOptions(delimiter="\t", quote_char=False),
            convert_options=pcsv.ConvertOptions(
                column_types=dict.fromkeys(names, pa.float64()), null_values=[],
                strings_can_be_null=False),
        )
    except (pa.ArrowInvalid, ValueError):
        return None
    if tb.num_columns != 12 or any(c.null_count for c in tb.columns) or not tb.num_rows:
        return None
    # the float64 chunks' data buffers, read in place (`to_numpy` would import pandas, ~0.8 s)
    out = np.empty((tb.num_rows, 12))
    for i, col in enumerate(tb.columns):
        at = 0
        for ch in col.chunks:
            out[at:at + len(ch), i] = np.frombuffer(ch.buffers()[1], dtype=np.float64,
                                                     count=len(ch), offset=8 * ch.offset)
            at += len(ch)
    return out


def _wpl_table_fast(body: str) -> np.ndarray | None:
    """The (n, 12) item table of a well-formed WPL body (Mission Planner's comma decimals
    read as points), or None for the line-by-line path that names the first bad line: tab-
    separated bodies through `_tab_table`, any other whitespace through numpy's parser."""
    import warnings

    data = body.replace(",", ".")
    table = _tab_table(data)  # every line it reads has 12 numbers: none to count
    if table is None:
        lines = body.splitlines()
        n_lines = len(lines) - lines.count("")
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                flat = np.fromstring(data, sep=" ")
        except ValueError:  # a token that is not a number
            return None
        if flat.size != 12 * n_lines or any(len(ln.split()) != 12 for ln in lines if ln):
            return None  # (a line of 11 numbers beside one of 13 is not 2 items)
        table = flat.reshape(-1, 12)
    with np.errstate(invalid="ignore"):
        return table if np.all(table[:, :4] % 1 == 0) else None


def _parse_wpl(text: str, where: str) -> tuple[np.ndarray, np.ndarray | None]:
    head, _, body = text.lstrip().partition("\n")
    if not head.startswith("QGC WPL"):
        raise UserInputError(f"{where}: not a QGC WPL mission (first line must be 'QGC WPL 110')")
    table = _wpl_table_fast(body) if body.strip() else None
    if table is None:
        table = _wpl_rows_slow([ln for ln in body.splitlines() if ln.strip()], where)
    bad = first_non_finite(table)
    if bad is not None:
        r, c = bad
        raise UserInputError(f"{where}: item {r}: {WPL_FIELDS[c]} is not a finite number "
                             f"({float(table[r, c])!r})")
    # columns: index, current, frame, command, p1..p4, lat, lon, alt, autocontinue
    rows = table[:, [0, 2, 3, 4, 5, 6, 7, 8, 9, 10]]
    home = None
    if len(rows) and rows[0, _SEQ] == 0 and (table[0, 1] == 1 or rows[0, _CMD] == NAV_WAYPOINT):
        home, rows = rows[0], rows[1:]  # Mission Planner writes home as item 0
    return rows, home


def _parse_plan(text: str, where: str) -> tuple[np.ndarray, np.ndarray | None]:
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as exc:
        raise UserInputError(f"{where}: not valid JSON ({exc.msg}, line {exc.lineno})") from None
    mission = doc.get("mission") if isinstance(doc, dict) else None
    if not isinstance(mission, dict) or not isinstance(mission.get("items"), list):
        raise UserInputError(f"{where}: a QGC .plan needs mission.items")
    rows: list[list[float]] = []

    def add(item: dict) -> None:
        params = list(item.get("params") or []) + [0.0] * 7
        try:
            vals = [0.0 if v is None else float(v) for v in params[:7]]
            head = [float(item.get("doJumpId", len(rows) + 1)), float(item.get("frame", 3)),
                    float(item.get("command", 0))]
        except (TypeError, ValueError):
            raise UserInputError(f"{where}: item {len(rows) + 1} has a non-numeric field") from None
        rows.append(head + vals)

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
        alt = float(hp[2]) if len(hp) > 2 and hp[2] is not None else 0.0
        home = np.array([0, 0, NAV_WAYPOINT, 0, 0, 0, 0, float(hp[0]), float(hp[1]), alt])
    return np.asarray(rows, dtype=float).reshape(-1, 10), home


_COLUMN_NAMES = ("index", "frame", "command", "p1", "p2", "p3", "p4", "lat", "lon", "alt")


def _check_finite(rows: np.ndarray, home: np.ndarray | None, where: str) -> None:
    """Every number of the mission is finite (a NaN or an infinity refused, named)."""
    for what, table in (("home", None if home is None else home[None, :]), ("item", rows)):
        bad = None if table is None else first_non_finite(table)
        if bad is not None:
            r, c = bad
            seq = table[r, _SEQ]
            label = "home" if what == "home" else (
                f"item {int(seq)}" if np.isfinite(seq) else f"item {r + 1}")
            raise UserInputError(f"{where}: {label}: {_COLUMN_NAMES[c]} is not a finite number "
                                 f"({float(table[r, c])!r})")


def _to_mission(rows: np.ndarray, home: np.ndarray | None, where: str) -> Mission:
    """The mission of the rows (finite, checked by the parser) and home of a file."""
    warnings: list[str] = []
    cmd = rows[:, _CMD].astype(int)
    has_pos = (rows[:, _LAT] != 0) | (rows[:, _LON] != 0)
    if home is None or (home[_LAT] == 0 and home[_LON] == 0):
        cand = np.flatnonzero(np.isin(cmd, (*_NAV, NAV_TAKEOFF)) & has_pos)
        if not len(cand):
            raise UserInputError(f"{where}: the mission has no waypoints")
        home = rows[cand[0]]
        warnings.append(f"no home position: home taken at item {int(home[_SEQ])}")
    lat0, lon0, alt0 = float(home[_LAT]), float(home[_LON]), float(home[_ALT])
    known = np.isin(cmd, list(KNOWN))
    for k in np.flatnonzero(~known):
        warnings.append(f"item {int(rows[k, _SEQ])}: command {cmd[k]} is not modelled, skipped")
    x, y = lonlat_to_local(rows[:, _LAT], rows[:, _LON], lat0, lon0)
    x = np.where(has_pos, x, np.nan)
    y = np.where(has_pos, y, np.nan)
    frame = rows[:, _FRAME].astype(int)
    positioned = np.isin(cmd, (*_NAV, NAV_TAKEOFF, NAV_LAND))
    glob = np.isin(frame, (0, 5))
    z = np.where(positioned, np.where(glob, rows[:, _ALT] - alt0, rows[:, _ALT]), np.nan)
    for k in np.flatnonzero(positioned & known & ~glob & ~np.isin(frame, (3, 6))):
        warnings.append(f"item {int(rows[k, _SEQ])}: frame {frame[k]} read as relative altitude")
    sel = np.flatnonzero(known)
    table = np.column_stack([rows[sel, _SEQ], cmd[sel], rows[sel, _P1], rows[sel, _P2], x[sel],
                             y[sel], z[sel]])
    if not np.isin(cmd[sel], list(_NAV)).any():
        raise UserInputError(f"{where}: the mission has no waypoints")
    return Mission(table, lat0, lon0, tuple(warnings), where)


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
        _check_finite(rows, home, str(path))
    else:  # finite, checked with the WPL's field names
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
    head = [(1, NAV_TAKEOFF, 0.0, 0.0, math.nan, math.nan, float(max(pts[0, 2], 1.0)))]
    if speed is not None:
        head.append((2, DO_CHANGE_SPEED, 1.0, float(speed), math.nan, math.nan, math.nan))
    seq0 = len(head) + 1
    n = len(pts)
    body = np.column_stack([seq0 + np.arange(n), np.full(n, NAV_WAYPOINT), np.full(n, float(hold_s)),
                            np.zeros(n), pts[:, 0] - hx, pts[:, 1] - hy, pts[:, 2]])
    parts = [np.array(head, dtype=float), body]
    if rtl:
        parts.append(np.array([[seq0 + n, NAV_RTL, 0, 0, math.nan, math.nan, math.nan]], dtype=float))
    return Mission(np.vstack(parts), source=source)



def mission_from_flight(points, *, speed: float | None = None, hold_s=0.0, radius_m=0.0,
                        source: str = "flight") -> Mission:
    """The mission that flies a whole flight as `eaoa export` writes it: `points` (N, 3) [m]
    from home on the ground, straight up, through the airborne vertices, to above home and
    straight down (`eaoa.planners.whole_flight.Flight.path`).

    NAV_TAKEOFF at home to the height of the vertex above it, DO_CHANGE_SPEED `speed` [m/s]
    (when given), a NAV_WAYPOINT at every airborne vertex after the take-off's top (p1 hold
    `hold_s` [s], p2 acceptance radius `radius_m` [m]: scalars or one per vertex of `points`),
    then NAV_LAND at home. Local frame of `points`, home = its first vertex.
    """
    pts = np.asarray(points, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 3 or len(pts) < 3:
        raise UserInputError(f"{source}: the flight has no airborne waypoints")
    if not np.all(np.isfinite(pts)):
        raise UserInputError(f"{source}: the flight has non-finite coordinates")
    n = len(pts)
    hold = np.broadcast_to(np.asarray(hold_s, dtype=float), (n,))
    radius = np.broadcast_to(np.asarray(radius_m, dtype=float), (n,))
    rel = pts - np.array([pts[0, 0], pts[0, 1], 0.0])
    vertical_up = np.hypot(*rel[1, :2]) < 1e-6 and rel[1, 2] > rel[0, 2]
    first = 2 if vertical_up else 1  # the take-off reaches the vertex above home itself
    land_below = np.hypot(*(rel[-1, :2] - rel[-2, :2])) < 1e-6 and rel[-1, 2] <= 1e-6
    last = n - 2 if land_below else n - 1  # the landing descends to home itself
    head = [(1, NAV_TAKEOFF, 0.0, 0.0, math.nan, math.nan, float(max(rel[1, 2], 1.0)))]
    if speed is not None:
        head.append((2, DO_CHANGE_SPEED, 1.0, float(speed), math.nan, math.nan, math.nan))
    sel = np.arange(first, last + 1)
    if not len(sel):
        raise UserInputError(f"{source}: the flight has no airborne waypoints")
    seq0 = len(head) + 1
    m = len(sel)
    body = np.column_stack([seq0 + np.arange(m), np.full(m, NAV_WAYPOINT), hold[sel], radius[sel],
                            rel[sel, 0], rel[sel, 1], rel[sel, 2]])
    land = np.array([[seq0 + m, NAV_LAND, 0.0, 0.0, rel[-1, 0], rel[-1, 1], 0.0]])
    return Mission(np.vstack([np.array(head, dtype=float), body, land]), source=source)
