"""Planar unions that keep every input (shapely / GEOS).

GEOS's floating-point overlay can drop a whole polygon from a union when long, thin polygons
share nearly collinear edges (libgeos/geos#965, #1344; seen with GEOS 3.14 on the swaths of
parallel sweep lines: 10 % of a field's seen area lost). Snap-rounding overlay (``grid_size``)
is robust by construction; at `GRID` = 1e-7 m it moves no vertex by more than 0.05 µm, far below
every tolerance of the project, for a union about 1.4 × slower.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import shapely

__all__ = ["GRID", "union"]

GRID = 1e-7  #: snap-rounding grid of `union` [m]


def union(geoms: Sequence[Any] | Any, grid: float = GRID) -> Any:
    """The union of ``geoms`` (a sequence or array of shapely geometries) by snap-rounding
    overlay on a ``grid`` [m]: every input lies in the result (to ``grid``). A finer grid suits
    small coordinates (a frontal frame's metres: 1e-10 m keeps 1e-12 of their scale)."""
    return shapely.union_all(geoms, grid_size=grid)
