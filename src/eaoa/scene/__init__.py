"""Static 3-D obstacles as exact solids (SPEC §3)."""

from eaoa.scene.solids import Box, Cylinder, Mesh, Obstacle, Palm, Plate, Tree

__all__ = ["Box", "Cylinder", "Mesh", "Obstacle", "Palm", "Plate", "Tree"]
