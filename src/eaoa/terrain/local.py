"""What every terrain source shares: the scenario's local frame as a CRS, the target grid over
the area, and a surface model (DSM + DTM) on that grid (SPEC §1, §16).

The local frame is the scenario's azimuthal equidistant projection (`eaoa.geo.LocalProjection`):
x east, y north [m]. Every source is brought onto a `LocalGrid`: square cells of ``res`` metres
covering the area's bounding box grown by ``margin`` metres (obstacles farther from the area
cannot come near a coverage path), snapped to whole cells.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from pyproj import CRS

from eaoa.errors import ScenarioError
from eaoa.extras import require
from eaoa.geo import LocalProjection
from eaoa.scene.raster import HeightGrid, RasterPrisms

__all__ = ["LocalGrid", "SurfaceModel", "grown_bounds", "local_crs", "parse_crs"]

#: Heights of a surface model are clipped to this band around the ground [m] (outliers: birds,
#: noise returns, nodata values stored as numbers).
_MAX_HEIGHT = 1000.0


def local_crs(proj: LocalProjection) -> CRS:
    """The scenario's local frame as a pyproj CRS: the projection of ``proj`` on the WGS84 datum
    (``+datum``, not only ``+ellps``, so that sources on other datums — Amersfoort, NAD83 —
    are shifted to WGS84 on the way instead of being taken as WGS84 coordinates)."""
    return CRS.from_proj4(
        f"+proj=aeqd +lat_0={proj.lat0!r} +lon_0={proj.lon0!r} +x_0=0 +y_0=0 "
        "+datum=WGS84 +units=m +no_defs"
    )


def parse_crs(text: str, where: str) -> CRS:
    """A CRS from user text (``EPSG:28992``, WKT, PROJ string); one-line error otherwise."""
    try:
        return CRS.from_user_input(text)
    except Exception as e:  # pyproj.exceptions.CRSError and friends
        raise ScenarioError(f"{where}: not a coordinate reference system: {text!r} ({e})") from None


@dataclass(frozen=True)
class LocalGrid:
    """A grid of square cells in the local frame: SW corner (x0, y0), ``nx`` × ``ny`` cells of
    ``res`` [m]; row 0 is the southern row."""

    x0: float
    y0: float
    res: float
    nx: int
    ny: int

    @classmethod
    def over(cls, bounds: tuple[float, float, float, float], res: float, margin: float) -> LocalGrid:
        """The grid covering ``bounds`` (xmin, ymin, xmax, ymax) [m] grown by ``margin`` [m]."""
        if not (math.isfinite(res) and res > 0):
            raise ScenarioError(f"resolution must be > 0 m, got {res!r}")
        xmin, ymin, xmax, ymax = bounds
        x0 = math.floor((xmin - margin) / res) * res
        y0 = math.floor((ymin - margin) / res) * res
        nx = max(1, math.ceil((xmax + margin - x0) / res))
        ny = max(1, math.ceil((ymax + margin - y0) / res))
        if nx * ny > 64_000_000:
            raise ScenarioError(
                f"a {nx} x {ny} grid of {res:g} m cells is too large; give a coarser resolution"
            )
        return cls(float(x0), float(y0), float(res), int(nx), int(ny))

    def centres(self) -> tuple[np.ndarray, np.ndarray]:
        """x (nx,) and y (ny,) of the cell centres [m]."""
        return (
            self.x0 + (np.arange(self.nx) + 0.5) * self.res,
            self.y0 + (np.arange(self.ny) + 0.5) * self.res,
        )

    def index(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(i, j, inside) of the cells holding the points (x, y) [m]."""
        j = np.floor((x - self.x0) / self.res).astype(np.int64)
        i = np.floor((y - self.y0) / self.res).astype(np.int64)
        ok = (i >= 0) & (i < self.ny) & (j >= 0) & (j < self.nx)
        return i, j, ok

    def rasterio_transform(self) -> Any:
        """The affine transform of the grid stored north-up (row 0 = the northern row)."""
        from_origin = require("rasterio.transform", "terrain", "a raster's transform").from_origin

        return from_origin(self.x0, self.y0 + self.ny * self.res, self.res, self.res)


def grown_bounds(
    bounds: tuple[float, float, float, float], point: tuple[float, float] | None
) -> tuple[float, float, float, float]:
    """``bounds`` (xmin, ymin, xmax, ymax) [m] grown to hold ``point`` (x, y) [m] (e.g. home, so
    that a source's grid holds the ground at home: SPEC §16)."""
    if point is None:
        return bounds
    x, y = float(point[0]), float(point[1])
    return (min(bounds[0], x), min(bounds[1], y), max(bounds[2], x), max(bounds[3], y))


#: The ground at home is the lowest ground within this many cells of home's cell (a 3 × 3 block):
#: a lower home ground only makes the obstacles stand higher.
_HOME_REACH_CELLS = 1


@dataclass(frozen=True, eq=False)
class SurfaceModel:
    """A surface (DSM) and the bare ground (DTM) on a `LocalGrid`, heights in the source's
    vertical datum [m] (e.g. NAP, NAVD88); NaN nowhere (the loaders fill and report gaps)."""

    grid: LocalGrid
    dsm: np.ndarray  #: (ny, nx) surface height [m], row 0 south
    dtm: np.ndarray  #: (ny, nx) ground height [m], row 0 south
    source: str  #: what it came from, for messages ("ahn.tif", "cloud.laz"...)
    #: (ny, nx) cells the file holds no data for (filled by the loader), or None
    gaps: np.ndarray | None = None
    #: (ny, nx) cells whose ground the source measured (the file covers them, ground returns lie
    #: near), as opposed to filled from farther cells or taken as bare ground; None = every cell
    measured: np.ndarray | None = None

    def ground_at(self, x: float, y: float) -> float | None:
        """The ground at (x, y) [m, local]: the lowest ground of the cells within one cell of the
        point's cell (conservative: a lower ground makes what stands on the surface higher above
        it), or None where the point lies off the grid or the source did not measure the
        ground there."""
        g = self.grid
        i, j, ok = g.index(np.array([float(x)]), np.array([float(y)]))
        if not ok[0]:
            return None
        r = _HOME_REACH_CELLS
        rows = slice(max(0, int(i[0]) - r), int(i[0]) + r + 1)
        cols = slice(max(0, int(j[0]) - r), int(j[0]) + r + 1)
        if self.measured is not None and not self.measured[int(i[0]), int(j[0])]:
            return None
        return float(np.min(self.dtm[rows, cols]))

    def height_grid(
        self, min_height: float, ground: Any = None, home_ground: float | None = None
    ) -> HeightGrid:
        """The obstacle cells as a `HeightGrid` in the local z [m].

        Over real ground (``ground`` a `eaoa.terrain.ground.Ground`, z = height above the ground
        below): a cell is an obstacle when its surface stands more than ``min_height`` [m] above
        its ground, and its prism spans [0, dsm − the lowest ground over the cell]
        (`Ground.cell_floor`), which holds the real prism from the ground up to the surface in
        the ground-following frame.

        Flat world (``ground`` None, SPEC §1, §16): z is the height above the ground at home,
        ``home_ground`` [m, the source's datum], everywhere. A cell's prism spans [0, dsm −
        home_ground], so where the ground rises from home the obstacles stand higher, never
        lower; a cell is an obstacle when its surface stands more than ``min_height`` above its
        own ground (a house, a tree) or when the ground itself rises more than ``min_height``
        above home (a slope the flat frame would otherwise fly into).
        """
        h = np.clip(self.dsm - self.dtm, 0.0, _MAX_HEIGHT)
        obstacle = h > float(min_height)
        if ground is None:
            if home_ground is None:
                raise ValueError("a flat-world height grid needs the ground at home")
            rise = self.dtm - float(home_ground)
            obstacle |= rise > float(min_height)
            top = np.where(obstacle, np.clip(self.dsm - float(home_ground), 0.0, _MAX_HEIGHT),
                           np.nan)
        else:
            floor = ground.cell_floor(self.grid)
            top = np.where(obstacle, np.clip(self.dsm - floor, 0.0, None), np.nan)
        base = np.zeros_like(h)
        g = self.grid
        return HeightGrid(top, base, g.x0, g.y0, g.res)

    def prisms(
        self, min_height: float, kind: str, name: str, ground: Any = None,
        block_m: float = 8.0, home_ground: float | None = None,
    ) -> RasterPrisms:
        """The obstacle cells as blocks of prisms (blocks of about ``block_m`` metres)."""
        cells = max(1, round(block_m / self.grid.res))
        return RasterPrisms(self.height_grid(min_height, ground, home_ground), kind, name,
                            block_cells=cells)
