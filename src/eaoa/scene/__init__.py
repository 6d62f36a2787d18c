"""Static 3-D obstacles as exact solids (SPEC §3) and a scene index for clearance queries."""

from eaoa.scene.index import Scene
from eaoa.scene.solids import (
    BandFootprint,
    BatchedSolid,
    Box,
    ConvexUnion,
    Cylinder,
    Mesh,
    MeshSupportError,
    Obstacle,
    Palm,
    Plate,
    SilhouettePieces,
    Tree,
    circle_polygon,
    ellipse_polygon,
)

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
    "Scene",
    "SilhouettePieces",
    "Tree",
    "circle_polygon",
    "ellipse_polygon",
]
