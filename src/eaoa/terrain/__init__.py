"""Real obstacles and real ground (SPEC §16): DSM GeoTIFFs, LiDAR point clouds and OpenStreetMap.

- `eaoa.terrain.dsm` — a DSM GeoTIFF (rasterio; any CRS, warped to the local frame);
- `eaoa.terrain.lidar` — a LAS/LAZ point cloud (laspy + lazrs), gridded to a surface;
- `eaoa.terrain.osm` — buildings, trees and power lines from an ``.osm.pbf`` (pyosmium);
- `eaoa.terrain.dtm` — the bare ground, given or derived;
- `eaoa.terrain.local` — the local grid and the surface model the sources share.

The rasters' obstacles are solids like any other: exact prisms per cell, in blocks
(`eaoa.scene.raster`, re-exported here).

`obstacles_from_source` turns one ``obstacles:`` entry with ``source:`` into obstacles.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from eaoa.errors import ScenarioError
from eaoa.extras import require_extra
from eaoa.scene.raster import HeightGrid, RasterBlock, RasterPrisms
from eaoa.terrain.local import SurfaceModel, local_crs

__all__ = [
    "HeightGrid",
    "RasterBlock",
    "RasterPrisms",
    "SurfaceModel",
    "obstacles_from_source",
    "osm_features",
    "surface_from_source",
]


#: The third-party reader each source needs (all in the ``terrain`` extra).
_READERS = {"dsm": ("rasterio",), "lidar": ("laspy", "lazrs"), "osm": ("osmium",)}


def _require(source: str, key: str) -> None:
    """The readers of ``source`` import, or a `ScenarioError` at ``key`` naming the extra
    (`eaoa.extras.require`)."""
    require_extra("terrain", f"{key}.source: {source!r}", modules=_READERS.get(source, ()),
                  error=ScenarioError)


def surface_from_source(
    spec: Any, resolve: Callable[[str], Path], proj: Any, area: Any, key: str,
    home: tuple[float, float] | None = None,
) -> SurfaceModel:
    """The surface model of a ``dsm`` or ``lidar`` source entry on the local grid (grown to hold
    ``home`` (x, y) [m] when given)."""
    _require(spec.source, key)
    dst = local_crs(proj) if proj is not None else None
    if spec.source == "dsm":
        from eaoa.terrain.dsm import load_dsm

        if dst is None:
            raise ScenarioError(
                f"{key}.file: a GeoTIFF is georeferenced, but the scenario has no geographic "
                "reference: give origin: {lat, lon, alt} or a geographic area file"
            )
        return load_dsm(
            resolve(spec.file), dst, area,
            dtm=resolve(spec.dtm) if spec.dtm else None, margin=spec.margin,
            resolution=spec.resolution, crs=spec.crs, ground_window=spec.ground_window, where=key,
            nodata=spec.nodata, home=home, units=spec.units,
        )
    if spec.source == "lidar":
        from eaoa.terrain.lidar import load_lidar

        return load_lidar(
            resolve(spec.file), dst, area, classes=spec.classes, margin=spec.margin,
            resolution=spec.resolution, crs=spec.crs, offset=tuple(spec.offset),
            ground_window=spec.ground_window, where=key, home=home, units=spec.units,
        )
    raise ScenarioError(f"{key}.source: {spec.source!r} is not a surface source")


#: Refuse a surface whose own ground and ``terrain:`` differ by more than this median [m].
_DATUM_MISMATCH_M = 10.0


def _on_ground(surface: SurfaceModel, ground: Any, spec: Any, area: Any, key: str) -> SurfaceModel:
    """``surface`` over the real ``ground`` (`eaoa.terrain.ground.Ground`): a DSM without its own
    ``dtm:`` takes the terrain's ground; the surface and the terrain must share a vertical datum
    (their grounds agree to within `_DATUM_MISMATCH_M` in the median over the area)."""
    from dataclasses import replace

    import numpy as np
    import shapely

    g = surface.grid
    xc, yc = g.centres()
    x, y = np.meshgrid(xc, yc)
    terrain = ground.height(x, y) + ground.datum
    over = shapely.contains_xy(area.buffer(g.res), x, y)
    if spec.source == "dsm" and not getattr(spec, "dtm", None):
        own = surface.dtm
        surface = replace(surface, dtm=terrain, dsm=np.maximum(surface.dsm, terrain))
    else:
        own = surface.dtm
    diff = float(np.median(np.abs(own - terrain)[over])) if over.any() else 0.0
    if diff > _DATUM_MISMATCH_M:
        raise ScenarioError(
            f"{key}: the ground of {Path(spec.file).name} lies a median {diff:.1f} m from "
            f"terrain.dtm ({ground.source}) over the area: not the same vertical datum?"
        )
    return surface


def _warn_gap_obstacles(prisms: RasterPrisms, surface: SurfaceModel, spec: Any, key: str) -> None:
    """Warn (one line) when obstacle cells stand where the file had no data: the nearest-cell
    fill of a gap may raise a false obstacle (``nodata: ground`` takes the ground instead)."""
    import numpy as np

    if surface.gaps is None or not np.any(surface.gaps) or len(prisms) == 0:
        return
    n = int(np.count_nonzero(surface.gaps[prisms.cell_i, prisms.cell_j]))
    if n:
        import logging

        logging.getLogger(__name__).warning(
            "%s: %s: %d of its %d obstacle cells stand where the file has no data (filled from "
            "the nearest cells): they may be false obstacles; nodata: ground takes the ground "
            "there instead", key, spec.file, n, len(prisms.cell_i),
        )


def home_ground(surface: SurfaceModel, home: tuple[float, float], key: str, file: str) -> float:
    """The ground at home [m, the source's datum] that a flat world's heights start from
    (SPEC §16), or a one-line refusal asking for ``terrain:`` where the source does not tell it."""
    g = surface.ground_at(*home)
    if g is None:
        raise ScenarioError(
            f"{key}: {Path(file).name} does not tell the ground at home ({home[0]:.1f}, "
            f"{home[1]:.1f}) m (home lies outside it, or it measures no ground near home): without "
            "terrain: heights are above home's ground; give terrain: {dtm: FILE} so that they "
            "follow the real ground"
        )
    return g


def osm_features(
    spec: Any, resolve: Callable[[str], Path], proj: Any, area: Any, key: str,
) -> Any:
    """The `eaoa.terrain.osm.OsmFeatures` of an ``osm`` source entry: its solids and how many
    buildings each height rule gave (arguments as `obstacles_from_source`)."""
    _require("osm", key)
    from eaoa.terrain.osm import read_osm

    return read_osm(
        resolve(spec.file), proj, area, kinds=spec.kinds, margin=spec.margin,
        storey_height=spec.storey_height, heights=dict(spec.heights), where=key,
    )


def obstacles_from_source(
    spec: Any, resolve: Callable[[str], Path], proj: Any, area: Any, key: str,
    ground: Any = None, home: tuple[float, float] = (0.0, 0.0),
) -> list[Any]:
    """The obstacles of one source entry (``source: dsm | lidar | osm``, SPEC §16).

    Parameters
    ----------
    spec : `eaoa.scenario.schema.DsmSourceSpec` | ``LidarSourceSpec`` | ``OsmSourceSpec``
    resolve : file name → path (relative to the scenario's folder)
    proj : `eaoa.geo.LocalProjection` of the scenario, or None (local metres only)
    area : the area polygon in local metres
    key : the entry's key path for messages (``obstacles[2]``)
    ground : the scenario's `eaoa.terrain.ground.Ground` (``terrain:``): the prisms are then in
        the ground-following frame; or None (flat world): heights above the ground at ``home``
        (`SurfaceModel.height_grid`)
    home : the take-off point (x, y) in local metres

    Raises
    ------
    ScenarioError
        ``"<key path>: <problem>"``, one line.
    """
    if spec.source == "osm":
        return list(osm_features(spec, resolve, proj, area, key).obstacles)
    if ground is not None:
        surface = _on_ground(surface_from_source(spec, resolve, proj, area, key), ground, spec,
                             area, key)
        at_home = None
    else:  # the grid holds home, whose ground every height starts from
        surface = surface_from_source(spec, resolve, proj, area, key, home=home)
        at_home = home_ground(surface, home, key, spec.file)
    prisms = surface.prisms(spec.min_height, spec.source, f"{spec.source} {Path(spec.file).name}",
                            ground=ground, home_ground=at_home)
    _warn_gap_obstacles(prisms, surface, spec, key)
    if len(prisms) == 0:
        import logging

        logging.getLogger(__name__).warning(
            "%s: %s: no cell stands more than %g m above the ground near the area",
            key, spec.file, spec.min_height,
        )
    return list(prisms.blocks)
