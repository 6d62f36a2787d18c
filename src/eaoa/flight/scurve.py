"""The symmetric S-curve speed change of the flight model (SPEC §13), vectorised over legs.

A speed change |Δv| under acceleration limit a and jerk limit j takes T(Δv) = Δv/a + a/j (or
2√(Δv/j) when the acceleration limit is not reached) over the distance (u + w)/2·T. From it:
the highest speed reachable within a distance (`reach`, in closed form), the corner passes
that keep every leg's entry and exit speeds within what its S-curve can reach (`limit_passes`),
a leg's peak speed when it is too short for its cruise speed (`peak_bisect`), the quadrature
nodes of the ramps (`ramp_nodes`) and the profile at given times (`profile_at`). The solver
(`eaoa.flight.trajectory`), the online loop's stopping distances and the calibration's
samples all use these.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["GL_W", "GL_X", "limit_passes", "peak_bisect", "profile_at", "ramp_dist", "ramp_nodes",
           "ramp_time", "reach", "reach_v"]

#: 2-point Gauss–Legendre nodes and weights on [−1, 1], per piece of a ramp
GL_X, GL_W = np.polynomial.legendre.leggauss(2)


def ramp_time(dv, a, j, consts=None):
    """Duration [s] of a symmetric S-curve speed change of |dv| under accel a and jerk j.
    ``consts``: (a²/j, a/j) when the caller has them (a loop over the same legs)."""
    c, aj = (a * a / j, a / j) if consts is None else consts
    dv = np.abs(dv)
    return np.where(dv >= c, dv / a + aj, 2.0 * np.sqrt(dv / j))


def ramp_dist(u, w, a, j, consts=None):
    """Distance [m] of a speed change u → w (symmetric: mean speed · duration)."""
    return 0.5 * (u + w) * ramp_time(w - u, a, j, consts)


def peak_bisect(u, w, a, j, L, lo, hi, iters: int = 40):
    """The largest vp in [lo, hi] with ``ramp_dist(u, vp) + ramp_dist(vp, w) <= L``, by
    bisection (``iters`` halvings; returns the feasible end), with `ramp_dist`'s arithmetic
    (the same bits) and its per-leg constants taken once."""
    # both ramps in one array, rows u → vp and vp → w (|w − vp| = |vp − w|, bit for bit)
    ends = np.stack([u, w])
    consts = (a * a / j, a / j)
    for _ in range(iters):
        mid = 0.5 * (lo + hi)
        dist = 0.5 * (ends + mid) * ramp_time(mid - ends, a, j, consts)
        ok = dist[0] + dist[1] <= L
        lo = np.where(ok, mid, lo)
        hi = np.where(ok, hi, mid)
    return lo


def reach(u: float, dist: float, a: float, j: float) -> float:
    """Highest speed reachable from u within `dist` [m] (closed form of ramp_dist = dist)."""
    if dist <= 0:
        return u
    c = a * a / j
    # full ramp: w² + w·c + (u·c − u² − 2a·dist) = 0
    disc = c * c - 4.0 * (u * c - u * u - 2.0 * a * dist)
    w = 0.5 * (-c + math.sqrt(max(disc, 0.0)))
    if w - u >= c:
        return w
    # partial ramp: s³ + 2u·s − dist·√j = 0, s = √(w − u)
    p, q = 2.0 * u, -dist * math.sqrt(j)
    r = math.sqrt(q * q / 4.0 + p**3 / 27.0)
    s = math.copysign(abs(-q / 2 + r) ** (1 / 3), -q / 2 + r) + math.copysign(
        abs(-q / 2 - r) ** (1 / 3), -q / 2 - r)
    for _ in range(2):  # Newton polish (Cardano's cancellation when u is tiny)
        s -= (s**3 + p * s + q) / (3 * s * s + p)
    return u + s * s


def reach_v(u, dist, a, j):
    """`reach` for arrays."""
    c = a * a / j
    disc = c * c - 4.0 * (u * c - u * u - 2.0 * a * dist)
    w_full = 0.5 * (-c + np.sqrt(np.maximum(disc, 0.0)))
    p, q = 2.0 * u, -dist * np.sqrt(j)
    r = np.sqrt(q * q / 4.0 + p**3 / 27.0)
    s = np.cbrt(-q / 2 + r) + np.cbrt(-q / 2 - r)
    with np.errstate(divide="ignore", invalid="ignore"):
        for _ in range(2):  # Newton polish (Cardano's cancellation when u is tiny)
            s = np.where(s > 0, s - (s**3 + p * s + q) / (3 * s * s + p), s)
    w = np.where(w_full - u >= c, w_full, u + s * s)
    return np.where(dist > 0, w, u)


def limit_passes(cap: np.ndarray, L: np.ndarray, a: np.ndarray, j: np.ndarray) -> np.ndarray:
    """Vertex speeds no leg's S-curve can violate: forward (accelerating) and backward (braking)
    passes, as vectorised relaxation sweeps (a sequential sweep when chains run long)."""
    cap = cap.copy()
    for _ in range(30):
        new = cap.copy()
        # the reach from u is never below u: only a leg that speeds up (slows down) can lower
        # its end (start) cap, forwards (backwards); a stop's zero cap never falls
        i = np.flatnonzero(cap[1:] > cap[:-1])
        new[1:][i] = np.minimum(new[1:][i], reach_v(cap[:-1][i], L[i], a[i], j[i]))
        k = np.flatnonzero(cap[:-1] > cap[1:])
        new[:-1][k] = np.minimum(new[:-1][k], reach_v(cap[1:][k], L[k], a[k], j[k]))
        if np.array_equal(new, cap):
            return cap
        cap = new
    capl, Ll, al, jl = cap.tolist(), L.tolist(), a.tolist(), j.tolist()
    for i in range(len(Ll)):
        r = reach(capl[i], Ll[i], al[i], jl[i])
        if r < capl[i + 1]:
            capl[i + 1] = r
    for i in range(len(Ll) - 1, -1, -1):
        r = reach(capl[i + 1], Ll[i], al[i], jl[i])
        if r < capl[i]:
            capl[i] = r
    return np.asarray(capl)


def ramp_nodes(u, w, a, j):
    """Gauss–Legendre nodes of u → w ramps (per leg): (weights [s], speed [m/s], accel [m/s²])
    each of shape (n_legs, 6)."""
    dv = np.abs(w - u)
    sgn = np.where(w >= u, 1.0, -1.0)
    full = dv >= a * a / j
    tj = np.where(full, a / j, np.sqrt(dv / j))
    am = j * tj
    ta = np.where(full, dv / a - a / j, 0.0)
    x = 0.5 * (GL_X + 1.0)  # nodes on [0, 1]
    wts, spd, acc = [], [], []
    # jerk up
    tau = tj[:, None] * x
    wts.append(0.5 * tj[:, None] * GL_W)
    spd.append(u[:, None] + sgn[:, None] * j[:, None] * tau**2 / 2)
    acc.append(sgn[:, None] * j[:, None] * tau)
    v1 = u + sgn * j * tj**2 / 2
    # constant acceleration
    tau = ta[:, None] * x
    wts.append(0.5 * ta[:, None] * GL_W)
    spd.append(v1[:, None] + sgn[:, None] * am[:, None] * tau)
    acc.append(np.broadcast_to(sgn[:, None] * am[:, None], tau.shape))
    v2 = v1 + sgn * am * ta
    # jerk down
    tau = tj[:, None] * x
    wts.append(0.5 * tj[:, None] * GL_W)
    spd.append(v2[:, None] + sgn[:, None] * (am[:, None] * tau - j[:, None] * tau**2 / 2))
    acc.append(sgn[:, None] * (am[:, None] - j[:, None] * tau))
    return np.hstack(wts), np.hstack(spd), np.hstack(acc)


def profile_at(tau, u, vp, w, a, j, L):
    """Speed and acceleration along one leg at times `tau` [s] from its start."""
    t1 = float(ramp_time(vp - u, a, j))
    d1 = float(ramp_dist(u, vp, a, j))
    d3 = float(ramp_dist(vp, w, a, j))
    t2 = max(L - d1 - d3, 0.0) / vp if vp > 0 else 0.0

    def ramp(t, v0, v1):
        dv = abs(v1 - v0)
        sg = 1.0 if v1 >= v0 else -1.0
        if dv <= 0:
            return np.full_like(t, v0), np.zeros_like(t)
        full = dv >= a * a / j
        tj = a / j if full else math.sqrt(dv / j)
        am = j * tj
        ta = dv / a - a / j if full else 0.0
        t = np.clip(t, 0.0, 2 * tj + ta)
        v = np.where(t < tj, v0 + sg * j * t**2 / 2,
                     np.where(t < tj + ta, v0 + sg * (j * tj**2 / 2 + am * (t - tj)),
                              v1 - sg * j * (2 * tj + ta - t) ** 2 / 2))
        acc = np.where(t < tj, sg * j * t, np.where(t < tj + ta, sg * am,
                                                    sg * j * (2 * tj + ta - t)))
        return v, acc

    v_a, a_a = ramp(tau, u, vp)
    v_d, a_d = ramp(tau - t1 - t2, vp, w)
    in_acc = tau < t1
    in_cru = (tau >= t1) & (tau < t1 + t2)
    spd = np.where(in_acc, v_a, np.where(in_cru, vp, v_d))
    acc = np.where(in_acc, a_a, np.where(in_cru, 0.0, a_d))
    return spd, acc
