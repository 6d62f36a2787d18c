"""Planar unions that keep every input (shapely / GEOS).

GEOS's floating-point overlay can drop a whole polygon from a union when long, thin polygons
share nearly collinear edges (libgeos/geos#965, #1344; seen with GEOS 3.14 on the swaths of
parallel sweep lines: 10 % of a field's seen area lost). `union` takes the fast floating union,
checks that every input vertex lies on it (to `CHECK_TOL`), and only when one does not redoes it
by snap-rounding overlay (``grid_size``), which is robust by construction and moves no vertex by
more than half its grid — far below every tolerance of the project.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import shapely

__all__ = ["CHECK_TOL", "GRID", "union"]

GRID = 1e-7  #: snap-rounding grid of `union`'s robust pass [m]
CHECK_TOL = 1e-6  #: how far an input vertex may lie from the fast union [m]


def union(geoms: Sequence[Any] | Any, grid: float = GRID) -> Any:
    """The union of ``geoms`` (a sequence or array of shapely geometries) with every input in
    it: the floating union when it holds every input vertex, else the snap-rounded union on a
    ``grid`` [m] (a finer grid suits small coordinates: a frontal frame's metres)."""
    arr = np.asarray(geoms, dtype=object).ravel()
    fast = shapely.union_all(arr)
    if len(arr) < 2 or _holds(fast, arr):
        return fast
    return shapely.union_all(arr, grid_size=grid)


def _holds(u: Any, geoms: np.ndarray) -> bool:
    """Every vertex of ``geoms`` within `CHECK_TOL` of ``u`` (a dropped or cut input fails)."""
    pts = shapely.points(shapely.get_coordinates(geoms))
    shapely.prepare(u)
    return bool(np.all(shapely.dwithin(u, pts, CHECK_TOL)))
