"""Mission exports for ground stations (SPEC §1, §10 ``eaoa export``).

``export_mission(path, scenario, fmt, out_file)`` writes the planned path in one of the formats
of `EXPORT_FORMATS`:

========== ============== ================================================================
name       suffix         what
========== ============== ================================================================
plan       ``.plan``      QGroundControl Plan (JSON): takeoff, waypoints at altitude relative
                          to home, return to launch; no-fly zones as exclusion geofences
waypoints  ``.waypoints`` ``QGC WPL 110`` (tab-separated; line 0 = home, AMSL)
kml        ``.kml``       KML 2.2 LineString, altitudeMode absolute (AMSL), home, zones
geojson    ``.geojson``   RFC 7946 FeatureCollection, 3-D LineString (alt relative to home),
                          metrics in properties
csv        ``.csv``       ``x,y,z,lon,lat,alt`` (local metres, WGS84, alt AMSL)
========== ============== ================================================================

One waypoint per path vertex, in order. Lon/lat come from the scenario's projection (SPEC §1),
the same numbers in every format (9 decimals), so the formats agree with each other. The output
is deterministic (no timestamps, fixed decimals, sorted keys) and written atomically.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import IO, Any

from eaoa.errors import ExportError
from eaoa.export.common import GeoMission, atomic_write, geo_mission, mission_geodetic
from eaoa.export.csv import render_csv
from eaoa.export.geojson import render_geojson
from eaoa.export.kml import render_kml
from eaoa.export.qgc_plan import render_plan
from eaoa.export.wpl import render_waypoints
from eaoa.path import Path
from eaoa.scenario.types import Scenario

__all__ = [
    "EXPORT_FORMATS",
    "ExportFormat",
    "export_mission",
    "format_for_suffix",
    "mission_geodetic",
    "render_mission",
]


@dataclass(frozen=True)
class ExportFormat:
    """One export format: its name, usual file suffix and text renderer."""

    name: str
    suffix: str
    description: str
    render: Callable[..., str]  #: ``render(GeoMission, *, method, metrics) -> str``


EXPORT_FORMATS: Mapping[str, ExportFormat] = MappingProxyType(
    {
        f.name: f
        for f in (
            ExportFormat("plan", ".plan", "QGroundControl Plan (JSON)", render_plan),
            ExportFormat("waypoints", ".waypoints", "QGC WPL 110 mission", render_waypoints),
            ExportFormat("kml", ".kml", "KML 2.2 (Google Earth)", render_kml),
            ExportFormat("geojson", ".geojson", "GeoJSON (RFC 7946)", render_geojson),
            ExportFormat("csv", ".csv", "CSV x,y,z,lon,lat,alt", render_csv),
        )
    }
)


def _format(fmt: str) -> ExportFormat:
    key = str(fmt).strip().lower().lstrip(".")
    if key not in EXPORT_FORMATS:
        raise ExportError(
            f"unknown export format {fmt!r}: choose one of {', '.join(EXPORT_FORMATS)}"
        )
    return EXPORT_FORMATS[key]


def format_for_suffix(filename: str | os.PathLike[str]) -> str | None:
    """The format whose usual suffix ``filename`` has (``mission.plan`` -> ``"plan"``), or None."""
    suffix = os.path.splitext(os.fspath(filename))[1].lower()
    if suffix == ".json":
        return "geojson"
    return next((f.name for f in EXPORT_FORMATS.values() if f.suffix == suffix), None)


def render_mission(
    path: Path,
    scenario: Scenario,
    fmt: str,
    *,
    method: str = "eaoa",
    metrics: dict[str, Any] | None = None,
) -> str:
    """The text `export_mission` would write (same arguments, no file)."""
    spec = _format(fmt)
    mission: GeoMission = geo_mission(path, scenario)
    return spec.render(mission, method=method, metrics=metrics)


def export_mission(
    path: Path,
    scenario: Scenario,
    fmt: str,
    out_file: str | os.PathLike[str] | IO[str],
    *,
    method: str = "eaoa",
    metrics: dict[str, Any] | None = None,
) -> None:
    """Write the planned mission for a ground station (SPEC §10 ``eaoa export``).

    Parameters
    ----------
    path : Path
        The planned path in the local frame (x east, y north, z = height above the take-off
        ground). [m]
    scenario : Scenario
        Gives the projection (``projection_origin``), home (``home``, alt AMSL [m]), no-fly
        zones and UAV speed [m/s]. A scenario without origin cannot be exported.
    fmt : str
        One of `EXPORT_FORMATS`: ``plan``, ``waypoints``, ``kml``, ``geojson``, ``csv``.
    out_file : path-like or text stream
        A file name (written atomically: a temporary file in the same folder, then
        `os.replace`; nothing half-written on error) or an open text stream (e.g. stdout).
    method : str
        The planner's method name, recorded in the file where the format has room for it.
    metrics : dict, optional
        The mission's metrics (SPEC §7: ``length_m``, ``turn_deg``, ``time_s``,
        ``energy_kj``, ``coverage``, ...) for the GeoJSON properties and KML ExtendedData.

    Raises
    ------
    ExportError
        Unknown format, no origin, empty path, or a folder that does not exist.
    """
    text = render_mission(path, scenario, fmt, method=method, metrics=metrics)
    if hasattr(out_file, "write"):
        out_file.write(text)
        return
    atomic_write(out_file, text)
