"""Independent oracles for the obstacle solids: dense surface samples and inside tests written
from the SPEC §3 definitions (not from the library's convex parts)."""

from __future__ import annotations

import itertools
import math

import numpy as np
import shapely
from scipy.spatial import cKDTree
from shapely.geometry import Polygon

from eaoa.scene import Box, Cylinder, Plate, Tree


def _grid_in_polygon(poly: Polygon, h: float) -> np.ndarray:
    x0, y0, x1, y1 = poly.bounds
    xs = np.arange(x0, x1 + h, h)
    ys = np.arange(y0, y1 + h, h)
    gx, gy = np.meshgrid(xs, ys)
    gx, gy = gx.ravel(), gy.ravel()
    ok = shapely.contains_xy(poly, gx, gy)
    return np.column_stack([gx[ok], gy[ok]])


def _ring_points(coords: np.ndarray, h: float) -> np.ndarray:
    out = []
    for a, b in itertools.pairwise(coords):
        n = max(2, math.ceil(np.hypot(*(b - a)) / h) + 1)
        t = np.linspace(0.0, 1.0, n)[:, None]
        out.append(a + t * (b - a))
    return np.vstack(out)


def _prism_surface(poly: Polygon, z0: float, z1: float, h: float) -> np.ndarray:
    ring = _ring_points(np.asarray(poly.exterior.coords), h)
    zs = np.linspace(z0, z1, max(2, math.ceil((z1 - z0) / h) + 1))
    walls = np.column_stack([np.repeat(ring, len(zs), axis=0), np.tile(zs, len(ring))])
    face = _grid_in_polygon(poly, h)
    caps = [np.column_stack([face, np.full(len(face), z)]) for z in (z0, z1)]
    return np.vstack([walls, *caps])


def _cylinder_surface(x, y, r, z0, z1, h) -> np.ndarray:
    n = max(16, math.ceil(2 * math.pi * r / h))
    th = np.linspace(0, 2 * math.pi, n, endpoint=False)
    zs = np.linspace(z0, z1, max(2, math.ceil((z1 - z0) / h) + 1))
    ring = np.column_stack([x + r * np.cos(th), y + r * np.sin(th)])
    walls = np.column_stack([np.repeat(ring, len(zs), axis=0), np.tile(zs, len(ring))])
    disk = _grid_in_polygon(shapely.Point(x, y).buffer(r, quad_segs=64), h)
    caps = [np.column_stack([disk, np.full(len(disk), z)]) for z in (z0, z1)]
    return np.vstack([walls, *caps])


def _spheroid_surface(x, y, zc, a, c, h) -> np.ndarray:
    nphi = max(16, math.ceil(math.pi * max(a, c) / h))
    phi = np.linspace(0, math.pi, nphi)
    pts = []
    for p in phi:
        rr = a * math.sin(p)
        n = max(1, math.ceil(2 * math.pi * rr / h))
        th = np.linspace(0, 2 * math.pi, n, endpoint=False)
        pts.append(np.column_stack([x + rr * np.cos(th), y + rr * np.sin(th),
                                    np.full(n, zc + c * math.cos(p))]))
    return np.vstack(pts)


def _plate_polys(o: Plate):
    a = math.radians(o.yaw)
    u = np.array([math.cos(a), math.sin(a)])
    n = np.array([-math.sin(a), math.cos(a)])
    c = np.array([o.x, o.y])
    hw, ht = o.width / 2, o.thickness / 2
    board = Polygon([c - hw * u - ht * n, c + hw * u - ht * n, c + hw * u + ht * n,
                     c - hw * u + ht * n])
    posts = [(o.x + off * u[0], o.y + off * u[1]) for off in o.posts] if o.bottom > 0 else []
    return board, posts


def surface_samples(o, h: float) -> np.ndarray:
    """Points on the surface of solid ``o``, no two neighbours more than ~h apart [m]."""
    if isinstance(o, Box):
        return _prism_surface(Polygon(o.footprint_xy), o.base, o.top, h)
    if isinstance(o, Cylinder):
        return _cylinder_surface(o.x, o.y, o.radius, o.base, o.top, h)
    if isinstance(o, Tree):
        half = (o.top - o.crown_base) / 2
        parts = [_spheroid_surface(o.x, o.y, o.crown_base + half, o.crown_radius, half, h)]
        if o.trunk_radius > 0 and o.crown_base > 0:
            parts.append(_cylinder_surface(o.x, o.y, o.trunk_radius, 0.0, o.crown_base, h))
        return np.vstack(parts)
    if isinstance(o, Plate):
        board, posts = _plate_polys(o)
        parts = [_prism_surface(board, o.bottom, o.top, h)]
        parts += [_cylinder_surface(px, py, o.post_radius, 0.0, o.bottom, h) for px, py in posts]
        return np.vstack(parts)
    raise TypeError(type(o))


def inside(o, p: np.ndarray) -> np.ndarray:
    """Closed-solid membership of points (N, 3), from the definitions."""
    x, y, z = p[:, 0], p[:, 1], p[:, 2]
    if isinstance(o, Box):
        return shapely.intersects_xy(Polygon(o.footprint_xy), x, y) & (z >= o.base) & (z <= o.top)
    if isinstance(o, Cylinder):
        return (np.hypot(x - o.x, y - o.y) <= o.radius) & (z >= o.base) & (z <= o.top)
    if isinstance(o, Tree):
        half = (o.top - o.crown_base) / 2
        zc = o.crown_base + half
        crown = ((x - o.x) ** 2 + (y - o.y) ** 2) / o.crown_radius**2 + ((z - zc) / half) ** 2 <= 1
        trunk = (np.hypot(x - o.x, y - o.y) <= o.trunk_radius) & (z >= 0) & (z <= o.crown_base)
        return crown | trunk
    if isinstance(o, Plate):
        board, posts = _plate_polys(o)
        res = shapely.intersects_xy(board, x, y) & (z >= o.bottom) & (z <= o.top)
        for px, py in posts:
            res |= (np.hypot(x - px, y - py) <= o.post_radius) & (z >= 0) & (z <= o.bottom)
        return res
    raise TypeError(type(o))


class Oracle:
    """Distance oracle of one solid from dense surface samples.

    ``point(p)`` ≥ the true distance (the samples are on the solid) and ≤ it + ``slack``.
    """

    def __init__(self, o, h: float) -> None:
        self.solid = o
        self.samples = surface_samples(o, h)
        self.tree = cKDTree(self.samples)
        self.slack = h  # covering radius of the samples, generously

    def point(self, p: np.ndarray) -> np.ndarray:
        d, _ = self.tree.query(p)
        return np.where(inside(self.solid, p), 0.0, d)

    def segment(self, p0: np.ndarray, p1: np.ndarray, step: float) -> tuple[float, float]:
        """(oracle minimum along the segment, its extra slack from the segment sampling)."""
        n = max(2, math.ceil(np.linalg.norm(p1 - p0) / step) + 1)
        t = np.linspace(0.0, 1.0, n)[:, None]
        pts = p0 + t * (p1 - p0)
        return float(self.point(pts).min()), float(np.linalg.norm(p1 - p0)) / (n - 1) / 2
