"""What every export format shares: the mission in geographic coordinates, fixed-decimal number
text, a small deterministic JSON writer and atomic file writes (SPEC §1, §8.4, §10).

Conventions (SPEC §1): the path is in the local frame (x east, y north, z up = height above the
take-off ground) [m]; lon/lat come from the scenario's azimuthal equidistant projection
(`eaoa.geo.LocalProjection` centred on ``scenario.projection_origin``), so that every format
holds exactly the same numbers. Heights: relative altitude = z; AMSL = ``home.alt + z`` (the
ground is flat at the home's altitude).

Over real ground (``terrain:``, `eaoa.terrain.ground`) z is the height above the ground below, and
``MissionOptions.altitude`` chooses what a format carries:

- ``relative`` (the default) — heights above home, ``ground(x, y) − ground(home) + z`` from the
  DTM; ``amsl`` — ``home.alt`` + that. Both are flown as straight legs between waypoints, so the
  legs are cut where the ground bends (`eaoa.terrain.ground.follow_ground`: every straight leg
  stays within `FOLLOW_TOLERANCE_M` of the planned height above the DTM);
- ``terrain`` — the height above the ground, z, for the vehicle's own terrain following
  (MAV_FRAME_GLOBAL_TERRAIN_ALT, DJI ``realTimeFollowSurface``, Litchi above ground): one
  waypoint per vertex as on flat ground; the vehicle's ground model is then the one flown.
"""

from __future__ import annotations

import json
import logging
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
from pyproj import Geod
from shapely.geometry import Polygon

from eaoa.atomic import atomic_write, atomic_write_many
from eaoa.errors import ExportError
from eaoa.export.survey import photo_plan
from eaoa.flown.mission import FlownMission, FlyOptions, flown_mission
from eaoa.geo import LocalProjection
from eaoa.path import Path, SegmentKind
from eaoa.scenario.types import Scenario
from eaoa.survey import DEFAULT_GIMBAL_PITCH_DEG, survey_span

__all__ = [
    "ALTITUDE_MODES",
    "ALT_DECIMALS",
    "LATLON_DECIMALS",
    "XYZ_DECIMALS",
    "ExportFormat",
    "GeoMission",
    "JsonNumber",
    "MissionOptions",
    "atomic_write",
    "atomic_write_many",
    "dumps_json",
    "fixed",
    "fly_options",
    "geo_mission",
    "headings_deg",
    "mission_geodetic",
    "refuse_terrain",
    "split_mission",
]

log = logging.getLogger(__name__)

LATLON_DECIMALS = 9  #: decimals of lon/lat [deg] in every format (1e-9° ≈ 0.1 mm)
ALT_DECIMALS = 3  #: decimals of altitudes [m] (1 mm)
XYZ_DECIMALS = 3  #: decimals of local coordinates [m] (1 mm)
_HOME_MISMATCH_M = 1.0  #: warn when scenario.home does not project onto scenario.home_xy
#: ``MissionOptions.altitude``: heights above home, above mean sea level, or above the ground
ALTITUDE_MODES: tuple[str, ...] = ("relative", "amsl", "terrain")


def fixed(value: float, decimals: int) -> str:
    """``value`` with exactly ``decimals`` decimals, never an exponent, never ``-0``.

    Raises `ExportError` for NaN or infinity (no format written here can hold them).
    """
    v = float(value)
    if not math.isfinite(v):
        raise ExportError(f"cannot export the non-finite number {v!r}")
    text = f"{v:.{decimals}f}"
    if text.startswith("-") and not text.strip("-0."):
        text = text[1:]  # "-0.000" -> "0.000"
    return text


@dataclass(frozen=True)
class JsonNumber:
    """A number whose JSON text is fixed in advance (see `fixed`)."""

    text: str

    @classmethod
    def of(cls, value: float, decimals: int) -> JsonNumber:
        return cls(fixed(value, decimals))


def _json_scalar(obj: Any) -> str:
    if obj is None:
        return "null"
    if obj is True:
        return "true"
    if obj is False:
        return "false"
    if isinstance(obj, JsonNumber):
        return obj.text
    if isinstance(obj, int | np.integer):
        return str(int(obj))
    if isinstance(obj, float | np.floating):
        text = fixed(float(obj), 9).rstrip("0")  # shortest fixed form, 9 decimals at most
        return text + "0" if text.endswith(".") else text
    if isinstance(obj, str):
        return json.dumps(obj, ensure_ascii=False)
    raise TypeError(f"cannot write {type(obj).__name__} as JSON")


def _json_lines(obj: Any, indent: str, level: int) -> str:
    pad, inner = indent * level, indent * (level + 1)
    if isinstance(obj, dict):
        if not obj:
            return "{}"
        body = ",\n".join(
            f"{inner}{_json_scalar(str(k))}: {_json_lines(obj[k], indent, level + 1)}"
            for k in sorted(obj, key=str)
        )
        return "{\n" + body + "\n" + pad + "}"
    if isinstance(obj, list | tuple):
        if not obj:
            return "[]"
        if not any(isinstance(v, dict | list | tuple) for v in obj):
            return "[" + ", ".join(_json_scalar(v) for v in obj) + "]"
        body = ",\n".join(inner + _json_lines(v, indent, level + 1) for v in obj)
        return "[\n" + body + "\n" + pad + "]"
    return _json_scalar(obj)


def dumps_json(obj: Any, indent: int = 2) -> str:
    """Deterministic JSON text: keys sorted, lists of scalars on one line, floats in fixed
    notation (`JsonNumber` for chosen decimals, else ≤ 9 decimals), never NaN (``null`` is
    written only for None). Ends with a newline."""
    return _json_lines(obj, " " * indent, 0) + "\n"


@dataclass(frozen=True)
class MissionOptions:
    """What a mission carries beyond the path (SPEC §17); every format uses what it can hold.

    Attributes
    ----------
    merge : bool
        Merge the waypoints of straight runs (`eaoa.export.merge`); False = one per vertex.
    firmware : str
        ``px4`` or ``ardupilot``: the autopilot a ``.plan``/``.waypoints`` mission is for.
    front_overlap, side_overlap : float or None
        Photo overlaps, fractions in [0, 1): camera triggering by distance
        (`eaoa.export.survey`). None = no camera triggering (the side overlap is only checked),
        unless the scenario has ``survey:`` (its front overlap then).
    gimbal_pitch_deg : float or None
        Gimbal pitch set at the start [deg] (−90 = nadir); None = gimbal left alone, or nadir
        (`eaoa.survey.DEFAULT_GIMBAL_PITCH_DEG`) when the camera is triggered.
    hover_s : float
        Hold at every waypoint [s] (0 = fly through).
    speeds : mapping of segment kind to speed, optional
        Speed flown on the segments of each kind [m/s]; kinds not named fly ``uav.speed``.
    drone, payload : str or None
        DJI WPML drone and payload names (`eaoa.export.dji_wpml.DRONES`, ``PAYLOADS``).
    height_mode : str
        DJI WPML height mode: ``relativeToStartPoint`` or ``EGM96``.
    max_waypoints : int or None
        Split the mission into files of at most this many waypoints (None = the format's own
        limit, e.g. Litchi's 99).
    altitude : str or None
        What the heights are measured from (`ALTITUDE_MODES`, module docstring): ``relative``
        (home), ``amsl`` or ``terrain`` (the ground below); None = the format's usual one.
    """

    merge: bool = True
    firmware: str = "px4"
    front_overlap: float | None = None
    side_overlap: float | None = None
    gimbal_pitch_deg: float | None = None
    hover_s: float = 0.0
    speeds: Mapping[int, float] = field(default_factory=dict)
    drone: str | None = None
    payload: str | None = None
    height_mode: str = "relativeToStartPoint"
    max_waypoints: int | None = None
    altitude: str | None = None

    def check_values(self) -> None:
        """`ExportError` (one line, the option named) for a value no format can write: an
        unknown altitude mode, a negative or non-finite hold, a speed not > 0. Checked before
        planning (`eaoa.export.validate_options`) and by `geo_mission` for library callers."""
        if self.altitude is not None and self.altitude not in ALTITUDE_MODES:
            raise ExportError(f"--altitude {self.altitude!r}: choose one of "
                              f"{', '.join(ALTITUDE_MODES)}")
        if not (math.isfinite(float(self.hover_s)) and float(self.hover_s) >= 0):
            raise ExportError(f"--hover {self.hover_s!r}: must be a time >= 0 s")
        for kind, v in self.speeds.items():
            if v is not None and not (math.isfinite(float(v)) and float(v) > 0):
                raise ExportError(f"speed of {SegmentKind(kind).name.lower()} legs {v!r}: "
                                  "must be > 0 m/s")


@dataclass(frozen=True, eq=False)
class GeoMission:
    """The mission in geographic coordinates, shared by every format.

    Attributes
    ----------
    scenario_name : str
    xyz : ndarray, shape (N, 3)
        The mission's waypoints in the local frame (the path's vertices, straight runs merged
        unless ``MissionOptions.merge`` is False). [m]
    lon, lat : ndarray, shape (N,)
        WGS84 longitude and latitude of each waypoint. [deg]
    alt_rel : ndarray, shape (N,)
        Altitude relative to home (= z, height above the take-off ground). [m]
    alt_amsl : ndarray, shape (N,)
        Altitude above mean sea level (= home.alt + z). [m]
    alt_agl : ndarray, shape (N,) or None
        Height above the ground below (= z; None = alt_rel, flat ground). [m]
    home_lat, home_lon, home_alt : float
        The take-off point; ``home_alt`` above mean sea level. [deg], [deg], [m]
    speed : float
        The UAV's cruise speed v. [m/s]
    area : list of ndarray (K, 2)
        Rings (exterior first, then holes) of the area of interest as (lon, lat), open (the
        closing vertex dropped). [deg]
    no_fly_zones : list of list of ndarray (K, 2)
        The same for each no-fly zone. [deg]
    kinds : ndarray, shape (N - 1,)
        `SegmentKind` of each leg.
    speeds : ndarray, shape (N,)
        Speed flown from waypoint i to i + 1 (the last repeats the one before). [m/s]
    hold_s : ndarray, shape (N,)
        Hold at each waypoint. [s]
    yaw_deg : ndarray, shape (N,)
        Heading at each waypoint: the geodesic azimuth of the leg leaving it (the last: of the
        leg reaching it), clockwise from north in [0, 360). [deg]
    photo : PhotoPlan or None
        Camera triggering by distance (`eaoa.export.survey`), None = no triggering.
    photo_span : (int, int) or None
        The camera is on from waypoint i (the start of the first survey leg) to waypoint j (the
        end of the last), indices in the whole mission (`eaoa.survey.survey_span`); never over
        take-off, transit or return. See `trigger_span` for a part's own indices.
    options : MissionOptions
    accept_m : ndarray, shape (N,), optional
        Acceptance (corner) radius to write at each waypoint, MAVLink NAV_WAYPOINT p2 [m]; 0 =
        the autopilot's default. Set by `geo_mission` with ``corners``.
    stop : ndarray of bool, shape (N,), optional
        Waypoints where the vehicle must stop (no corner cut keeps the clearance there; for
        ArduPilot also where the safe radius is below its default); ``hold_s`` holds there.
    first_index : int
        Index of the first waypoint in the whole mission (a part of a split mission starts
        later; see `split_mission`).
    """

    scenario_name: str
    xyz: np.ndarray
    lon: np.ndarray
    lat: np.ndarray
    alt_rel: np.ndarray
    alt_amsl: np.ndarray
    home_lat: float
    home_lon: float
    home_alt: float
    speed: float
    area: list[np.ndarray]
    no_fly_zones: list[list[np.ndarray]]
    kinds: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int8))
    speeds: np.ndarray | None = None
    hold_s: np.ndarray | None = None
    yaw_deg: np.ndarray | None = None
    photo: Any = None
    options: MissionOptions = field(default_factory=MissionOptions)
    first_index: int = 0
    alt_agl: np.ndarray | None = None
    accept_m: np.ndarray | None = None
    stop: np.ndarray | None = None
    photo_span: tuple[int, int] | None = None
    flown: FlownMission | None = None  #: the flown mission these waypoints are (`geo_mission`)

    def __post_init__(self) -> None:
        n = len(self.lon)
        if self.alt_agl is None:
            object.__setattr__(self, "alt_agl", self.alt_rel)
        if self.speeds is None:
            object.__setattr__(self, "speeds", np.full(n, float(self.speed)))
        if self.hold_s is None:
            object.__setattr__(self, "hold_s", np.zeros(n))
        if self.yaw_deg is None:
            object.__setattr__(self, "yaw_deg", headings_deg(self.lon, self.lat))
        if self.accept_m is None:
            object.__setattr__(self, "accept_m", np.zeros(n))
        if self.stop is None:
            object.__setattr__(self, "stop", np.zeros(n, dtype=bool))
        if len(self.kinds) != max(n - 1, 0):
            object.__setattr__(self, "kinds", np.zeros(max(n - 1, 0), dtype=np.int8))

    def __len__(self) -> int:
        return len(self.lon)

    @property
    def leg_lengths_m(self) -> np.ndarray:
        """3-D length of each leg as flown, shape (N - 1,): over x, y and the height above home
        (over real ground the DTM's rise included; on flat ground = over ``xyz``). [m]"""
        flown = np.column_stack([self.xyz[:, :2], self.alt_rel])
        return np.linalg.norm(np.diff(flown, axis=0), axis=1)

    def trigger_span(self) -> tuple[int, int] | None:
        """(lo, hi): this mission's (or part's) waypoints where the camera goes on and off
        (``photo_span`` clipped to it, local indices), or None when it takes no photo."""
        if self.photo is None or self.photo_span is None:
            return None
        a, b = (int(k) - self.first_index for k in self.photo_span)
        lo, hi = max(a, 0), min(b, len(self) - 1)
        return (lo, hi) if lo < hi else None

    def part(self, start: int, stop: int) -> GeoMission:
        """Waypoints ``start`` to ``stop`` inclusive, as a mission of their own."""
        sl = slice(start, stop + 1)
        return replace(
            self,
            xyz=self.xyz[sl],
            lon=self.lon[sl],
            lat=self.lat[sl],
            alt_rel=self.alt_rel[sl],
            alt_amsl=self.alt_amsl[sl],
            alt_agl=self.alt_agl[sl],
            kinds=self.kinds[start:stop],
            speeds=self.speeds[sl],
            hold_s=self.hold_s[sl],
            yaw_deg=self.yaw_deg[sl],
            accept_m=self.accept_m[sl],
            stop=self.stop[sl],
            first_index=self.first_index + start,
            flown=None if self.flown is None else self.flown.part(start, stop),
        )


_GEOD = Geod(ellps="WGS84")


def headings_deg(lon: np.ndarray, lat: np.ndarray) -> np.ndarray:
    """Heading at each waypoint [deg, clockwise from north, in [0, 360)]: the geodesic azimuth
    of the leg leaving it; the last waypoint and vertical legs keep the heading before them."""
    lon, lat = np.asarray(lon, dtype=float), np.asarray(lat, dtype=float)
    n = len(lon)
    out = np.zeros(n)
    if n < 2:
        return out
    az, _, dist = _GEOD.inv(lon[:-1], lat[:-1], lon[1:], lat[1:])
    az = np.mod(np.round(np.asarray(az, dtype=float), 6), 360.0)
    moving = np.asarray(dist) > 1e-3
    if not moving.any():
        return out
    # carry the last horizontal heading over vertical legs (forward, then back for the start)
    idx = np.where(moving, np.arange(n - 1), -1)
    idx = np.maximum.accumulate(idx)
    first = int(np.flatnonzero(moving)[0])
    idx[idx < 0] = first
    out[:-1] = az[idx]
    out[-1] = out[-2]
    return out


def split_mission(mission: GeoMission, max_waypoints: int | None) -> list[GeoMission]:
    """The mission in parts of at most ``max_waypoints`` waypoints each.

    Consecutive parts share one waypoint: the last of part k is the first of part k + 1 (its
    resume point), so that the parts fly the whole line. ``None`` or a mission within the limit
    gives one part. Raises `ExportError` for a limit below 2 (no part could move on).
    """
    n = len(mission)
    if max_waypoints is None or n <= max_waypoints:
        return [mission]
    if max_waypoints < 2:
        raise ExportError(
            f"a waypoint limit of {max_waypoints} cannot be met: the mission has {n} waypoints "
            "and each part needs at least 2 (it starts where the one before ended)"
        )
    step = max_waypoints - 1
    starts = range(0, n - 1, step)
    return [mission.part(a, min(a + step, n - 1)) for a in starts]


def _projection(scenario: Scenario) -> LocalProjection:
    origin, home = scenario.projection_origin, scenario.home
    if origin is None or home is None:
        raise ExportError(
            f"scenario '{scenario.name}' has no origin: add origin: {{lat, lon, alt}} to export it"
        )
    return LocalProjection(float(origin.lat), float(origin.lon))


def _rings_lonlat(poly: Polygon, proj: LocalProjection) -> list[np.ndarray]:
    rings = []
    for ring in [poly.exterior, *poly.interiors]:
        xy = np.asarray(ring.coords, dtype=float)[:, :2]
        if len(xy) > 1 and np.array_equal(xy[0], xy[-1]):
            xy = xy[:-1]
        lon, lat = proj.to_lonlat(xy[:, 0], xy[:, 1])
        rings.append(np.column_stack([lon, lat]))
    return rings


def mission_geodetic(
    path: Path, scenario: Scenario
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The path's vertices as WGS84 coordinates (SPEC §1).

    Parameters
    ----------
    path : Path
        The planned path, local frame. [m]
    scenario : Scenario
        Must have ``projection_origin`` and ``home`` (else `ExportError`).

    Returns
    -------
    lon, lat : ndarray, shape (N,)
        [deg]
    alt_rel : ndarray, shape (N,)
        Altitude relative to home = z (over real ground: + the DTM's ground below − the ground
        at home). [m]
    alt_amsl : ndarray, shape (N,)
        ``home.alt + alt_rel``. [m]
    """
    proj = _projection(scenario)
    pts = np.asarray(path.points, dtype=float).reshape(-1, 3)
    lon, lat = proj.to_lonlat(pts[:, 0], pts[:, 1])
    alt_rel = pts[:, 2] + scenario.ground.height(pts[:, 0], pts[:, 1])
    alt_amsl = float(scenario.home.alt) + alt_rel
    return np.atleast_1d(lon), np.atleast_1d(lat), alt_rel, alt_amsl


def follows_terrain(options: MissionOptions) -> bool:
    """Whether the vehicle is to follow the ground itself (``altitude`` terrain, or DJI's
    ``realTimeFollowSurface`` height mode): heights above the ground, no legs cut."""
    return options.altitude == "terrain" or (
        str(options.height_mode).strip().lower() == "realtimefollowsurface")


def fly_options(options: MissionOptions, fmt: ExportFormat | None = None) -> FlyOptions:
    """The flight-relevant part of ``options`` for a mission of format ``fmt``
    (`eaoa.flown.mission.FlyOptions`): merging, holds, speeds, ground following, corner radii
    and stops where the format's vehicle cuts corners (`ExportFormat.corners`), and the
    firmware for the MAVLink formats (`ExportFormat.firmware`: ArduPilot stops below its
    WPNAV_RADIUS; the others fly as PX4 does)."""
    firmware = str(options.firmware) if fmt is not None and fmt.firmware else "px4"
    return FlyOptions(merge=bool(options.merge), firmware=firmware,
                      hover_s=float(options.hover_s), speeds=dict(options.speeds),
                      corners=fmt is not None and fmt.corners,
                      follow_ground=not follows_terrain(options))


@dataclass(frozen=True)
class ExportFormat:
    """One export format: its name, usual file suffix, renderer, waypoint limit and what it can
    carry.

    Attributes
    ----------
    render : ``render(GeoMission, *, method, metrics)`` -> the file's text (bytes for a KMZ)
    max_waypoints : the target app's limit of waypoints in one mission (None: none)
    corners : whether the vehicle that flies it cuts corners (MAVLink autopilots: acceptance
        radii, stops as holds; DJI: turns damped by the same radii, stops where none is safe),
        so that the largest safe corner radius and the stops are part of its flown mission;
        Litchi missions stop at every waypoint, the other formats are not flown
    firmware : whether ``--firmware`` is for it (a MAVLink mission, fitted to the autopilot's
        mission storage)
    check : its own rules of `MissionOptions` (`ExportError`), e.g. the height references it
        can carry; None: no more than every format's
    """

    name: str
    suffix: str
    description: str
    render: Callable[..., str | bytes]
    max_waypoints: int | None = None
    corners: bool = False
    firmware: bool = False
    check: Callable[[MissionOptions], None] | None = None

    @property
    def binary(self) -> bool:
        return self.suffix == ".kmz"


def refuse_terrain(name: str) -> Callable[[MissionOptions], None]:
    """The rule of a format that holds heights above home or sea level only (``kml``,
    ``geojson``, ``csv``): ``--altitude terrain`` is refused."""

    def check(options: MissionOptions) -> None:
        if options.altitude == "terrain":
            raise ExportError(f"--altitude terrain: a {name} file carries heights above home or "
                              "sea level (the DTM's ground included); use relative or amsl")

    return check


def geo_mission(
    path: Path, scenario: Scenario, options: MissionOptions | None = None, *,
    fmt: ExportFormat | None = None, flown: FlownMission | None = None,
) -> GeoMission:
    """Everything the writers need, converted once: the flown mission
    (`eaoa.flown.mission.flown_mission` of ``path`` under ``options``: straight runs merged unless
    ``options.merge`` is False, legs cut along a DTM, holds, speeds, and for a format ``fmt``
    whose vehicle cuts corners (`ExportFormat.corners`) the acceptance radii and stops:
    `fly_options`) in geographic
    coordinates, with home and zones. ``flown`` is that mission when it has been built already
    (it is then written as it is). ``hold_s`` is the mission's own hold (``--hover``); the
    MAVLink writer holds at least `eaoa.flight.clearance.STOP_HOLD_S` at the stops, as the
    flown mission does.
    """
    options = options or MissionOptions()
    if len(path) == 0 and flown is None:
        raise ExportError(f"nothing to export: the path of scenario '{scenario.name}' is empty")
    proj = _projection(scenario)
    options.check_values()
    if flown is None:
        flown = flown_mission(scenario, path, fly_options(options, fmt))
    photo = None
    if options.front_overlap is not None or scenario.survey is not None:
        photo = photo_plan(scenario, options.front_overlap, options.side_overlap)
    elif options.side_overlap is not None:
        photo_plan(scenario, 0.0, options.side_overlap)  # checked even without triggering
    if photo is not None and options.gimbal_pitch_deg is None:  # mapping: nadir unless set
        options = replace(options, gimbal_pitch_deg=DEFAULT_GIMBAL_PITCH_DEG)
    xyz = flown.xyz
    lon, lat = proj.to_lonlat(xyz[:, 0], xyz[:, 1])
    lon, lat = np.atleast_1d(lon), np.atleast_1d(lat)
    home = scenario.home
    hx, hy = proj.to_local(home.lon, home.lat)
    off = math.hypot(float(hx) - scenario.home_xy[0], float(hy) - scenario.home_xy[1])
    if off > _HOME_MISMATCH_M:
        log.warning(
            "scenario '%s': home (%.7f, %.7f) projects %.1f m away from home_xy %s",
            scenario.name, home.lat, home.lon, off, scenario.home_xy,
        )  # fmt: skip
    return GeoMission(
        scenario_name=scenario.name,
        xyz=xyz,
        lon=lon,
        lat=lat,
        alt_rel=flown.alt_rel,
        alt_amsl=float(home.alt) + flown.alt_rel,
        alt_agl=xyz[:, 2].copy(),
        home_lat=float(home.lat),
        home_lon=float(home.lon),
        home_alt=float(home.alt),
        speed=float(scenario.uav.speed),
        area=_rings_lonlat(scenario.area, proj),
        no_fly_zones=[_rings_lonlat(z, proj) for z in scenario.no_fly_zones],
        kinds=flown.kinds,
        speeds=flown.speeds,
        hold_s=np.full(len(flown), float(options.hover_s)),
        yaw_deg=headings_deg(lon, lat),
        photo=photo,
        photo_span=None if photo is None else survey_span(flown.kinds),
        options=options,
        accept_m=flown.accept_m,
        stop=flown.stop,
        flown=flown,
    )
