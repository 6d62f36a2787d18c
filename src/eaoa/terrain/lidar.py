"""Obstacles from a LAS/LAZ point cloud (SPEC §16), read with laspy (LAZ through lazrs).

``{source: lidar, file: FILE.las|.laz, classes: [...], min_height: M, resolution: R}``:

- Coordinates: the file's CRS (from its header), or ``crs:`` (any pyproj CRS, which overrides the
  header), transformed to the scenario's local frame with pyproj; ``crs: local`` takes the file's
  x, y as local metres after subtracting ``offset: [x, y]`` (an unreferenced survey: local =
  file − offset, so ``offset`` is where the scenario's local (0, 0) lies in the file's
  coordinates). Heights are multiplied by the CRS's vertical unit when it has one, else by its
  horizontal unit (Autzen's international feet → metres), or by ``units:`` (m, ft, us-ft) when
  given (`eaoa.terrain.units`).
- Gridding, on cells of ``resolution`` metres (default 1 m) over the area's bounding box grown
  by ``margin`` (default 30 m): the surface of a cell is the **highest** return of the selected
  ``classes`` in it (default: every class except 2 ground, 7 low noise, 9 water and 18 high
  noise). A cell with no selected return between cells that have some (a gap in the scan line,
  smaller than one cell's neighbourhood) is filled by a 3 × 3 grey closing of the surface; a cell
  with no selected return otherwise holds no obstacle.
- Ground: the **lowest** class-2 return per cell, gaps filled from the nearest ground cell; a
  cloud without class-2 returns: the lowest return of any class per cell, then a morphological
  opening (`eaoa.terrain.dtm`). Cells more than ``min_height`` (default 2 m) above the ground are
  prisms up to the surface (`eaoa.terrain.local.SurfaceModel.height_grid`: without ``terrain:``
  the heights are above the ground at home, which the grid is grown to hold; a home with no
  ground return within 3 m is refused, asking for ``terrain:``).
- Refused with one line: an unreadable file, no CRS (and no ``crs:``), no points at all in the
  area, no points of the selected classes in the area. Warned about: a cloud that covers only part
  of the area (no return in more than 10 % of the area's cells: no obstacle known there).
"""

from __future__ import annotations

import logging
import struct
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import shapely
from pyproj import CRS, Transformer
from scipy import ndimage
from shapely.geometry import Polygon

from eaoa.errors import ScenarioError
from eaoa.extras import require
from eaoa.terrain.dtm import GROUND_WINDOW_M, fill_nearest, ground_from_points, ground_from_surface
from eaoa.terrain.local import LocalGrid, SurfaceModel, grown_bounds, parse_crs
from eaoa.terrain.locate import refuse_if_elsewhere
from eaoa.terrain.units import VERTICAL_UNITS

__all__ = ["DEFAULT_EXCLUDED_CLASSES", "load_lidar"]

log = logging.getLogger(__name__)

#: ASPRS classes never taken as obstacles by default: ground, low noise, water, high noise.
DEFAULT_EXCLUDED_CLASSES = (2, 7, 9, 18)
GROUND_CLASS = 2
#: The ground of a cell counts as measured when a ground return lies within this distance [m].
_GROUND_REACH_M = 3.0


def _unit_factors(crs: CRS) -> tuple[float, float]:
    """(horizontal, vertical) metres per unit of ``crs``."""
    h = v = 1.0
    axes = crs.axis_info
    if axes:
        h = axes[0].unit_conversion_factor or 1.0
        v = h
    for sub in crs.sub_crs_list or []:
        if sub.is_vertical and sub.axis_info:
            v = sub.axis_info[0].unit_conversion_factor or v
    if crs.is_geographic:
        h = 1.0  # degrees go through the transformation; heights in metres
        v = 1.0
        for sub in crs.sub_crs_list or []:
            if sub.is_vertical and sub.axis_info:
                v = sub.axis_info[0].unit_conversion_factor or 1.0
    return h, v


#: The most points a cloud may hold (read whole: about 70 bytes a point in memory); crop
#: a bigger one round the area first (``pdal translate ... --filter crop``).
MAX_LIDAR_POINTS = 60_000_000

#: The most a LAZ may expand: bytes of point records per byte of its compressed points (LAZ
#: gives 5 to 10; a header claiming far more is damaged or forged).
MAX_LAZ_RATIO = 64


def _check_header(path: Path, key: str) -> None:
    """The LAS public header read with `struct` and checked against the file's size before
    laspy reads anything: a truncated file, or a header of random bytes claiming billions of
    points or VLRs (laspy would allocate or loop for what it says), is refused with one line."""
    size = path.stat().st_size
    with path.open("rb") as fh:
        head = fh.read(375)

    def bad(why: str) -> ScenarioError:
        return ScenarioError(f"{key}: {path}: truncated or damaged LAS/LAZ ({why})")

    if len(head) < 227 or head[:4] != b"LASF":
        raise bad("no LAS header" if head[:4] != b"LASF" else f"{size} bytes, shorter than a header")
    minor = head[25]
    header_size, offset, n_vlr = struct.unpack_from("<HII", head, 94)
    fmt, rec, n = struct.unpack_from("<BHI", head, 104)
    if minor >= 4 and len(head) >= 375:
        evlr_start, n_evlr, n14 = struct.unpack_from("<QIQ", head, 235)
        n = n14 or n
        if n_evlr and evlr_start + 60 * n_evlr > size:
            raise bad(f"{n_evlr:,} extended VLRs claimed past the end of the file")
    if header_size < 227 or offset > size or header_size + 54 * n_vlr > offset:
        raise bad(f"header of {header_size} bytes and {n_vlr:,} VLRs before byte {offset:,} "
                  f"of {size:,}")
    if (fmt & 0x3F) > 10 or rec < 20:
        raise bad(f"point format {fmt & 0x3F} of {rec} bytes")
    if n > MAX_LIDAR_POINTS:
        raise ScenarioError(f"{key}: {path}: the header claims {n:,} points, over the "
                            f"{MAX_LIDAR_POINTS:,}-point limit; crop the cloud round the area first")
    body = size - offset
    compressed = bool(fmt & 0x80)
    if n * rec > (body * MAX_LAZ_RATIO if compressed else body):
        raise bad(f"the header claims {n:,} points of {rec} bytes, the file holds {body:,} bytes "
                  "of points")


def load_lidar(
    path: Path,
    dst_crs: CRS | None,
    area: Polygon,
    *,
    classes: Sequence[int] | None = None,
    margin: float = 30.0,
    resolution: float = 1.0,
    crs: str | None = None,
    offset: Sequence[float] = (0.0, 0.0),
    ground_window: float = GROUND_WINDOW_M,
    where: str = "obstacles",
    home: tuple[float, float] | None = None,
    units: str | None = None,
) -> SurfaceModel:
    """The surface model of a point cloud on the local grid (see the module docstring).

    ``units``: the vertical unit of the file's z (a key of `eaoa.terrain.units.VERTICAL_UNITS`);
    default: its CRS's (a vertical CRS, else the projected CRS's unit), metres for ``crs: local``.

    ``home`` (x, y) [m]: the grid is grown to hold it, so that the ground at home is known
    (`SurfaceModel.ground_at`) where ground returns lie within `_GROUND_REACH_M` of it.
    """
    key = f"{where}.file"
    las = _read(path, key)
    x, y, z, cls = _local_points(las, path, key, where, dst_crs, area, margin, crs, offset, units)
    grid = LocalGrid.over(grown_bounds(area.bounds, home), float(resolution), margin)
    i, j, ok = grid.index(x, y)
    near = shapely.contains_xy(area.buffer(grid.res), x, y)
    if not np.any(near):
        b = np.array([x.min(), y.min(), x.max(), y.max()])
        raise ScenarioError(
            f"{key}: {path}: no points in the area (the cloud spans x {b[0]:.0f}..{b[2]:.0f}, "
            f"y {b[1]:.0f}..{b[3]:.0f} m in the local frame)"
        )
    if classes is None:
        sel = ~np.isin(cls, DEFAULT_EXCLUDED_CLASSES)
        what = "non-ground classes"
    else:
        sel = np.isin(cls, np.asarray(list(classes), dtype=np.int64))
        what = f"classes {sorted(set(int(c) for c in classes))}"
    if not np.any(sel & near):
        present = sorted(set(np.unique(cls[near]).tolist()))
        raise ScenarioError(
            f"{key}: {path}: no points of {what} in the area (classes present: {present})"
        )
    shape = (grid.ny, grid.nx)
    _warn_sparse(grid, area, i[ok], j[ok], key, path)
    # surface: highest selected return per cell, single gaps closed
    s = sel & ok
    surf = np.full(shape, -np.inf)
    np.maximum.at(surf, (i[s], j[s]), z[s])
    closed = ndimage.grey_closing(surf, size=(3, 3), mode="constant", cval=-np.inf)
    surf = np.where(np.isfinite(surf), surf, closed)
    # ground: class 2, else an opening of the lowest returns
    g = (cls == GROUND_CLASS) & ok
    if np.any(g):
        raw = ground_from_points(i[g], j[g], z[g], shape)
        ground = fill_nearest(raw)
    else:
        raw = ground_from_points(i[ok], j[ok], z[ok], shape)
        low = fill_nearest(raw)
        ground = ground_from_surface(low, grid.res, ground_window)
        log.warning("%s: %s has no ground (class 2) returns; the ground is a %g m opening of the "
                    "lowest returns", key, path, ground_window)
    dsm = np.where(np.isfinite(surf), np.maximum(surf, ground), ground)
    # the ground is measured where a ground return lies within _GROUND_REACH_M
    reach = max(1, int(np.ceil(_GROUND_REACH_M / grid.res)))
    measured = ndimage.binary_dilation(np.isfinite(raw), iterations=reach)
    return SurfaceModel(grid=grid, dsm=dsm, dtm=ground, source=path.name, measured=measured)


def _read(path: Path, key: str):
    """The LAS/LAZ file read by laspy (`ScenarioError` naming ``key`` when it cannot be)."""
    laspy = require("laspy", "terrain", f"{key}: a LAS/LAZ cloud", error=ScenarioError)
    if not path.is_file():
        raise ScenarioError(f"{key}: {path}: no such file")
    try:
        _check_header(path, key)
        return laspy.read(path)
    except ScenarioError:
        raise
    except Exception as e:  # laspy.errors.LaspyException, lazrs errors, OSError
        msg = str(e).splitlines()[0] if str(e) else type(e).__name__
        raise ScenarioError(f"{key}: {path}: not a LAS/LAZ file laspy can read ({msg})") from None


def _local_points(las, path: Path, key: str, where: str, dst_crs, area: Polygon, margin: float,
                  crs: str | None, offset: Sequence[float], units: str | None):
    """The cloud's points (x, y, z, class) in the local frame [m]: ``crs: local`` shifted by
    ``offset``, else transformed from the file's (or the given) CRS, the z unit converted; a
    cloud far from the area is refused, points outside the CRS's domain dropped."""
    x = np.asarray(las.x, dtype=float)
    y = np.asarray(las.y, dtype=float)
    z = np.asarray(las.z, dtype=float)
    cls = np.asarray(las.classification, dtype=np.int64)
    if len(x) == 0:
        raise ScenarioError(f"{key}: {path} holds no points")
    if crs is not None and crs.strip().lower() == "local":
        x = x - float(offset[0])
        y = y - float(offset[1])
        return x, y, (z if units is None else z * VERTICAL_UNITS[units]), cls
    if crs is not None:
        src_crs = parse_crs(crs, f"{where}.crs")
    else:
        try:
            src_crs = las.header.parse_crs()
        except Exception:  # a malformed CRS record
            src_crs = None
        if src_crs is None:
            raise ScenarioError(
                f"{key}: {path} has no coordinate reference system; give crs: (e.g. "
                "EPSG:2992), or crs: local with offset: [x, y] for local metres"
            )
    if dst_crs is None:
        raise ScenarioError(
            f"{key}: {path} is georeferenced, but the scenario has no geographic reference: "
            "give origin: {lat, lon, alt} or a geographic area file"
        )
    _, v = _unit_factors(src_crs)
    if len(src_crs.sub_crs_list or []) > 1:  # a compound CRS: x, y through the horizontal
        src_crs = src_crs.sub_crs_list[0]
    t = Transformer.from_crs(src_crs, dst_crs, always_xy=True)
    sx, sy = x, y
    with np.errstate(invalid="ignore", over="ignore"):
        x, y = (np.asarray(c, dtype=float) for c in t.transform(x, y))
    refuse_if_elsewhere(x, y, area.buffer(margin), key=key, path=path, crs=src_crs,
                        given=crs is not None, src_x=sx, src_y=sy)
    keep = np.isfinite(x) & np.isfinite(y)  # points outside the CRS's domain: dropped
    z = z[keep] * (v if units is None else VERTICAL_UNITS[units])
    return x[keep], y[keep], z, cls[keep]


def _warn_sparse(grid: LocalGrid, area: Polygon, i: np.ndarray, j: np.ndarray, key: str,
                 path: Path) -> None:
    """A warning when the returns (cells i, j) come within ~3 m of under 90 % of the area's
    cells: no obstacle is known where the cloud has none."""
    hit = np.zeros((grid.ny, grid.nx), dtype=bool)
    hit[i, j] = True
    xc, yc = grid.centres()
    gx, gy = np.meshgrid(xc, yc)
    over = shapely.contains_xy(area, gx, gy)
    if over.any():
        reach = max(1, int(np.ceil(3.0 / grid.res)))  # a return within ~3 m counts
        seen = ndimage.binary_dilation(hit, iterations=reach)
        frac = float(np.count_nonzero(seen & over)) / float(np.count_nonzero(over))
        if frac < 0.9:
            log.warning("%s: %s: the cloud has returns within 3 m of only %.0f %% of the area's cells; "
                        "no obstacle is known elsewhere", key, path, 100 * frac)
