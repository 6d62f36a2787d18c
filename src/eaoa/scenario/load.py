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

The stages: the document read (`eaoa.scenario.document`), validated (`eaoa.scenario.schema`),
then resolved here with one `eaoa.scenario.context.LoadContext` — polygons
(`eaoa.scenario.polygons`), the real ground, obstacles (`eaoa.scenario.obstacles`), the checks
and warnings that need the geometry (`eaoa.scenario.checks`).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import ValidationError
from shapely import make_valid
from shapely.geometry import MultiPoint, Polygon
from shapely.ops import unary_union
from shapely.validation import explain_validity

from eaoa.errors import ScenarioError
from eaoa.geo import LocalProjection
from eaoa.scenario import sanity
from eaoa.scenario import schema as S
from eaoa.scenario.builtin import BUILTIN_DIR, builtin_names, builtin_path
from eaoa.scenario.checks import (
    cell_diagonal,
    check_local_area_near_origin,
    from_source,
    local_inputs,
    warn_outside,
)
from eaoa.scenario.context import Fail, LoadContext
from eaoa.scenario.document import format_validation_error, read_document
from eaoa.scenario.obstacles import (
    OBSTACLE_BUILDERS,
    geojson_obstacles,
    solids,
)
from eaoa.scenario.polygons import (
    MAX_POLYGON_VERTICES,
    SIMPLIFY_ABOVE,
    SIMPLIFY_TOLERANCE_PER_CELL,
    area_lonlat,
    lonlat_arrays,
    make_polygon,
    project_polygon,
    simplified,
    zone_polygons,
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
from eaoa.terrain import _require
from eaoa.terrain.ground import load_ground
from eaoa.terrain.local import local_crs
from eaoa.terrain.units import implausible_home

__all__ = [
    "MAX_POLYGON_VERTICES",
    "OBSTACLE_BUILDERS",
    "SIMPLIFY_ABOVE",
    "SIMPLIFY_TOLERANCE_PER_CELL",
    "load_scenario",
    "parse_scenario",
]



def _anchor(ctx: LoadContext, a: Any) -> tuple[float, float] | None:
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
        raise Fail("terrain.dtm", f"{ground.source}: {problem}")


def _terrain(ctx: LoadContext, spec: S.TerrainSpec, home_xy: tuple[float, float]) -> Any:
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
            raise Fail(where, problem) from e
        raise Fail("terrain.dtm", str(e)) from e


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
    except Fail as f:
        raise ScenarioError(f"{path}: {f.key}: {f.msg}") from None


def _local_frame(ctx: LoadContext, spec: S.ScenarioSpec, origin: Origin | None):
    """A local-metre area: (area [m], home, home_xy [m], projection origin); local (0, 0) is
    ``origin`` when given."""
    area = make_polygon("area.polygon", spec.area.polygon, spec.area.holes)
    if origin is not None:
        ctx.proj = LocalProjection(origin.lat, origin.lon)
        ctx.ref, ctx.ref_name = (origin.lon, origin.lat), "origin"
        check_local_area_near_origin(spec.area)
    return area, origin, (0.0, 0.0), origin


def _geographic_frame(ctx: LoadContext, spec: S.ScenarioSpec, origin: Origin | None, geo):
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
            *lonlat_arrays([ll]), (home.lon, home.lat), what="the area", ref_name=ref_name,
            order=order,
        )
        if found is not None:
            lon, lat = lonlat_arrays([ll])
            if (found[0] == "swapped" and ref_name == "origin" and spec.area.file
                    and abs(home.lon) <= 90.0  # the origin may be the swapped one
                    and sanity.farthest_distance_m(home.lat, home.lon, lon, lat)
                    <= sanity.MAX_ORIGIN_DISTANCE_M):
                raise Fail("origin or area.file", sanity.origin_or_file_swapped(
                    home.lat, home.lon, lon, lat, what=Path(spec.area.file).name, order=order))
            raise Fail(key, found[1])
    c = Polygon(ll.exterior, ll.holes)
    # an invalid polygon (refused just below, in its own coordinates) has no centroid
    c = c.centroid if c.is_valid and c.area > 0 else MultiPoint(ll.exterior).centroid
    proj = ctx.proj = LocalProjection(float(c.y), float(c.x))
    area = project_polygon(proj, ll, key)
    proj_origin = Origin(lat=float(c.y), lon=float(c.x), alt=home.alt if home else 0.0)
    if home is None:
        ctx.ref, ctx.ref_name = (float(c.x), float(c.y)), "the area's centre"
        if local := local_inputs(spec):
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


def _resolve(spec: S.ScenarioSpec, path: Path, default_name: str, extra: dict) -> Scenario:
    ctx = LoadContext(path)
    origin = _origin(spec.origin)
    geo = area_lonlat(ctx, spec.area)
    if geo is None:
        area, home, home_xy, proj_origin = _local_frame(ctx, spec, origin)
    else:
        area, home, home_xy, proj_origin = _geographic_frame(ctx, spec, origin, geo)
    tolerance = cell_diagonal(spec) * SIMPLIFY_TOLERANCE_PER_CELL
    area = simplified(ctx, "area", area, tolerance)

    zones: list[tuple[str, Polygon]] = []
    for i, z in enumerate(spec.no_fly_list()):
        key = f"no_fly_zones[{i}]"
        for poly in zone_polygons(ctx, key, z):
            zones.append((key, simplified(ctx, key, poly, tolerance)))
    if zones:
        free = area.difference(unary_union([z for _, z in zones]))
        if free.is_empty or free.area <= 0:
            raise Fail("no_fly_zones", "the no-fly zones cover the whole area")
        if not free.is_valid:  # pragma: no cover - shapely's overlay output is valid
            free = make_valid(free)
            raise Fail(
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
        obstacles = geojson_obstacles(ctx, spec.obstacles)
    else:
        obstacles = []
        for i, o in enumerate(spec.obstacles):
            if isinstance(o, S.BoxSpec):  # checked where the user wrote it, before moving
                make_polygon(f"obstacles[{i}].footprint", o.footprint_xy())
            placed = o.placed(ctx.from_home) if ctx.from_home is not None else o
            obstacles += [(f"obstacles[{i}]", s) for s in solids(placed, ctx, f"obstacles[{i}]")]
    listed = [(k, o) for k, o in obstacles if not from_source(spec, k)]  # sources: read round
    warn_outside(ctx, spec, area, zones, listed, measured_from_home=ctx.from_home is not None)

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
