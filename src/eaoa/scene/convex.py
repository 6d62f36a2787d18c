"""Convex parts of the obstacle solids and their vectorised distance kernels (SPEC §3).

Every analytic solid of :mod:`eaoa.scene.solids` is a union of convex parts of three kinds:

- *prisms*: convex polygon (counter-clockwise, padded to a common vertex count) × [z0, z1];
- *cylinders*: vertical, centre (cx, cy), radius r, z ∈ [z0, z1];
- *spheroids*: ellipsoids with a vertical axis, centre (cx, cy, cz), horizontal semi-axis a and
  vertical semi-axis c (tree crowns).

The distance to a union is the least distance to its parts, so every query reduces to
"distance from point m to part ``idx[m]``", evaluated for many (point, part) pairs at once:

- prism and cylinder: the part is a Cartesian product (planar convex set) × (interval), so the
  distance is exactly √(d_xy² + d_z²);
- spheroid: the nearest point lies in the meridian plane through the axis, where the problem is
  the point–ellipse distance in Eberly's formulation ("Distance from a point to an ellipse, an
  ellipsoid, or a hyperellipsoid", 2013), its root found by a fixed number of monotone Newton
  steps (Eberly's robust bisection is kept as the reference).

Along a segment p(t) = p0 + t (p1 − p0), the distance to a convex set is a convex function of
t ∈ [0, 1]; :func:`segment_distance` minimises it by a vectorised golden-section search whose
iteration count is fixed per call (from the longest segment) so that the error in t times the
segment length stays below ``tol`` [m].

All lengths are in metres.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

__all__ = [
    "ConvexParts",
    "aabb_distance",
    "golden_min",
    "point_distance",
    "segment_distance",
]

_GOLD = (np.sqrt(5.0) - 1.0) / 2.0  # 0.618…
_ELLIPSE_ITERS = 72  # bisection steps of Eberly's root finder (2^-72 of the bracket)
_NEWTON_ITERS = 24  # Newton steps at most (converged to 1e-13 m after 15 over aspect ratios 1:300)
_NEWTON_STOP = 1e-8  # relative step below which Newton stops (the next would be ~1e-16)


@dataclass(frozen=True, eq=False)
class ConvexParts:
    """Arrays of convex parts, grouped by kind, each part tagged with its ``owner`` index.

    Attributes
    ----------
    prism_xy : (P, K, 2) float
        Convex footprints, counter-clockwise, padded by repeating the last vertex [m].
    prism_z : (P, 2) float
        [z0, z1] of each prism [m].
    prism_owner : (P,) int
    cyl : (C, 5) float
        Rows (cx, cy, r, z0, z1) [m].
    cyl_owner : (C,) int
    sph : (S, 5) float
        Rows (cx, cy, cz, a, c): horizontal semi-axis a, vertical semi-axis c [m].
    sph_owner : (S,) int
    """

    prism_xy: np.ndarray
    prism_z: np.ndarray
    prism_owner: np.ndarray
    cyl: np.ndarray
    cyl_owner: np.ndarray
    sph: np.ndarray
    sph_owner: np.ndarray

    @staticmethod
    def build(
        prisms: list[tuple[np.ndarray, float, float, int]],
        cylinders: list[tuple[float, float, float, float, float, int]],
        spheroids: list[tuple[float, float, float, float, float, int]],
    ) -> ConvexParts:
        """Pack lists of parts: prisms ``(xy (K, 2) CCW, z0, z1, owner)``, cylinders
        ``(cx, cy, r, z0, z1, owner)``, spheroids ``(cx, cy, cz, a, c, owner)``."""
        kmax = max((len(p[0]) for p in prisms), default=3)
        pxy = np.zeros((len(prisms), kmax, 2))
        for i, (xy, _, _, _) in enumerate(prisms):
            xy = np.asarray(xy, dtype=float)
            pxy[i, : len(xy)] = xy
            pxy[i, len(xy) :] = xy[-1]
        pz = np.array([(p[1], p[2]) for p in prisms], dtype=float).reshape(-1, 2)
        pown = np.array([p[3] for p in prisms], dtype=np.intp)
        cyl = np.array([c[:5] for c in cylinders], dtype=float).reshape(-1, 5)
        cown = np.array([c[5] for c in cylinders], dtype=np.intp)
        sph = np.array([s[:5] for s in spheroids], dtype=float).reshape(-1, 5)
        sown = np.array([s[5] for s in spheroids], dtype=np.intp)
        return ConvexParts(pxy, pz, pown, cyl, cown, sph, sown)

    @property
    def groups(self) -> tuple[str, ...]:
        return ("prism", "cyl", "sph")

    def owner(self, group: str) -> np.ndarray:
        return {"prism": self.prism_owner, "cyl": self.cyl_owner, "sph": self.sph_owner}[group]

    def count(self, group: str) -> int:
        return len(self.owner(group))

    def aabb(self, group: str) -> np.ndarray:
        """(n, 6) axis-aligned boxes (xmin, ymin, zmin, xmax, ymax, zmax) of a group's parts [m]."""
        if group == "prism":
            lo = self.prism_xy.min(axis=1)
            hi = self.prism_xy.max(axis=1)
            return np.column_stack([lo, self.prism_z[:, 0], hi, self.prism_z[:, 1]])
        if group == "cyl":
            c = self.cyl
            return np.column_stack(
                [c[:, 0] - c[:, 2], c[:, 1] - c[:, 2], c[:, 3], c[:, 0] + c[:, 2],
                 c[:, 1] + c[:, 2], c[:, 4]]
            )
        s = self.sph
        return np.column_stack(
            [s[:, 0] - s[:, 3], s[:, 1] - s[:, 3], s[:, 2] - s[:, 4], s[:, 0] + s[:, 3],
             s[:, 1] + s[:, 3], s[:, 2] + s[:, 4]]
        )

    def probe(self, group: str, idx: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Bounding data of parts ``idx``: centre (M, 3), ``vertical`` (M,) bool, radius (M,) [m].

        A vertical part (prism, cylinder) lies within ``radius`` of its centre's vertical line in
        the top view; a spheroid lies within ``radius`` of its centre in 3-D.
        """
        idx = np.asarray(idx, dtype=np.intp)
        if group == "prism":
            xy = self.prism_xy[idx]
            cxy = 0.5 * (xy.min(axis=1) + xy.max(axis=1))
            rad = np.sqrt(np.max(np.sum((xy - cxy[:, None, :]) ** 2, axis=2), axis=1))
            z = self.prism_z[idx]
            centre = np.column_stack([cxy, 0.5 * (z[:, 0] + z[:, 1])])
            return centre, np.ones(len(idx), dtype=bool), rad
        if group == "cyl":
            c = self.cyl[idx]
            centre = np.column_stack([c[:, :2], 0.5 * (c[:, 3] + c[:, 4])])
            return centre, np.ones(len(idx), dtype=bool), c[:, 2].copy()
        sph = self.sph[idx]
        return sph[:, :3].copy(), np.zeros(len(idx), dtype=bool), np.maximum(sph[:, 3], sph[:, 4])

    def distance_fn(self, group: str, idx: np.ndarray) -> Callable[[np.ndarray], np.ndarray]:
        """Function ``points (M, 3) -> (M,)`` distance from point m to part ``idx[m]`` [m]."""
        idx = np.asarray(idx, dtype=np.intp)
        if group == "prism":
            xy = self.prism_xy[idx]
            z = self.prism_z[idx]
            e = np.roll(xy, -1, axis=1) - xy  # (M, K, 2) edges
            ee = np.einsum("mkj,mkj->mk", e, e)
            inv = np.divide(1.0, ee, out=np.zeros_like(ee), where=ee > 0)
            return lambda p: _prism_distance(xy, e, inv, z, p)
        if group == "cyl":
            c = self.cyl[idx]
            return lambda p: _cylinder_distance(c, p)
        if group == "sph":
            s = self.sph[idx]
            return lambda p: _spheroid_distance(s, p)
        raise ValueError(f"unknown part group {group!r}")

    def contains_fn(self, group: str, idx: np.ndarray) -> Callable[[np.ndarray], np.ndarray]:
        """Function ``points (M, 3) -> (M,) bool``: point m inside (or on) part ``idx[m]``."""
        idx = np.asarray(idx, dtype=np.intp)
        if group == "prism":
            xy = self.prism_xy[idx]
            z = self.prism_z[idx]
            e = np.roll(xy, -1, axis=1) - xy
            return lambda p: _prism_contains(xy, e, z, p)
        if group == "cyl":
            c = self.cyl[idx]
            return lambda p: (
                (np.hypot(p[:, 0] - c[:, 0], p[:, 1] - c[:, 1]) <= c[:, 2])
                & (p[:, 2] >= c[:, 3])
                & (p[:, 2] <= c[:, 4])
            )
        if group == "sph":
            s = self.sph[idx]
            return lambda p: (
                ((p[:, 0] - s[:, 0]) ** 2 + (p[:, 1] - s[:, 1]) ** 2) / s[:, 3] ** 2
                + ((p[:, 2] - s[:, 2]) / s[:, 4]) ** 2
                <= 1.0
            )
        raise ValueError(f"unknown part group {group!r}")


def _interval_gap(z: np.ndarray, z0: np.ndarray, z1: np.ndarray) -> np.ndarray:
    return np.maximum(np.maximum(z0 - z, z - z1), 0.0)


def _prism_contains(xy, e, z, p) -> np.ndarray:
    w = p[:, None, :2] - xy
    cross = e[..., 0] * w[..., 1] - e[..., 1] * w[..., 0]
    return np.all(cross >= 0.0, axis=1) & (p[:, 2] >= z[:, 0]) & (p[:, 2] <= z[:, 1])


def _prism_distance(xy, e, inv, z, p) -> np.ndarray:
    w = p[:, None, :2] - xy  # (M, K, 2)
    cross = e[..., 0] * w[..., 1] - e[..., 1] * w[..., 0]
    inside = np.all(cross >= 0.0, axis=1)
    t = np.clip(np.einsum("mkj,mkj->mk", w, e) * inv, 0.0, 1.0)
    r = w - t[..., None] * e
    dxy = np.sqrt(np.min(np.einsum("mkj,mkj->mk", r, r), axis=1))
    dxy = np.where(inside, 0.0, dxy)
    dz = _interval_gap(p[:, 2], z[:, 0], z[:, 1])
    return np.hypot(dxy, dz)


def _cylinder_distance(c, p) -> np.ndarray:
    dxy = np.maximum(np.hypot(p[:, 0] - c[:, 0], p[:, 1] - c[:, 1]) - c[:, 2], 0.0)
    return np.hypot(dxy, _interval_gap(p[:, 2], c[:, 3], c[:, 4]))


def ellipse_distance(
    y0: np.ndarray, y1: np.ndarray, e0: np.ndarray, e1: np.ndarray, method: str = "newton"
) -> np.ndarray:
    """Distance from (y0, y1) to the ellipse (x0/e0)² + (x1/e1)² = 1, 0 inside [m].

    Eberly's formulation for the first quadrant with e0 ≥ e1 > 0 (inputs are folded into the
    first quadrant and the axes swapped where e0 < e1): with z = y/e and r0 = (e0/e1)², the
    nearest point is x0 = r0·y0/(s + r0), x1 = y1/(s + 1) where s is the root of
    F(s) = (r0·z0/(s + r0))² + (z1/(s + 1))² − 1. For a point outside the ellipse the root lies
    in [max(z1 − 1, r0·z0 − r0), |(r0·z0, z1)| − 1], where F is convex and decreasing.

    ``method="newton"`` (default) runs a fixed number of Newton steps from the left end of the
    bracket: on a convex decreasing function they increase monotonically to the root, never
    overshooting. ``method="bisect"`` is Eberly's robust bisection (72 fixed steps), kept as the
    reference. Points inside or on the ellipse get 0.
    """
    y0 = np.abs(np.asarray(y0, dtype=float))
    y1 = np.abs(np.asarray(y1, dtype=float))
    e0 = np.broadcast_to(np.asarray(e0, dtype=float), y0.shape)
    e1 = np.broadcast_to(np.asarray(e1, dtype=float), y0.shape)
    swap = e0 < e1
    y0, y1 = np.where(swap, y1, y0), np.where(swap, y0, y1)
    e0, e1 = np.where(swap, e1, e0), np.where(swap, e0, e1)
    z0 = y0 / e0
    z1 = y1 / e1
    outside = z0 * z0 + z1 * z1 > 1.0
    r0 = (e0 / e1) ** 2
    n0 = r0 * z0
    with np.errstate(divide="ignore", invalid="ignore"):
        if method == "newton":
            s = _newton_root(r0, n0, z1)
        elif method == "bisect":
            s = _bisect_root(r0, n0, z1)
        else:
            raise ValueError(f"method must be 'newton' or 'bisect', got {method!r}")
        x0 = r0 * y0 / (s + r0)
        x1 = y1 / (s + 1.0)
        return np.where(outside, np.hypot(x0 - y0, x1 - y1), 0.0)


def _newton_root(r0, n0, z1) -> np.ndarray:
    """Newton steps from the left end of the bracket, stopped once every step is below
    `_NEWTON_STOP` relative to max(1, |s|) (the next one would be at rounding level: the
    convergence is quadratic there), or after `_NEWTON_ITERS` steps."""
    s = np.maximum(z1 - 1.0, n0 - r0)
    for _ in range(_NEWTON_ITERS):
        a = n0 / (s + r0)
        b = z1 / (s + 1.0)
        f = a * a + b * b - 1.0
        df = -2.0 * (a * a / (s + r0) + b * b / (s + 1.0))
        step = np.where(f > 0.0, f / df, 0.0)
        s = s - step
        if not np.any(np.abs(step) > _NEWTON_STOP * np.maximum(np.abs(s), 1.0)):
            break
    return s


def _bisect_root(r0, n0, z1) -> np.ndarray:
    s0 = z1 - 1.0
    s1 = np.hypot(n0, z1) - 1.0
    for _ in range(_ELLIPSE_ITERS):
        s = 0.5 * (s0 + s1)
        g = (n0 / (s + r0)) ** 2 + (z1 / (s + 1.0)) ** 2 - 1.0
        pos = g > 0.0
        s0 = np.where(pos, s, s0)
        s1 = np.where(pos, s1, s)
    return 0.5 * (s0 + s1)


def _spheroid_distance(s, p) -> np.ndarray:
    rho = np.hypot(p[:, 0] - s[:, 0], p[:, 1] - s[:, 1])
    return ellipse_distance(rho, p[:, 2] - s[:, 2], s[:, 3], s[:, 4])


def golden_min(
    f: Callable[[np.ndarray], np.ndarray],
    n: int,
    iters: int,
    *,
    length: np.ndarray | None = None,
    tol: float = 1e-7,
    cutoff: np.ndarray | float | None = None,
    accept: np.ndarray | float | None = None,
    t_guess: np.ndarray | None = None,
    lower: np.ndarray | None = None,
    f_ends: tuple[np.ndarray, np.ndarray] | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Vectorised golden-section minimisation of ``n`` convex functions of t ∈ [0, 1].

    ``f(t (n,)) -> (n,)`` evaluates function m at ``t[m]``. The end points are evaluated too;
    returns ``(t_best, f_best)`` over every evaluated point, so ``f_best ≤ min(f(0), f(1))``.

    Parameters
    ----------
    f, n, iters
        The functions, their count and the most golden-section steps.
    length : (n,) float, optional
        When given, function m is ``t ↦ dist(p0 + t·(p1 − p0), K)`` for a convex set K and a
        segment of this length [m], so it is ``length``-Lipschitz in t with
        f''(t) ≤ length² / f(t) outside K (the Hessian of the distance to a convex set is at
        most 1/distance). The search then stops as soon as every function is settled to
        ``tol`` [m]: with w the t-bracket and f_in the best value inside it, the minimum is
        ≥ lb = f_in − w·length, and f_in exceeds it by at most min(w·length,
        (w·length)² / (2·lb)) (Taylor at the interior minimiser, f' = 0 there); a zero value
        is final.
    cutoff : float or (n,), optional
        With ``length``: function m is also settled once lb > cutoff[m] (its minimum exceeds
        the cutoff; f_best is then only an upper bound of it, itself > cutoff).
    accept : float or (n,), optional
        With ``length``: function m is also settled once f_best ≤ accept[m] (enough to know
        that its minimum is ≤ accept; f_best is then only an upper bound of it).
    t_guess : (n,) float in [0, 1], optional
        A likely minimiser, evaluated first (with ``accept`` it may settle a function at once).
    lower : (n,) float, optional
        A known lower bound of each minimum, used with ``cutoff`` before any search step.
    f_ends : ((n,), (n,)) float, optional
        f(0) and f(1) when the caller has them already.
    """
    a = np.zeros(n)
    b = np.ones(n)
    f_start, f_end = (f(a), f(b)) if f_ends is None else f_ends
    better = f_end < f_start
    best = np.where(better, f_end, f_start)
    best_t = np.where(better, 1.0, 0.0)
    screen = length is not None and (cutoff is not None or accept is not None)
    for probe in ("ends", "guess"):
        if probe == "guess" and t_guess is not None:
            t_guess = np.asarray(t_guess, dtype=float)
            f_g = f(t_guess)
            better = f_g < best
            best = np.where(better, f_g, best)
            best_t = np.where(better, t_guess, best_t)
        if screen:
            done = best <= 0.0
            if cutoff is not None and lower is not None:
                done |= lower > cutoff
            if accept is not None:
                done |= best <= accept
            if done.all():
                return best_t, best
    x1 = b - _GOLD * (b - a)
    x2 = a + _GOLD * (b - a)
    f1 = f(x1)
    f2 = f(x2)
    fa, fb = f_start, f_end
    if length is not None:
        length = np.asarray(length, dtype=float)
    for _ in range(iters):
        if length is not None and _settled(
            b - a, f1, f2, best, length, tol, cutoff, accept, lower,
            _chord_bound(a, x1, x2, b, fa, f1, f2, fb),
        ):
            break
        left = f1 < f2  # minimum in [a, x2]
        fb = np.where(left, f2, fb)
        fa = np.where(left, fa, f1)
        b = np.where(left, x2, b)
        a = np.where(left, a, x1)
        keep_x = np.where(left, x1, x2)
        keep_f = np.where(left, f1, f2)
        xn = np.where(left, b - _GOLD * (b - a), a + _GOLD * (b - a))
        fn = f(xn)
        x1 = np.where(left, xn, keep_x)
        f1 = np.where(left, fn, keep_f)
        x2 = np.where(left, keep_x, xn)
        f2 = np.where(left, keep_f, fn)
    for xt, ft in ((x1, f1), (x2, f2)):
        better = ft < best
        best = np.where(better, ft, best)
        best_t = np.where(better, xt, best_t)
    return best_t, best


def _chord_bound(a, x1, x2, b, fa, f1, f2, fb) -> np.ndarray:
    """A lower bound of min f over the golden bracket [a, b] (a < x1 < x2 < b, f evaluated at
    the four) for a convex f: left of x1, f lies above the chord x1–x2 extended; right of x2,
    likewise; on [x1, x2] above the chords a–x1 and x2–b extended (each line's least value on
    [x1, x2] is at an end). Less a margin for the rounding of the values (1e-9 m + 1e-9 of
    them; a chord's slope times a gap at most 1.7 of its own span)."""
    s12 = (f2 - f1) / (x2 - x1)
    lb_left = f1 - np.maximum(s12, 0.0) * (x1 - a)
    lb_right = f2 + np.minimum(s12, 0.0) * (b - x2)
    w12 = x2 - x1
    lb_mid = np.maximum(
        np.minimum(f1, f1 + (f1 - fa) / (x1 - a) * w12),
        np.minimum(f2, f2 - (fb - f2) / (b - x2) * w12),
    )
    lb = np.minimum(np.minimum(lb_left, lb_right), lb_mid)
    big = np.maximum(np.maximum(np.abs(fa), np.abs(fb)), np.maximum(np.abs(f1), np.abs(f2)))
    return lb - (1e-9 + 1e-9 * big)


def _settled(w, f1, f2, best, length, tol, cutoff, accept, lower=None, chord=None) -> bool:
    """Every function of `golden_min` settled (see its ``length``, ``cutoff``, ``accept``).
    ``chord``: a further lower bound of each minimum (`_chord_bound`)."""
    wl = w * length
    lb = np.minimum(f1, f2) - wl
    if lower is not None:
        lb = np.maximum(lb, lower)
    if chord is not None:
        lb = np.maximum(lb, chord)
    done = (wl <= tol) | (np.minimum(best, np.minimum(f1, f2)) <= 0.0) | (wl * wl <= 2.0 * tol * lb)
    if chord is not None:
        done |= np.minimum(best, np.minimum(f1, f2)) - lb <= tol
    if cutoff is not None:
        done |= lb > cutoff
    if accept is not None:
        done |= np.minimum(best, np.minimum(f1, f2)) <= accept
    return bool(done.all())


def golden_iterations(max_length: float, tol: float = 1e-7) -> int:
    """Golden-section steps so that the bracket, times ``max_length`` [m], is below ``tol`` [m]."""
    if not np.isfinite(max_length) or max_length <= tol:
        return 4
    return int(np.ceil(np.log(tol / max_length) / np.log(_GOLD))) + 1


def point_distance(parts: ConvexParts, group: str, idx: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Distance from ``points[m]`` to part ``idx[m]`` of ``group`` [m]."""
    if len(idx) == 0:
        return np.zeros(0)
    return parts.distance_fn(group, idx)(np.asarray(points, dtype=float))


def segment_distance(
    parts: ConvexParts,
    group: str,
    idx: np.ndarray,
    p0: np.ndarray,
    p1: np.ndarray,
    tol: float = 1e-7,
    cutoff: np.ndarray | float | None = None,
    accept: np.ndarray | float | None = None,
    f_ends: tuple[np.ndarray, np.ndarray] | None = None,
) -> np.ndarray:
    """Least distance from segment m (``p0[m]`` → ``p1[m]``) to part ``idx[m]`` of ``group`` [m].

    Golden-section search on the convex function t ↦ dist(p0 + t (p1 − p0)), stopped once every
    value is within ``tol`` [m] of its minimum (`golden_min` with ``length``: at most as many
    steps as make the t-bracket times the longest segment ≤ ``tol``, far fewer away from the
    parts thanks to the curvature bound of the distance).

    ``cutoff`` (scalar or per pair): a pair whose distance is certainly above it may stop early
    and report a value > cutoff (an upper bound of its own distance). ``accept``: a pair may stop
    as soon as a value ≤ accept is found (an upper bound of its distance, ≤ accept). Without
    them every value is exact to ``tol``. ``f_ends``: the distances of the end points to their
    parts, when the caller has them.
    """
    if len(idx) == 0:
        return np.zeros(0)
    p0 = np.asarray(p0, dtype=float)
    d = np.asarray(p1, dtype=float) - p0
    dist = parts.distance_fn(group, idx)
    length = np.sqrt(np.einsum("ij,ij->i", d, d))
    iters = golden_iterations(float(np.max(length)), tol)
    t_guess = lower = None
    if cutoff is not None or accept is not None:
        t_guess, lower = _probe_segment(parts, group, idx, p0, d)
    _, best = golden_min(
        lambda t: dist(p0 + t[:, None] * d), len(idx), iters,
        length=length, tol=tol, cutoff=cutoff, accept=accept, t_guess=t_guess, lower=lower,
        f_ends=f_ends,
    )
    return best


def _probe_segment(parts: ConvexParts, group: str, idx, p0, d) -> tuple[np.ndarray, np.ndarray]:
    """(t_guess, lower) of segments p0 + t·d, t ∈ [0, 1], against parts ``idx``: the point of
    the segment nearest the part's centre (its vertical line for vertical parts; in the
    spheroid's own normalised metric for spheroids) and a lower bound of the distance (that
    nearest approach minus the bounding radius, or the gap in z if larger) [m]."""
    centre, vertical, rad = parts.probe(group, idx)
    wgt = np.ones_like(centre)
    wgt[vertical, 2] = 0.0
    q = p0 - centre

    def nearest(w):
        dd = d * w
        den = np.einsum("ij,ij->i", d, dd)
        num = -np.einsum("ij,ij->i", q, dd)
        t = np.divide(num, den, out=np.full(len(den), 0.5), where=den > 0)
        return np.clip(t, 0.0, 1.0)

    t_near = nearest(wgt)
    r = q + t_near[:, None] * d
    lower = np.sqrt(np.einsum("ij,ij->i", r * wgt, r)) - rad
    zlo = np.minimum(p0[:, 2], p0[:, 2] + d[:, 2])
    zhi = np.maximum(p0[:, 2], p0[:, 2] + d[:, 2])
    idx = np.asarray(idx, dtype=np.intp)
    if group == "prism":
        z0, z1 = parts.prism_z[idx, 0], parts.prism_z[idx, 1]
    elif group == "cyl":
        z0, z1 = parts.cyl[idx, 3], parts.cyl[idx, 4]
    else:
        z0, z1 = parts.sph[idx, 2] - parts.sph[idx, 4], parts.sph[idx, 2] + parts.sph[idx, 4]
    lower = np.maximum(lower, np.maximum(np.maximum(z0 - zhi, zlo - z1), 0.0))
    if group == "sph":
        sph = parts.sph[idx]
        norm = np.column_stack([sph[:, 3], sph[:, 3], sph[:, 4]]) ** -2.0
        t_near = nearest(norm)
    return t_near, lower


def aabb_distance(lo: np.ndarray, hi: np.ndarray, box: np.ndarray) -> np.ndarray:
    """Distance between axis-aligned boxes [lo, hi] (M, 3) and ``box`` (M, 6) [m] (0 if they meet).

    A lower bound of the distance between anything inside the two boxes.
    """
    gap = np.maximum(np.maximum(box[:, :3] - hi, lo - box[:, 3:]), 0.0)
    return np.sqrt(np.einsum("ij,ij->i", gap, gap))
