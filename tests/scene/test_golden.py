"""The search along a segment (`golden_min` with its Lipschitz, curvature and chord bounds, and
its ``cutoff`` / ``accept`` early stops) against an oracle that knows nothing of it: the exact
point distance of each solid sampled densely along the segment, then refined by scipy's bounded
Brent search round the best sample."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import minimize_scalar
from test_scene_index import OBS

from eaoa.scene import Scene
from eaoa.scene.convex import golden_iterations, golden_min

SAMPLES = 2001


def oracle(o, p0: np.ndarray, p1: np.ndarray) -> float:
    """min over t ∈ [0, 1] of the distance from p0 + t (p1 − p0) to solid ``o`` [m]."""
    d = p1 - p0
    t = np.linspace(0.0, 1.0, SAMPLES)
    f = o.distance(p0 + t[:, None] * d)
    k = int(np.argmin(f))
    lo, hi = t[max(k - 1, 0)], t[min(k + 1, SAMPLES - 1)]
    res = minimize_scalar(lambda s: float(o.distance((p0 + s * d)[None])[0]), bounds=(lo, hi),
                          method="bounded", options={"xatol": 1e-12})
    return float(min(f[k], res.fun))


def _box_gap(o, a, b) -> float:
    """Distance between the segment's bounding box and the solid's: a lower bound of their
    distance (a solid farther than c can be left out of the least distance up to c)."""
    box = np.asarray(o.bounds(), dtype=float)
    gap = np.maximum(np.maximum(box[:3] - np.maximum(a, b), np.minimum(a, b) - box[3:]), 0.0)
    return float(np.hypot.reduce(gap))


xy = st.floats(-10, 80, allow_nan=False)
z = st.floats(0, 30, allow_nan=False)
pt = st.tuples(xy, xy, z)


@settings(max_examples=20, deadline=None)
@given(a=pt, b=pt, which=st.integers(0, len(OBS) - 1))
def test_a_solids_segment_distance_is_the_oracles(a, b, which):
    o = OBS[which]
    p0, p1 = np.array(a, dtype=float), np.array(b, dtype=float)
    got = float(o.segment_distance(p0[None], p1[None])[0])
    assert abs(got - oracle(o, p0, p1)) <= 1e-7


@settings(max_examples=25, deadline=None)
@given(segs=st.lists(st.tuples(pt, pt), min_size=1, max_size=4), c=st.floats(0.0, 12.0),
       tol=st.sampled_from([0.0, 1e-6, 0.05]))
def test_segments_clear_is_the_oracles_clearance_test(segs, c, tol):
    """Whether each segment keeps c − tol from every obstacle, as the oracle says (a value
    within 1e-7 of the bar may go either way: the search is exact to 1e-7)."""
    p0 = np.array([s[0] for s in segs], dtype=float)
    p1 = np.array([s[1] for s in segs], dtype=float)
    got = Scene(OBS).segments_clear(p0, p1, c, tol)
    ref = np.array([min((oracle(o, a, b) for o in OBS if _box_gap(o, a, b) <= c), default=np.inf)
                    for a, b in zip(p0, p1, strict=True)])
    sure = np.abs(ref - (c - tol)) > 1e-7
    np.testing.assert_array_equal(got[sure], ref[sure] >= c - tol)


def _hyperbolas(seed: int, n: int):
    """n convex distance-like functions of t ∈ [0, 1]: the distance from p0 + t·d to a ball
    (centre q, radius r) — convex, Lipschitz in t with the segment's length."""
    rng = np.random.default_rng(seed)
    p0 = rng.uniform(-20, 20, (n, 3))
    d = rng.uniform(-30, 30, (n, 3))
    q = rng.uniform(-20, 20, (n, 3))
    r = rng.uniform(0.0, 6.0, n)

    def f(t):
        x = p0 + t[:, None] * d - q
        return np.maximum(np.sqrt(np.einsum("ij,ij->i", x, x)) - r, 0.0)

    # exact minimum: the nearest point of the line clipped to the segment
    t_star = np.clip(np.einsum("ij,ij->i", q - p0, d) / np.einsum("ij,ij->i", d, d), 0.0, 1.0)
    return f, np.sqrt(np.einsum("ij,ij->i", d, d)), f(t_star)


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), bar=st.floats(0.0, 25.0))
def test_golden_min_stops_early_only_on_the_right_side_of_its_bars(seed, bar):
    """Exact to tol where no bar applies; with ``cutoff``, a value > cutoff only for a minimum
    > cutoff; with ``accept``, a value ≤ accept only for a minimum ≤ accept (an upper bound)."""
    n, tol = 40, 1e-7
    f, length, true = _hyperbolas(seed, n)
    iters = golden_iterations(float(length.max()), tol)
    _, exact = golden_min(f, n, iters, length=length, tol=tol)
    np.testing.assert_allclose(exact, true, atol=tol)
    _, cut = golden_min(f, n, iters, length=length, tol=tol, cutoff=bar)
    below = true <= bar - tol
    np.testing.assert_allclose(cut[below], true[below], atol=tol)
    assert np.all(cut >= true - tol)
    assert np.all(cut[true > bar + tol] > bar)
    _, acc = golden_min(f, n, iters, length=length, tol=tol, accept=bar)
    above = true > bar + tol
    np.testing.assert_allclose(acc[above], true[above], atol=tol)
    assert np.all(acc >= true - tol)
    assert np.all((acc <= bar) == (true <= bar) | (np.abs(true - bar) <= tol))
