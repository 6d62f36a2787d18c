"""A forward pinhole depth camera rendered by a vectorised ray cast against the exact solids
(SPEC §19).

The camera is level (pitch and roll of the airframe are not modelled) and looks along the yaw.
Pixel (i, j) — row i from the top, column j from the left — looks along

    D = f̂ + a_j r̂ + b_i ẑ,   a_j = (j + ½ − W/2)/f,   b_i = −(i + ½ − H/2)/f,

f̂ the forward and r̂ the right horizontal unit vectors, f = (W/2)/tan(HFOV/2) [px]. With D's
forward component 1 the ray parameter λ of p = o + λD *is* the depth the camera reports (the
distance along the optical axis). Because the camera is level, D's horizontal part depends on the
column only and its vertical part on the row only: for a vertical prism or cylinder the entry and
exit of the horizontal cross-section are computed once per column, those of the z slab once per
row, and the pixel's hit is max(entries) ≤ min(exits) on the (rows × columns) grid — exact, and
cheap. Spheroids (tree crowns) solve their quadratic per pixel; raster prisms are boxes (the same
separable slabs); meshes go to Embree (``embreex``, through trimesh) when it is installed, else to
a vectorised Möller–Trumbore test. Every part is first culled to the rectangle of pixels its
bounding box projects to (a Python loop over parts, never over pixels).

The ground is not rendered (the vehicle knows where it is); a pixel without a hit within range
has depth ``inf``. The sensor model (`sensor`) adds noise σ·d² (σ in 1/m), dropouts (pixels
without a return) and quantisation.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from eaoa.online.types import CameraSpec, DepthFrame, Pose
from eaoa.scene.common import BatchedSolid, ConvexUnion, Obstacle, conforms
from eaoa.scene.mesh import Mesh

__all__ = ["ray_coefficients", "render", "render_depth", "sensor", "solid_primitives"]

_EPS = 1e-9


@lru_cache(maxsize=8)
def ray_coefficients(cam: CameraSpec) -> tuple[np.ndarray, np.ndarray]:
    """(a (W,), b (H,)): the lateral and vertical slopes of each column's and row's ray."""
    f = cam.focal_px
    a = (np.arange(cam.width) + 0.5 - cam.width / 2.0) / f
    b = -(np.arange(cam.height) + 0.5 - cam.height / 2.0) / f
    a.setflags(write=False)
    b.setflags(write=False)
    return a, b


def _rays_world(cam: CameraSpec, yaw: float) -> np.ndarray:
    """(H·W, 3) the world direction of every pixel's ray (forward component 1), row-major."""
    a, b = ray_coefficients(cam)
    fw = np.array([math.cos(yaw), math.sin(yaw)])
    rt = np.array([math.sin(yaw), -math.cos(yaw)])
    d = np.empty((cam.height, cam.width, 3))
    d[..., 0] = fw[0] + a[None, :] * rt[0]
    d[..., 1] = fw[1] + a[None, :] * rt[1]
    d[..., 2] = b[:, None]
    return d.reshape(-1, 3)


# --------------------------------------------------------------------------- primitives


class Primitives:
    """The exact parts of one solid, as arrays (all in the solid's own placement) [m]."""

    def __init__(self, prisms, cylinders, spheroids, boxes=None, triangles=None):
        self.prisms = prisms  # list of (xy (K, 2) CCW, z0, z1)
        self.cyl = np.asarray(cylinders, dtype=float).reshape(-1, 5)
        self.sph = np.asarray(spheroids, dtype=float).reshape(-1, 5)
        self.boxes = None if boxes is None else np.asarray(boxes, dtype=float).reshape(-1, 6)
        self.triangles = triangles  # (F, 3, 3) or None
        self._embree = None

    def embree(self):
        """trimesh's ray intersector over the triangles (Embree when ``embreex`` is installed)."""
        if self._embree is None:
            import trimesh

            tri = self.triangles
            m = trimesh.Trimesh(vertices=tri.reshape(-1, 3),
                                faces=np.arange(len(tri) * 3).reshape(-1, 3), process=False)
            self._embree = m.ray
        return self._embree


def solid_primitives(solid: Obstacle) -> Primitives:
    """The ray-castable parts of a solid: a `ConvexUnion`'s parts, a `BatchedSolid`'s boxes (a
    raster block), a mesh's triangles (cached on the solid: solids are immutable)."""
    cache = solid.__dict__.get("_ray_primitives") if hasattr(solid, "__dict__") else None
    if cache is not None:
        return cache
    if conforms(solid, ConvexUnion):
        pr, cy, sp = solid.parts()
        prim = Primitives([(np.asarray(xy, dtype=float), float(z0), float(z1)) for xy, z0, z1 in pr],
                          cy, sp)
    elif conforms(solid, BatchedSolid):  # a raster block: its cells are boxes
        s = solid.owner.cells(solid.index)
        prim = Primitives([], [], [], boxes=np.hstack([solid.owner.lo[s], solid.owner.hi[s]]))
    else:
        if not isinstance(solid, Mesh):
            raise TypeError(f"{solid.kind} {solid.name!r}: the depth camera cannot see this solid")
        prim = Primitives([], [], [], triangles=np.asarray(solid._triangles, dtype=float))
    try:
        object.__setattr__(solid, "_ray_primitives", prim)
    except (AttributeError, TypeError):  # pragma: no cover - slotted objects
        pass
    return prim


# --------------------------------------------------------------------------- culling


class _View:
    """The camera's frame for one render: origin o (3,), forward f̂ and right r̂ (2,)."""

    def __init__(self, cam: CameraSpec, position: np.ndarray, yaw: float):
        self.cam = cam
        self.o = np.asarray(position, dtype=float).reshape(3)
        self.fw = np.array([math.cos(yaw), math.sin(yaw)])
        self.rt = np.array([math.sin(yaw), -math.cos(yaw)])
        self.a, self.b = ray_coefficients(cam)
        self.f = cam.focal_px

    def rect(self, lo: np.ndarray, hi: np.ndarray, origin: np.ndarray):
        """(r0, r1, c0, c1): the pixel rectangle the box [lo, hi] (seen from ``origin``) may
        cover, or None when it is behind the camera or beyond range."""
        cam = self.cam
        xs = np.array([lo[0], hi[0], hi[0], lo[0]]) - origin[0]
        ys = np.array([lo[1], lo[1], hi[1], hi[1]]) - origin[1]
        fwd = xs * self.fw[0] + ys * self.fw[1]
        rgt = xs * self.rt[0] + ys * self.rt[1]
        if fwd.max() <= _EPS or fwd.min() > cam.range_m:
            return None
        if fwd.min() > _EPS:
            slope = rgt / fwd
            c0 = max(math.floor(slope.min() * self.f + cam.width / 2.0 - 0.5), 0)
            c1 = min(math.ceil(slope.max() * self.f + cam.width / 2.0 + 0.5) + 1, cam.width)
            ups = np.array([lo[2] - origin[2], hi[2] - origin[2]])
            bs = ups[:, None] / fwd[None, :]
            r0 = max(math.floor(cam.height / 2.0 - bs.max() * self.f - 0.5), 0)
            r1 = min(math.ceil(cam.height / 2.0 - bs.min() * self.f + 0.5) + 1, cam.height)
        else:  # the box straddles the camera plane: every column and row may see it
            c0, c1, r0, r1 = 0, cam.width, 0, cam.height
        if c0 >= c1 or r0 >= r1:
            return None
        return r0, r1, c0, c1


# --------------------------------------------------------------------------- intersections


def _z_slab(oz: float, b: np.ndarray, z0: float, z1: float) -> tuple[np.ndarray, np.ndarray]:
    """Entry and exit λ of the rays o_z + λ b within [z0, z1] (per row)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        t0 = (z0 - oz) / b
        t1 = (z1 - oz) / b
    lo = np.minimum(t0, t1)
    hi = np.maximum(t0, t1)
    flat = np.abs(b) < 1e-15
    inside = (oz >= z0) & (oz <= z1)
    lo = np.where(flat, np.where(inside, -np.inf, np.inf), lo)
    hi = np.where(flat, np.where(inside, np.inf, -np.inf), hi)
    return lo, hi


def _combine(xy_in, xy_out, z_in, z_out) -> np.ndarray:
    """Depth of the first hit on the (rows, cols) grid, inf where none."""
    ent = np.maximum(np.maximum(xy_in[None, :], z_in[:, None]), 0.0)
    ext = np.minimum(xy_out[None, :], z_out[:, None])
    return np.where(ent <= ext, ent, np.inf)


def _polygon_columns(xy: np.ndarray, ox: float, oy: float, dx: np.ndarray, dy: np.ndarray):
    """Entry/exit λ of horizontal rays (o + λ(dx, dy)) into the convex CCW polygon (per column)."""
    e = np.roll(xy, -1, axis=0) - xy
    nx, ny = e[:, 1], -e[:, 0]  # outward normals of a counter-clockwise polygon
    keep = (nx * nx + ny * ny) > 1e-24
    nx, ny, p = nx[keep], ny[keep], xy[keep]
    num = (p[:, 0] - ox) * nx + (p[:, 1] - oy) * ny  # n·(p_k − o) ≥ λ n·D inside
    den = nx[:, None] * dx[None, :] + ny[:, None] * dy[None, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = num[:, None] / den
    lo = np.where(den < 0, t, -np.inf).max(axis=0)
    hi = np.where(den > 0, t, np.inf).min(axis=0)
    parallel_out = ((np.abs(den) <= 1e-15) & (num[:, None] < 0)).any(axis=0)
    hi = np.where(parallel_out, -np.inf, hi)
    return lo, hi


def _circle_columns(cx: float, cy: float, r: float, ox: float, oy: float, dx, dy):
    px, py = ox - cx, oy - cy
    qa = dx * dx + dy * dy
    qb = 2.0 * (dx * px + dy * py)
    qc = px * px + py * py - r * r
    disc = qb * qb - 4.0 * qa * qc
    sq = np.sqrt(np.maximum(disc, 0.0))
    lo = np.where(disc >= 0, (-qb - sq) / (2.0 * qa), np.inf)
    hi = np.where(disc >= 0, (-qb + sq) / (2.0 * qa), -np.inf)
    return lo, hi


def _spheroid(row, o, dx, dy, b) -> np.ndarray:
    cx, cy, cz, a, c = row
    k = a / c
    px, py, pz = o[0] - cx, o[1] - cy, (o[2] - cz) * k
    bz = b * k
    qa = (dx * dx + dy * dy)[None, :] + (bz * bz)[:, None]
    qb = 2.0 * ((dx * px + dy * py)[None, :] + (bz * pz)[:, None])
    qc = px * px + py * py + pz * pz - a * a
    disc = qb * qb - 4.0 * qa * qc
    sq = np.sqrt(np.maximum(disc, 0.0))
    t0 = (-qb - sq) / (2.0 * qa)
    t1 = (-qb + sq) / (2.0 * qa)
    ent = np.maximum(t0, 0.0)
    return np.where((disc >= 0) & (t1 >= 0), ent, np.inf)


def _boxes(boxes: np.ndarray, o, dx, dy, b) -> np.ndarray:
    """Least hit depth over axis-aligned boxes (n, 6) on the (rows, cols) grid."""
    best = np.full((len(b), len(dx)), np.inf)
    with np.errstate(divide="ignore", invalid="ignore"):
        for lo_k, hi_k in zip(boxes[:, :3], boxes[:, 3:], strict=True):
            tx0, tx1 = (lo_k[0] - o[0]) / dx, (hi_k[0] - o[0]) / dx
            ty0, ty1 = (lo_k[1] - o[1]) / dy, (hi_k[1] - o[1]) / dy
            xin = np.maximum(np.minimum(tx0, tx1), np.minimum(ty0, ty1))
            xout = np.minimum(np.maximum(tx0, tx1), np.maximum(ty0, ty1))
            # a ray parallel to an axis: inside the slab or never
            xin = np.where(np.isnan(xin), -np.inf, xin)
            xout = np.where(np.isnan(xout), np.inf, xout)
            for d, lo_, hi_, oo in ((dx, lo_k[0], hi_k[0], o[0]), (dy, lo_k[1], hi_k[1], o[1])):
                par = np.abs(d) < 1e-15
                if par.any():
                    out = par & ((oo < lo_) | (oo > hi_))
                    xout = np.where(out, -np.inf, xout)
            zin, zout = _z_slab(o[2], b, lo_k[2], hi_k[2])
            np.minimum(best, _combine(xin, xout, zin, zout), out=best)
    return best


def _triangles(tri: np.ndarray, o, dirs: np.ndarray) -> np.ndarray:
    """Möller–Trumbore: least positive λ of rays o + λ·dirs (n, 3) over triangles (F, 3, 3)."""
    best = np.full(len(dirs), np.inf)
    v0, e1, e2 = tri[:, 0], tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    step = max(1, 2_000_000 // max(len(tri), 1))
    s = o - v0  # (F, 3)
    q = np.cross(s, e1)  # (F, 3)
    for k in range(0, len(dirs), step):
        d = dirs[k:k + step]
        p = np.cross(d[:, None, :], e2[None])  # (n, F, 3)
        det = np.einsum("nfj,fj->nf", p, e1)
        with np.errstate(divide="ignore", invalid="ignore"):
            inv = 1.0 / det
            u = np.einsum("nfj,fj->nf", p, s) * inv
            v = np.einsum("nj,fj->nf", d, q) * inv
            t = np.einsum("fj,fj->f", e2, q)[None, :] * inv
        ok = (np.abs(det) > 1e-15) & (u >= 0) & (v >= 0) & (u + v <= 1) & (t >= 0)
        best[k:k + step] = np.where(ok, t, np.inf).min(axis=1)
    return best


# --------------------------------------------------------------------------- the render


def _render_solid(buf: np.ndarray, view: _View, prim: Primitives, offset, use_embree: bool):
    o = view.o - np.array([offset[0], offset[1], 0.0])
    fw, rt = view.fw, view.rt

    def patch(lo, hi):
        rc = view.rect(lo, hi, o)
        if rc is None:
            return None
        r0, r1, c0, c1 = rc
        a = view.a[c0:c1]
        return rc, fw[0] + a * rt[0], fw[1] + a * rt[1], view.b[r0:r1]

    for xy, z0, z1 in prim.prisms:
        got = patch(np.array([*xy.min(axis=0), z0]), np.array([*xy.max(axis=0), z1]))
        if got is None:
            continue
        (r0, r1, c0, c1), dx, dy, b = got
        xin, xout = _polygon_columns(xy, o[0], o[1], dx, dy)
        zin, zout = _z_slab(o[2], b, z0, z1)
        np.minimum(buf[r0:r1, c0:c1], _combine(xin, xout, zin, zout), out=buf[r0:r1, c0:c1])
    for cx, cy, r, z0, z1 in prim.cyl:
        got = patch(np.array([cx - r, cy - r, z0]), np.array([cx + r, cy + r, z1]))
        if got is None:
            continue
        (r0, r1, c0, c1), dx, dy, b = got
        xin, xout = _circle_columns(cx, cy, r, o[0], o[1], dx, dy)
        zin, zout = _z_slab(o[2], b, z0, z1)
        np.minimum(buf[r0:r1, c0:c1], _combine(xin, xout, zin, zout), out=buf[r0:r1, c0:c1])
    for row in prim.sph:
        cx, cy, cz, a, c = row
        got = patch(np.array([cx - a, cy - a, cz - c]), np.array([cx + a, cy + a, cz + c]))
        if got is None:
            continue
        (r0, r1, c0, c1), dx, dy, b = got
        np.minimum(buf[r0:r1, c0:c1], _spheroid(row, o, dx, dy, b), out=buf[r0:r1, c0:c1])
    if prim.boxes is not None and len(prim.boxes):
        got = patch(prim.boxes[:, :3].min(axis=0), prim.boxes[:, 3:].max(axis=0))
        if got is not None:
            (r0, r1, c0, c1), dx, dy, b = got
            np.minimum(buf[r0:r1, c0:c1], _boxes(prim.boxes, o, dx, dy, b),
                       out=buf[r0:r1, c0:c1])
    if prim.triangles is not None:
        tri = prim.triangles
        got = patch(tri.reshape(-1, 3).min(axis=0), tri.reshape(-1, 3).max(axis=0))
        if got is not None:
            (r0, r1, c0, c1), dx, dy, b = got
            h, w = r1 - r0, c1 - c0
            dirs = np.empty((h, w, 3))
            dirs[..., 0] = dx[None, :]
            dirs[..., 1] = dy[None, :]
            dirs[..., 2] = b[:, None]
            dirs = dirs.reshape(-1, 3)
            if use_embree:
                depth = _embree_depth(prim, o, dirs)
            else:
                depth = _triangles(tri, o, dirs)
            np.minimum(buf[r0:r1, c0:c1], depth.reshape(h, w), out=buf[r0:r1, c0:c1])


def _embree_depth(prim: Primitives, o: np.ndarray, dirs: np.ndarray) -> np.ndarray:
    """First-hit λ by trimesh's intersector (Embree with ``embreex``); the direction's forward
    component is 1, so λ = (hit − o)·f̂ computed from the hit location."""
    ray = prim.embree()
    n = len(dirs)
    norm = np.linalg.norm(dirs, axis=1)
    loc, idx, _ = ray.intersects_location(np.broadcast_to(o, (n, 3)), dirs / norm[:, None],
                                          multiple_hits=False)
    out = np.full(n, np.inf)
    if len(idx):
        dist = np.linalg.norm(loc - o, axis=1) / norm[idx]
        np.minimum.at(out, idx, dist)
    return out


@lru_cache(maxsize=1)
def embree_available() -> bool:
    """Whether trimesh's ray intersector is the Embree one (``embreex`` installed)."""
    try:
        from trimesh.ray import ray_pyembree

        return bool(getattr(ray_pyembree, "_has_embree", True))
    except Exception:
        return False


def render_depth(cam: CameraSpec, position, yaw: float, placed, *, embree: bool | None = None
                 ) -> np.ndarray:
    """The exact depth image (H, W) [m] (inf: no hit within range) of ``placed`` — pairs
    (solid, (dx, dy) horizontal offset [m]) — seen from ``position`` with heading ``yaw`` [rad].

    ``embree``: cast meshes with trimesh/Embree (None: when available)."""
    view = _View(cam, position, yaw)
    buf = np.full((cam.height, cam.width), np.inf)
    use = embree_available() if embree is None else bool(embree)
    for solid, off in placed:
        _render_solid(buf, view, solid_primitives(solid), off, use)
    buf[buf > cam.range_m] = np.inf
    return buf


def sensor(depth: np.ndarray, cam: CameraSpec, rng: np.random.Generator) -> np.ndarray:
    """The measured depth (float32): exact depth + σ·d²·N(0, 1), a fraction ``dropout`` of the
    pixels without return (inf), quantised to ``quantum``; returns beyond range dropped."""
    d = depth.astype(np.float32)
    if cam.noise > 0:
        noise = rng.standard_normal(d.shape, dtype=np.float32)
        noise *= np.float32(cam.noise)
        with np.errstate(invalid="ignore"):  # no return (inf) stays without one (NaN → inf below)
            noise *= d
            noise *= d
            d += noise
    if cam.dropout > 0:
        d[rng.random(d.shape, dtype=np.float32) < cam.dropout] = np.inf
    if cam.quantum > 0:
        q = np.float32(cam.quantum)
        with np.errstate(invalid="ignore"):
            d = np.round(d / q) * q
    with np.errstate(invalid="ignore"):
        d[~((d > 0) & (d <= cam.range_m))] = np.inf
    return d


def render(cam: CameraSpec, pose: Pose, placed, rng: np.random.Generator | None = None
           ) -> DepthFrame:
    """One measured depth frame from ``pose`` (exact when ``rng`` is None)."""
    depth = render_depth(cam, pose.position, pose.yaw, placed)
    if rng is not None:
        depth = sensor(depth, cam, rng)
    else:
        depth = depth.astype(np.float32)
    return DepthFrame(pose=pose, depth=depth, camera=cam)
