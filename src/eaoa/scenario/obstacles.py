"""The obstacles of a scenario (SPEC §3, §9, §16): each validated ``obstacles:`` item built into
the solids of `eaoa.scene.solids` (`OBSTACLE_BUILDERS`), a source's read through `eaoa.terrain`,
and the obstacles of a GeoJSON file.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from pydantic import TypeAdapter, ValidationError

from eaoa.errors import ScenarioError
from eaoa.scenario import schema as S
from eaoa.scenario.context import Fail, LoadContext
from eaoa.scenario.document import format_validation_error
from eaoa.scenario.polygons import make_polygon
from eaoa.scenario.readers import ORDER_GEOJSON, read_geojson_features
from eaoa.scene.solids import Box, Cylinder, Mesh, Obstacle, Palm, Plate, Tree
from eaoa.terrain import obstacles_from_source, osm_features

__all__ = ["OBSTACLE_BUILDERS", "geojson_obstacles", "solids"]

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


def solids(spec: Any, ctx: LoadContext, key: str) -> list[Obstacle]:
    """The solids of `eaoa.scene.solids` that a validated ``obstacles:`` item stands for (one
    for a solid's spec; a source may give many)."""
    try:
        return OBSTACLE_BUILDERS[type(spec)](spec, ctx, key)
    except ScenarioError as e:  # the solids' own checks
        raise Fail(key, str(e)) from e


def _box(spec: S.BoxSpec, ctx: LoadContext, key: str) -> list[Obstacle]:
    make_polygon(f"{key}.footprint", spec.footprint_xy())
    return [Box(spec.footprint_xy(), spec.base, spec.top, name=spec.name)]


def _cylinder(spec: S.CylinderSpec, ctx: LoadContext, key: str) -> list[Obstacle]:
    return [Cylinder(spec.x, spec.y, spec.radius, spec.base, spec.top, name=spec.name)]


def _tree(spec: S.TreeSpec, ctx: LoadContext, key: str) -> list[Obstacle]:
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


def _plate(spec: S.PlateSpec, ctx: LoadContext, key: str) -> list[Obstacle]:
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


def _mesh(spec: S.MeshSpec, ctx: LoadContext, key: str) -> list[Obstacle]:
    path = ctx.resolve(spec.file)
    if not path.is_file():
        raise Fail(f"{key}.file", f"{path}: no such file")
    return [Mesh(str(path), spec.x, spec.y, spec.z, spec.scale, spec.yaw, name=spec.name)]


def _source(spec: Any, ctx: LoadContext, key: str) -> list[Obstacle]:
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
            raise Fail(where, problem) from e
        raise Fail(key, msg) from e


#: The builder of each obstacle spec class of `schema.OBSTACLE_KINDS`: (spec, resolution context
#: — files, projection —, key path) → solids. A new kind adds its builder here.
OBSTACLE_BUILDERS: dict[type, Callable[[Any, LoadContext, str], list[Obstacle]]] = {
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


OBSTACLE_ADAPTER = TypeAdapter(S.ObstacleSpec)


def geojson_obstacles(ctx: LoadContext, spec: S.ObstacleFileSpec) -> list[tuple[str, Obstacle]]:
    """Obstacles of a GeoJSON FeatureCollection (lon/lat): Point features are centres of
    cylinder/tree/palm/plate/mesh, Polygon features box footprints; ``height`` = ``top``."""
    path = ctx.resolve(spec.file)
    try:
        features = read_geojson_features(path)
    except ScenarioError as e:
        raise Fail("obstacles.file", str(e)) from e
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
                raise Fail("obstacles.file", f"{path}: {where}: give 'height' or 'top', not both")
            props["top"] = props.pop("height")
        props.setdefault("type", "box" if f.geometry == "Polygon" else None)
        if props["type"] is None:
            raise Fail(
                "obstacles.file",
                f"{path}: {where}.type: required for a Point feature; "
                "valid: " + ", ".join(t for t in S.OBSTACLE_TYPES if t != "box"),
            )
        if f.geometry == "Polygon":
            if props["type"] != "box":
                raise Fail(
                    "obstacles.file",
                    f"{path}: {where}.type: a Polygon feature is a "
                    f"'box' footprint, got {props['type']!r}",
                )
            if f.coordinates.holes:
                raise Fail(
                    "obstacles.file", f"{path}: features[{f.index}]: a box footprint has no holes"
                )
            x, y = proj.to_local(
                [p[0] for p in f.coordinates.exterior], [p[1] for p in f.coordinates.exterior]
            )
            props["footprint"] = [[a, b] for a, b in zip(x.tolist(), y.tolist(), strict=True)]
            try:  # located in the file's lon/lat when invalid
                make_polygon("", props["footprint"], to_lonlat=proj.to_lonlat)
            except Fail as e:
                raise Fail(
                    "obstacles.file", f"{path}: features[{f.index}].geometry: {e.msg}"
                ) from None
        else:
            if props["type"] == "box":
                for k in ("x", "y"):
                    if k in props:
                        raise Fail(
                            "obstacles.file",
                            f"{path}: {where}.{k}: the position is the feature's geometry",
                        )
            x, y = proj.to_local(f.coordinates[0], f.coordinates[1])
            props["x"], props["y"] = float(x), float(y)
        try:
            ob = OBSTACLE_ADAPTER.validate_python(props)
        except ValidationError as e:
            raise Fail(
                "obstacles.file", f"{path}: {format_validation_error(e, ['features', f.index])}"
            ) from e
        out += [
            (f"obstacles.file features[{f.index}]", o) for o in solids(ob, ctx, "obstacles.file")
        ]
    return out
