"""Readers of geographic polygon and obstacle files (SPEC §9): GeoJSON, KML, QGC WPL 110.

Every reader returns WGS84 lon/lat [deg] rings (closing vertex dropped, holes kept) and, when the
format holds one, the home position. Projection to local metres is the loader's business
(`eaoa.scenario.load`, with `eaoa.geo.LocalProjection`).

Errors are `eaoa.errors.ScenarioError` with one line: ``"<file>: <problem>"``.
"""

from __future__ import annotations

import json
import logging
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from eaoa.errors import ScenarioError, UserInputError
from eaoa.safeio import WPL_FIELDS, not_text, read_zip_member

__all__ = [
    "POLYGON_SUFFIXES",
    "GeoFeature",
    "LonLatPolygon",
    "PolygonFile",
    "read_geojson_features",
    "read_geojson_polygons",
    "read_kml_polygons",
    "read_plan_polygons",
    "read_polygon_file",
    "read_wpl_polygon",
]

log = logging.getLogger(__name__)

Ring = tuple[tuple[float, float], ...]

#: How each format orders the two numbers of a position (named in messages).
ORDER_GEOJSON = "[lon, lat]"
ORDER_KML = "lon,lat[,alt]"
ORDER_WPL = "lat, lon (columns 9 and 10)"
ORDER_PLAN = "[lat, lon]"


#: File suffixes of polygon files and the reader of each.
POLYGON_SUFFIXES: tuple[str, ...] = (".geojson", ".json", ".kml", ".kmz", ".waypoints", ".plan")

#: What each suffix promises, for the message of a file that is something else.
_FORMAT_NAMES = {".geojson": "a GeoJSON file", ".json": "a JSON file", ".kml": "a KML file",
                 ".waypoints": "a QGC WPL file", ".plan": "a QGroundControl plan"}


@dataclass(frozen=True)
class LonLatPolygon:
    """A polygon in lon/lat [deg]: exterior ring and holes, each without the closing vertex."""

    exterior: Ring
    holes: tuple[Ring, ...] = ()


@dataclass(frozen=True)
class PolygonFile:
    """What a polygon file holds: its polygons and, for QGC WPL, the home row.

    ``home`` is (lon [deg], lat [deg], alt [m above mean sea level]) or None.
    """

    path: Path
    polygons: tuple[LonLatPolygon, ...]
    home: tuple[float, float, float] | None = None
    order: str = ORDER_GEOJSON  #: the format's order of a position's numbers, for messages


@dataclass(frozen=True)
class GeoFeature:
    """One GeoJSON feature: geometry type, its lon/lat coordinates, its properties.

    ``coordinates`` is (lon, lat) for a Point, or a `LonLatPolygon` for a Polygon.
    """

    index: int
    geometry: str
    coordinates: Any
    properties: dict[str, Any] = field(default_factory=dict)


def _err(path: os.PathLike | str, msg: str) -> ScenarioError:
    return ScenarioError(f"{path}: {msg}")


def _read_text(path: Path) -> str:
    if not path.exists():
        raise _err(path, "no such file")
    if path.is_dir():
        raise _err(path, "is a directory, not a file")
    try:
        text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError as e:
        expected = _FORMAT_NAMES.get(path.suffix.lower(), "a text file")
        raise _err(path, f"{not_text(path, expected)} ({e.reason} at byte {e.start})") from e
    except OSError as e:
        raise _err(path, f"cannot read ({e.strerror})") from e
    if not text.strip():
        raise _err(path, "empty file")
    return text


def _lonlat(
    path: Path, where: str, lon: Any, lat: Any, order: str = ORDER_GEOJSON
) -> tuple[float, float]:
    try:
        lon_f, lat_f = float(lon), float(lat)
    except (TypeError, ValueError):
        raise _err(path, f"{where}: coordinates must be numbers, got {lon!r}, {lat!r}") from None
    if not (math.isfinite(lon_f) and math.isfinite(lat_f)):
        raise _err(path, f"{where}: coordinates must be finite")
    if not -180 <= lon_f <= 180:
        raise _err(path, f"{where}: longitude {lon_f:g} is outside [-180, 180]")
    if not -90 <= lat_f <= 90:
        hint = (
            f"; the coordinates look swapped (this format's order is {order})"
            if -90 <= lon_f <= 90
            else ""
        )
        raise _err(path, f"{where}: latitude {lat_f:g} is outside [-90, 90]{hint}")
    return lon_f, lat_f


def _fast_ring(points) -> list[tuple[float, float]] | None:
    """The (lon, lat) of ``points`` at once (a traced boundary has 10^5 vertices), None when
    one is not a finite number in range (`_lonlat` then names it)."""
    try:
        a = np.array([p[:2] for p in points], dtype=float)
    except (TypeError, ValueError):
        return None
    if a.ndim != 2 or a.shape[1] != 2 or not np.isfinite(a).all():
        return None
    if not ((np.abs(a[:, 0]) <= 180).all() and (np.abs(a[:, 1]) <= 90).all()):
        return None
    return list(zip(a[:, 0].tolist(), a[:, 1].tolist(), strict=True))


def _ring(path: Path, where: str, points, order: str = ORDER_GEOJSON) -> Ring:
    """A ring of (lon, lat), closing vertex dropped, at least 3 distinct vertices."""
    ring = _fast_ring(points)
    if ring is None:  # a bad vertex: found one at a time, for its message
        ring = [_lonlat(path, f"{where}[{i}]", *p[:2], order=order) for i, p in enumerate(points)]
    if len(ring) >= 2 and ring[0] == ring[-1]:
        ring.pop()
    if len(set(ring)) < 3:
        raise _err(path, f"{where}: a polygon needs at least 3 vertices, got {len(set(ring))}")
    return tuple(ring)


# --------------------------------------------------------------------------- GeoJSON


def _load_geojson(path: Path) -> Any:
    text = _read_text(path)
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        raise _err(path, f"not JSON (line {e.lineno}, column {e.colno}: {e.msg})") from e


def _geojson_polygon(path: Path, where: str, coords: Any) -> LonLatPolygon:
    if not isinstance(coords, list) or not coords:
        raise _err(path, f"{where}: Polygon coordinates must be a non-empty list of rings")
    rings = []
    for k, ring in enumerate(coords):
        if not isinstance(ring, list) or not all(
            isinstance(p, list | tuple) and len(p) >= 2 for p in ring
        ):
            raise _err(path, f"{where}.coordinates[{k}]: a ring is a list of [lon, lat] positions")
        rings.append(_ring(path, f"{where}.coordinates[{k}]", ring))
    return LonLatPolygon(rings[0], tuple(rings[1:]))


def _geometries(path: Path, doc: Any) -> list[tuple[int, str, dict[str, Any], dict[str, Any]]]:
    """(feature index, key path, geometry, properties) of every geometry in a GeoJSON doc."""
    if not isinstance(doc, dict) or "type" not in doc:
        raise _err(path, "not GeoJSON (no top-level 'type')")
    kind = doc["type"]
    if kind == "FeatureCollection":
        feats = doc.get("features")
        if not isinstance(feats, list):
            raise _err(path, "FeatureCollection without a 'features' list")
        out = []
        for i, f in enumerate(feats):
            if not isinstance(f, dict) or f.get("type") != "Feature":
                raise _err(path, f"features[{i}]: not a Feature")
            out.append((i, f"features[{i}].geometry", f.get("geometry"), f.get("properties")))
    elif kind == "Feature":
        out = [(0, "geometry", doc.get("geometry"), doc.get("properties"))]
    else:
        out = [(0, "", doc, {})]
    result = []
    for i, where, geom, props in out:
        if geom is None:
            log.warning("%s: %s is null; skipped", path, where or "geometry")
            continue
        if not isinstance(geom, dict) or "type" not in geom:
            raise _err(path, f"{where or 'geometry'}: not a GeoJSON geometry")
        if props is not None and not isinstance(props, dict):
            raise _err(path, f"features[{i}].properties: must be an object")
        if geom["type"] == "GeometryCollection":
            for k, g in enumerate(geom.get("geometries") or []):
                result.append((i, f"{where}.geometries[{k}]".lstrip("."), g, props or {}))
        else:
            result.append((i, where, geom, props or {}))
    return result


def read_geojson_polygons(path: os.PathLike | str) -> PolygonFile:
    """Polygons of a GeoJSON file (RFC 7946, lon/lat): Polygon, MultiPolygon, Feature,
    FeatureCollection (or GeometryCollection); holes kept; other geometries skipped (logged)."""
    path = Path(path)
    doc = _load_geojson(path)
    polys: list[LonLatPolygon] = []
    for _, where, geom, _props in _geometries(path, doc):
        name = where or geom["type"]
        if geom["type"] == "Polygon":
            polys.append(_geojson_polygon(path, name, geom.get("coordinates")))
        elif geom["type"] == "MultiPolygon":
            coords = geom.get("coordinates")
            if not isinstance(coords, list):
                raise _err(path, f"{name}: MultiPolygon coordinates must be a list")
            for k, c in enumerate(coords):
                polys.append(_geojson_polygon(path, f"{name}.coordinates[{k}]", c))
        else:
            log.warning("%s: %s is a %s, not a polygon; skipped", path, name, geom["type"])
    if not polys:
        raise _err(path, "no Polygon or MultiPolygon in the file")
    return PolygonFile(path, tuple(polys))


def read_geojson_features(path: os.PathLike | str) -> list[GeoFeature]:
    """The Point and Polygon features of a GeoJSON file (obstacles, SPEC §3), lon/lat.

    MultiPoint/MultiPolygon features are split into one feature per part (same properties).
    """
    path = Path(path)
    doc = _load_geojson(path)
    out: list[GeoFeature] = []
    for i, where, geom, props in _geometries(path, doc):
        kind, coords = geom["type"], geom.get("coordinates")
        if kind == "Point":
            if not isinstance(coords, list) or len(coords) < 2:
                raise _err(path, f"{where}: a Point is [lon, lat]")
            out.append(GeoFeature(i, "Point", _lonlat(path, where, *coords[:2]), dict(props)))
        elif kind == "MultiPoint":
            for k, c in enumerate(coords or []):
                out.append(
                    GeoFeature(i, "Point", _lonlat(path, f"{where}[{k}]", *c[:2]), dict(props))
                )
        elif kind == "Polygon":
            out.append(GeoFeature(i, "Polygon", _geojson_polygon(path, where, coords), dict(props)))
        elif kind == "MultiPolygon":
            for k, c in enumerate(coords or []):
                out.append(
                    GeoFeature(
                        i,
                        "Polygon",
                        _geojson_polygon(path, f"{where}.coordinates[{k}]", c),
                        dict(props),
                    )
                )
        else:
            raise _err(path, f"{where}: {kind} is not an obstacle (use Point or Polygon)")
    if not out:
        raise _err(path, "no Point or Polygon feature in the file")
    return out


# --------------------------------------------------------------------------- KML


def _kml_coords(path: Path, where: str, text: str | None) -> Ring:
    if not text or not text.strip():
        raise _err(path, f"{where}: empty <coordinates>")
    points = []
    for k, tup in enumerate(text.split()):
        parts = tup.split(",")
        if len(parts) < 2:
            raise _err(path, f"{where}: coordinate {k} {tup!r} is not lon,lat[,alt]")
        if len(parts) > 2 and not math.isfinite(_number(parts[2], float("nan"))):
            raise _err(path, f"{where}: coordinate {k} {tup!r}: the altitude must be a finite number")
        points.append(parts[:2])
    return _ring(path, where, points, order=ORDER_KML)


def _number(text: str, default: float) -> float:
    try:
        return float(text)
    except ValueError:
        return default


def read_kml_polygons(path: os.PathLike | str) -> PolygonFile:
    """Polygons of a KML file (every ``<Polygon>``, ``outerBoundaryIs`` / ``innerBoundaryIs``),
    lon/lat; the KML namespace version does not matter. A ``.kmz`` is read through its
    ``doc.kml`` (or first ``.kml``), after its uncompressed size is checked (`eaoa.safeio`)."""
    path = Path(path)
    if path.suffix.lower() == ".kmz":
        return _read_kml(path, _kmz_text(path))
    return _read_kml(path, _read_text(path))


def _kmz_text(path: Path) -> str:
    """The KML inside a KMZ (``doc.kml`` or the first ``.kml``), its size checked first."""
    if not path.is_file():
        raise _err(path, "no such file")
    try:
        name, data = read_zip_member(path, ".kml")
    except UserInputError as e:
        raise ScenarioError(str(e)) from None
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise _err(path, f"{name}: not a text KML ({e.reason} at byte {e.start})") from None


def _read_kml(path: Path, text: str) -> PolygonFile:
    from lxml import etree

    parser = etree.XMLParser(resolve_entities=False, no_network=True, remove_comments=True,
                             huge_tree=False)
    try:
        root = etree.fromstring(text.encode("utf-8"), parser)
    except etree.XMLSyntaxError as e:
        raise _err(path, f"not KML (XML error at line {e.lineno}: {e.msg})") from e
    if etree.QName(root).localname != "kml":
        raise _err(path, f"not KML (root element is <{etree.QName(root).localname}>)")

    def local(node, name: str):
        return node.xpath(f"./*[local-name()='{name}']")

    polys = []
    for n, poly in enumerate(root.xpath("//*[local-name()='Polygon']")):
        where = f"Polygon {n + 1} (line {poly.sourceline})"
        rings = []
        for boundary in ("outerBoundaryIs", "innerBoundaryIs"):
            for b in local(poly, boundary):
                for lr in local(b, "LinearRing"):
                    coords = local(lr, "coordinates")
                    rings.append(
                        (boundary, _kml_coords(path, where, coords[0].text if coords else None))
                    )
        outer = [r for b, r in rings if b == "outerBoundaryIs"]
        if len(outer) != 1:
            raise _err(path, f"{where}: needs exactly one outerBoundaryIs, got {len(outer)}")
        polys.append(LonLatPolygon(outer[0], tuple(r for b, r in rings if b == "innerBoundaryIs")))
    if not polys:
        raise _err(path, "no <Polygon> in the KML file")
    return PolygonFile(path, tuple(polys), order=ORDER_KML)


# --------------------------------------------------------------------------- QGC WPL 110

#: MAV_CMD values whose row carries a position: NAV_WAYPOINT, LOITER_*, LAND, TAKEOFF, SPLINE.
_POSITIONAL_COMMANDS = frozenset({16, 17, 18, 19, 21, 22, 31, 82})


def read_wpl_polygon(path: os.PathLike | str) -> PolygonFile:
    """A polygon from a QGC WPL 110 ``.waypoints`` file.

    Line 0 after the header is the home (lat, lon, alt AMSL); the lat/lon of the other rows are
    the polygon's vertices, in order. Rows of non-positional commands (e.g. return to launch) are
    skipped. Fields are tab separated (any whitespace accepted):
    ``index current frame command p1 p2 p3 p4 lat lon alt autocontinue``.
    """
    path = Path(path)
    lines = _read_text(path).splitlines()
    header = lines[0].strip()
    if not header.startswith("QGC WPL"):
        raise _err(path, f"line 1: not a QGC WPL file (header {header[:30]!r})")
    if header.split()[-1] != "110":
        raise _err(path, f"line 1: unsupported version {header!r} (expected 'QGC WPL 110')")
    home = None
    ring = []
    for n, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        fields = line.split()
        if len(fields) != 12:
            raise _err(path, f"line {n}: expected 12 tab-separated fields, got {len(fields)}")
        try:
            values = [float(f) for f in fields]
            command = int(fields[3])
        except ValueError:
            raise _err(path, f"line {n}: the 12 fields must be numbers (command an integer)") from None
        for k, v in enumerate(values):
            if not math.isfinite(v):
                raise _err(path, f"line {n}: {WPL_FIELDS[k]} must be finite, got {fields[k]!r}")
        lat, lon, alt = values[8:11]
        lon, lat = _lonlat(path, f"line {n}", lon, lat, order=ORDER_WPL)
        if home is None:
            home = (lon, lat, alt)
        elif command in _POSITIONAL_COMMANDS and not (lat == 0 and lon == 0):
            ring.append((lon, lat))
        else:
            log.info("%s: line %d: command %d has no position; skipped", path, n, command)
    if home is None:
        raise _err(path, "no waypoint rows (line 0 = home, then the polygon's vertices)")
    if len(ring) >= 2 and ring[0] == ring[-1]:
        ring.pop()
    if len(set(ring)) < 3:
        raise _err(
            path, f"a polygon needs at least 3 vertices after the home row, got {len(set(ring))}"
        )
    return PolygonFile(path, (LonLatPolygon(tuple(ring)),), home, order=ORDER_WPL)


# --------------------------------------------------------------------------- QGC .plan

#: ComplexItem types of a QGroundControl plan whose ``polygon`` is an area: survey (QGC's
#: "Survey" pattern) and structure scan.
_PLAN_AREA_ITEMS = ("survey", "StructureScan")


def read_plan_polygons(path: os.PathLike | str) -> PolygonFile:
    """The area from a QGroundControl ``.plan`` (JSON): the ``polygon`` of each survey (and
    structure-scan) ComplexItem, ``[[lat, lon], ...]``; a plan without survey gives its geofence
    inclusion polygons instead (so that an ``eaoa export`` plan reads back as its area). Home is
    ``mission.plannedHomePosition`` [lat, lon, alt AMSL], which QGroundControl requires: a plan
    without it is refused."""
    path = Path(path)
    try:
        doc = json.loads(_read_text(path))
    except json.JSONDecodeError as e:
        raise _err(path, f"not JSON: {e.msg} at line {e.lineno} column {e.colno}") from None
    if not isinstance(doc, dict) or doc.get("fileType") != "Plan":
        raise _err(path, "not a QGroundControl plan (fileType 'Plan' is missing)")
    mission = doc.get("mission")
    if not isinstance(mission, dict):
        raise _err(path, "mission: missing (a QGroundControl plan has one)")
    home_v = mission.get("plannedHomePosition")
    if not isinstance(home_v, list) or len(home_v) < 3 or home_v[2] is None:
        raise _err(path, "mission.plannedHomePosition: missing or not [lat, lon, alt] (home)")
    hlon, hlat = _lonlat(
        path, "mission.plannedHomePosition", home_v[1], home_v[0], order=ORDER_PLAN
    )
    try:
        halt = float(home_v[2])
    except (TypeError, ValueError):
        raise _err(path, "mission.plannedHomePosition: altitude must be a number") from None
    if not math.isfinite(halt):
        raise _err(path, f"mission.plannedHomePosition: altitude must be finite, got {halt!r}")
    polygons = []
    items = mission.get("items") or []
    for k, item in enumerate(items if isinstance(items, list) else []):
        if not isinstance(item, dict) or item.get("type") != "ComplexItem":
            continue
        if item.get("complexItemType") not in _PLAN_AREA_ITEMS:
            continue
        where = f"mission.items[{k}].polygon"
        poly = item.get("polygon")
        if not isinstance(poly, list):
            raise _err(path, f"{where}: missing")
        pairs = _pairs(path, where, poly)
        polygons.append(
            LonLatPolygon(_ring(path, where, [(q[1], q[0]) for q in pairs], order=ORDER_PLAN))
        )
    if not polygons:
        fence = (doc.get("geoFence") or {}).get("polygons") or []
        for k, f in enumerate(fence):
            if isinstance(f, dict) and f.get("inclusion") is True:
                where = f"geoFence.polygons[{k}].polygon"
                pairs = _pairs(path, where, f.get("polygon"))
                polygons.append(
                    LonLatPolygon(
                        _ring(path, where, [(q[1], q[0]) for q in pairs], order=ORDER_PLAN)
                    )
                )
    if not polygons:
        raise _err(path, "no survey polygon (and no inclusion geofence) to take the area from")
    return PolygonFile(path, tuple(polygons), (hlon, hlat, halt), order=ORDER_PLAN)


def _pairs(path: Path, where: str, value: Any) -> list[tuple[Any, Any]]:
    if not isinstance(value, list) or not all(isinstance(q, list) and len(q) >= 2 for q in value):
        raise _err(path, f"{where}: must be a list of [lat, lon]")
    return [(q[0], q[1]) for q in value]


_READERS = {
    ".geojson": read_geojson_polygons,
    ".json": read_geojson_polygons,
    ".kml": read_kml_polygons,
    ".kmz": read_kml_polygons,
    ".waypoints": read_wpl_polygon,
    ".plan": read_plan_polygons,
}


def read_polygon_file(path: os.PathLike | str) -> PolygonFile:
    """Read a polygon file, the format chosen by its suffix (see `POLYGON_SUFFIXES`)."""
    path = Path(path)
    reader = _READERS.get(path.suffix.lower())
    if reader is None:
        raise _err(
            path,
            f"unknown polygon file type {path.suffix or '(none)'!r}; valid: "
            + ", ".join(POLYGON_SUFFIXES),
        )
    return reader(path)
