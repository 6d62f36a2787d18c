"""Obstacles from a digital surface model GeoTIFF (SPEC §16), read with rasterio.

``{source: dsm, file: FILE.tif, dtm: FILE.tif, min_height: M}``:

- The raster (band 1, any CRS that pyproj knows) is warped with ``rasterio.warp.reproject`` onto a
  `eaoa.terrain.local.LocalGrid` in the scenario's local frame: the area's bounding box grown by
  ``margin`` (default 30 m), cells of ``resolution`` metres (default: the file's own cell size in
  metres). The DSM is resampled with ``Resampling.max`` (a surface never loses height when the
  grids do not line up: conservative), a given DTM bilinearly.
- Ground: ``dtm:`` if given (warped the same way), else a morphological opening of the DSM
  (`eaoa.terrain.dtm`). Cells standing more than ``min_height`` (default 2 m) above the ground
  are obstacles: vertical prisms from the ground to the surface, exact for clearance
  (`eaoa.scene.raster`). Without ``terrain:`` the heights are above the ground at home
  (`eaoa.terrain.local.SurfaceModel.height_grid`): the grid is grown to hold home, and a DSM
  (or ``dtm:``) that does not cover home is refused, asking for ``terrain:``.
- Heights in feet: ``units: ft`` (or ``us-ft``), or a file whose vertical CRS or band unit says so
  (`eaoa.terrain.units`); the values are converted to metres.
- Refused with one line: a file rasterio cannot read, no CRS (unless ``crs:`` is given), a DSM
  that does not cover the whole area, no data at all over the area. Warned about: no-data cells
  over the area (filled from the nearest cell with data, or with ``nodata: ground`` the ground
  there), the obstacle cells that stand in such gaps (possibly false obstacles), cells of the
  margin outside the file (taken as bare ground).
"""

from __future__ import annotations

import logging
import math
from pathlib import Path
from typing import Any

import numpy as np
import shapely
from pyproj import CRS, Transformer
from shapely.geometry import Polygon

from eaoa.errors import ScenarioError
from eaoa.extras import require
from eaoa.terrain.dtm import GROUND_WINDOW_M, fill_nearest, ground_from_surface
from eaoa.terrain.local import LocalGrid, SurfaceModel, grown_bounds, parse_crs
from eaoa.terrain.locate import refuse_if_elsewhere
from eaoa.terrain.units import raster_unit

__all__ = ["load_dsm", "read_raster"]

log = logging.getLogger(__name__)

#: The most cells a raster may have (read whole as float64: 800 MB).
MAX_RASTER_CELLS = 100_000_000


def _open(path: Path, where: str) -> Any:
    rasterio = require("rasterio", "terrain", f"{where}: a GeoTIFF", error=ScenarioError)
    if not path.is_file():
        raise ScenarioError(f"{where}: {path}: no such file")
    try:
        return rasterio.open(path)
    except Exception as e:  # rasterio.errors.RasterioIOError and friends
        msg = str(e).splitlines()[0] if str(e) else type(e).__name__
        raise ScenarioError(f"{where}: {path}: not a raster rasterio can read ({msg})") from None


def _source_crs(src: Any, path: Path, crs: str | None, where: str) -> CRS:
    if crs is not None:
        return parse_crs(crs, f"{where}.crs")
    if src.crs is None:
        raise ScenarioError(
            f"{where}: {path} has no coordinate reference system; give crs: (e.g. EPSG:28992)"
        )
    return CRS.from_user_input(src.crs.to_wkt())


def _footprint(src: Any, src_crs: CRS, dst_crs: CRS, area: Polygon, key: str,
               path: Path, given: bool) -> Polygon:
    """The file's extent as a polygon in the local frame (edges densified before the
    transformation, so a curved image of a straight edge is followed); a file whose extent is
    no coordinates of its CRS, or lies wholly away from the area, is refused in one line
    (`eaoa.terrain.locate`)."""
    b = src.bounds
    ring = shapely.segmentize(shapely.box(b.left, b.bottom, b.right, b.top), max(
        abs(b.right - b.left), abs(b.top - b.bottom)) / 64)
    xy = shapely.get_coordinates(ring)
    t = Transformer.from_crs(src_crs, dst_crs, always_xy=True)
    with np.errstate(invalid="ignore", over="ignore"):
        x, y = (np.asarray(v, dtype=float) for v in t.transform(xy[:, 0], xy[:, 1]))
    refuse_if_elsewhere(x, y, area, key=key, path=path, crs=src_crs, given=given,
                        src_x=xy[:, 0], src_y=xy[:, 1])
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):  # partly outside its CRS
        ok = np.isfinite(x) & np.isfinite(y)
        return shapely.MultiPoint(np.column_stack([x[ok], y[ok]])).convex_hull
    return Polygon(np.column_stack([x, y])).buffer(0)


def _native_res(src: Any, src_crs: CRS, dst_crs: CRS, where: str) -> float:
    """The file's cell size in metres near its centre (through the transformation)."""
    b = src.bounds
    cx, cy = (b.left + b.right) / 2, (b.bottom + b.top) / 2
    rx, ry = src.res
    t = Transformer.from_crs(src_crs, dst_crs, always_xy=True)
    x, y = t.transform(np.array([cx, cx + rx, cx]), np.array([cy, cy, cy + ry]))
    res = math.sqrt(abs((x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0])))
    if not (math.isfinite(res) and res > 0):
        raise ScenarioError(f"{where}: cannot tell the cell size of the file; give resolution:")
    return float(res)


def read_raster(
    path: Path,
    dst_crs: CRS,
    bounds: tuple[float, float, float, float],
    *,
    margin: float,
    resolution: float | None,
    resampling: str,
    crs: str | None,
    where: str,
    area: Polygon,
    grid: LocalGrid | None = None,
    units: str | None = None,
) -> tuple[np.ndarray, np.ndarray, LocalGrid, str]:
    """Band 1 of ``path`` warped onto the local grid over ``bounds`` + ``margin`` [m].

    Returns (values (ny, nx) [m] with NaN for no data, in_file (ny, nx) bool: inside the
    file's extent, the grid, the vertical unit read and why: `eaoa.terrain.units.raster_unit`,
    ``units`` the user's); row 0 is the southern row. Refuses a file that does not cover ``area``.
    """
    rasterio = require("rasterio", "terrain", f"{where}: a GeoTIFF", error=ScenarioError)
    Resampling = require("rasterio.enums", "terrain", "warping a GeoTIFF",
                         error=ScenarioError).Resampling
    reproject = require("rasterio.warp", "terrain", "warping a GeoTIFF",
                        error=ScenarioError).reproject

    # GDAL keeps a GeoTIFF's vertical CRS (its unit) only when asked
    with rasterio.Env(GTIFF_REPORT_COMPD_CS=True), _open(path, where) as src:
        src_crs = _source_crs(src, path, crs, where)
        per_unit, unit = raster_unit(src, src_crs, units, where)
        if len(src_crs.sub_crs_list or []) > 1:  # the warp is horizontal: drop the vertical
            src_crs = src_crs.sub_crs_list[0]
        fp = _footprint(src, src_crs, dst_crs, area, where, path, crs is not None)
        if grid is None:
            res = resolution if resolution is not None else _native_res(src, src_crs, dst_crs, where)
            grid = LocalGrid.over(bounds, res, margin)
        missing = area.difference(fp).area / area.area if area.area > 0 else 0.0
        if missing > 1e-3:
            raise ScenarioError(
                f"{where}: {path} does not cover the area ({100 * (1 - missing):.1f} % covered); "
                "the surface model must cover the whole area"
            )
        if src.width * src.height > MAX_RASTER_CELLS:
            raise ScenarioError(
                f"{where}: {path} is {src.width} x {src.height} cells, over the "
                f"{MAX_RASTER_CELLS:,}-cell limit; crop it round the area first "
                "(gdal_translate -projwin ...)")
        try:
            band = src.read(1, masked=True)
        except Exception as e:  # a truncated or damaged file fails here, not at open
            msg = " ".join(str(e).replace("See previous exception for details.", "").split())
            raise ScenarioError(f"{where}: {path}: damaged or truncated raster ({msg})") from None
        data = np.where(np.ma.getmaskarray(band), np.nan, np.ma.getdata(band)).astype(np.float64)
        data[~np.isfinite(data)] = np.nan
        data *= per_unit
        out = np.full((grid.ny, grid.nx), np.nan)
        inside = np.zeros((grid.ny, grid.nx), dtype=np.uint8)
        kw = dict(
            src_transform=src.transform,
            src_crs=src_crs.to_wkt(),
            dst_transform=grid.rasterio_transform(),
            dst_crs=dst_crs.to_wkt(),
        )
        reproject(data, out, src_nodata=np.nan, dst_nodata=np.nan,
                  resampling=getattr(Resampling, resampling), **kw)
        reproject(np.ones(data.shape, dtype=np.uint8), inside, src_nodata=0, dst_nodata=0,
                  resampling=Resampling.nearest, **kw)
    # rasterio rows run north to south; ours south to north
    return out[::-1].copy(), inside[::-1].astype(bool), grid, unit


def _area_cells(grid: LocalGrid, area: Polygon) -> np.ndarray:
    """(ny, nx) bool: cells whose square meets the area."""
    xc, yc = grid.centres()
    x, y = np.meshgrid(xc, yc)
    near = area.buffer(grid.res * 0.75)
    return shapely.contains_xy(near, x, y)


def load_dsm(
    path: Path,
    dst_crs: CRS,
    area: Polygon,
    *,
    dtm: Path | None = None,
    margin: float = 30.0,
    resolution: float | None = None,
    crs: str | None = None,
    ground_window: float = GROUND_WINDOW_M,
    where: str = "obstacles",
    nodata: str = "nearest",
    home: tuple[float, float] | None = None,
    units: str | None = None,
) -> SurfaceModel:
    """The surface model of a DSM GeoTIFF (and DTM) on the local grid (see the module docstring).

    ``nodata``: what a no-data cell of the file becomes — ``nearest`` (the nearest cell with
    data: conservative next to a roof, but it may raise false obstacles in a gap) or ``ground``
    (the ground there: no obstacle unless the ground says so). ``home`` (x, y) [m]: the grid is
    grown to hold it, so that the ground at home is known (`SurfaceModel.ground_at`).
    ``units``: the vertical unit of the file and its ``dtm`` (`eaoa.terrain.units`; default
    what the file says, else metres).
    """
    bounds = grown_bounds(area.bounds, home)
    dsm, inside, grid, _ = read_raster(
        path, dst_crs, bounds, margin=margin, resolution=resolution, resampling="max", crs=crs,
        where=f"{where}.file", area=area, units=units,
    )
    over = _area_cells(grid, area)
    gaps = inside & np.isnan(dsm)
    if not np.any(np.isfinite(dsm) & over):
        raise ScenarioError(f"{where}.file: {path} holds no data over the area")
    if np.any(gaps & over):
        n = int(np.count_nonzero(gaps & over))
        log.warning(
            "%s.file: %s: %d cells over the area (%.1f %%) have no data; %s", where, path, n,
            100.0 * n / max(1, int(over.sum())),
            "taken as the ground there (nodata: ground)" if nodata == "ground"
            else "filled from the nearest cells with data",
        )
    if np.any(~inside):
        log.warning(
            "%s.file: %s: %d cells of the %g m margin round the area lie outside the file; taken "
            "as bare ground", where, path, int(np.count_nonzero(~inside)), margin,
        )
    dsm = fill_nearest(dsm)
    if dtm is not None:
        ground, g_inside, _, _ = read_raster(
            dtm, dst_crs, bounds, margin=margin, resolution=grid.res, resampling="bilinear",
            crs=crs, where=f"{where}.dtm", area=area, grid=grid, units=units,
        )
        _raw_ground = ground
        if not np.any(np.isfinite(ground) & over):
            raise ScenarioError(f"{where}.dtm: {dtm} holds no data over the area")
        gaps = (g_inside & np.isnan(ground)) & over
        if np.any(gaps):
            log.warning("%s.dtm: %s: %d cells over the area have no data; filled from the nearest "
                        "cells with data", where, dtm, int(np.count_nonzero(gaps)))
        ground = fill_nearest(ground)
        measured = g_inside & ~np.isnan(_raw_ground)
    else:
        ground = ground_from_surface(dsm, grid.res, ground_window)
        measured = inside
    if nodata == "ground":
        dsm = np.where(gaps, ground, dsm)
    dsm = np.where(inside, np.maximum(dsm, ground), ground)
    return SurfaceModel(grid=grid, dsm=dsm, dtm=ground, source=path.name, gaps=gaps,
                        measured=measured)
