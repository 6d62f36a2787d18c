"""Values passed out of phase 1: the top-view grid and the coverage path."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from eaoa.path import Path

__all__ = ["CoveragePlan", "Grid"]


@dataclass(frozen=True, eq=False)
class Grid:
    """The top-view grid tiling the area's rotated bounding rectangle (SPEC §2).

    The track direction is ``u = (cos angle, sin angle)``; the across-track axis is
    ``w = (-sin angle, cos angle)`` (to the left of u). Cell (row, col) has its centre at
    ``origin + (col + 1/2)·cell_width·w + (row + 1/2)·cell_length·u``. Columns are sweep lines;
    rows run along the track.

    Attributes
    ----------
    origin : (2,) corner of the rotated bounding rectangle [m]
    angle_deg : track direction, counter-clockwise from east [deg]
    cell_width : across track [m];  cell_length : along track [m]
    coverage : (n_rows, n_cols) fraction of each cell inside (area − no-fly zones)
    kept : (n_rows, n_cols) bool, coverage >= min_coverage
    """

    origin: np.ndarray
    angle_deg: float
    cell_width: float
    cell_length: float
    coverage: np.ndarray
    kept: np.ndarray

    @property
    def n_rows(self) -> int:
        return int(self.coverage.shape[0])

    @property
    def n_cols(self) -> int:
        return int(self.coverage.shape[1])

    @property
    def u(self) -> np.ndarray:
        """Unit track direction (along the columns)."""
        a = np.radians(self.angle_deg)
        return np.array([np.cos(a), np.sin(a)])

    @property
    def w(self) -> np.ndarray:
        """Unit across-track direction (column index grows along it)."""
        a = np.radians(self.angle_deg)
        return np.array([-np.sin(a), np.cos(a)])

    def centres(self, rows=None, cols=None) -> np.ndarray:
        """Cell centres [m]; all cells as (n_rows, n_cols, 2), or the given index arrays (K, 2)."""
        if rows is None:
            rows, cols = np.meshgrid(np.arange(self.n_rows), np.arange(self.n_cols), indexing="ij")
        rows = np.asarray(rows, dtype=float)
        cols = np.asarray(cols, dtype=float)
        return (
            np.asarray(self.origin, dtype=float)
            + ((cols + 0.5) * self.cell_width)[..., None] * self.w
            + ((rows + 0.5) * self.cell_length)[..., None] * self.u
        )

    def cell_corners(self, row: int, col: int) -> np.ndarray:
        """The four corners (4, 2) of cell (row, col), counter-clockwise. [m]"""
        o = np.asarray(self.origin, dtype=float)
        lo = o + col * self.cell_width * self.w + row * self.cell_length * self.u
        du, dw = self.cell_length * self.u, self.cell_width * self.w
        return np.array([lo, lo + du, lo + du + dw, lo + dw])


@dataclass(frozen=True, eq=False)
class CoveragePlan:
    """Phase 1's result: the coverage path and the order in which it visits the kept cells.

    Attributes
    ----------
    grid : the top-view grid
    path : the boustrophedon path at the nominal altitude; its vertices include every visited
        cell centre, in visit order, plus any waypoints routing transitions round no-fly zones
    cells : (K, 2) int, (row, col) of the visited cells in visit order
    cell_vertex : (K,) int, index in ``path.points`` of each visited cell's centre
    line : (K,) int, sweep-line number of each visit (0, 1, ...; one per column pass)
    start_corner : e.g. "sw" — the chosen start corner;  first_direction : +1 along u, -1 against
    """

    grid: Grid
    path: Path
    cells: np.ndarray
    cell_vertex: np.ndarray
    line: np.ndarray
    start_corner: str = ""
    first_direction: int = 1
