"""Obstacle solids (SPEC §3). Every obstacle is an exact solid in the local frame [m].

Constructors (fields) are the contract with the scenario loader; the geometry methods are the
contract with phase 2 and the invariant checkers:

- ``bounds() -> (xmin, ymin, zmin, xmax, ymax, zmax)``
- ``footprint(inflate=0.0) -> shapely Polygon`` (top view, optionally buffered) [m]
- ``distance(points (N, 3)) -> (N,)`` Euclidean distance to the solid, 0 inside [m]
- ``contains(points (N, 3)) -> (N,) bool``
- ``segment_distance(p0 (N, 3), p1 (N, 3)) -> (N,)`` least distance along each segment [m]
- ``silhouette(direction_xy, origin_xy, inflate=0.0) -> shapely Polygon`` in the (s, z) plane:
  the solid projected along the horizontal unit ``direction_xy`` onto the plane through
  ``origin_xy`` perpendicular to it; s = signed lateral offset to the right of the direction of
  travel [m], z = height [m]
- ``along_extent(direction_xy, origin_xy) -> (t_min, t_max)`` the solid's extent along the
  direction, measured from ``origin_xy`` [m]
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

__all__ = ["Box", "Cylinder", "Mesh", "Obstacle", "Palm", "Plate", "Tree"]


@runtime_checkable
class Obstacle(Protocol):
    """What every obstacle solid offers (see the module docstring)."""

    kind: str
    name: str


@dataclass(frozen=True)
class Box:
    """Vertical prism: footprint polygon (counter-clockwise or not), z in [base, top]. Buildings."""

    footprint_xy: tuple[tuple[float, float], ...]
    base: float
    top: float
    name: str = ""
    kind: str = field(default="box", init=False)


@dataclass(frozen=True)
class Cylinder:
    """Vertical cylinder: centre (x, y), radius, z in [base, top]. Poles, trunks."""

    x: float
    y: float
    radius: float
    base: float
    top: float
    name: str = ""
    kind: str = field(default="cylinder", init=False)


@dataclass(frozen=True)
class Tree:
    """Trunk cylinder (trunk_radius, z in [0, crown_base]) ∪ crown ellipsoid centred at
    (x, y, (crown_base + top)/2) with semi-axes (crown_radius, crown_radius, (top - crown_base)/2)."""

    x: float
    y: float
    top: float
    trunk_radius: float
    crown_radius: float
    crown_base: float
    name: str = ""
    kind: str = field(default="tree", init=False)


@dataclass(frozen=True)
class Palm(Tree):
    """A tree with palm defaults: thin tall trunk, flat wide crown."""

    kind: str = field(default="palm", init=False)


@dataclass(frozen=True)
class Plate:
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


@dataclass(frozen=True)
class Mesh:
    """A triangle mesh file (STL/OBJ/PLY), optional extra (needs trimesh)."""

    file: str
    x: float = 0.0
    y: float = 0.0
    z: float = 0.0
    scale: float = 1.0
    yaw: float = 0.0
    name: str = ""
    kind: str = field(default="mesh", init=False)
