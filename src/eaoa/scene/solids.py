"""Obstacle solids (SPEC §3). Every obstacle is an exact solid in the local frame [m].

Constructors (fields) are the contract with the scenario loader; the geometry methods are the
contract with phase 2 and the invariant checkers (`eaoa.scene.common.Obstacle`, which the raster
blocks of `eaoa.scene.raster` and a user's own solids fulfil too):

- ``bounds() -> (xmin, ymin, zmin, xmax, ymax, zmax)``
- ``footprint(inflate=0.0) -> shapely Polygon`` (top view, optionally buffered) [m]
- ``distance(points (N, 3)) -> (N,)`` Euclidean distance to the solid, 0 inside [m]
- ``contains(points (N, 3)) -> (N,) bool``
- ``segment_distance(p0 (N, 3), p1 (N, 3)) -> (N,)`` least distance along each segment [m]
- ``silhouette(direction_xy, origin_xy, inflate=0.0, span=None) -> shapely Polygon`` in the
  (s, z) plane: the solid projected along the horizontal unit ``direction_xy`` onto the plane
  through ``origin_xy`` perpendicular to it; s = signed lateral offset to the right of the
  direction of travel [m], z = height [m]
- ``along_extent(direction_xy, origin_xy) -> (t_min, t_max)`` the solid's extent along the
  direction, measured from ``origin_xy`` [m]

Conventions: x east, y north, z up [m]; yaw [deg] counter-clockwise from east. For a direction
d = (d_x, d_y) the along-track coordinate is t = (p − o)·d and the lateral one is s = (p − o)·r
with r = (d_y, −d_x) (to the right of the direction of travel).

The analytic solids (box, cylinder, tree, palm, plate) are unions of convex parts
(:mod:`eaoa.scene.convex`): a box with a non-convex footprint is split into triangular prisms by a
constrained Delaunay triangulation, a tree is a trunk cylinder and a crown spheroid, a plate is an
oriented thin box and post cylinders. Distances are exact (closed forms; Eberly's bisection for the
spheroid), segment distances are exact to ~1e-7 m (golden section on a convex function per part),
silhouettes are exact up to the polygonisation of round outlines (circumscribed polygons, so the
polygon always contains the true outline; area error < 0.1 %).

Round outlines in footprints are circumscribed 64-gons (conservative: they contain the true disk);
buffers of polygons use 16 segments per quarter circle.

One module per family — `eaoa.scene.box` (Box, Cylinder), `eaoa.scene.tree` (Tree, Palm),
`eaoa.scene.plate` (Plate), `eaoa.scene.mesh` (Mesh) — over the shared convex-union geometry
(`eaoa.scene.convex_solid`) and the protocol and helpers (`eaoa.scene.common`); this module
gathers them.
"""

from eaoa.scene.box import Box, Cylinder
from eaoa.scene.common import (
    BandFootprint,
    BatchedSolid,
    ConvexUnion,
    Obstacle,
    SilhouettePieces,
    as_points,
    circle_polygon,
    ellipse_polygon,
    track_frame,
)
from eaoa.scene.mesh import Mesh, MeshSupportError
from eaoa.scene.plate import Plate
from eaoa.scene.tree import Palm, Tree

__all__ = [
    "BandFootprint",
    "BatchedSolid",
    "Box",
    "ConvexUnion",
    "Cylinder",
    "Mesh",
    "MeshSupportError",
    "Obstacle",
    "Palm",
    "Plate",
    "SilhouettePieces",
    "Tree",
    "as_points",
    "circle_polygon",
    "ellipse_polygon",
    "track_frame",
]
