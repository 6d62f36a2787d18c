"""Planar unions that keep every input (shapely / GEOS).

GEOS's floating-point overlay can drop a polygon, or part of one, from a union when long, thin
polygons share nearly collinear edges (libgeos/geos#965, #1344; seen with GEOS 3.14 on the
swaths of parallel sweep lines: up to 10 % of a field's seen area lost, with every input vertex
still on the result). `union` therefore always takes the snap-rounding overlay (``grid_size``),
robust by construction, which moves no vertex by more than half its grid — far below every
tolerance of the project — for a union about 1.5 × slower. `checked_union` is for a handful of
small polygons on a hot path (a frontal frame's silhouettes): the floating union, redone by snap
rounding when an input vertex is off it (the dropped-polygon failure; a partial loss can pass).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import shapely

__all__ = ["CHECK_TOL", "GRID", "checked_union", "union", "union_all"]

GRID = 1e-7  #: snap-rounding grid of `union` [m]
CHECK_TOL = 1e-6  #: how far an input vertex may lie from `checked_union`'s fast union [m]


def union(geoms: Sequence[Any] | Any, grid: float = GRID) -> Any:
    """The union of ``geoms`` (a sequence or array of shapely geometries) by snap-rounding
    overlay on a ``grid`` [m]: every input lies in the result (to ``grid``)."""
    return shapely.union_all(np.asarray(geoms, dtype=object).ravel(), grid_size=grid)


def union_all(geoms: Sequence[Any] | Any) -> Any:
    """``shapely.union_all(geoms)`` (the floating union), without the call for a lone polygon:
    GEOS's unary union of one polygon is a copy of it (a lone solid's view, footprint …)."""
    arr = np.asarray(geoms, dtype=object).ravel()
    if len(arr) == 1 and arr[0].geom_type == "Polygon":
        return arr[0]
    return shapely.union_all(arr)


def checked_union(geoms: Sequence[Any] | Any, grid: float = GRID) -> Any:
    """The floating union of a few small ``geoms`` when it holds every input vertex, else
    `union` on a ``grid`` [m] (a finer grid suits small coordinates: a frame's metres)."""
    arr = np.asarray(geoms, dtype=object).ravel()
    fast = union_all(arr)
    if len(arr) < 2 or _holds(fast, arr):
        return fast
    return union(arr, grid)


def _holds(u: Any, geoms: np.ndarray) -> bool:
    """Every vertex of ``geoms`` within `CHECK_TOL` of ``u`` (a dropped input fails)."""
    xy = shapely.get_coordinates(geoms)
    shapely.prepare(u)
    on = shapely.intersects_xy(u, xy[:, 0], xy[:, 1])  # the usual case: every vertex kept as is
    if on.all():
        return True
    return bool(np.all(shapely.dwithin(u, shapely.points(xy[~on]), CHECK_TOL)))
