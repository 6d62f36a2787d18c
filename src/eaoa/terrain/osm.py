"""Obstacles from OpenStreetMap (SPEC §16), read with pyosmium.

``{source: osm, file: FILE.osm.pbf (or .osm), kinds: [building, tree, power]}``: the features
whose outline or position lies within ``margin`` metres (default 30 m) of the area become analytic
solids of `eaoa.scene.solids` (exact for clearance like hand-typed ones):

- **building** (areas — closed ways and multipolygons — tagged ``building=*`` other than ``no``,
  and ``building:part=*``): a `Box` over each outer ring (holes filled: conservative), base
  ``min_height`` (else 0), top = the first of
  1. ``height`` (metres; ``12``, ``12 m``, ``12.5m``, feet as ``40'`` or ``40 ft``),
  2. ``building:levels`` × ``storey_height`` (default 3.0 m) for the walls, plus the roof
     (OSM's Simple 3D Buildings): ``roof:height``, else ``roof:levels`` × ``storey_height``
     when it is > 0, else nothing for ``roof:shape=flat``, else 2.0 m (`ROOF_ALLOWANCE_M`: a
     pitched or unknown roof; ``roof:levels=0`` is a roof without a storey, not a flat one),
  3. the default of the kind, `DEFAULT_HEIGHT_M` (building 10 m; override with ``heights:``).
- **tree** (nodes ``natural=tree``): a `Tree` with top = ``height`` else 10 m; crown radius =
  ``diameter_crown`` / 2 else max(1.5 m, 0.3 × top); crown base = 0.35 × top; trunk radius =
  ``circumference`` / 2π else 0.3 m.
- **power** (nodes ``power=tower`` / ``pole``, ways ``power=line`` / ``minor_line``): a tower is a
  `Cylinder` of radius 2 m, a pole of 0.3 m, top = ``height`` else 30 m (tower) / 10 m (pole);
  each span of a line is a `Box` 1 m wide along the span from the ground to the height of its
  higher end support (the wires sag to an unknown depth, so the space under them is blocked as
  well: conservative; no flight under power lines).

How many buildings each height rule gave is `BuildingHeights` (`read_osm`), which
``plan`` prints as one line and ``plan --json`` lists under ``building_heights``.

Refused with one line: an unreadable file, a scenario without a geographic reference, nothing of
the listed kinds within the area.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import shapely
from shapely.geometry import Polygon

from eaoa.errors import ScenarioError
from eaoa.extras import require
from eaoa.geo import LocalProjection
from eaoa.scene.solids import Box, Cylinder, Obstacle, Tree
from eaoa.terrain.locate import NEAR_M, describe_offset

__all__ = [
    "DEFAULT_HEIGHT_M", "HEIGHT_RULES", "KINDS", "ROOF_ALLOWANCE_M", "BuildingHeights",
    "OsmFeatures", "building_height", "parse_height", "read_osm",
]

KINDS = ("building", "tree", "power")
#: Height of a feature without ``height`` or levels [m].
DEFAULT_HEIGHT_M: dict[str, float] = {
    "building": 10.0,
    "tree": 10.0,
    "tower": 30.0,
    "pole": 10.0,
}
STOREY_HEIGHT_M = 3.0
ROOF_ALLOWANCE_M = 2.0
TOWER_RADIUS_M = 2.0
POLE_RADIUS_M = 0.3
LINE_WIDTH_M = 1.0

_NUM = re.compile(r"^\s*([0-9]+(?:[.,][0-9]+)?)\s*(m|meters?|metres?|ft|feet|'|)\s*$", re.I)
_FEET_INCH = re.compile(r"^\s*([0-9]+)\s*'\s*([0-9]+(?:\.[0-9]+)?)\s*\"\s*$")


def parse_height(text: str | None) -> float | None:
    """An OSM length tag in metres (``12``, ``12.5 m``, ``40'``, ``40 ft``, ``3'6"``); None when
    missing or unreadable."""
    if text is None:
        return None
    m = _FEET_INCH.match(text)
    if m:
        return (float(m.group(1)) * 12 + float(m.group(2))) * 0.0254
    m = _NUM.match(text)
    if not m:
        return None
    v = float(m.group(1).replace(",", "."))
    unit = m.group(2).lower()
    if unit in ("ft", "feet", "'"):
        v *= 0.3048
    return v if math.isfinite(v) else None


def _levels(tags: Mapping[str, str], key: str) -> float | None:
    v = tags.get(key)
    if v is None:
        return None
    try:
        n = float(v.replace(",", "."))
    except ValueError:
        return None
    return n if math.isfinite(n) and n >= 0 else None


#: The rules of `building_height`, in the order they are tried (the keys of the counts that
#: `read_osm` reports in `BuildingHeights`).
HEIGHT_RULES: tuple[str, ...] = (
    "height", "levels+roof:height", "levels+roof:levels", "levels, flat roof",
    "levels+roof allowance", "default",
)

#: How each rule reads in the report line.
_RULE_TEXT = {
    "height": "from height",
    "levels+roof:height": "from building:levels + roof:height",
    "levels+roof:levels": "from building:levels + roof:levels",
    "levels, flat roof": "from building:levels with roof:shape=flat",
    "levels+roof allowance": f"from building:levels + {ROOF_ALLOWANCE_M:g} m of roof",
    "default": "the default",
}


def building_height(
    tags: Mapping[str, str], storey: float = STOREY_HEIGHT_M, default: float | None = None
) -> tuple[float, str]:
    """(top [m], which of `HEIGHT_RULES` gave it), after OSM's Simple 3D Buildings: ``height``
    is the whole building, roof included; else the walls are ``building:levels`` × ``storey``
    and the roof above them is ``roof:height``, else ``roof:levels`` × ``storey`` (when > 0),
    else nothing for ``roof:shape=flat``, else `ROOF_ALLOWANCE_M` (an unknown or pitched roof —
    ``roof:levels=0`` only says the roof has no storey, not that it is flat)."""
    h = parse_height(tags.get("height"))
    if h is not None and h > 0:
        return h, "height"
    lv = _levels(tags, "building:levels")
    if lv is not None and lv > 0:
        walls = lv * storey
        roof_h = parse_height(tags.get("roof:height"))
        if roof_h is not None and roof_h >= 0:
            return walls + roof_h, "levels+roof:height"
        roof_lv = _levels(tags, "roof:levels")
        if roof_lv is not None and roof_lv > 0:
            return walls + roof_lv * storey, "levels+roof:levels"
        if tags.get("roof:shape", "").strip().lower() == "flat":
            return walls, "levels, flat roof"
        return walls + ROOF_ALLOWANCE_M, "levels+roof allowance"
    return (DEFAULT_HEIGHT_M["building"] if default is None else default), "default"


@dataclass(frozen=True)
class BuildingHeights:
    """How many buildings of one OSM file each rule of `building_height` gave their top."""

    key: str  #: the source's key path (``obstacles[2]``)
    file: str  #: the file's name
    counts: Mapping[str, int]  #: rule of `HEIGHT_RULES` → number of buildings
    default_m: float  #: the top the ``default`` rule gives [m]

    @property
    def total(self) -> int:
        return sum(self.counts.values())

    def line(self) -> str:
        """``"obstacles[0]: town.osm.pbf: 41 buildings: 3 from height, 22 from building:levels
        + 2 m of roof, 16 the default 10 m"`` (rules that gave no building left out)."""
        parts = [f"{self.counts[r]} {_RULE_TEXT[r]}" + (f" {self.default_m:g} m" if r == "default"
                                                        else "")
                 for r in HEIGHT_RULES if self.counts.get(r)]
        n = self.total
        return f"{self.key}: {self.file}: {n} building{'s' if n != 1 else ''}: {', '.join(parts)}"

    def as_json(self) -> dict[str, Any]:
        """One item of ``plan --json``'s ``building_heights``."""
        return {"source": self.key, "file": self.file, "buildings": self.total,
                "rules": {r: int(self.counts.get(r, 0)) for r in HEIGHT_RULES},
                "default_m": self.default_m}


@dataclass(frozen=True)
class OsmFeatures:
    """What `read_osm` found: the solids and how the buildings' heights were set."""

    obstacles: tuple[Obstacle, ...]
    buildings: BuildingHeights


def read_osm(
    path: Path,
    proj: LocalProjection | None,
    area: Polygon,
    *,
    kinds: Iterable[str] = KINDS,
    margin: float = 30.0,
    storey_height: float = STOREY_HEIGHT_M,
    heights: Mapping[str, float] | None = None,
    where: str = "obstacles",
) -> OsmFeatures:
    """The OSM features near the area as solids (see the module docstring), with the count of
    buildings per height rule."""
    key = f"{where}.file"
    osmium = require("osmium", "terrain", f"{key}: an OSM file", error=ScenarioError)
    kinds = tuple(kinds)
    bad = [k for k in kinds if k not in KINDS]
    if bad:
        raise ScenarioError(f"{where}.kinds: unknown kind {bad[0]!r}; valid: {', '.join(KINDS)}")
    if proj is None:
        raise ScenarioError(
            f"{key}: OpenStreetMap is lon/lat, but the scenario has no geographic reference: give "
            "origin: {lat, lon, alt} or a geographic area file"
        )
    if not path.is_file():
        raise ScenarioError(f"{key}: {path}: no such file")
    dflt = {**DEFAULT_HEIGHT_M, **(heights or {})}
    reach = area.buffer(margin)
    xmin, ymin, xmax, ymax = reach.bounds
    lon, lat = proj.to_lonlat(np.array([xmin, xmax, xmax, xmin]), np.array([ymin, ymin, ymax, ymax]))
    lon0, lon1, lat0, lat1 = lon.min(), lon.max(), lat.min(), lat.max()

    def in_box(lo: float, la: float) -> bool:
        return lon0 <= lo <= lon1 and lat0 <= la <= lat1

    out: list[Obstacle] = []
    rules = dict.fromkeys(HEIGHT_RULES, 0)
    supports: dict[int, float] = {}
    lines: list[tuple[str, list[tuple[int, float, float]]]] = []
    seen = _Extent()  # of the features of the file read, for a file of somewhere else
    try:
        fp = osmium.FileProcessor(str(path)).with_areas().with_filter(
            osmium.filter.KeyFilter("building", "building:part", "natural", "power")
        )
        for obj in fp:
            tags = {t.k: t.v for t in obj.tags}
            if isinstance(obj, osmium.osm.Node):
                loc = obj.location
                if not loc.valid():
                    continue
                seen.add(loc.lon, loc.lat)
                if not in_box(loc.lon, loc.lat):
                    continue
                pw = tags.get("power")
                if pw in ("tower", "pole"):
                    top = parse_height(tags.get("height")) or dflt[pw]
                    supports[obj.id] = top
                    if "power" in kinds:
                        x, y = proj.to_local(loc.lon, loc.lat)
                        r = TOWER_RADIUS_M if pw == "tower" else POLE_RADIUS_M
                        out.append(Cylinder(float(x), float(y), r, 0.0, top,
                                            name=f"osm power {pw} {obj.id}"))
                elif tags.get("natural") == "tree" and "tree" in kinds:
                    x, y = proj.to_local(loc.lon, loc.lat)
                    out.append(_tree(float(x), float(y), tags, dflt["tree"], obj.id))
            elif isinstance(obj, osmium.osm.Way):
                if tags.get("power") in ("line", "minor_line") and "power" in kinds:
                    nodes = [(n.ref, n.lon, n.lat) for n in obj.nodes if n.location.valid()]
                    if nodes:
                        seen.add_all(np.array([(lo, la) for _, lo, la in nodes]))
                    if any(in_box(lo, la) for _, lo, la in nodes):
                        lines.append((tags["power"], nodes))
            elif isinstance(obj, osmium.osm.Area) and "building" in kinds:
                b = tags.get("building", tags.get("building:part"))
                if b is None or b == "no":
                    continue
                for ring in obj.outer_rings():
                    ll = np.array([(n.lon, n.lat) for n in ring])
                    seen.add_all(ll)
                    if len(ll) < 4 or not np.any((ll[:, 0] >= lon0) & (ll[:, 0] <= lon1)
                                                 & (ll[:, 1] >= lat0) & (ll[:, 1] <= lat1)):
                        continue
                    box = _building(proj, ll, tags, storey_height, dflt["building"], obj, rules)
                    if box is not None and box.footprint().intersects(reach):
                        out.append(box)
    except ScenarioError:
        raise
    except Exception as e:  # osmium raises RuntimeError on a bad file
        msg = str(e).splitlines()[0] if str(e) else type(e).__name__
        raise ScenarioError(f"{key}: {path}: not an OSM file pyosmium can read ({msg})") from None
    for kind, nodes in lines:
        out.extend(_line_walls(proj, kind, nodes, supports, dflt, reach))
    if not out:
        raise ScenarioError(
            f"{key}: {path}: nothing of {', '.join(kinds)} within {margin:g} m of the area"
            + _elsewhere(path, seen, proj, area)
        )
    return OsmFeatures(tuple(out), BuildingHeights(where, path.name, rules, dflt["building"]))


class _Extent:
    """The lon/lat box [deg] of the positions added."""

    def __init__(self) -> None:
        self.box = [math.inf, math.inf, -math.inf, -math.inf]  # lon0, lat0, lon1, lat1

    def add(self, lon: float, lat: float) -> None:
        b = self.box
        b[0], b[1], b[2], b[3] = min(b[0], lon), min(b[1], lat), max(b[2], lon), max(b[3], lat)

    def add_all(self, ll: np.ndarray) -> None:
        if len(ll):
            self.add(float(ll[:, 0].min()), float(ll[:, 1].min()))
            self.add(float(ll[:, 0].max()), float(ll[:, 1].max()))


def _elsewhere(path: Path, seen: _Extent, proj: LocalProjection, area: Polygon) -> str:
    """``": the file covers somewhere else, 600 km north-east of the area (lon .., lat ..)"``
    when its extent (its header's box, else that of the features read) lies farther than
    `eaoa.terrain.locate.NEAR_M` from the area; else "" (the right place, nothing there)."""
    import osmium

    try:
        reader = osmium.io.Reader(str(path), osmium.osm.osm_entity_bits.NOTHING)
        hb = reader.header().box()
        reader.close()
    except Exception:  # pragma: no cover - the file was read just before
        hb = None
    if hb is not None and hb.valid():
        lon0, lat0 = hb.bottom_left.lon, hb.bottom_left.lat
        lon1, lat1 = hb.top_right.lon, hb.top_right.lat
    elif math.isfinite(seen.box[0]):
        lon0, lat0, lon1, lat1 = seen.box
    else:
        return ""
    lon = np.array([lon0, lon1, lon1, lon0])
    lat = np.array([lat0, lat0, lat1, lat1])
    x, y = proj.to_local(lon, lat)
    extent = shapely.MultiPoint(np.column_stack([x, y])).envelope
    if float(area.distance(extent)) <= NEAR_M:
        return ""
    return (f": the file covers somewhere else, {describe_offset(area, extent)} (lon "
            f"{lon0:.4f}..{lon1:.4f}, lat {lat0:.4f}..{lat1:.4f})")


def _tree(x: float, y: float, tags: Mapping[str, str], default: float, oid: int) -> Tree:
    top = parse_height(tags.get("height")) or default
    crown = parse_height(tags.get("diameter_crown"))
    crown_r = crown / 2 if crown else max(1.5, 0.3 * top)
    circ = parse_height(tags.get("circumference"))
    trunk = circ / (2 * math.pi) if circ else 0.3
    return Tree(x, y, top, min(trunk, crown_r), crown_r, 0.35 * top, name=f"osm tree {oid}")


def _building(
    proj: LocalProjection, ll: np.ndarray, tags: Mapping[str, str], storey: float,
    default: float, obj: Any, rules: dict[str, int],
) -> Box | None:
    x, y = proj.to_local(ll[:, 0], ll[:, 1])
    poly = Polygon(np.column_stack([x, y])).buffer(0)
    if poly.geom_type == "MultiPolygon":
        poly = max(poly.geoms, key=lambda g: g.area)
    if poly.is_empty or poly.area < 0.5:
        return None
    poly = shapely.Polygon(poly.exterior).simplify(0.05)
    top, rule = building_height(tags, storey, default)
    base = parse_height(tags.get("min_height")) or 0.0
    if top <= base:
        return None
    rules[rule] += 1
    ring = np.asarray(poly.exterior.coords)[:-1]
    name = f"osm building {obj.orig_id()}" if hasattr(obj, "orig_id") else "osm building"
    try:
        return Box(tuple(map(tuple, ring.tolist())), base, top, name=name)
    except ScenarioError:
        return None


def _line_walls(
    proj: LocalProjection, kind: str, nodes: list[tuple[int, float, float]],
    supports: dict[int, float], dflt: Mapping[str, float], reach: Any,
) -> list[Box]:
    default = dflt["tower" if kind == "line" else "pole"]
    ids = [n[0] for n in nodes]
    ll = np.array([(n[1], n[2]) for n in nodes])
    x, y = proj.to_local(ll[:, 0], ll[:, 1])
    h = np.array([supports.get(i, default) for i in ids])
    out = []
    for k in range(len(ids) - 1):
        p, q = np.array([x[k], y[k]]), np.array([x[k + 1], y[k + 1]])
        seg = shapely.LineString([p, q])
        if seg.length < 1e-6 or not seg.intersects(reach):
            continue
        wall = seg.buffer(LINE_WIDTH_M / 2, cap_style="flat")
        ring = np.asarray(wall.exterior.coords)[:-1]
        out.append(Box(tuple(map(tuple, ring.tolist())), 0.0, float(max(h[k], h[k + 1])),
                       name=f"osm power {kind} {ids[k]}-{ids[k + 1]}"))
    return out
