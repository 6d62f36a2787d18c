"""Plates: signboards, walls and fences — an oriented thin board, optionally on posts."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from shapely.geometry import Polygon

from eaoa.scene.common import check_finite, check_param
from eaoa.scene.convex_solid import ConvexSolid

__all__ = ["Plate"]


@dataclass(frozen=True)
class Plate(ConvexSolid):
    """Signboard: thin box (centre, width, thickness, yaw, z in [bottom, top]) ∪ optional posts
    (vertical cylinders of ``post_radius`` from the ground to ``bottom`` at the given lateral
    offsets along the board's width, measured from its centre)."""

    x: float
    y: float
    width: float
    thickness: float
    yaw: float  # [deg], counter-clockwise from east, of the board's width axis
    bottom: float
    top: float
    posts: tuple[float, ...] = ()
    post_radius: float = 0.05
    name: str = ""
    kind: str = field(default="plate", init=False)

    def __post_init__(self) -> None:
        check_finite("plate", x=self.x, y=self.y, width=self.width, thickness=self.thickness,
                yaw=self.yaw, bottom=self.bottom, top=self.top, post_radius=self.post_radius)
        check_param(self.width > 0, "plate", f"width ({self.width}) must be positive")
        check_param(self.thickness > 0, "plate", f"thickness ({self.thickness}) must be positive")
        check_param(self.top > self.bottom, "plate",
               f"top ({self.top}) must be above bottom ({self.bottom})")
        if self.posts:
            check_param(self.post_radius > 0, "plate",
                   f"post_radius ({self.post_radius}) must be positive")

    def _axes(self) -> tuple[np.ndarray, np.ndarray]:
        a = math.radians(self.yaw)
        return np.array([math.cos(a), math.sin(a)]), np.array([-math.sin(a), math.cos(a)])

    def _board_xy(self) -> np.ndarray:
        u, n = self._axes()
        c = np.array([self.x, self.y])
        hw, ht = self.width / 2.0, self.thickness / 2.0
        return np.array([c - hw * u - ht * n, c + hw * u - ht * n, c + hw * u + ht * n,
                         c - hw * u + ht * n])

    def _post_xy(self) -> list[tuple[float, float]]:
        if self.bottom <= 0:
            return []
        u, _ = self._axes()
        return [(self.x + off * u[0], self.y + off * u[1]) for off in self.posts]

    def _footprint_shapes(self):
        return [Polygon(self._board_xy())], [(px, py, self.post_radius) for px, py in self._post_xy()]

    def _part_lists(self):
        posts = [(px, py, self.post_radius, 0.0, self.bottom) for px, py in self._post_xy()]
        return [(self._board_xy(), self.bottom, self.top)], posts, []
