"""Boxes (vertical prisms over a footprint polygon: buildings) and cylinders (poles, trunks)."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import shapely
from shapely.geometry import Polygon
from shapely.geometry.polygon import orient

from eaoa.scene.common import check_finite, check_param
from eaoa.scene.convex_solid import ConvexSolid

__all__ = ["Box", "Cylinder"]


@dataclass(frozen=True)
class Box(ConvexSolid):
    """Vertical prism: footprint polygon (counter-clockwise or not), z in [base, top]. Buildings.

    A convex footprint is one convex prism; a non-convex one is split into triangular prisms by a
    constrained Delaunay triangulation (``shapely.constrained_delaunay_triangles``).
    """

    footprint_xy: tuple[tuple[float, float], ...]
    base: float
    top: float
    name: str = ""
    kind: str = field(default="box", init=False)

    def __post_init__(self) -> None:
        check_finite("box", base=self.base, top=self.top)
        check_param(self.top > self.base, "box", f"top ({self.top}) must be above base ({self.base})")
        xy = np.asarray(self.footprint_xy, dtype=float)
        check_param(xy.ndim == 2 and xy.shape[1] == 2 and len(xy) >= 3, "box",
               "footprint needs at least 3 [x, y] vertices")
        check_param(bool(np.all(np.isfinite(xy))), "box", "footprint vertices must be finite")
        poly = Polygon(xy)
        check_param(poly.is_valid and poly.area > 0, "box",
               f"footprint is not a simple polygon of positive area ({shapely.is_valid_reason(poly)})")

    @cached_property
    def _polygon(self) -> Polygon:
        return orient(Polygon(self.footprint_xy), sign=1.0)

    def _footprint_shapes(self):
        return [self._polygon], []

    def _part_lists(self):
        poly = self._polygon
        hull = poly.convex_hull
        if hull.area - poly.area <= 1e-12 * max(hull.area, 1.0):
            pieces = [poly]
        else:
            pieces = [orient(t, sign=1.0) for t in shapely.constrained_delaunay_triangles(poly).geoms]
        prisms = [(np.asarray(p.exterior.coords)[:-1], self.base, self.top) for p in pieces]
        return prisms, [], []


@dataclass(frozen=True)
class Cylinder(ConvexSolid):
    """Vertical cylinder: centre (x, y), radius, z in [base, top]. Poles, trunks."""

    x: float
    y: float
    radius: float
    base: float
    top: float
    name: str = ""
    kind: str = field(default="cylinder", init=False)

    def __post_init__(self) -> None:
        check_finite("cylinder", x=self.x, y=self.y, radius=self.radius, base=self.base, top=self.top)
        check_param(self.radius > 0, "cylinder", f"radius ({self.radius}) must be positive")
        check_param(self.top > self.base, "cylinder",
               f"top ({self.top}) must be above base ({self.base})")

    def _footprint_shapes(self):
        return [], [(self.x, self.y, self.radius)]

    def _part_lists(self):
        return [], [(self.x, self.y, self.radius, self.base, self.top)], []
