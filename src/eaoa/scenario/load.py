"""Load a scenario file (SPEC §9) into a validated, frozen `Scenario` in local metres.

``load_scenario(source)`` takes a file path (``.yaml``/``.yml`` or ``.json``) or the name of a
built-in scenario (`eaoa.scenario.builtin`). Every problem is raised as one
`eaoa.errors.ScenarioError` line ``"<file>: <key path>: <problem>"``.

Frames (SPEC §1):

- Inline polygons are local metres (x east, y north), unless ``lonlat: true``.
- File polygons (.geojson/.json, .kml, .waypoints) are lon/lat. When the area is geographic,
  local (0, 0) is the lon/lat centroid of the area polygon (azimuthal equidistant projection,
  `eaoa.geo.LocalProjection`), kept as ``Scenario.projection_origin``; ``home`` is ``origin:``
  if given, else the home row of a ``.waypoints`` area file, else None (exports then refuse).
- A local-metre area with ``origin:`` is centred on the origin: ``projection_origin = home =
  origin`` and ``home_xy = (0, 0)``; geographic no-fly zones and obstacles are then projected
  with it. Without either, geographic inputs are refused.
- Relative paths inside a scenario resolve against the scenario file's folder.
"""

from __future__ import annotations

import json
import logging
import math
import os
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError
from shapely import make_valid
from shapely.geometry import MultiPoint, Point, Polygon
from shapely.geometry.polygon import orient
from shapely.ops import unary_union
from shapely.validation import explain_validity

from eaoa.errors import ScenarioError
from eaoa.geo import LocalProjection
from eaoa.readers import (
    LonLatPolygon,
    read_geojson_features,
    read_polygon_file,
)
from eaoa.scenario import schema as S
from eaoa.scenario.types import (
    UAV,
    Camera,
    EnergySpec,
    FrameSpec,
    GridSpec,
    Origin,
    Scenario,
)
from eaoa.scene.solids import Box, Cylinder, Mesh, Obstacle, Palm, Plate, Tree

__all__ = ["format_validation_error", "load_scenario", "parse_scenario", "read_document"]

log = logging.getLogger(__name__)

#: GeoJSON properties written by map editors (geojson.io, QGIS...) that are not obstacle keys.
_STYLE_PROPERTIES = frozenset(
    {
        "stroke",
        "stroke-width",
        "stroke-opacity",
        "fill",
        "fill-opacity",
        "marker-color",
        "marker-size",
        "marker-symbol",
        "title",
        "description",
        "id",
        "fid",
    }
)


class _Fail(Exception):
    """Internal: a problem at a key path, turned into a ScenarioError with the file name."""

    def __init__(self, key: str, msg: str) -> None:
        super().__init__(msg)
        self.key, self.msg = key, msg


# --------------------------------------------------------------------------- reading the file


class _UniqueKeyLoader(yaml.SafeLoader):
    """SafeLoader that refuses duplicate keys (the later one would silently win)."""


def _mapping(loader: _UniqueKeyLoader, node: yaml.MappingNode, deep: bool = False) -> dict:
    loader.flatten_mapping(node)
    out: dict = {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=deep)
        if key in out:
            raise yaml.constructor.ConstructorError(
                None, None, f"duplicate key {key!r}", key_node.start_mark
            )
        out[key] = loader.construct_object(value_node, deep=deep)
    return out


_UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping)


def read_document(path: Path) -> dict[str, Any]:
    """The top-level mapping of a YAML or JSON file (JSON by the ``.json`` suffix)."""
    if not path.exists():
        raise ScenarioError(f"{path}: no such file")
    if path.is_dir():
        raise ScenarioError(f"{path}: is a directory, not a scenario file")
    try:
        text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError as e:
        raise ScenarioError(f"{path}: not a text file ({e.reason} at byte {e.start})") from e
    except OSError as e:
        raise ScenarioError(f"{path}: cannot read ({e.strerror})") from e
    if not text.strip():
        raise ScenarioError(f"{path}: empty file")
    if path.suffix.lower() == ".json":
        try:
            doc = json.loads(text)
        except json.JSONDecodeError as e:
            raise ScenarioError(
                f"{path}: JSON syntax error at line {e.lineno}, column {e.colno}: {e.msg}"
            ) from e
    else:
        try:
            doc = yaml.load(text, Loader=_UniqueKeyLoader)
        except yaml.YAMLError as e:
            mark = getattr(e, "problem_mark", None) or getattr(e, "context_mark", None)
            where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
            problem = getattr(e, "problem", None) or str(e).splitlines()[0]
            kind = "YAML error" if problem.startswith("duplicate key") else "YAML syntax error"
            raise ScenarioError(f"{path}: {kind}{where}: {problem}") from e
    if doc is None:
        raise ScenarioError(f"{path}: empty file (no content besides comments)")
    if not isinstance(doc, dict):
        raise ScenarioError(
            f"{path}: the top level must be a mapping of keys (name, area, uav...), "
            f"got {type(doc).__name__}"
        )
    return doc


# --------------------------------------------------------------------------- error formatting


def _key_path(parts: Iterable[Any]) -> str:
    """Dotted key path from a pydantic loc: ``uav.speed``, ``obstacles[2].top``.

    Union branch tags are dropped: our own ``<...>`` tags, and the obstacle ``type`` tag that
    pydantic inserts after a list index.
    """
    out = ""
    prev: Any = None
    for p in parts:
        tag = isinstance(p, str) and p.startswith("<")
        skip = tag or (
            isinstance(p, str)
            and p in (*S.OBSTACLE_TYPES, *S.OBSTACLE_SOURCES)
            and isinstance(prev, int)
        )
        prev = prev if tag else p
        if skip:
            continue
        if isinstance(p, int):
            out += f"[{p}]"
        elif isinstance(p, str) and p.isdigit():
            out += f"[{p}]"
        elif p != "":
            out += f".{p}" if out else str(p)
    return out or "(top level)"


def _show(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def format_validation_error(err: ValidationError, prefix: Iterable[Any] = ()) -> str:
    """One line ``"<key path>: <problem>"`` from the first error of a pydantic ValidationError."""
    first = err.errors(include_url=False)[0]
    loc = [*prefix, *first["loc"]]
    ctx = first.get("ctx") or {}
    if first["type"] == "eaoa":
        if ctx.get("key"):
            loc += ctx["key"].split(".")
        return f"{_key_path(loc)}: {ctx['msg']}"
    msg = first["msg"]
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, ") :]
    if first["type"] == "missing":
        msg = "required key is missing"
    elif first["type"] == "extra_forbidden":
        msg = "unknown key"
    elif first["type"] in ("model_type", "model_attributes_type", "dict_type"):
        msg = f"must be a mapping of keys, got {type(first.get('input')).__name__}"
    elif first["type"] in ("union_tag_invalid", "union_tag_not_found") and isinstance(
        first.get("input"), dict
    ) and "source" in first["input"]:
        loc.append("source")
        got = first["input"]["source"]
        msg = f"{_show(got)} is not a valid obstacle source; valid: " + ", ".join(
            S.OBSTACLE_SOURCES
        )
    elif first["type"] in ("union_tag_invalid", "union_tag_not_found"):
        loc.append("type")
        got = first.get("input", {}).get("type") if isinstance(first.get("input"), dict) else None
        hint = S.suggest(got, S.OBSTACLE_TYPES) if isinstance(got, str) else ""
        msg = (
            (
                f"{_show(got)} is not a valid obstacle type{hint}; valid: "
                + ", ".join(S.OBSTACLE_TYPES)
            )
            if got is not None
            else ("missing 'type'; valid: " + ", ".join(S.OBSTACLE_TYPES))
        )
    elif "input" in first and not isinstance(first["input"], dict | list):
        msg = f"{msg} (got {_show(first['input'])})"
    elif isinstance(first.get("input"), dict | list):
        msg = f"{msg} (got a {type(first['input']).__name__})"
    return f"{_key_path(loc)}: {msg}"


# --------------------------------------------------------------------------- geometry


def _polygon(key: str, exterior, holes=()) -> Polygon:
    """A valid shapely polygon [m] (oriented counter-clockwise) or a _Fail naming ``key``."""
    ext = [tuple(map(float, p)) for p in exterior]
    if len(ext) >= 2 and ext[0] == ext[-1]:
        ext.pop()
    n = len(set(ext))
    if n < 3:
        raise _Fail(key, f"a polygon needs at least 3 distinct vertices, got {n}")
    rings = []
    for h in holes:
        r = [tuple(map(float, p)) for p in h]
        if len(set(r)) < 3:
            raise _Fail(f"{key}.holes", "a hole needs at least 3 distinct vertices")
        rings.append(r)
    poly = Polygon(ext, rings)
    if not MultiPoint(ext).convex_hull.area > 0:  # all vertices on one line
        raise _Fail(key, f"the polygon has zero area (shapely: {explain_validity(poly)})")
    if not poly.is_valid:
        raise _Fail(key, f"invalid polygon: {explain_validity(poly)}")
    return orient(poly, 1.0)


def _project_polygon(proj: LocalProjection, p: LonLatPolygon, key: str) -> Polygon:
    def ring(r):
        x, y = proj.to_local([q[0] for q in r], [q[1] for q in r])
        return list(zip(x.tolist(), y.tolist(), strict=True))

    return _polygon(key, ring(p.exterior), [ring(h) for h in p.holes])


class _Ctx:
    """Resolution state: the scenario's folder, file name and projection."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.folder = path.parent
        self.proj: LocalProjection | None = None

    def resolve(self, name: str) -> Path:
        p = Path(os.path.expanduser(name))
        return p if p.is_absolute() else self.folder / p

    def need_proj(self, key: str, what: str) -> LocalProjection:
        if self.proj is None:
            raise _Fail(
                key,
                f"{what} are lon/lat, but the scenario has no geographic reference: give "
                "origin: {lat, lon, alt} or a geographic area file",
            )
        return self.proj


def _read_area_file(ctx: _Ctx, key: str, spec: S.AreaSpec):
    try:
        return read_polygon_file(ctx.resolve(spec.file))
    except ScenarioError as e:
        raise _Fail(f"{key}.file", str(e)) from e


def _area_lonlat(ctx: _Ctx, spec: S.AreaSpec) -> tuple[LonLatPolygon, Any] | None:
    """The lon/lat area polygon and the file's home, or None for a local-metre area."""
    if spec.file is None and not spec.lonlat:
        return None
    if spec.file is None:
        ll = LonLatPolygon(
            tuple((p[0], p[1]) for p in spec.polygon),
            tuple(tuple((p[0], p[1]) for p in h) for h in spec.holes),
        )
        for k, (lon, lat) in enumerate(ll.exterior):
            if not (-180 <= lon <= 180 and -90 <= lat <= 90):
                raise _Fail(f"area.polygon[{k}]", f"[{lon:g}, {lat:g}] is not a lon/lat position")
        return ll, None
    pf = _read_area_file(ctx, "area", spec)
    if len(pf.polygons) != 1:
        raise _Fail("area.file", f"{pf.path}: holds {len(pf.polygons)} polygons; the area is one")
    return pf.polygons[0], pf.home


def _zone_polygons(ctx: _Ctx, key: str, spec: S.AreaSpec) -> list[Polygon]:
    if spec.file is None and not spec.lonlat:
        return [_polygon(f"{key}.polygon", spec.polygon, spec.holes)]
    if spec.file is None:
        proj = ctx.need_proj(f"{key}.lonlat", "these vertices")
        ll = LonLatPolygon(
            tuple((p[0], p[1]) for p in spec.polygon),
            tuple(tuple((p[0], p[1]) for p in h) for h in spec.holes),
        )
        return [_project_polygon(proj, ll, f"{key}.polygon")]
    pf = _read_area_file(ctx, key, spec)
    proj = ctx.need_proj(f"{key}.file", f"the polygons of {pf.path}")
    return [
        _project_polygon(proj, p, f"{key}.file ({pf.path}, polygon {i + 1})")
        for i, p in enumerate(pf.polygons)
    ]


# --------------------------------------------------------------------------- obstacles


def _solid(spec: Any, ctx: _Ctx, key: str) -> Obstacle:
    """Construct the solid of `eaoa.scene.solids` from a validated obstacle spec."""
    try:
        return _construct(spec, ctx, key)
    except ScenarioError as e:  # the solids' own checks
        raise _Fail(key, str(e)) from e


def _construct(spec: Any, ctx: _Ctx, key: str) -> Obstacle:
    if isinstance(spec, S.BoxSpec):
        _polygon(f"{key}.footprint", spec.footprint_xy())
        return Box(spec.footprint_xy(), spec.base, spec.top, name=spec.name)
    if isinstance(spec, S.CylinderSpec):
        return Cylinder(spec.x, spec.y, spec.radius, spec.base, spec.top, name=spec.name)
    if isinstance(spec, S.TreeSpec):  # PalmSpec too
        cls = Palm if isinstance(spec, S.PalmSpec) else Tree
        return cls(
            spec.x,
            spec.y,
            spec.top,
            spec.trunk_radius,
            spec.crown_radius,
            spec.crown_base,
            name=spec.name,
        )
    if isinstance(spec, S.PlateSpec):
        return Plate(
            spec.x,
            spec.y,
            spec.width,
            spec.thickness,
            spec.yaw,
            spec.bottom,
            spec.top,
            tuple(spec.posts),
            spec.post_radius,
            name=spec.name,
        )
    if isinstance(spec, S.MeshSpec):
        path = ctx.resolve(spec.file)
        if not path.is_file():
            raise _Fail(f"{key}.file", f"{path}: no such file")
        return Mesh(str(path), spec.x, spec.y, spec.z, spec.scale, spec.yaw, name=spec.name)
    raise AssertionError(type(spec))  # pragma: no cover


def _source(spec: Any, ctx: _Ctx, area: Polygon, key: str) -> list[Obstacle]:
    """The obstacles of a DSM, point cloud or OSM source (SPEC §16, `eaoa.terrain`)."""
    from eaoa.terrain import obstacles_from_source

    try:
        return obstacles_from_source(spec, ctx.resolve, ctx.proj, area, key)
    except ScenarioError as e:  # "<key path>: <problem>" from the readers
        msg = str(e)
        if msg.startswith(key):
            where, _, problem = msg.partition(": ")
            raise _Fail(where, problem) from e
        raise _Fail(key, msg) from e


def _plan_footprint(o: Obstacle) -> Any:
    """A conservative top-view footprint, only to warn about obstacles outside the area."""
    if isinstance(o, Box):
        return Polygon(o.footprint_xy)
    if isinstance(o, Cylinder):
        return Point(o.x, o.y).buffer(o.radius)
    if isinstance(o, Tree):
        return Point(o.x, o.y).buffer(max(o.trunk_radius, o.crown_radius))
    if isinstance(o, Plate):
        return Point(o.x, o.y).buffer(math.hypot(o.width, o.thickness) / 2)
    return None


_OBSTACLE_ADAPTER = None


def _obstacle_adapter():
    global _OBSTACLE_ADAPTER
    if _OBSTACLE_ADAPTER is None:
        from pydantic import TypeAdapter

        _OBSTACLE_ADAPTER = TypeAdapter(S.ObstacleSpec)
    return _OBSTACLE_ADAPTER


def _geojson_obstacles(ctx: _Ctx, spec: S.ObstacleFileSpec) -> list[Obstacle]:
    """Obstacles of a GeoJSON FeatureCollection (lon/lat): Point features are centres of
    cylinder/tree/palm/plate/mesh, Polygon features box footprints; ``height`` = ``top``."""
    path = ctx.resolve(spec.file)
    try:
        features = read_geojson_features(path)
    except ScenarioError as e:
        raise _Fail("obstacles.file", str(e)) from e
    proj = ctx.need_proj("obstacles.file", f"the obstacles of {path}")
    out = []
    for f in features:
        where = f"features[{f.index}].properties"
        props = {k: v for k, v in f.properties.items() if k not in _STYLE_PROPERTIES}
        if "height" in props:
            if "top" in props:
                raise _Fail("obstacles.file", f"{path}: {where}: give 'height' or 'top', not both")
            props["top"] = props.pop("height")
        props.setdefault("type", "box" if f.geometry == "Polygon" else None)
        if props["type"] is None:
            raise _Fail(
                "obstacles.file",
                f"{path}: {where}.type: required for a Point feature; "
                "valid: " + ", ".join(t for t in S.OBSTACLE_TYPES if t != "box"),
            )
        if f.geometry == "Polygon":
            if props["type"] != "box":
                raise _Fail(
                    "obstacles.file",
                    f"{path}: {where}.type: a Polygon feature is a "
                    f"'box' footprint, got {props['type']!r}",
                )
            if f.coordinates.holes:
                raise _Fail(
                    "obstacles.file", f"{path}: features[{f.index}]: a box footprint has no holes"
                )
            x, y = proj.to_local(
                [p[0] for p in f.coordinates.exterior], [p[1] for p in f.coordinates.exterior]
            )
            props["footprint"] = [[a, b] for a, b in zip(x.tolist(), y.tolist(), strict=True)]
        else:
            if props["type"] == "box":
                for k in ("x", "y"):
                    if k in props:
                        raise _Fail(
                            "obstacles.file",
                            f"{path}: {where}.{k}: the position is the feature's geometry",
                        )
            x, y = proj.to_local(f.coordinates[0], f.coordinates[1])
            props["x"], props["y"] = float(x), float(y)
        try:
            ob = _obstacle_adapter().validate_python(props)
        except ValidationError as e:
            raise _Fail(
                "obstacles.file", f"{path}: {format_validation_error(e, ['features', f.index])}"
            ) from e
        out.append(_solid(ob, ctx, "obstacles.file"))
    return out


# --------------------------------------------------------------------------- the loader


def _origin(o: S.OriginSpec | None) -> Origin | None:
    return None if o is None else Origin(lat=o.lat, lon=o.lon, alt=o.alt)


def parse_scenario(
    doc: dict[str, Any], path: os.PathLike | str, name: str | None = None
) -> Scenario:
    """Validate a scenario document (the parsed YAML/JSON mapping) and resolve it.

    Parameters
    ----------
    doc : the top-level mapping.
    path : the file it came from; relative file names resolve against its folder and every
        error message starts with it.
    name : the scenario's name when the document gives none (default: the file's stem).
    """
    path = Path(path)
    data = dict(doc)
    extra = data.pop("extra", {})
    if not isinstance(extra, dict):
        raise ScenarioError(f"{path}: extra: must be a mapping")
    extra = {**extra, **{k: data.pop(k) for k in list(data) if str(k).startswith("x-")}}
    try:
        spec = S.ScenarioSpec.model_validate(data)
    except ValidationError as e:
        raise ScenarioError(f"{path}: {format_validation_error(e)}") from None
    try:
        return _resolve(spec, path, name or path.stem, extra)
    except _Fail as f:
        raise ScenarioError(f"{path}: {f.key}: {f.msg}") from None


def _resolve(spec: S.ScenarioSpec, path: Path, default_name: str, extra: dict) -> Scenario:
    ctx = _Ctx(path)
    origin = _origin(spec.origin)
    geo = _area_lonlat(ctx, spec.area)
    if geo is None:
        area = _polygon("area.polygon", spec.area.polygon, spec.area.holes)
        home, home_xy = origin, (0.0, 0.0)
        proj_origin = origin
        if origin is not None:
            ctx.proj = LocalProjection(origin.lat, origin.lon)
    else:
        ll, file_home = geo
        key = "area.file" if spec.area.file else "area.polygon"
        c = Polygon(ll.exterior, ll.holes).centroid
        ctx.proj = LocalProjection(float(c.y), float(c.x))
        area = _project_polygon(ctx.proj, ll, key)
        if origin is not None:
            home = origin
        elif file_home is not None:
            home = Origin(lat=file_home[1], lon=file_home[0], alt=file_home[2])
        else:
            home = None
        if home is not None:
            hx, hy = ctx.proj.to_local(home.lon, home.lat)
            home_xy = (float(hx), float(hy))
        else:
            home_xy = (0.0, 0.0)
        proj_origin = Origin(lat=float(c.y), lon=float(c.x), alt=home.alt if home else 0.0)

    zones: list[Polygon] = []
    for i, z in enumerate(spec.no_fly_list()):
        key = f"no_fly_zones[{i}]"
        for poly in _zone_polygons(ctx, key, z):
            if not poly.intersects(area):
                log.warning("%s: %s lies entirely outside the area", path, key)
            zones.append(poly)
    if zones:
        free = area.difference(unary_union(zones))
        if free.is_empty or free.area <= 0:
            raise _Fail("no_fly_zones", "the no-fly zones cover the whole area")
        if not free.is_valid:  # pragma: no cover - shapely's overlay output is valid
            free = make_valid(free)
            raise _Fail(
                "no_fly_zones", f"area minus no-fly zones is invalid: {explain_validity(free)}"
            )

    if isinstance(spec.obstacles, S.ObstacleFileSpec):
        obstacles = _geojson_obstacles(ctx, spec.obstacles)
    else:
        obstacles, sourced = [], []
        for i, o in enumerate(spec.obstacles):
            if isinstance(o, S.DsmSourceSpec | S.LidarSourceSpec | S.OsmSourceSpec):
                sourced += _source(o, ctx, area, f"obstacles[{i}]")  # read round the area
            else:
                obstacles.append(_solid(o, ctx, f"obstacles[{i}]"))
    for i, o in enumerate(obstacles):
        fp = _plan_footprint(o)
        if fp is not None and not fp.intersects(area):
            log.warning(
                "%s: obstacle %d (%s%s) lies entirely outside the area",
                path,
                i,
                o.kind,
                f" {o.name!r}" if o.name else "",
            )

    if not isinstance(spec.obstacles, S.ObstacleFileSpec):
        obstacles += sourced
    u, cam, g, fr, en = spec.uav, spec.camera, spec.grid, spec.frame, spec.energy
    return Scenario(
        name=spec.name or default_name,
        area=area,
        no_fly_zones=tuple(zones),
        obstacles=tuple(obstacles),
        uav=UAV(
            u.altitude, u.speed, u.rotation_rate, u.width, u.height, u.clearance, u.max_altitude
        ),
        camera=Camera(cam.footprint_fov, cam.aspect, cam.front_fov),
        grid=GridSpec(
            g.cell_width,
            g.cell_length,
            float(g.sweep_angle) if isinstance(g.sweep_angle, int | float) else g.sweep_angle,
            g.min_coverage,
            g.start,
        ),
        frame=FrameSpec(fr.h_min, fr.h_max, fr.width, fr.max_growth),
        energy=EnergySpec(en.model, dict(en.params)),
        projection_origin=proj_origin,
        home=home,
        home_xy=home_xy,
        description=" ".join(spec.description.split()),
        extra=extra,
    )


def load_scenario(source: str | os.PathLike) -> Scenario:
    """Load a scenario from a YAML/JSON file or a built-in name (see ``eaoa scenarios``).

    Parameters
    ----------
    source : a file path (``.yaml``, ``.yml``, ``.json``) or a built-in scenario name.

    Returns
    -------
    Scenario
        Validated and resolved, in local metres (SPEC §1, §9).

    Raises
    ------
    ScenarioError
        One line ``"<file>: <key path>: <problem>"``.
    """
    from eaoa.scenario.builtin import BUILTIN_DIR, builtin_names, builtin_path

    text = os.fspath(source)
    path = Path(text)
    looks_like_file = (
        path.suffix.lower() in (".yaml", ".yml", ".json")
        or os.sep in text
        or "/" in text
        or path.exists()
    )
    if not looks_like_file:
        if text in builtin_names():
            path = builtin_path(text)
        else:
            names = builtin_names()
            raise ScenarioError(
                f"{text}: no such scenario file or built-in scenario"
                f"{S.suggest(text, names)}; built-ins: {', '.join(names) or '(none)'}"
                f" (in {BUILTIN_DIR})"
            )
    doc = read_document(path)
    return parse_scenario(doc, path, name=path.stem)
