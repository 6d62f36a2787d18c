"""The fence of the coverage path (SPEC §14: the coverage path never leaves the area, plus half
a cell, except on transit legs).

"Half a cell" is half the cell's diagonal, h = ½·√(W² + L²) [m]: the radius of the circular
camera footprint the cell is inscribed in (SPEC §2), and the farthest a kept cell's centre can
lie from the area (the cell overlaps the area). Beyond area ⊕ h the camera sees nothing of the
area. The fence is orientation-free, so one fence serves every sweep angle of ``auto``.

Two polygons:

- `fence_polygon` — what the checker (`eaoa.check`) holds every coverage segment to: the area
  grown by h (and a tolerance), drawn finely (the circle arcs as 128-gons, inside the true
  offset, so the test is never looser than h·(1 + 1e-3) + tol);
- `keep_in` — what the planners route inside (phase 1's transitions, the 2-D routes, the
  detours, the grid methods' moves): the area grown by h − `FENCE_MARGIN`, with coarse arcs
  (inscribed, so inside the checker's fence): its outside is treated as a no-fly region.
"""

from __future__ import annotations

import math

import shapely
from shapely.geometry import Polygon

__all__ = ["FENCE_MARGIN", "fence_half_width", "fence_polygon", "keep_in"]

#: How far inside the checker's fence the planners stay. [m]
FENCE_MARGIN = 0.05


def fence_half_width(cell_width: float, cell_length: float) -> float:
    """Half a cell, h = ½·√(W² + L²): half the cell's diagonal (module doc). [m]"""
    return 0.5 * math.hypot(float(cell_width), float(cell_length))


def fence_polygon(area: Polygon, half: float, tol: float = 1e-6) -> Polygon:
    """area ⊕ disc(h·(1 + 1e-3) + tol), for the checker; its arcs (32 segments a quarter)
    deviate inwards by at most h·(1 − cos(π/128)) < h·1e-3, so it contains area ⊕ disc(h + tol)
    short of nothing the planners fly. [m]"""
    return shapely.buffer(area, half * (1.0 + 1e-3) + tol, quad_segs=32)


def keep_in(area: Polygon, half: float, margin: float = FENCE_MARGIN) -> Polygon:
    """The region the planners keep the coverage path in: area ⊕ disc(h − margin), its arcs
    coarse (4 segments a quarter, inscribed) so a visibility graph over it stays small. [m]"""
    return shapely.buffer(area, max(half - margin, 0.0), quad_segs=4)
