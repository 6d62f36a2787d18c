"""Mission exports for ground stations and flight apps (SPEC §1, §10, §17 ``eaoa export``).

``export_mission(path, scenario, fmt, out_file, options=...)`` writes the planned mission in one
of the formats of `EXPORT_FORMATS`:

=========== ============== =============================================================
name        suffix         what
=========== ============== =============================================================
dji-wpml    ``.kmz``       DJI WPML 1.0.6 KMZ (template.kml + waylines.wpml; DJI Pilot 2)
litchi      ``.csv``       Litchi mission CSV (split into files of at most 99 waypoints)
plan        ``.plan``      QGroundControl Plan (JSON) for PX4 or ArduPilot: takeoff, speed,
                           gimbal, camera triggering, waypoints at altitude relative to home,
                           return to launch; the area as inclusion fence, no-fly zones excluded
waypoints   ``.waypoints`` ``QGC WPL 110`` (tab-separated; line 0 = home, AMSL; the .plan's items)
kml         ``.kml``       KML 2.2 LineString, altitudeMode absolute (AMSL), home, zones
geojson     ``.geojson``   RFC 7946 FeatureCollection, 3-D LineString (alt relative to home),
                           metrics in properties
csv         ``.csv``       ``x,y,z,lon,lat,alt`` (local metres, WGS84, alt AMSL)
=========== ============== =============================================================

Waypoints on straight runs are merged (`eaoa.export.merge`; ``MissionOptions(merge=False)`` for
one per path vertex). Lon/lat come from the scenario's projection (SPEC §1), the same numbers in
every format (9 decimals), so the formats agree with each other. The output is deterministic (no
timestamps, fixed decimals, sorted keys) and written atomically — all files of a split mission
or none.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path as FsPath
from types import MappingProxyType
from typing import IO, Any

from eaoa.errors import ExportError
from eaoa.export import dji_wpml, litchi, mavlink
from eaoa.export.common import (
    ExportFormat,
    GeoMission,
    MissionOptions,
    atomic_write_many,
    dumps_json,
    geo_mission,
    mission_geodetic,
    refuse_terrain,
    split_mission,
)
from eaoa.export.csv import render_csv
from eaoa.export.dji_wpml import _check_height_mode, render_dji_wpml, resolve_drone
from eaoa.export.geojson import render_geojson
from eaoa.export.kml import render_kml
from eaoa.export.litchi import LITCHI_MAX_WAYPOINTS, render_litchi
from eaoa.export.mavlink import check_firmware, mission_items
from eaoa.export.qgc_plan import render_plan
from eaoa.export.survey import photo_plan
from eaoa.export.wpl import render_waypoints
from eaoa.path import Path
from eaoa.scenario.sanity import WAYPOINT_LIMITS
from eaoa.scenario.types import Scenario

__all__ = [
    "EXPORT_FORMATS",
    "ExportFormat",
    "MissionOptions",
    "export_mission",
    "format_for_suffix",
    "mission_files",
    "mission_geodetic",
    "render_mission",
    "resolve_format",
    "sortie_files",
    "validate_options",
]


EXPORT_FORMATS: Mapping[str, ExportFormat] = MappingProxyType(
    {
        f.name: f
        for f in (
            ExportFormat("dji-wpml", ".kmz", "DJI WPML 1.0.6 KMZ", render_dji_wpml, 65536,
                         corners=True, check=dji_wpml.check_options),
            ExportFormat("litchi", ".csv", "Litchi mission CSV", render_litchi,
                         LITCHI_MAX_WAYPOINTS, check=litchi.check_options),
            ExportFormat("plan", ".plan", "QGroundControl Plan (JSON)", render_plan,
                         corners=True, firmware=True, check=mavlink.check_options),
            ExportFormat("waypoints", ".waypoints", "QGC WPL 110 mission", render_waypoints,
                         corners=True, firmware=True, check=mavlink.check_options),
            ExportFormat("kml", ".kml", "KML 2.2 (Google Earth)", render_kml,
                         check=refuse_terrain("kml")),
            ExportFormat("geojson", ".geojson", "GeoJSON (RFC 7946)", render_geojson,
                         check=refuse_terrain("geojson")),
            ExportFormat("csv", ".csv", "CSV x,y,z,lon,lat,alt", render_csv,
                         check=refuse_terrain("csv")),
        )
    }
)


def _format(fmt: str, unknown: str = "unknown export format {fmt!r}") -> ExportFormat:
    """The registered format ``fmt`` names (case, spaces and a leading dot ignored); an
    `ExportError` beginning with ``unknown`` (``{fmt!r}`` filled in) and the choices."""
    key = str(fmt).strip().lower().lstrip(".")
    if key not in EXPORT_FORMATS:
        raise ExportError(f"{unknown.format(fmt=fmt)}: choose one of {', '.join(EXPORT_FORMATS)}")
    return EXPORT_FORMATS[key]


def format_for_suffix(filename: str | os.PathLike[str]) -> str | None:
    """The format whose usual suffix ``filename`` has (``mission.plan`` -> ``"plan"``), or None."""
    suffix = os.path.splitext(os.fspath(filename))[1].lower()
    if suffix == ".json":
        return "geojson"
    if suffix == ".csv":
        return "csv"  # the plain CSV; Litchi's is chosen with --format litchi
    return next((f.name for f in EXPORT_FORMATS.values() if f.suffix == suffix), None)


def resolve_format(fmt: str | None, out: str) -> ExportFormat:
    """The export format (`EXPORT_FORMATS`, looked up at each call: a format registered later
    counts): ``fmt`` when given, else the one the suffix of ``out`` names (``-``: none).

    Raises `ExportError` (a `UserInputError`) for an unknown format or a suffix that names none.
    """
    if fmt is not None:
        return _format(fmt, "--format {fmt!r} is unknown")
    found = format_for_suffix(out) if out != "-" else None
    if found is None:
        raise ExportError(
            f"--format is missing and the suffix of --out '{out}' names no format: "
            f"give --format {'|'.join(EXPORT_FORMATS)}"
        )
    return EXPORT_FORMATS[found]


def validate_options(fmt: str, options: MissionOptions, scenario: Scenario | None = None) -> None:
    """Check what can be checked before planning (`ExportError` naming the choices): the
    format, the firmware, the DJI drone, payload and height mode, the waypoint limit, overlaps,
    hold time and speeds; with the scenario also the side overlap its grid gives."""
    spec = _format(fmt)
    check_firmware(options.firmware)  # the options every format reads, named or not
    if options.drone is not None or options.payload is not None:
        resolve_drone(options.drone, options.payload)
    _check_height_mode(options.height_mode)
    options.check_values()
    if spec.check is not None:  # the format's own (`ExportFormat.check`)
        spec.check(options)
    if options.max_waypoints is not None and int(options.max_waypoints) < 2:
        raise ExportError(
            f"--max-waypoints {options.max_waypoints} cannot be met: a mission needs at least 2 "
            "waypoints per file (each file starts where the one before ended)"
        )
    _limit(spec, options)
    for name, v in (
        ("--front-overlap", options.front_overlap),
        ("--side-overlap", options.side_overlap),
    ):
        if v is not None and not (0.0 <= float(v) < 1.0):
            raise ExportError(f"{name} {v!r}: must be a fraction in [0, 1), e.g. 0.75")
    if scenario is not None and options.side_overlap is not None:
        photo_plan(scenario, options.front_overlap or 0.0, options.side_overlap)


def _limit(spec: ExportFormat, options: MissionOptions) -> int | None:
    limit = options.max_waypoints
    if limit is None:
        return spec.max_waypoints
    limit = int(limit)
    if spec.max_waypoints is not None and limit > spec.max_waypoints:
        raise ExportError(
            f"--max-waypoints {limit}: {spec.description} takes at most {spec.max_waypoints}"
        )
    return limit


def render_mission(
    path: Path,
    scenario: Scenario,
    fmt: str,
    *,
    method: str = "eaoa",
    metrics: dict[str, Any] | None = None,
    options: MissionOptions | None = None,
) -> str | bytes:
    """The content `export_mission` would write for a mission of one file (same arguments, no
    file); `ExportError` when the mission must be split (use `mission_files`)."""
    parts = mission_parts(path, scenario, fmt, options=options)
    if len(parts) > 1:
        raise ExportError(
            f"the mission has {sum(len(p) for p in parts) - len(parts) + 1} waypoints, more than "
            f"{_format(fmt).description} takes in one file: write it to a file to split it"
        )
    return _format(fmt).render(parts[0], method=method, metrics=metrics)


def mission_parts(
    path: Path, scenario: Scenario, fmt: str, *, options: MissionOptions | None = None,
    flown=None,
) -> list[GeoMission]:
    """The mission split at the format's (or ``options.max_waypoints``') waypoint limit;
    ``flown`` the flown mission (`eaoa.flown.mission.FlownMission`) of ``path`` when it has
    been built (and priced) already, so that it is written as it is."""
    spec = _format(fmt)
    options = options or MissionOptions()
    if spec.check is not None:  # what the format cannot carry (`validate_options` says so too)
        spec.check(options)
    # autopilots cut corners: radii and stops that keep the flown path clear (SPEC §13)
    mission: GeoMission = geo_mission(path, scenario, options, fmt=spec, flown=flown)
    parts = split_mission(mission, _limit(spec, options))
    if spec.firmware:
        parts = _fit_autopilot(mission, parts, options)
    return parts


def _fit_autopilot(
    mission: GeoMission, parts: list[GeoMission], options: MissionOptions
) -> list[GeoMission]:
    """Parts whose MAVLink items (home included) fit the firmware's mission storage
    (`eaoa.scenario.sanity.WAYPOINT_LIMITS`: ArduPilot 700, PX4 2000): a longer mission is split
    further, each part again from home and back (SPEC §14: split, not refused)."""
    cap = WAYPOINT_LIMITS[check_firmware(options.firmware)].max_items
    limit = options.max_waypoints or len(mission)
    while True:
        worst = max(len(mission_items(p)) + 1 for p in parts)
        if worst <= cap:
            return parts
        limit = max(2, min(limit, max(len(p) for p in parts)) - (worst - cap))
        parts = split_mission(mission, limit)


def part_file_names(out_file: str | os.PathLike[str], n_parts: int) -> list[FsPath]:
    """``name.ext`` for one part, else ``name-1.ext``, ``name-2.ext``, ..."""
    target = FsPath(os.fspath(out_file))
    if n_parts == 1:
        return [target]
    return [target.with_name(f"{target.stem}-{k}{target.suffix}") for k in range(1, n_parts + 1)]


def mission_files(
    path: Path,
    scenario: Scenario,
    fmt: str,
    out_file: str | os.PathLike[str],
    *,
    method: str = "eaoa",
    metrics: dict[str, Any] | None = None,
    options: MissionOptions | None = None,
) -> dict[FsPath, str | bytes]:
    """The files `export_mission` writes: {file name: content}, in flight order."""
    spec = _format(fmt)
    parts = mission_parts(path, scenario, fmt, options=options)
    names = part_file_names(out_file, len(parts))
    return {
        name: spec.render(part, method=method, metrics=metrics)
        for name, part in zip(names, parts, strict=True)
    }


def export_mission(
    path: Path,
    scenario: Scenario,
    fmt: str,
    out_file: str | os.PathLike[str] | IO[str],
    *,
    method: str = "eaoa",
    metrics: dict[str, Any] | None = None,
    options: MissionOptions | None = None,
) -> list[FsPath]:
    """Write the planned mission for a ground station or flight app (SPEC §10, §17).

    Parameters
    ----------
    path : Path
        The planned path in the local frame (x east, y north, z = height above the take-off
        ground), with the kind of each segment. [m]
    scenario : Scenario
        Gives the projection (``projection_origin``), home (``home``, alt AMSL [m]), area,
        no-fly zones, camera and UAV speed [m/s]. A scenario without origin cannot be exported.
    fmt : str
        One of `EXPORT_FORMATS`.
    out_file : path-like or stream
        A file name, or an open stream (text; binary for ``dji-wpml``) for a one-file mission.
        A mission over the format's waypoint limit (``options.max_waypoints``, else the app's:
        Litchi 99) goes to ``name-1.ext``, ``name-2.ext``, ... (consecutive files share the
        point where one ends and the next starts). Files are written atomically, all or none.
    method : str
        The planner's method name, recorded in the file where the format has room for it.
    metrics : dict, optional
        The mission's metrics (SPEC §7) for the GeoJSON properties and KML ExtendedData.
    options : MissionOptions, optional
        Firmware, overlaps, gimbal, holds, speeds, DJI drone/payload/height mode, waypoint limit.

    Returns
    -------
    list of pathlib.Path
        The files written (empty for a stream).

    Raises
    ------
    ExportError
        Unknown format or option, no origin, empty path, a limit that cannot be met, a folder
        that does not exist.
    """
    if hasattr(out_file, "write"):
        content = render_mission(
            path, scenario, fmt, method=method, metrics=metrics, options=options
        )
        out_file.write(content)
        return []
    files = mission_files(
        path, scenario, fmt, out_file, method=method, metrics=metrics, options=options
    )
    atomic_write_many(files)
    return list(files)


def sortie_files(
    sorties: list,
    scenario: Scenario,
    fmt: str,
    out_file: str | os.PathLike[str],
    *,
    method: str = "eaoa",
    budget_kj: float | None = None,
    options: MissionOptions | None = None,
    vehicle: str | None = None,
    payload_kg: float | None = None,
) -> dict[FsPath, str | bytes]:
    """The files of a mission flown in sorties (`eaoa.planners.sorties.split_sorties`, or
    `eaoa.flown.sorties.vehicle_sorties`' priced sorties, whose flown missions are written as
    they were priced): one mission per sortie, ``name-sortie-1.ext``, ``name-sortie-2.ext``, ...
    (each split further at the format's waypoint limit: ``name-sortie-1-1.ext``, ...), and
    ``name-sorties.json`` with the vehicle and payload, each sortie's files, coverage vertices,
    energy [kJ] (and, priced by a vehicle, time [s] and battery share [%]) and resume point
    (lat, lon [deg], height above home [m]). Write them with `atomic_write_many` (all or none)."""
    spec = _format(fmt)
    target = FsPath(os.fspath(out_file))
    files: dict[FsPath, str | bytes] = {}
    summary = []
    for item in sorties:
        s = getattr(item, "sortie", item)
        report = getattr(item, "report", None)
        base = target.with_name(f"{target.stem}-sortie-{s.index}{target.suffix}")
        metrics = {"energy_kj": float(s.energy_kj), "length_m": float(s.coverage.length_m)}
        parts = mission_parts(s.mission, scenario, fmt, options=options,
                              flown=getattr(item, "flown", None))
        names = part_file_names(base, len(parts))
        for name, part in zip(names, parts, strict=True):
            files[name] = spec.render(part, method=method, metrics=metrics)
        lon, lat, alt_rel, _ = mission_geodetic(s.coverage, scenario)
        entry = {
            "sortie": s.index,
            "files": [n.name for n in names],
            "coverage_vertices": [int(s.start), int(s.stop)],
            "energy_kj": float(s.energy_kj),
            "resume": {"lat": float(lat[0]), "lon": float(lon[0]), "alt_rel_m": float(alt_rel[0])},
            "stop": {"lat": float(lat[-1]), "lon": float(lon[-1]), "alt_rel_m": float(alt_rel[-1])},
        }
        if report is not None:
            entry.update(time_s=float(report.time_s), battery_pct=float(report.battery_pct),
                         waypoints=sum(len(p) for p in parts) - (len(parts) - 1))
        summary.append(entry)
    doc = {
        "scenario": scenario.name,
        "method": method,
        "format": spec.name,
        "budget_kj": None if budget_kj is None else float(budget_kj),
        "vehicle": vehicle,
        "payload_kg": None if payload_kg is None else float(payload_kg),
        "sorties": summary,
    }
    files[target.with_name(f"{target.stem}-sorties.json")] = dumps_json(doc)
    return files
