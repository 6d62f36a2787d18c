"""The checks of a scenario being resolved that need its geometry (SPEC §14; the rules are
`eaoa.scenario.sanity`): a local-metre area near its origin, and the warnings about no-fly
zones and obstacles wholly outside the area.
"""

from __future__ import annotations

import math

import numpy as np
import shapely
from shapely.geometry import Polygon

from eaoa.errors import ScenarioError
from eaoa.scenario import sanity
from eaoa.scenario import schema as S
from eaoa.scenario.context import Fail, LoadContext
from eaoa.scene.solids import MeshSupportError, Obstacle
from eaoa.survey import camera_of, survey_geometry

__all__ = ["cell_diagonal", "check_local_area_near_origin", "from_source", "local_inputs",
           "warn_outside"]


def check_local_area_near_origin(spec: S.AreaSpec) -> None:
    """A local-metre area lies within 50 km of its origin (local (0, 0))."""
    a = np.asarray(spec.polygon, dtype=float)
    d = np.hypot(a[:, 0], a[:, 1])
    k = int(np.argmax(d))
    if d[k] > sanity.MAX_ORIGIN_DISTANCE_M:
        raise Fail(
            f"area.polygon[{k}]",
            f"vertex [{a[k, 0]:g}, {a[k, 1]:g}] m lies {d[k] / 1000:.1f} km from origin, more "
            f"than {sanity.MAX_ORIGIN_DISTANCE_M / 1000:g} km",
        )


def local_inputs(spec: S.ScenarioSpec) -> list[str]:
    """Key paths of the local-metre zones and obstacles of a scenario."""
    keys = [
        f"no_fly_zones[{i}]"
        for i, z in enumerate(spec.no_fly_list())
        if z.file is None and not z.lonlat
    ]
    if not isinstance(spec.obstacles, S.ObstacleFileSpec):
        keys += [f"obstacles[{i}]" for i in range(len(spec.obstacles))]
    return keys


def cell_diagonal(spec: S.ScenarioSpec) -> float:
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
        return tuple(o.bounds())
    except MeshSupportError:
        return (math.nan,) * 6
    except ScenarioError as e:
        raise Fail(key, str(e)) from e


def from_source(spec: S.ScenarioSpec, key: str) -> bool:
    """Whether the obstacle at ``key`` (``obstacles[i]``) came from a source entry (its features
    are read within the source's margin round the area on purpose)."""
    if isinstance(spec.obstacles, S.ObstacleFileSpec) or not key.startswith("obstacles["):
        return False
    i = int(key[len("obstacles["):].split("]")[0])
    return isinstance(spec.obstacles[i], S.DsmSourceSpec | S.LidarSourceSpec | S.OsmSourceSpec)


#: Most obstacles outside the area named one by one; past it one line sums them up.
_MAX_OUTSIDE_LISTED = 5


def warn_outside(
    ctx: LoadContext,
    spec: S.ScenarioSpec,
    area: Polygon,
    zones: list[tuple[str, Polygon]],
    obstacles: list[tuple[str, Obstacle]],
    *,
    measured_from_home: bool,
) -> None:
    """Warn about each no-fly zone and obstacle wholly outside the area grown by one cell."""
    cell = cell_diagonal(spec)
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
        inside[k] = near.intersects(obstacles[k][1].footprint())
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
