"""Trees (a trunk cylinder under a crown spheroid) and palms (a tall trunk, a flat crown)."""

from __future__ import annotations

from dataclasses import dataclass, field

from eaoa.scene.common import check_finite, check_param
from eaoa.scene.convex_solid import ConvexSolid

__all__ = ["Palm", "Tree"]


@dataclass(frozen=True)
class Tree(ConvexSolid):
    """Trunk cylinder (trunk_radius, z in [0, crown_base]) ∪ crown ellipsoid centred at
    (x, y, (crown_base + top)/2) with semi-axes (crown_radius, crown_radius, (top - crown_base)/2).

    A zero trunk radius or crown base means no trunk; a zero crown radius or top = crown_base
    means no crown (at least one of them must exist).
    """

    x: float
    y: float
    top: float
    trunk_radius: float
    crown_radius: float
    crown_base: float
    name: str = ""
    kind: str = field(default="tree", init=False)

    def __post_init__(self) -> None:
        k = self.kind
        check_finite(k, x=self.x, y=self.y, top=self.top, trunk_radius=self.trunk_radius,
                crown_radius=self.crown_radius, crown_base=self.crown_base)
        check_param(self.trunk_radius >= 0, k, f"trunk_radius ({self.trunk_radius}) must be ≥ 0")
        check_param(self.crown_radius >= 0, k, f"crown_radius ({self.crown_radius}) must be ≥ 0")
        check_param(0 <= self.crown_base <= self.top, k,
               f"crown_base ({self.crown_base}) must lie in [0, top = {self.top}]")
        _, cy, sp = self._part_lists()
        check_param(bool(cy or sp), k, "has neither a trunk nor a crown")

    def _has_trunk(self) -> bool:
        return self.trunk_radius > 0 and self.crown_base > 0

    def _has_crown(self) -> bool:
        return self.crown_radius > 0 and self.top > self.crown_base

    def _footprint_shapes(self):
        r = max(self.trunk_radius if self._has_trunk() else 0.0,
                self.crown_radius if self._has_crown() else 0.0)
        return [], [(self.x, self.y, r)]

    def _part_lists(self):
        cyl = [(self.x, self.y, self.trunk_radius, 0.0, self.crown_base)] if self._has_trunk() else []
        half = (self.top - self.crown_base) / 2.0
        sph = ([(self.x, self.y, self.crown_base + half, self.crown_radius, half)]
               if self._has_crown() else [])
        return [], cyl, sph


@dataclass(frozen=True)
class Palm(Tree):
    """A tree with palm defaults: thin tall trunk, flat wide crown."""

    kind: str = field(default="palm", init=False)
