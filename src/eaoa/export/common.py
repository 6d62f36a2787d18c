"""What every export format shares: the mission in geographic coordinates, fixed-decimal number
text, a small deterministic JSON writer and atomic file writes (SPEC §1, §8.4, §10).

Conventions (SPEC §1): the path is in the local frame (x east, y north, z up = height above the
take-off ground) [m]; lon/lat come from the scenario's azimuthal equidistant projection
(`eaoa.geo.LocalProjection` centred on ``scenario.projection_origin``), so that every format
holds exactly the same numbers. Heights: relative altitude = z; AMSL = ``home.alt + z`` (the
ground is flat at the home's altitude).
"""

from __future__ import annotations

import json
import logging
import math
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path as FsPath
from typing import Any

import numpy as np
from shapely.geometry import Polygon

from eaoa.errors import ExportError
from eaoa.geo import LocalProjection
from eaoa.path import Path
from eaoa.scenario.types import Scenario

__all__ = [
    "ALT_DECIMALS",
    "LATLON_DECIMALS",
    "XYZ_DECIMALS",
    "GeoMission",
    "JsonNumber",
    "atomic_write",
    "dumps_json",
    "fixed",
    "geo_mission",
    "mission_geodetic",
]

log = logging.getLogger(__name__)

LATLON_DECIMALS = 9  #: decimals of lon/lat [deg] in every format (1e-9° ≈ 0.1 mm)
ALT_DECIMALS = 3  #: decimals of altitudes [m] (1 mm)
XYZ_DECIMALS = 3  #: decimals of local coordinates [m] (1 mm)
_HOME_MISMATCH_M = 1.0  #: warn when scenario.home does not project onto scenario.home_xy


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


@dataclass(frozen=True, eq=False)
class GeoMission:
    """The mission in geographic coordinates, shared by every format.

    Attributes
    ----------
    scenario_name : str
    xyz : ndarray, shape (N, 3)
        The path's vertices in the local frame. [m]
    lon, lat : ndarray, shape (N,)
        WGS84 longitude and latitude of each vertex. [deg]
    alt_rel : ndarray, shape (N,)
        Altitude relative to home (= z, height above the take-off ground). [m]
    alt_amsl : ndarray, shape (N,)
        Altitude above mean sea level (= home.alt + z). [m]
    home_lat, home_lon, home_alt : float
        The take-off point; ``home_alt`` above mean sea level. [deg], [deg], [m]
    speed : float
        The UAV's cruise speed v. [m/s]
    area : list of ndarray (K, 2)
        Rings (exterior first, then holes) of the area of interest as (lon, lat), open (the
        closing vertex dropped). [deg]
    no_fly_zones : list of list of ndarray (K, 2)
        The same for each no-fly zone. [deg]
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

    def __len__(self) -> int:
        return len(self.lon)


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
        Altitude relative to home = z. [m]
    alt_amsl : ndarray, shape (N,)
        ``home.alt + z``. [m]
    """
    proj = _projection(scenario)
    pts = np.asarray(path.points, dtype=float).reshape(-1, 3)
    lon, lat = proj.to_lonlat(pts[:, 0], pts[:, 1])
    alt_rel = pts[:, 2].copy()
    alt_amsl = float(scenario.home.alt) + alt_rel
    return np.atleast_1d(lon), np.atleast_1d(lat), alt_rel, alt_amsl


def geo_mission(path: Path, scenario: Scenario) -> GeoMission:
    """Everything the writers need, converted once (`mission_geodetic` plus home and zones)."""
    if len(path) == 0:
        raise ExportError(f"nothing to export: the path of scenario '{scenario.name}' is empty")
    proj = _projection(scenario)
    lon, lat, alt_rel, alt_amsl = mission_geodetic(path, scenario)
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
        xyz=np.asarray(path.points, dtype=float).reshape(-1, 3),
        lon=lon,
        lat=lat,
        alt_rel=alt_rel,
        alt_amsl=alt_amsl,
        home_lat=float(home.lat),
        home_lon=float(home.lon),
        home_alt=float(home.alt),
        speed=float(scenario.uav.speed),
        area=_rings_lonlat(scenario.area, proj),
        no_fly_zones=[_rings_lonlat(z, proj) for z in scenario.no_fly_zones],
    )


def atomic_write(out_file: str | os.PathLike[str], text: str) -> None:
    """Write ``text`` (UTF-8, ``\\n`` line ends) to ``out_file`` atomically.

    The bytes go to a temporary file in the same folder, which then replaces ``out_file``
    (`os.replace`): a reader sees either the old file or the complete new one, and nothing is
    left behind on error.
    """
    target = FsPath(os.fspath(out_file))
    folder = target.parent if str(target.parent) else FsPath(".")
    if not folder.is_dir():
        raise ExportError(f"cannot write '{target}': folder '{folder}' does not exist")
    if target.is_dir():
        raise ExportError(f"cannot write '{target}': it is a folder")
    data = text.encode("utf-8")
    if target.exists():
        mode = target.stat().st_mode & 0o777
    else:
        umask = os.umask(0)
        os.umask(umask)
        mode = 0o666 & ~umask
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=folder)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, mode)  # mkstemp makes 0600; give the file the mode a plain write would
        os.replace(tmp, target)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise
