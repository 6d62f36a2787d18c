"""The real ground under the flight: terrain following (SPEC §16, ``terrain: {dtm: FILE}``).

**Frame.** With a ``terrain:`` key every stage works in the *ground-following frame*: x east,
y north as ever, and z = height above the ground directly below (x, y) [m]. The nominal altitude
``uav.altitude``, the frames' band ``[frame.h_min, frame.h_max]``, the ceiling
``uav.max_altitude`` and every check of SPEC §8 are therefore relative to the ground below, and
the planners, the frontal heatmaps and `eaoa.check` need no change: over flat ground the frame is
the flat-world frame of SPEC §1 (ground = 0) and every output is byte-identical. The absolute
height of a point is ``ground(x, y) + z`` (`Ground.height`: above the home's ground); only the
exports (`eaoa.export`) and the independent 3-D check (`check_over_ground`) leave the frame.

**Obstacles in the frame.** Listed solids (boxes, trees, OSM buildings...) give heights above the
ground they stand on: each of their points is raised by the ground below it (a box's roof
follows the slope, never lower than a flat roof ``top`` above the lowest ground under it). A DSM
or point-cloud cell becomes the prism [0, surface − the lowest ground over the cell] (the real
prism from the ground to the surface, shifted down by the ground's highest point below the cell's
roof: a superset of it in the frame; `cell_floor`).

**Clearance.** The map (x, y, z) ↦ (x, y, z + g(x, y)) is a shear; where |∇g| ≤ s it shrinks
distances by at most σ(s) = (√(s² + 4) − s) / 2 (the least singular value of [[1, 0], [s, 1]]).
So the planner keeps ``uav.clearance / σ(s_max)`` in the frame (`Ground.clearance_factor`, s_max
the steepest slope of the DTM round the area), and the Euclidean clearance over the real ground
is at least ``uav.clearance``; `check_over_ground` verifies it without the frame.

**The DTM.** A GeoTIFF (any CRS, rasterio + pyproj; band 1 heights [m], bilinear onto a local
grid over the area, home and a margin) or a LAS/LAZ point cloud: the lowest ground-class (2)
return per cell, gaps from the nearest cell, or a morphological opening of the lowest returns
when the cloud has no ground class (`eaoa.terrain.dtm`). Between cell centres the ground is
bilinear (`scipy.ndimage.map_coordinates`, order 1). The DTM's vertical datum does not matter:
heights are used relative to the ground at home, whose altitude is ``origin.alt``. Its unit
does: heights in feet are converted (``units: ft``, or the file's vertical unit,
`eaoa.terrain.units`), and a ground at home that origin.alt shows to be in feet is refused.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from scipy import ndimage

from eaoa.errors import ScenarioError
from eaoa.path import Path as PlannedPath
from eaoa.terrain.dtm import fill_nearest
from eaoa.terrain.local import LocalGrid, grown_bounds

__all__ = ["FLAT_GROUND", "FlatGround", "Ground", "check_over_ground", "follow_ground", "load_ground",
           "shear_sigma"]

log = logging.getLogger(__name__)

#: Refuse a DTM whose ground under the area spans more than this [m] (a wrong unit or datum).
_MAX_RELIEF_M = 3000.0


def shear_sigma(slope: float) -> float:
    """σ(s) = (√(s² + 4) − s) / 2: the least factor by which the ground-following shear with
    |∇g| ≤ ``slope`` [m/m] shrinks a distance (1 on flat ground)."""
    s = abs(float(slope))
    return (math.sqrt(s * s + 4.0) - s) / 2.0


@dataclass(frozen=True, eq=False)
class Ground:
    """The bare ground on a `LocalGrid` (values at cell centres, bilinear between them).

    Attributes
    ----------
    grid : the local grid (row 0 south)
    dtm : (ny, nx) ground height in the DTM's vertical datum [m]
    datum : the ground height at home in that datum [m] (`height` is relative to it)
    source : the file it came from (for messages)
    max_slope : an upper bound of |∇g| over the grid [m/m]
    unit : the file's vertical unit, converted to metres, and how it was decided
        (`eaoa.terrain.units`; for messages)
    """

    grid: LocalGrid
    dtm: np.ndarray
    datum: float
    source: str
    max_slope: float
    unit: str = "m"

    @classmethod
    def build(cls, grid: LocalGrid, dtm: np.ndarray, home_xy: tuple[float, float],
              source: str, unit: str = "m") -> Ground:
        """The ground of ``dtm`` [m] (no NaN) with its datum at ``home_xy`` [m]."""
        dtm = np.asarray(dtm, dtype=float)
        r = grid.res
        g = cls(grid, dtm, 0.0, source, _slope_bound(dtm, r))
        datum = float(g._absolute(np.array([home_xy[0]]), np.array([home_xy[1]]))[0])
        return cls(grid, dtm, datum, source, g.max_slope, unit)

    def _absolute(self, x: Any, y: Any) -> np.ndarray:
        g = self.grid
        col = (np.asarray(x, dtype=float) - g.x0) / g.res - 0.5
        row = (np.asarray(y, dtype=float) - g.y0) / g.res - 0.5
        shape = np.broadcast_shapes(col.shape, row.shape)
        col, row = np.broadcast_to(col, shape).ravel(), np.broadcast_to(row, shape).ravel()
        out = ndimage.map_coordinates(self.dtm, [row, col], order=1, mode="nearest")
        return out.reshape(shape)

    def height(self, x: Any, y: Any) -> np.ndarray:
        """Ground height at (x, y) [m] above the ground at home (bilinear; beyond the grid the
        edge cells continue flat)."""
        return self._absolute(x, y) - self.datum

    @property
    def clearance_factor(self) -> float:
        """1 / σ(max_slope): the clearance kept in the frame per metre of real clearance."""
        return 1.0 / shear_sigma(self.max_slope)

    def cell_floor(self, grid: LocalGrid) -> np.ndarray:
        """(ny, nx) of ``grid``: a lower bound of the ground [m, DTM datum] over each cell of
        ``grid`` — the least of the ground at the cell's corners, edge midpoints and centre,
        less ``max_slope`` × the farthest any point of the cell lies from those nine points."""
        xs = grid.x0 + np.arange(2 * grid.nx + 1) * (grid.res / 2)
        ys = grid.y0 + np.arange(2 * grid.ny + 1) * (grid.res / 2)
        g = self._absolute(xs[None, :], ys[:, None])  # (2ny+1, 2nx+1)
        low = ndimage.minimum_filter(g, size=3, mode="nearest")[1::2, 1::2]
        return low - self.max_slope * grid.res * math.sqrt(2.0) / 4.0

    #: False: a real ground (`FlatGround` is the flat one)
    flat = False

    def lift(self, points: Any, step: float | None = None) -> np.ndarray:
        """The polyline ``points`` (N, 3) of the frame as absolute points [m above the home's
        ground], with vertices added every ``step`` metres of horizontal travel (default: the
        grid's cell size) so that straight absolute legs follow the ground."""
        pts = np.asarray(points, dtype=float).reshape(-1, 3)
        dense = densify(pts, self.grid.res if step is None else step)
        out = dense.copy()
        out[:, 2] += self.height(dense[:, 0], dense[:, 1])
        return out

    def follow(self, points: Any, kinds: Any) -> tuple[np.ndarray, np.ndarray]:
        """`follow_ground` over this ground: the vertices (in the frame) and kinds of a path
        whose straight legs at the absolute heights follow the ground."""
        return follow_ground(points, kinds, self)

    def flown(self, path: Any) -> Any:
        """The `eaoa.path.Path` a vehicle flies for ``path`` (in the frame): its absolute points
        [m above the home's ground] along the ground (`follow`), kinds kept. Length, time and
        energy (climbs included) of a plan over real ground are those of this path."""
        if len(path) < 2:
            return path
        pts, kinds = self.follow(path.points, path.kinds)
        pts = pts.copy()
        pts[:, 2] += self.height(pts[:, 0], pts[:, 1])
        return PlannedPath(pts, kinds)


@dataclass(frozen=True)
class FlatGround:
    """The flat ground at home (SPEC §1): `Ground`'s null object, so that callers say
    ``scenario.ground.height(x, y)`` or ``scenario.ground.flown(path)`` without asking first
    whether the scenario has a ``terrain:``. Its height is 0 everywhere, a path is flown as
    planned and the frame's clearance is the real one."""

    max_slope: float = 0.0
    clearance_factor: float = 1.0
    flat = True

    def height(self, x: Any, y: Any) -> np.ndarray:
        """0 [m] at every (x, y)."""
        return np.zeros(np.broadcast_shapes(np.shape(x), np.shape(y)))

    def lift(self, points: Any, step: float | None = None) -> np.ndarray:
        """The polyline ``points`` (N, 3) itself (a copy): the frame is the absolute one."""
        return np.array(points, dtype=float).reshape(-1, 3)

    def follow(self, points: Any, kinds: Any) -> tuple[np.ndarray, np.ndarray]:
        """The path's own vertices and kinds (copies): straight legs already follow it."""
        return np.array(points, dtype=float).reshape(-1, 3), np.array(kinds)

    def flown(self, path: Any) -> Any:
        """``path`` itself: on flat ground the vehicle flies the plan as drawn."""
        return path


#: The flat ground (`Scenario.ground` without a ``terrain:``).
FLAT_GROUND = FlatGround()


def _slope_bound(dtm: np.ndarray, res: float) -> float:
    """An upper bound of |∇g| [m/m] of the bilinear surface through ``dtm`` (cells of ``res``
    metres): in the patch between four centres ∂g/∂x lies between the patch's two x-differences
    (and ∂g/∂y its two y-differences), so |∇g| ≤ hypot(larger |Δx|, larger |Δy|) / res."""
    if min(dtm.shape) < 2:
        d = np.abs(np.diff(dtm.ravel()))
        return float(d.max(initial=0.0)) / res
    dx = np.abs(np.diff(dtm, axis=1))
    dy = np.abs(np.diff(dtm, axis=0))
    px = np.maximum(dx[:-1], dx[1:])
    py = np.maximum(dy[:, :-1], dy[:, 1:])
    return float(np.max(np.hypot(px, py))) / res


def densify(points: np.ndarray, step: float, *, vertical: bool = False) -> np.ndarray:
    """``points`` (N, 3) with each leg cut into equal parts of at most ``step`` metres of
    horizontal travel (``vertical``: of 3-D length, so vertical legs are cut too; else they are
    left whole); the original vertices are kept."""
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    if len(pts) < 2:
        return pts.copy()
    d = np.diff(pts, axis=0)
    h = np.linalg.norm(d if vertical else d[:, :2], axis=1)
    n = np.maximum(np.ceil(h / float(step)).astype(np.int64), 1)
    leg = np.repeat(np.arange(len(n)), n)
    start = np.concatenate([[0], np.cumsum(n)[:-1]])
    t = (np.arange(int(n.sum())) - np.repeat(start, n)) / np.repeat(n, n)
    out = pts[leg] + t[:, None] * (pts[leg + 1] - pts[leg])
    return np.vstack([out, pts[-1:]])


def load_ground(
    path: Path,
    dst_crs: Any,
    area: Any,
    home_xy: tuple[float, float],
    *,
    margin: float = 30.0,
    resolution: float | None = None,
    crs: str | None = None,
    ground_window: float = 40.0,
    where: str = "terrain.dtm",
    units: str | None = None,
) -> Ground:
    """The ground of a DTM GeoTIFF or a LAS/LAZ cloud over the area and home (module docstring).

    ``units``: the file's vertical unit (`eaoa.terrain.units.VERTICAL_UNITS`), else what the
    file says, else metres.

    Raises `ScenarioError` (one line) for a file without CRS, one that does not cover the area
    or home, one without data over the area, or one whose relief is implausible.
    """
    from shapely.geometry import Point
    from shapely.ops import unary_union

    if not path.is_file():
        raise ScenarioError(f"{where}: {path}: no such file")
    reach = unary_union([area, Point(home_xy).buffer(1.0)])
    if path.suffix.lower() in (".las", ".laz"):
        from eaoa.terrain.lidar import load_lidar

        try:
            surface = load_lidar(
                path, dst_crs, reach.envelope, classes=list(range(256)), margin=margin,
                resolution=1.0 if resolution is None else resolution, crs=crs,
                offset=(0.0, 0.0), ground_window=ground_window, where="terrain", units=units,
            )
        except ScenarioError as e:
            raise ScenarioError(str(e).replace("terrain.file", where)) from None
        grid, dtm = surface.grid, surface.dtm
        unit = f"units: {units}" if units else "in the unit of the cloud's CRS"
    else:
        from eaoa.terrain.dsm import _area_cells, read_raster
        dtm, inside, grid, unit = read_raster(
            path, dst_crs, grown_bounds(area.bounds, home_xy), margin=margin, resolution=resolution,
            resampling="bilinear", crs=crs, where=where, area=reach, units=units,
        )
        over = _area_cells(grid, reach)
        if not np.any(np.isfinite(dtm) & over):
            raise ScenarioError(f"{where}: {path} holds no data over the area")
        gaps = inside & np.isnan(dtm) & over
        if np.any(gaps):
            log.warning("%s: %s: %d cells over the area have no data; filled from the nearest "
                        "cells with data", where, path, int(np.count_nonzero(gaps)))
        if np.any(~inside):
            log.warning("%s: %s: %d cells of the %g m margin round the area lie outside the "
                        "file; the ground there continues from the nearest cells", where, path,
                        int(np.count_nonzero(~inside)), margin)
        dtm = fill_nearest(dtm)
    relief = float(np.max(dtm) - np.min(dtm))
    if not (math.isfinite(relief) and relief <= _MAX_RELIEF_M):
        raise ScenarioError(
            f"{where}: {path}: the ground spans {relief:.0f} m over the area; not heights in "
            "metres (or no-data values stored as numbers)"
        )
    return Ground.build(grid, dtm, home_xy, path.name, unit)


def check_over_ground(
    ground: Ground,
    path_points: Any,
    *,
    h_min: float,
    h_max: float,
    cells: tuple[np.ndarray, np.ndarray] | None = None,
    clearance: float = 0.0,
    step: float = 0.1,
    tol: float = 1e-6,
) -> list[str]:
    """SPEC §8.1/8.3 in absolute 3-D over the real ground, without the ground-following frame.

    The path (N, 3, in the frame) is lifted (`Ground.lift`) and sampled every ``step`` metres;
    at every sample the height above the real ground (bilinear DTM) must lie in [h_min, h_max],
    and the Euclidean distance to every raster cell ``cells`` = (lo, hi) (K, 3) absolute boxes
    [m above the home's ground] must be ≥ ``clearance``. Returns the violations ([] = ok).
    """
    p = densify(ground.lift(path_points, step=step), step, vertical=True)
    above = p[:, 2] - ground.height(p[:, 0], p[:, 1])
    out: list[str] = []
    bad = np.flatnonzero((above < h_min - tol) | (above > h_max + tol))
    for k in bad[:3]:
        out.append(f"sample {p[k].round(3).tolist()} is {above[k]:.3f} m above the ground, "
                   f"outside [{h_min:g}, {h_max:g}]")
    if cells is not None and len(cells[0]):
        lo, hi = cells
        reach = clearance + 1.0
        for s in range(0, len(p), 256):
            q = p[s:s + 256]
            gap = np.maximum(np.maximum(lo - q.max(axis=0), q.min(axis=0) - hi), 0.0)
            near = np.sqrt((gap**2).sum(axis=1)) <= reach
            if not near.any():
                continue
            cl, ch = lo[near][None], hi[near][None]
            d = np.sqrt(((q[:, None] - np.clip(q[:, None], cl, ch)) ** 2).sum(axis=2)).min(axis=1)
            k = int(np.argmin(d))
            if d[k] < clearance - tol:
                out.append(f"sample {q[k].round(3).tolist()} is {d[k]:.3f} m from a raster cell "
                           f"(clearance {clearance:g})")
                break
    return out


#: Largest distance [m] (in the (travel, absolute height) plane) of the ground-following curve
#: from the straight leg that replaces it in an export with absolute or take-off-relative heights.
FOLLOW_TOLERANCE_M = 0.1


def follow_ground(
    points: Any, kinds: Any, ground: Ground, *, tol: float = FOLLOW_TOLERANCE_M,
    step: float | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Vertices (M, 3, in the frame) and kinds (M − 1,) of a path whose straight legs, flown at
    the absolute heights ``ground.height + z``, follow the ground within ``tol`` metres.

    Each leg is sampled every ``step`` metres of horizontal travel (default: a quarter of the
    DTM's cell size, and at most ``tol / max_slope``: between two samples h apart a ground whose
    slope lies in [−s, s] departs from their chord by at most s·h/2 = tol/2); the samples of
    all legs are simplified at once (Douglas–Peucker with ``tol / 2``, GEOS through shapely,
    vectorised over the legs) in the plane (horizontal travel stretched a thousandfold, absolute
    height), so that the distance it bounds is the vertical one. The path's own vertices are all
    kept.
    """
    import shapely

    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    kinds = np.asarray(kinds)
    if len(pts) < 2:
        return pts.copy(), kinds.copy()
    if step is None:
        step = ground.grid.res / 4
        if ground.max_slope > 0:
            step = min(step, tol / ground.max_slope)
    step = float(step)
    dense = densify(pts, step)
    d = np.diff(pts, axis=0)
    h = np.linalg.norm(d[:, :2], axis=1)
    n = np.maximum(np.ceil(h / step).astype(np.int64), 1)
    start = np.concatenate([[0], np.cumsum(n)])  # leg k: dense[start[k] : start[k + 1] + 1]
    absolute = dense[:, 2] + ground.height(dense[:, 0], dense[:, 1])
    leg = np.repeat(np.arange(len(n)), n + 1)
    idx = (np.repeat(start[:-1], n + 1) + np.arange(int((n + 1).sum()))
           - np.repeat(np.concatenate([[0], np.cumsum(n + 1)[:-1]]), n + 1))
    t = (idx - start[leg]) / n[leg]
    s = t * h[leg] * 1e3
    # one (travel, height, index) line per leg; simplify keeps a subset of its vertices
    lines = shapely.linestrings(np.column_stack([s, absolute[idx], idx.astype(float)]),
                                indices=leg)
    simple = shapely.simplify(lines, tol / 2, preserve_topology=False)
    kept = shapely.get_coordinates(simple, include_z=True)[:, 2].round().astype(np.int64)
    kept = np.unique(np.concatenate([kept, start]))
    kept_kinds = kinds[np.searchsorted(start, kept[:-1], side="right") - 1]
    return dense[kept], kept_kinds
