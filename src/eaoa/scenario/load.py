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
- Local ``x, y`` obstacles and local no-fly zone vertices [m] are always measured from the home
  (``origin:``, else the home row of a ``.waypoints`` area): x east, y north of it, in the home's
  own azimuthal equidistant frame, carried exactly into the scenario's frame. A lon/lat scenario
  without any home measures them from the area's centroid (local (0, 0)), with a warning.
- Geographic sanity (SPEC §14, rules in `eaoa.scenario.sanity`): an area more than 50 km from
  its origin, or whose coordinates look swapped, is refused; so are no-fly zones and obstacle
  files whose coordinates look swapped. Obstacles and no-fly zones wholly outside the area by
  more than one cell (its diagonal) are warned about in ``Scenario.warnings``.
- Relative paths inside a scenario resolve against the scenario file's folder.
"""

from __future__ import annotations

import logging
import math
import os
import re
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

import numpy as np
import shapely
from pydantic import TypeAdapter, ValidationError
from shapely import make_valid
from shapely.geometry import MultiPoint, Polygon
from shapely.geometry.polygon import orient
from shapely.ops import unary_union
from shapely.validation import explain_validity

from eaoa.errors import ScenarioError
from eaoa.geo import LocalProjection
from eaoa.scenario import sanity
from eaoa.scenario import schema as S
from eaoa.scenario.builtin import BUILTIN_DIR, builtin_names, builtin_path
from eaoa.scenario.document import format_validation_error, read_document
from eaoa.scenario.readers import (
    ORDER_GEOJSON,
    LonLatPolygon,
    read_geojson_features,
    read_polygon_file,
)
from eaoa.scenario.types import (
    UAV,
    Camera,
    EnergySpec,
    FrameSpec,
    GridSpec,
    Origin,
    Scenario,
    Survey,
)
from eaoa.scene.solids import (
    Box,
    Cylinder,
    Mesh,
    MeshSupportError,
    Obstacle,
    Palm,
    Plate,
    Tree,
)
from eaoa.survey import camera_of, survey_geometry
from eaoa.terrain import _require, obstacles_from_source, osm_features
from eaoa.terrain.ground import load_ground
from eaoa.terrain.local import local_crs
from eaoa.terrain.units import implausible_home

Move = Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]

__all__ = ["load_scenario", "parse_scenario"]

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


# --------------------------------------------------------------------------- geometry


_WHERE = re.compile(r"\[(-?[0-9.eE+-]+) (-?[0-9.eE+-]+)\]")


def _explain(poly: Polygon, to_lonlat: Move | None) -> str:
    """shapely's reason why ``poly`` is invalid, its position in lon/lat when ``to_lonlat`` is
    given (the file's own coordinates), else in local metres."""
    text = explain_validity(poly)
    m = _WHERE.search(text)
    if m is None:
        return text
    x, y = float(m.group(1)), float(m.group(2))
    if to_lonlat is None:
        return f"{text[: m.start()]} at x {x:.2f} m, y {y:.2f} m (local metres)"
    lon, lat = to_lonlat(np.array([x]), np.array([y]))
    return f"{text[: m.start()]} at lon {float(lon[0]):.7f}, lat {float(lat[0]):.7f}"


#: The most vertices a polygon (its rings together) may have; more is refused before it is built.
MAX_POLYGON_VERTICES = 1_000_000

#: Polygons of more vertices are simplified (`_simplified`) for planning...
SIMPLIFY_ABOVE = 5_000

#: ... to within this share of the grid cell's diagonal (1/200: 8 cm for a 16 m cell).
SIMPLIFY_TOLERANCE_PER_CELL = 1 / 200


def _polygon(key: str, exterior, holes=(), to_lonlat: Move | None = None) -> Polygon:
    """A valid shapely polygon [m] (oriented counter-clockwise) or a _Fail naming ``key``.

    ``to_lonlat`` maps local metres back to the lon/lat the polygon was given in, so that a
    problem is located in the file's own coordinates. Above `MAX_POLYGON_VERTICES` vertices
    the polygon is refused unbuilt (time and memory stay bounded).
    """
    count = len(exterior) + sum(len(h) for h in holes)
    if count > MAX_POLYGON_VERTICES:
        raise _Fail(key, f"the polygon has {count:,} vertices, over the limit of "
                    f"{MAX_POLYGON_VERTICES:,}; simplify it first (e.g. ogr2ogr -simplify 0.05)")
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
    poly = Polygon(np.asarray(ext), [np.asarray(r) for r in rings])  # arrays: no per-vertex objects
    if not shapely.multipoints(np.asarray(ext)).convex_hull.area > 0:  # all vertices on one line
        raise _Fail(key, f"the polygon has zero area (shapely: {explain_validity(poly)})")
    if not poly.is_valid:
        raise _Fail(key, f"invalid polygon: {_explain(poly, to_lonlat)}")
    return orient(poly, 1.0)


def _project_polygon(proj: LocalProjection, p: LonLatPolygon, key: str) -> Polygon:
    def ring(r):
        x, y = proj.to_local([q[0] for q in r], [q[1] for q in r])
        return list(zip(x.tolist(), y.tolist(), strict=True))

    return _polygon(key, ring(p.exterior), [ring(h) for h in p.holes], to_lonlat=proj.to_lonlat)


def _lonlat_arrays(polys: Iterable[LonLatPolygon]) -> tuple[np.ndarray, np.ndarray]:
    pts = [q for p in polys for r in (p.exterior, *p.holes) for q in r]
    a = np.asarray(pts, dtype=float).reshape(-1, 2)
    return a[:, 0], a[:, 1]


class _Ctx:
    """Resolution state: the scenario's folder, file name and projection."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.folder = path.parent
        self.proj: LocalProjection | None = None
        #: local metres measured from the home → the scenario's frame (None = the same frame)
        self.from_home: Move | None = None
        #: lon/lat [deg] that geographic zones and obstacles must lie near, and its name
        self.ref: tuple[float, float] | None = None
        self.ref_name = ""
        self.warnings: list[str] = []
        #: per OSM source, how many buildings each height rule gave (`Scenario.building_heights`)
        self.building_heights: list[Any] = []
        #: the area in local metres, once known (obstacle sources are read round it)
        self.area: Polygon | None = None
        #: the real ground (``terrain:``, `eaoa.terrain.ground.Ground`), once read
        self.ground: Any = None
        #: home, the take-off point, in local metres, once known
        self.home_xy: tuple[float, float] = (0.0, 0.0)

    def warn(self, msg: str) -> None:
        log.warning("%s: %s", self.path, msg)
        self.warnings.append(msg)

    def check_swapped(self, key: str, lon, lat, what: str, order: str) -> None:
        """Refuse geographic points whose coordinates look swapped against the reference."""
        if self.ref is None:
            return
        other = "" if self.ref_name != "the area's centre" else "or the area's own order"
        found = sanity.far_or_swapped(
            lon, lat, self.ref, what=what, ref_name=self.ref_name, order=order, other=other
        )
        if found is not None and found[0] == "swapped":
            raise _Fail(key, found[1])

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


def _anchor(ctx: _Ctx, a: Any) -> tuple[float, float] | None:
    """``grid.anchor`` in local metres: {lat, lon} projected; [x, y] as given, measured from the
    home in a lon/lat scenario like every local position."""
    if a is None:
        return None
    if isinstance(a, S.LatLonSpec):
        x, y = ctx.need_proj("grid.anchor", "its coordinates").to_local(a.lon, a.lat)
        return (float(x), float(y))
    if ctx.from_home is not None:
        x, y = ctx.from_home(np.array([float(a[0])]), np.array([float(a[1])]))
        return (float(x[0]), float(y[0]))
    return (float(a[0]), float(a[1]))


def _read_area_file(ctx: _Ctx, key: str, spec: S.AreaSpec):
    try:
        return read_polygon_file(ctx.resolve(spec.file))
    except ScenarioError as e:
        raise _Fail(f"{key}.file", str(e)) from e


def _check_lonlat_vertices(key: str, ll: LonLatPolygon) -> None:
    for k, (lon, lat) in enumerate(ll.exterior):
        if not (-180 <= lon <= 180 and -90 <= lat <= 90):
            hint = (
                "; the coordinates look swapped: write each vertex as [lon, lat]"
                if -90 <= lon <= 90 and -180 <= lat <= 180
                else ""
            )
            raise _Fail(f"{key}[{k}]", f"[{lon:g}, {lat:g}] is not a lon/lat position{hint}")


def _area_lonlat(ctx: _Ctx, spec: S.AreaSpec) -> tuple[LonLatPolygon, Any, str] | None:
    """The lon/lat area polygon and the file's home, or None for a local-metre area."""
    if spec.file is None and not spec.lonlat:
        return None
    if spec.file is None:
        ll = LonLatPolygon(
            tuple((p[0], p[1]) for p in spec.polygon),
            tuple(tuple((p[0], p[1]) for p in h) for h in spec.holes),
        )
        _check_lonlat_vertices("area.polygon", ll)
        return ll, None, ORDER_GEOJSON
    pf = _read_area_file(ctx, "area", spec)
    if len(pf.polygons) != 1:
        raise _Fail("area.file", f"{pf.path}: holds {len(pf.polygons)} polygons; the area is one")
    return pf.polygons[0], pf.home, pf.order


def _zone_polygons(ctx: _Ctx, key: str, spec: S.AreaSpec) -> list[Polygon]:
    if spec.file is None and not spec.lonlat:
        # checked in the user's own frame (a problem is located where they wrote it)
        poly = _polygon(f"{key}.polygon", spec.polygon, spec.holes)
        if ctx.from_home is None:
            return [poly]
        move = ctx.from_home  # local vertices are measured from the home
        ext = _moved_ring(move, spec.polygon)
        return [_polygon(f"{key}.polygon", ext, [_moved_ring(move, h) for h in spec.holes])]
    if spec.file is None:
        proj = ctx.need_proj(f"{key}.lonlat", "these vertices")
        ll = LonLatPolygon(
            tuple((p[0], p[1]) for p in spec.polygon),
            tuple(tuple((p[0], p[1]) for p in h) for h in spec.holes),
        )
        _check_lonlat_vertices(f"{key}.polygon", ll)
        ctx.check_swapped(f"{key}.polygon", *_lonlat_arrays([ll]), "the zone", ORDER_GEOJSON)
        return [_project_polygon(proj, ll, f"{key}.polygon")]
    pf = _read_area_file(ctx, key, spec)
    proj = ctx.need_proj(f"{key}.file", f"the polygons of {pf.path}")
    ctx.check_swapped(
        f"{key}.file", *_lonlat_arrays(pf.polygons), f"the zone of {pf.path}", pf.order
    )
    return [
        _project_polygon(proj, p, f"{key}.file ({pf.path}, polygon {i + 1})")
        for i, p in enumerate(pf.polygons)
    ]


def _moved_ring(move: Move, ring) -> list[tuple[float, float]]:
    a = np.asarray(ring, dtype=float).reshape(-1, 2)
    x, y = move(a[:, 0], a[:, 1])
    return list(zip(np.asarray(x).tolist(), np.asarray(y).tolist(), strict=True))


# --------------------------------------------------------------------------- obstacles


def _solids(spec: Any, ctx: _Ctx, key: str) -> list[Obstacle]:
    """The solids of `eaoa.scene.solids` that a validated ``obstacles:`` item stands for (one
    for a solid's spec; a source may give many)."""
    try:
        return OBSTACLE_BUILDERS[type(spec)](spec, ctx, key)
    except ScenarioError as e:  # the solids' own checks
        raise _Fail(key, str(e)) from e


def _box(spec: S.BoxSpec, ctx: _Ctx, key: str) -> list[Obstacle]:
    _polygon(f"{key}.footprint", spec.footprint_xy())
    return [Box(spec.footprint_xy(), spec.base, spec.top, name=spec.name)]


def _cylinder(spec: S.CylinderSpec, ctx: _Ctx, key: str) -> list[Obstacle]:
    return [Cylinder(spec.x, spec.y, spec.radius, spec.base, spec.top, name=spec.name)]


def _tree(spec: S.TreeSpec, ctx: _Ctx, key: str) -> list[Obstacle]:
    cls = Palm if isinstance(spec, S.PalmSpec) else Tree
    return [
        cls(
            spec.x,
            spec.y,
            spec.top,
            spec.trunk_radius,
            spec.crown_radius,
            spec.crown_base,
            name=spec.name,
        )
    ]


def _plate(spec: S.PlateSpec, ctx: _Ctx, key: str) -> list[Obstacle]:
    return [
        Plate(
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
    ]


def _mesh(spec: S.MeshSpec, ctx: _Ctx, key: str) -> list[Obstacle]:
    path = ctx.resolve(spec.file)
    if not path.is_file():
        raise _Fail(f"{key}.file", f"{path}: no such file")
    return [Mesh(str(path), spec.x, spec.y, spec.z, spec.scale, spec.yaw, name=spec.name)]


#: Warn when origin.alt and the DTM's ground at home differ by more than this [m] (more than any
#: geoid undulation between an ellipsoidal and a sea-level datum).
_ALT_MISMATCH_M = 120.0


def _check_home_alt(ground: Any, home: Origin | None, declared: bool) -> None:
    """Refuse a DTM whose ground at home and ``origin.alt`` differ as a foot/metre mix-up would
    (`eaoa.terrain.units.implausible_home`): the relief would be 3.28 times too steep or too
    flat. A unit the user declared (``terrain.units``) is trusted: only the warning of `_resolve`
    remains."""
    if home is None or declared:
        return
    problem = implausible_home(ground.datum, float(home.alt), ground.unit, _ALT_MISMATCH_M)
    if problem is not None:
        raise _Fail("terrain.dtm", f"{ground.source}: {problem}")


def _terrain(ctx: _Ctx, spec: S.TerrainSpec, home_xy: tuple[float, float]) -> Any:
    """The real ground of ``terrain:`` (SPEC §16, `eaoa.terrain.ground`)."""
    suffix = Path(spec.dtm).suffix.lower()
    try:
        _require("lidar" if suffix in (".las", ".laz") else "dsm", "terrain")
        proj = ctx.need_proj("terrain.dtm", "the DTM's coordinates")
        return load_ground(
            ctx.resolve(spec.dtm), local_crs(proj), ctx.area, home_xy, margin=spec.margin,
            resolution=spec.resolution, crs=spec.crs, ground_window=spec.ground_window,
            where="terrain.dtm", units=spec.units,
        )
    except ScenarioError as e:
        where, _, problem = str(e).partition(": ")
        if where.startswith("terrain"):
            raise _Fail(where, problem) from e
        raise _Fail("terrain.dtm", str(e)) from e


def _source(spec: Any, ctx: _Ctx, key: str) -> list[Obstacle]:
    """The obstacles of a DSM, point cloud or OSM source (SPEC §16, `eaoa.terrain`)."""
    try:
        if spec.source == "osm":  # solids, and how many buildings each height rule gave
            found = osm_features(spec, ctx.resolve, ctx.proj, ctx.area, key)
            if found.buildings.total:
                ctx.building_heights.append(found.buildings)
            return list(found.obstacles)
        return obstacles_from_source(spec, ctx.resolve, ctx.proj, ctx.area, key, ctx.ground,
                                     home=ctx.home_xy)
    except ScenarioError as e:  # "<key path>: <problem>" from the readers
        msg = str(e)
        if msg.startswith(key):
            where, _, problem = msg.partition(": ")
            raise _Fail(where, problem) from e
        raise _Fail(key, msg) from e


#: The builder of each obstacle spec class of `schema.OBSTACLE_KINDS`: (spec, resolution context
#: — files, projection —, key path) → solids. A new kind adds its builder here.
OBSTACLE_BUILDERS: dict[type, Callable[[Any, _Ctx, str], list[Obstacle]]] = {
    S.BoxSpec: _box,
    S.CylinderSpec: _cylinder,
    S.TreeSpec: _tree,
    S.PalmSpec: _tree,
    S.PlateSpec: _plate,
    S.MeshSpec: _mesh,
    S.DsmSourceSpec: _source,
    S.LidarSourceSpec: _source,
    S.OsmSourceSpec: _source,
}


_OBSTACLE_ADAPTER = TypeAdapter(S.ObstacleSpec)


def _geojson_obstacles(ctx: _Ctx, spec: S.ObstacleFileSpec) -> list[tuple[str, Obstacle]]:
    """Obstacles of a GeoJSON FeatureCollection (lon/lat): Point features are centres of
    cylinder/tree/palm/plate/mesh, Polygon features box footprints; ``height`` = ``top``."""
    path = ctx.resolve(spec.file)
    try:
        features = read_geojson_features(path)
    except ScenarioError as e:
        raise _Fail("obstacles.file", str(e)) from e
    proj = ctx.need_proj("obstacles.file", f"the obstacles of {path}")
    pts = [
        q
        for f in features
        for q in ((f.coordinates,) if f.geometry == "Point" else f.coordinates.exterior)
    ]
    ctx.check_swapped(
        "obstacles.file",
        [q[0] for q in pts],
        [q[1] for q in pts],
        f"the obstacles of {path}",
        ORDER_GEOJSON,
    )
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
            try:  # located in the file's lon/lat when invalid
                _polygon("", props["footprint"], to_lonlat=proj.to_lonlat)
            except _Fail as e:
                raise _Fail(
                    "obstacles.file", f"{path}: features[{f.index}].geometry: {e.msg}"
                ) from None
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
            ob = _OBSTACLE_ADAPTER.validate_python(props)
        except ValidationError as e:
            raise _Fail(
                "obstacles.file", f"{path}: {format_validation_error(e, ['features', f.index])}"
            ) from e
        out += [
            (f"obstacles.file features[{f.index}]", o) for o in _solids(ob, ctx, "obstacles.file")
        ]
    return out


# --------------------------------------------------------------------------- sanity (SPEC §14)


def _check_local_area_near_origin(spec: S.AreaSpec) -> None:
    """A local-metre area lies within 50 km of its origin (local (0, 0))."""
    a = np.asarray(spec.polygon, dtype=float)
    d = np.hypot(a[:, 0], a[:, 1])
    k = int(np.argmax(d))
    if d[k] > sanity.MAX_ORIGIN_DISTANCE_M:
        raise _Fail(
            f"area.polygon[{k}]",
            f"vertex [{a[k, 0]:g}, {a[k, 1]:g}] m lies {d[k] / 1000:.1f} km from origin, more "
            f"than {sanity.MAX_ORIGIN_DISTANCE_M / 1000:g} km",
        )


def _local_inputs(spec: S.ScenarioSpec) -> list[str]:
    """Key paths of the local-metre zones and obstacles of a scenario."""
    keys = [
        f"no_fly_zones[{i}]"
        for i, z in enumerate(spec.no_fly_list())
        if z.file is None and not z.lonlat
    ]
    if not isinstance(spec.obstacles, S.ObstacleFileSpec):
        keys += [f"obstacles[{i}]" for i in range(len(spec.obstacles))]
    return keys


def _cell_diagonal(spec: S.ScenarioSpec) -> float:
    """The diagonal of a grid cell [m]: of the given cell, else the camera footprint's diameter
    2·H·tan(fov/2) (the inscribed cell's diagonal, SPEC §2)."""
    g = spec.grid
    if g.cell_width is not None and g.cell_length is not None:
        return math.hypot(g.cell_width, g.cell_length)
    if spec.survey is not None:  # the survey's cell (SPEC §17, `eaoa.survey`)
        sv = survey_geometry(camera_of(spec.camera), spec.survey.side_overlap,
                             spec.survey.front_overlap, spec.uav.altitude)
        return math.hypot(sv.line_spacing_m, sv.trigger_m)
    return 2 * spec.uav.altitude * math.tan(math.radians(spec.camera.footprint_fov) / 2)


def _bounds(key: str, o: Obstacle) -> tuple[float, ...]:
    """(xmin, ymin, zmin, xmax, ymax, zmax) [m] of a solid, NaN when it cannot tell (a mesh
    without the optional trimesh); a mesh file that holds nothing is refused here."""
    try:
        return tuple(o.bounds()) if hasattr(o, "bounds") else (math.nan,) * 6
    except MeshSupportError:
        return (math.nan,) * 6
    except ScenarioError as e:
        raise _Fail(key, str(e)) from e


def _from_source(spec: S.ScenarioSpec, key: str) -> bool:
    """Whether the obstacle at ``key`` (``obstacles[i]``) came from a source entry (its features
    are read within the source's margin round the area on purpose)."""
    if isinstance(spec.obstacles, S.ObstacleFileSpec) or not key.startswith("obstacles["):
        return False
    i = int(key[len("obstacles["):].split("]")[0])
    return isinstance(spec.obstacles[i], S.DsmSourceSpec | S.LidarSourceSpec | S.OsmSourceSpec)


#: Most obstacles outside the area named one by one; past it one line sums them up.
_MAX_OUTSIDE_LISTED = 5


def _warn_outside(
    ctx: _Ctx,
    spec: S.ScenarioSpec,
    area: Polygon,
    zones: list[tuple[str, Polygon]],
    obstacles: list[tuple[str, Obstacle]],
    *,
    measured_from_home: bool,
) -> None:
    """Warn about each no-fly zone and obstacle wholly outside the area grown by one cell."""
    cell = _cell_diagonal(spec)
    near = area.buffer(cell)
    shapely.prepare(near)
    hint = " (local x, y are measured from origin)" if measured_from_home else ""
    for key, z in zones:
        if not near.intersects(z):
            ctx.warn(
                f"{key} lies wholly outside the area, more than one cell ({cell:.1f} m) from it"
            )
    if not obstacles:
        return
    bounds = np.array([_bounds(key, o) for key, o in obstacles], dtype=float)
    known = np.isfinite(bounds).all(axis=1)
    boxes = shapely.box(bounds[:, 0], bounds[:, 1], bounds[:, 3], bounds[:, 4])
    inside = np.ones(len(obstacles), dtype=bool)
    inside[known] = shapely.intersects(near, boxes[known])
    # a bounding box that meets the grown area only at its corners: the footprint decides
    edge = np.flatnonzero(known & inside & ~shapely.within(boxes, near))
    for k in edge:
        fp = getattr(obstacles[k][1], "footprint", None)
        if fp is not None:
            inside[k] = near.intersects(fp())
    out = np.flatnonzero(~inside)
    where = f"lies wholly outside the area, more than one cell ({cell:.1f} m) from it"
    if len(out) > _MAX_OUTSIDE_LISTED:  # one line, not one per solid of a large source
        keys = ", ".join(obstacles[k][0] for k in out[:_MAX_OUTSIDE_LISTED])
        ctx.warn(
            f"{len(out)} obstacles lie wholly outside the area, more than one cell "
            f"({cell:.1f} m) from it: {keys}, ..."
        )
        return
    for k in out:
        key, o = obstacles[k]
        label = f"{o.kind}{f' {o.name!r}' if o.name else ''}"
        local = hint if key.startswith("obstacles[") else ""
        ctx.warn(f"{key} ({label}) {where}{local}")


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


def _local_frame(ctx: _Ctx, spec: S.ScenarioSpec, origin: Origin | None):
    """A local-metre area: (area [m], home, home_xy [m], projection origin); local (0, 0) is
    ``origin`` when given."""
    area = _polygon("area.polygon", spec.area.polygon, spec.area.holes)
    if origin is not None:
        ctx.proj = LocalProjection(origin.lat, origin.lon)
        ctx.ref, ctx.ref_name = (origin.lon, origin.lat), "origin"
        _check_local_area_near_origin(spec.area)
    return area, origin, (0.0, 0.0), origin


def _geographic_frame(ctx: _Ctx, spec: S.ScenarioSpec, origin: Origin | None, geo):
    """A lon/lat area: (area [m], home, home_xy [m], projection origin) in the azimuthal
    equidistant frame centred on the area's centroid (SPEC §1); the area is refused when it
    lies too far from its home or looks swapped (SPEC §14)."""
    ll, file_home, order = geo
    key = "area.file" if spec.area.file else "area.polygon"
    if origin is not None:
        home, ref_name = origin, "origin"
    elif file_home is not None:
        home = Origin(lat=file_home[1], lon=file_home[0], alt=file_home[2])
        ref_name = "the home in the area file"
    else:
        home, ref_name = None, ""
    if home is not None:
        found = sanity.far_or_swapped(
            *_lonlat_arrays([ll]), (home.lon, home.lat), what="the area", ref_name=ref_name,
            order=order,
        )
        if found is not None:
            lon, lat = _lonlat_arrays([ll])
            if (found[0] == "swapped" and ref_name == "origin" and spec.area.file
                    and abs(home.lon) <= 90.0  # the origin may be the swapped one
                    and sanity.farthest_distance_m(home.lat, home.lon, lon, lat)
                    <= sanity.MAX_ORIGIN_DISTANCE_M):
                raise _Fail("origin or area.file", sanity.origin_or_file_swapped(
                    home.lat, home.lon, lon, lat, what=Path(spec.area.file).name, order=order))
            raise _Fail(key, found[1])
    c = Polygon(ll.exterior, ll.holes)
    # an invalid polygon (refused just below, in its own coordinates) has no centroid
    c = c.centroid if c.is_valid and c.area > 0 else MultiPoint(ll.exterior).centroid
    proj = ctx.proj = LocalProjection(float(c.y), float(c.x))
    area = _project_polygon(proj, ll, key)
    proj_origin = Origin(lat=float(c.y), lon=float(c.x), alt=home.alt if home else 0.0)
    if home is None:
        ctx.ref, ctx.ref_name = (float(c.x), float(c.y)), "the area's centre"
        if local := _local_inputs(spec):
            ctx.warn(
                f"{', '.join(local)}: local x, y [m] in a lon/lat scenario without origin are "
                f"measured from the area's centre (lat {c.y:.7f}, lon {c.x:.7f}); give "
                "origin: {lat, lon, alt} to measure them from home"
            )
        return area, None, (0.0, 0.0), proj_origin
    hx, hy = proj.to_local(home.lon, home.lat)
    ctx.ref, ctx.ref_name = (home.lon, home.lat), ref_name
    at_home = LocalProjection(home.lat, home.lon)
    ctx.from_home = lambda x, y: proj.to_local(*at_home.to_lonlat(x, y))
    return area, home, (float(hx), float(hy)), proj_origin


def _vertex_count(poly: Polygon) -> int:
    return len(poly.exterior.coords) - 1 + sum(len(r.coords) - 1 for r in poly.interiors)


def _simplified(ctx: _Ctx, key: str, poly: Polygon, tolerance: float) -> Polygon:
    """``poly`` with fewer vertices when it has more than `SIMPLIFY_ABOVE` (a boundary traced
    from a raster has hundreds of thousands, and planning time grows with them): Douglas-Peucker
    within ``tolerance`` [m], topology kept, said in a warning; as it was when the simplified
    one would not be valid."""
    n = _vertex_count(poly)
    if n <= SIMPLIFY_ABOVE:
        return poly
    simple = poly.simplify(tolerance, preserve_topology=True)
    if not isinstance(simple, Polygon) or simple.is_empty or not simple.is_valid:
        return poly  # pragma: no cover - preserve_topology keeps a valid polygon valid
    simple = orient(simple, 1.0)
    ctx.warn(f"{key}: {n:,} vertices simplified to {_vertex_count(simple):,} for planning "
             f"(within {tolerance:.3g} m, 1/{round(1 / SIMPLIFY_TOLERANCE_PER_CELL)} of the cell "
             f"diagonal; the area changes by {abs(simple.area - poly.area):.3g} m²)")
    return simple


def _resolve(spec: S.ScenarioSpec, path: Path, default_name: str, extra: dict) -> Scenario:
    ctx = _Ctx(path)
    origin = _origin(spec.origin)
    geo = _area_lonlat(ctx, spec.area)
    if geo is None:
        area, home, home_xy, proj_origin = _local_frame(ctx, spec, origin)
    else:
        area, home, home_xy, proj_origin = _geographic_frame(ctx, spec, origin, geo)
    tolerance = _cell_diagonal(spec) * SIMPLIFY_TOLERANCE_PER_CELL
    area = _simplified(ctx, "area", area, tolerance)

    zones: list[tuple[str, Polygon]] = []
    for i, z in enumerate(spec.no_fly_list()):
        key = f"no_fly_zones[{i}]"
        for poly in _zone_polygons(ctx, key, z):
            zones.append((key, _simplified(ctx, key, poly, tolerance)))
    if zones:
        free = area.difference(unary_union([z for _, z in zones]))
        if free.is_empty or free.area <= 0:
            raise _Fail("no_fly_zones", "the no-fly zones cover the whole area")
        if not free.is_valid:  # pragma: no cover - shapely's overlay output is valid
            free = make_valid(free)
            raise _Fail(
                "no_fly_zones", f"area minus no-fly zones is invalid: {explain_validity(free)}"
            )

    ctx.area, ctx.home_xy = area, home_xy
    if spec.terrain is not None:
        ctx.ground = _terrain(ctx, spec.terrain, home_xy)
        _check_home_alt(ctx.ground, home, spec.terrain.units is not None)
        if home is not None and abs(float(home.alt) - ctx.ground.datum) > _ALT_MISMATCH_M:
            ctx.warn(
                f"terrain.dtm: the ground at home is {ctx.ground.datum:.1f} m in the DTM, origin.alt "
                f"{float(home.alt):g} m: AMSL heights (--altitude amsl, KML, CSV) start from "
                "origin.alt; is it the home's altitude above mean sea level?"
            )
    if isinstance(spec.obstacles, S.ObstacleFileSpec):
        obstacles = _geojson_obstacles(ctx, spec.obstacles)
    else:
        obstacles = []
        for i, o in enumerate(spec.obstacles):
            if isinstance(o, S.BoxSpec):  # checked where the user wrote it, before moving
                _polygon(f"obstacles[{i}].footprint", o.footprint_xy())
            placed = o.placed(ctx.from_home) if ctx.from_home is not None else o
            obstacles += [(f"obstacles[{i}]", s) for s in _solids(placed, ctx, f"obstacles[{i}]")]
    listed = [(k, o) for k, o in obstacles if not _from_source(spec, k)]  # sources: read round
    _warn_outside(ctx, spec, area, zones, listed, measured_from_home=ctx.from_home is not None)

    u, cam, g, fr, en = spec.uav, spec.camera, spec.grid, spec.frame, spec.energy
    clearance = u.clearance
    if ctx.ground is not None:  # kept in the ground-following frame (eaoa.terrain.ground)
        clearance = u.clearance * ctx.ground.clearance_factor
    return Scenario(
        name=spec.name or default_name,
        area=area,
        no_fly_zones=tuple(z for _, z in zones),
        obstacles=tuple(o for _, o in obstacles),
        uav=UAV(
            u.altitude, u.speed, u.rotation_rate, u.width, u.height, clearance, u.max_altitude
        ),
        camera=Camera(cam.footprint_fov, cam.aspect, cam.front_fov, cam.model,
                      None if cam.sensor_mm is None else tuple(cam.sensor_mm), cam.focal_mm,
                      None if cam.image_px is None else tuple(cam.image_px)),
        survey=None if spec.survey is None else Survey(spec.survey.side_overlap,
                                                       spec.survey.front_overlap),
        grid=GridSpec(
            g.cell_width,
            g.cell_length,
            float(g.sweep_angle) if isinstance(g.sweep_angle, int | float) else g.sweep_angle,
            g.min_coverage,
            g.start,
            _anchor(ctx, g.anchor),
        ),
        frame=FrameSpec(fr.h_min, spec.frame_top, fr.width, fr.max_growth),
        energy=EnergySpec(en.model, dict(en.params)),
        projection_origin=proj_origin,
        home=home,
        home_xy=home_xy,
        description=" ".join(spec.description.split()),
        extra=extra,
        warnings=tuple(ctx.warnings),
        terrain=ctx.ground,
        building_heights=tuple(ctx.building_heights),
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
