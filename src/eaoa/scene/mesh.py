"""Triangle-mesh obstacles (STL/OBJ/PLY through the optional ``mesh`` extra, trimesh)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import numpy as np
import shapely
from shapely.geometry import Polygon

from eaoa.errors import ScenarioError, UserInputError
from eaoa.extras import require
from eaoa.scene import convex as cx
from eaoa.scene.common import CHUNK, as_points, pieces_silhouette, track_frame, union_of

__all__ = ["Mesh", "MeshSupportError"]


class MeshSupportError(UserInputError):
    """A mesh obstacle was used without the optional ``mesh`` extra (trimesh) installed."""


_MESH_STEP = 0.05  #: sampling step of Mesh.segment_distance [m]


@dataclass(frozen=True)
class Mesh:
    """A triangle mesh file (STL/OBJ/PLY), optional extra (needs trimesh).

    The file's vertices are scaled by ``scale``, turned by ``yaw`` [deg] about the vertical axis
    and moved by (x, y, z) [m]. Point distances are exact (brute force over the triangles,
    vectorised); ``contains`` uses the generalised winding number (robust for closed meshes,
    orientation-agnostic); ``segment_distance`` samples each segment every 0.05 m and refines the
    best sample by a golden-section search over its neighbouring interval (a mesh is not convex,
    so this finds the least distance to within the refinement unless two minima lie closer than
    the sampling step).
    """

    file: str
    x: float = 0.0
    y: float = 0.0
    z: float = 0.0
    scale: float = 1.0
    yaw: float = 0.0
    name: str = ""
    kind: str = field(default="mesh", init=False)

    @cached_property
    def _triangles(self) -> np.ndarray:
        """(F, 3, 3) triangles in the local frame [m]."""
        trimesh = require("trimesh", "mesh", f"mesh obstacle {self.file!r}", error=MeshSupportError)
        try:
            m = trimesh.load(self.file, force="mesh")
        except Exception as err:
            raise ScenarioError(f"mesh: cannot read file {self.file!r}: {err}") from err
        v = np.asarray(m.vertices, dtype=float) * float(self.scale)
        f = np.asarray(m.faces, dtype=np.intp)
        if len(f) == 0:
            raise ScenarioError(f"mesh: file {self.file!r} holds no triangles")
        if not np.all(np.isfinite(v)):
            raise ScenarioError(f"mesh: file {self.file!r} has vertices that are not finite "
                                "numbers (NaN or infinity)")
        a = math.radians(self.yaw)
        rot = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
        v[:, :2] = v[:, :2] @ rot.T
        v += np.array([self.x, self.y, self.z])
        return v[f]

    def bounds(self) -> tuple[float, float, float, float, float, float]:
        """(xmin, ymin, zmin, xmax, ymax, zmax) of the mesh [m]."""
        t = self._triangles.reshape(-1, 3)
        lo, hi = t.min(axis=0), t.max(axis=0)
        return (float(lo[0]), float(lo[1]), float(lo[2]), float(hi[0]), float(hi[1]), float(hi[2]))

    def footprint(self, inflate: float = 0.0) -> Any:
        """Top view: union of the triangles projected on the ground, buffered by ``inflate`` [m]."""
        return union_of(_projected_triangles(self._triangles[..., :2]), inflate)

    def distance(self, points: Any) -> np.ndarray:
        """Euclidean distance from each point (N, 3) to the mesh solid, 0 inside [m]."""
        p = as_points(points)
        d = _mesh_surface_distance(self._triangles, p)
        return np.where(self.contains(p), 0.0, d)

    def contains(self, points: Any) -> np.ndarray:
        """(N,) bool: generalised winding number |w| > 0.5 (inside a closed mesh)."""
        return np.abs(_winding_number(self._triangles, as_points(points))) > 0.5

    def segment_distance(self, p0: Any, p1: Any) -> np.ndarray:
        """Least distance along each segment (N, 3) → (N, 3) [m]: samples every 0.05 m, then a
        golden-section refinement around the best sample (see the class docstring)."""
        a = as_points(p0)
        b = as_points(p1)
        if len(a) == 0:
            return np.zeros(0)
        seg = b - a
        length = np.linalg.norm(seg, axis=1)
        ns = np.maximum(np.ceil(length / _MESH_STEP).astype(int), 1) + 1
        owner = np.repeat(np.arange(len(a)), ns)
        start = np.cumsum(ns) - ns
        k = np.arange(len(owner)) - np.repeat(start, ns)
        t = k / np.repeat(ns - 1, ns)
        dist = self.distance(a[owner] + t[:, None] * seg[owner])
        best = np.full(len(a), np.inf)
        np.minimum.at(best, owner, dist)
        # index of the best sample of each segment (first one among ties)
        is_best = dist == best[owner]
        first = np.full(len(a), -1)
        idx = np.nonzero(is_best)[0][::-1]
        first[owner[idx]] = idx
        tb = t[first]
        h = 1.0 / (ns - 1)
        lo = np.clip(tb - h, 0.0, 1.0)
        hi = np.clip(tb + h, 0.0, 1.0)
        iters = cx.golden_iterations(float(np.max(length * (hi - lo))), 1e-7)
        _, ref = cx.golden_min(
            lambda u: self.distance(a + (lo + u * (hi - lo))[:, None] * seg), len(a), iters
        )
        return np.minimum(best, ref)

    def along_extent(self, direction_xy: Any, origin_xy: Any) -> tuple[float, float]:
        """(t_min, t_max) of the mesh along ``direction_xy`` from ``origin_xy`` [m]."""
        d, _, o = track_frame(direction_xy, origin_xy)
        t = (self._triangles[..., :2].reshape(-1, 2) - o) @ d
        return float(t.min()), float(t.max())

    def silhouette(
        self,
        direction_xy: Any,
        origin_xy: Any,
        inflate: float = 0.0,
        span: tuple[float, float] | None = None,
    ) -> Any:
        """Union of the triangles projected on the (s, z) plane (see ``Box.silhouette``), then
        buffered by ``inflate`` [m]. With ``span`` a triangle is kept whole when its along-track
        extent meets [t0 − inflate, t1 + inflate] (conservative)."""
        return pieces_silhouette(self, direction_xy, origin_xy, inflate, span)

    def silhouette_pieces(self, direction_xy: Any, origin_xy: Any, span: Any = None) -> list:
        """The projected triangles (not merged) whose along-track extent meets ``span``."""
        d, r, o = track_frame(direction_xy, origin_xy)
        tri = self._triangles
        rel = tri[..., :2] - o
        t = rel @ d  # (F, 3)
        s = rel @ r
        keep = np.ones(len(tri), dtype=bool)
        if span is not None:
            keep = (t.max(axis=1) >= span[0]) & (t.min(axis=1) <= span[1])
        sz = np.stack([s, tri[..., 2]], axis=-1)[keep]
        return _projected_triangles(sz)


def _projected_triangles(xy: np.ndarray) -> list[Polygon]:
    """Shapely triangles from (F, 3, 2) coordinates, dropping degenerate (zero-area) ones."""
    e1 = xy[:, 1] - xy[:, 0]
    e2 = xy[:, 2] - xy[:, 0]
    area = 0.5 * np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    good = xy[area > 1e-12]
    return list(shapely.polygons(good))


def _mesh_surface_distance(tri: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Exact distance from points (N, 3) to the union of triangles (F, 3, 3), in chunks [m]."""
    out = np.empty(len(p))
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    ab, ac = b - a, c - a
    nrm = np.cross(ab, ac)
    nn = np.einsum("ij,ij->i", nrm, nrm)
    good = nn > 0
    d00 = np.einsum("ij,ij->i", ab, ab)
    d01 = np.einsum("ij,ij->i", ab, ac)
    d11 = np.einsum("ij,ij->i", ac, ac)
    den = d00 * d11 - d01 * d01
    den = np.where(good, den, 1.0)
    step = max(1, CHUNK // len(tri))
    for s in range(0, len(p), step):
        q = p[s : s + step, None, :]  # (n, 1, 3)
        w = q - a  # (n, F, 3)
        d20 = np.einsum("nfj,fj->nf", w, ab)
        d21 = np.einsum("nfj,fj->nf", w, ac)
        v = (d11 * d20 - d01 * d21) / den
        u = (d00 * d21 - d01 * d20) / den
        inside = good & (v >= 0) & (u >= 0) & (v + u <= 1)
        plane = np.abs(np.einsum("nfj,fj->nf", w, nrm)) / np.sqrt(np.where(good, nn, 1.0))
        best = np.full(w.shape[:2], np.inf)
        for e0, e1 in ((a, b), (b, c), (c, a)):
            ed = e1 - e0
            ee = np.einsum("ij,ij->i", ed, ed)
            wq = q - e0
            tt = np.clip(np.einsum("nfj,fj->nf", wq, ed) / np.where(ee > 0, ee, 1.0), 0.0, 1.0)
            r = wq - tt[..., None] * ed
            best = np.minimum(best, np.einsum("nfj,nfj->nf", r, r))
        dist = np.where(inside, plane, np.sqrt(best))
        out[s : s + step] = dist.min(axis=1)
    return out


def _winding_number(tri: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Generalised winding number of the triangle soup about each point (Van Oosterom–Strackee)."""
    out = np.empty(len(p))
    step = max(1, CHUNK // len(tri))
    for s in range(0, len(p), step):
        q = p[s : s + step, None, None, :]
        v = tri[None] - q  # (n, F, 3, 3)
        ln = np.linalg.norm(v, axis=-1)  # (n, F, 3)
        A, B, C = v[:, :, 0], v[:, :, 1], v[:, :, 2]
        la, lb, lc = ln[..., 0], ln[..., 1], ln[..., 2]
        det = np.einsum("nfj,nfj->nf", A, np.cross(B, C))
        den = (la * lb * lc + np.einsum("nfj,nfj->nf", A, B) * lc
               + np.einsum("nfj,nfj->nf", A, C) * lb + np.einsum("nfj,nfj->nf", B, C) * la)
        out[s : s + step] = np.arctan2(det, den).sum(axis=1) / (2.0 * np.pi)
    return out
