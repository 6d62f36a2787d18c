"""Phase 1, the top-view grid (SPEC §2; the paper's §3.2 and its ref. [14]).

- `cell_size` — the rectangle inscribed in the circular camera footprint;
- `sweep_angle_longest_side` — the track direction parallel to the area's longest side;
- `build_grid` — the cells tiling the area's bounding rectangle in the track frame, with the
  fraction of each cell inside (area − no-fly zones), computed for all cells at once.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import shapely
from shapely.geometry import Polygon

from eaoa.errors import ScenarioError
from eaoa.topview.types import Grid

__all__ = ["build_grid", "cell_polygons", "cell_size", "free_region", "sweep_angle_longest_side"]


def cell_size(altitude: float, footprint_fov_deg: float, aspect: float) -> tuple[float, float]:
    """Cell inscribed in the circular camera footprint (SPEC §2).

    r = H·tan(fov/2); for k = width/length the inscribed rectangle is 2r·k/√(1 + k²) wide
    (across track) and 2r/√(1 + k²) long (along track): its diagonal is the footprint diameter.

    Parameters
    ----------
    altitude : H, flight height [m], > 0
    footprint_fov_deg : downward camera field of view [deg], in (0, 180)
    aspect : k = width / length, > 0

    Returns
    -------
    (width, length) : across and along track [m]
    """
    if not (math.isfinite(altitude) and altitude > 0):
        raise ScenarioError(f"uav.altitude: must be > 0 m, got {altitude!r}")
    if not (math.isfinite(footprint_fov_deg) and 0 < footprint_fov_deg < 180):
        raise ScenarioError(
            f"camera.footprint_fov: must be in (0, 180) deg, got {footprint_fov_deg!r}"
        )
    if not (math.isfinite(aspect) and aspect > 0):
        raise ScenarioError(f"camera.aspect: must be > 0, got {aspect!r}")
    r = altitude * math.tan(math.radians(footprint_fov_deg) / 2)
    d = math.sqrt(1 + aspect * aspect)
    return 2 * r * aspect / d, 2 * r / d


def sweep_angle_longest_side(polygon: Polygon) -> float:
    """Direction of the longer side of the polygon's minimum rotated rectangle (SPEC §2). [deg]

    Counter-clockwise from east, normalised to [0, 180). A square (two equal sides) gives the
    smaller of the two angles.
    """
    if polygon is None or polygon.is_empty or polygon.area <= 0:
        raise ScenarioError("area: must be a polygon of positive area")
    rect = shapely.oriented_envelope(polygon)
    c = np.asarray(rect.exterior.coords)[:3]
    sides = np.diff(c, axis=0)  # two adjacent sides
    lengths = np.hypot(sides[:, 0], sides[:, 1])
    angles = np.round(np.degrees(np.arctan2(sides[:, 1], sides[:, 0])) % 180.0, 9) % 180.0
    if abs(lengths[0] - lengths[1]) <= 1e-9 * max(lengths.max(), 1.0):
        return float(min(angles))
    return float(angles[int(np.argmax(lengths))])


def free_region(area: Polygon, no_fly_zones: Sequence[Polygon] = ()):
    """area − ∪ no-fly zones (shapely geometry) [m]."""
    if no_fly_zones:
        return shapely.difference(area, shapely.union_all(list(no_fly_zones)))
    return area


def cell_polygons(grid: Grid, rows=None, cols=None) -> np.ndarray:
    """Cell rectangles as a shapely array: all cells (n_rows, n_cols) or the given indices (K,)."""
    if rows is None:
        rows, cols = np.meshgrid(np.arange(grid.n_rows), np.arange(grid.n_cols), indexing="ij")
    rows = np.asarray(rows, dtype=float)
    cols = np.asarray(cols, dtype=float)
    lo = (np.asarray(grid.origin, dtype=float)
          + (cols * grid.cell_width)[..., None] * grid.w
          + (rows * grid.cell_length)[..., None] * grid.u)
    du, dw = grid.cell_length * grid.u, grid.cell_width * grid.w
    ring = np.stack([lo, lo + du, lo + du + dw, lo + dw], axis=-2)
    return shapely.polygons(ring)


def _snap(lo: float, centre: float, step: float) -> float:
    """The largest start ≤ ``lo`` of cells of size ``step`` with a cell centred on ``centre``."""
    edge = centre - 0.5 * step
    return edge - step * math.ceil((edge - lo) / step - 1e-9)


def build_grid(
    area: Polygon,
    no_fly_zones: Sequence[Polygon] = (),
    cell_width: float = 1.0,
    cell_length: float = 1.0,
    angle_deg: float = 0.0,
    min_coverage: float = 0.1,
    anchor: tuple[float, float] | None = None,
) -> Grid:
    """The top-view grid tiling the area's bounding rectangle in the track frame (SPEC §2).

    The bounding rectangle is taken in the frame of the track u = (cos a, sin a) and the
    across-track axis w = (−sin a, cos a); the grid is anchored at its (min u, min w) corner and
    has ⌈extent/cell − 1e-9⌉ cells along each axis (the tolerance keeps an exact tiling, e.g.
    115 m / 11.5 m, from getting a spurious extra row). Every cell's coverage,
    area(cell ∩ (area − no-fly zones)) / area(cell), is computed for all cells at once; a cell
    is kept when coverage ≥ `min_coverage` and coverage > 0.

    Parameters
    ----------
    area : area of interest (may be concave, may have holes) [m]
    no_fly_zones : polygons never to be entered [m]
    cell_width, cell_length : across / along track [m], > 0
    angle_deg : track direction, counter-clockwise from east [deg]
    min_coverage : least coverage to keep a cell, in [0, 1]
    anchor : a point that must be a cell centre [m] (e.g. another planner's grid): the grid is
        shifted back from the bounding rectangle's corner by less than a cell to put one there
    """
    if area is None or area.is_empty or area.area <= 0:
        raise ScenarioError("area: must be a polygon of positive area")
    if not area.is_valid:
        raise ScenarioError(f"area: invalid polygon ({shapely.is_valid_reason(area)})")
    for name, v in (("grid.cell_width", cell_width), ("grid.cell_length", cell_length)):
        if not (math.isfinite(v) and v > 0):
            raise ScenarioError(f"{name}: must be > 0 m, got {v!r}")
    if not (math.isfinite(angle_deg)):
        raise ScenarioError(f"grid.sweep_angle: must be a finite angle, got {angle_deg!r}")
    if not (0 <= min_coverage <= 1):
        raise ScenarioError(f"grid.min_coverage: must be in [0, 1], got {min_coverage!r}")
    a = math.radians(angle_deg)
    u = np.array([math.cos(a), math.sin(a)])
    w = np.array([-math.sin(a), math.cos(a)])
    xy = shapely.get_coordinates(area.exterior)
    pu, pw = xy @ u, xy @ w
    umin, wmin = float(pu.min()), float(pw.min())
    if anchor is not None:
        umin = _snap(umin, float(np.dot(anchor, u)), cell_length)
        wmin = _snap(wmin, float(np.dot(anchor, w)), cell_width)
    n_rows = max(1, math.ceil((pu.max() - umin) / cell_length - 1e-9))
    n_cols = max(1, math.ceil((pw.max() - wmin) / cell_width - 1e-9))
    origin = umin * u + wmin * w

    free = free_region(area, no_fly_zones)
    probe = Grid(origin, float(angle_deg), float(cell_width), float(cell_length),
                 np.zeros((n_rows, n_cols)), np.zeros((n_rows, n_cols), dtype=bool))
    cells = cell_polygons(probe).ravel()
    shapely.prepare(free)
    inside = shapely.contains_properly(free, cells)
    cov = np.ones(len(cells))
    partial = ~inside
    if partial.any():
        inter = shapely.intersection(cells[partial], free)
        cov[partial] = shapely.area(inter) / (cell_width * cell_length)
    cov = np.clip(cov, 0.0, 1.0).reshape(n_rows, n_cols)
    kept = (cov >= min_coverage) & (cov > 0)
    cov.flags.writeable = False
    kept.flags.writeable = False
    origin.flags.writeable = False
    return Grid(origin, float(angle_deg), float(cell_width), float(cell_length), cov, kept)
