"""Static 3-D obstacles as exact solids (SPEC §3) and a scene index for clearance queries."""

from eaoa.scene.index import Scene
from eaoa.scene.solids import (
    Box,
    Cylinder,
    Mesh,
    MeshSupportError,
    Obstacle,
    Palm,
    Plate,
    Tree,
    circle_polygon,
    ellipse_polygon,
)

__all__ = [
    "Box",
    "Cylinder",
    "Mesh",
    "MeshSupportError",
    "Obstacle",
    "Palm",
    "Plate",
    "Scene",
    "Tree",
    "circle_polygon",
    "ellipse_polygon",
]
