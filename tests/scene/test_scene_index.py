"""Scene queries against brute force over every obstacle."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import Polygon

from eaoa.scene import Box, Cylinder, Mesh, Palm, Plate, Scene, Tree


def random_obstacles(seed: int, n: int, extent: float = 100.0) -> list:
    rng = np.random.default_rng(seed)
    obs = []
    for i in range(n):
        x, y = rng.uniform(0, extent, 2)
        k = i % 5
        if k == 0:
            w, h = rng.uniform(2, 10, 2)
            obs.append(Box(((x, y), (x + w, y), (x + w, y + h), (x, y + h)), 0.0,
                           float(rng.uniform(3, 25))))
        elif k == 1:
            obs.append(Box(((x, y), (x + 8, y), (x + 8, y + 3), (x + 3, y + 3), (x + 3, y + 8),
                            (x, y + 8)), float(rng.uniform(0, 3)), float(rng.uniform(5, 20))))
        elif k == 2:
            obs.append(Tree(x, y, float(rng.uniform(6, 14)), 0.25, float(rng.uniform(1, 3)), 4.0))
        elif k == 3:
            obs.append(Cylinder(x, y, float(rng.uniform(0.1, 0.6)), 0.0, float(rng.uniform(4, 12))))
        else:
            obs.append(Plate(x, y, 6.0, 0.2, float(rng.uniform(0, 180)), 8.0, 12.0, (-2.0, 2.0)))
    return obs


OBS = [*random_obstacles(1, 30, extent=70.0), Palm(35.0, 35.0, 15.0, 0.3, 3.0, 12.0)]
SCENE = Scene(OBS)


def brute_segments(obs, p0, p1):
    return np.min([o.segment_distance(p0, p1) for o in obs], axis=0)


xy = st.floats(-10, 80, allow_nan=False)
z = st.floats(0, 30, allow_nan=False)
pt = st.tuples(xy, xy, z)


@settings(max_examples=20, deadline=None)
@given(segs=st.lists(st.tuples(pt, pt), min_size=1, max_size=10))
def test_segment_clearance_equals_brute_force(segs):
    p0 = np.array([s[0] for s in segs])
    p1 = np.array([s[1] for s in segs])
    np.testing.assert_allclose(SCENE.segment_clearance(p0, p1), brute_segments(OBS, p0, p1),
                               atol=1e-9)


@settings(max_examples=20, deadline=None)
@given(segs=st.lists(st.tuples(pt, pt), min_size=1, max_size=10),
       cap=st.floats(0.1, 20.0))
def test_capped_clearance_is_exact_below_the_cap(segs, cap):
    p0 = np.array([s[0] for s in segs])
    p1 = np.array([s[1] for s in segs])
    got = SCENE.segment_clearance(p0, p1, max_distance=cap)
    ref = brute_segments(OBS, p0, p1)
    below = ref <= cap
    np.testing.assert_allclose(got[below], ref[below], atol=1e-9)
    assert np.all(np.isinf(got[~below]) | (got[~below] > cap))


def test_many_short_segments_and_points_equal_brute_force():
    rng = np.random.default_rng(5)
    p0 = np.column_stack([rng.uniform(-5, 75, (300, 2)), rng.uniform(0, 20, 300)])
    p1 = p0 + rng.uniform(-8, 8, (300, 3))
    np.testing.assert_allclose(SCENE.segment_clearance(p0, p1), brute_segments(OBS, p0, p1),
                               atol=1e-9)
    ref = np.min([o.distance(p0) for o in OBS], axis=0)
    np.testing.assert_allclose(SCENE.point_clearance(p0), ref, atol=1e-12)


def test_path_clearance_is_the_least_over_its_segments():
    pts = np.array([[0.0, 0.0, 10.5], [40.0, 60.0, 10.5], [100.0, 60.0, 10.5], [100.0, 0.0, 5.0]])
    ref = brute_segments(OBS, pts[:-1], pts[1:]).min()
    assert SCENE.path_clearance(pts) == pytest.approx(ref, abs=1e-9)
    assert SCENE.path_clearance(pts[:1]) == pytest.approx(
        min(o.distance(pts[:1])[0] for o in OBS))


@settings(max_examples=40, deadline=None)
@given(path=st.lists(pt, min_size=2, max_size=12))
def test_path_clearance_equals_brute_force(path):
    """Only the least over the segments is searched for exactly (a pair whose lower bound
    exceeds any segment's end-point distance is skipped): still the brute-force least."""
    pts = np.array(path)
    ref = brute_segments(OBS, pts[:-1], pts[1:]).min()
    assert SCENE.path_clearance(pts) == pytest.approx(ref, abs=1e-7)


@settings(max_examples=40, deadline=None)
@given(path=st.lists(pt, min_size=2, max_size=8), upto=st.floats(0.05, 25.0))
def test_path_clearance_below_a_bound_is_exact_below_it(path, upto):
    pts = np.array(path)
    ref = brute_segments(OBS, pts[:-1], pts[1:]).min()
    got = SCENE.path_clearance(pts, upto=upto)
    if ref < upto - 1e-7:
        assert got == pytest.approx(ref, abs=1e-7)
    else:
        assert got >= upto - 1e-7


@pytest.mark.parametrize("lift", [0.0, 70.0])
def test_path_clearance_near_and_beyond_its_first_reach(lift):
    """A path among the obstacles (least clearance within the first reach) and one 70 m higher, far above
    them (beyond it: the whole search) — both the least over brute force."""
    rng = np.random.default_rng(11)
    pts = np.column_stack([rng.uniform(-5, 75, (40, 2)), rng.uniform(2, 20, 40) + lift])
    ref = brute_segments(OBS, pts[:-1], pts[1:]).min()
    assert (ref > 10.0) == (lift > 0)
    assert SCENE.path_clearance(pts) == pytest.approx(ref, abs=1e-9)


@settings(max_examples=25, deadline=None)
@given(segs=st.lists(st.tuples(pt, pt), min_size=1, max_size=6), cap=st.floats(0.1, 20.0),
       order=st.permutations(range(4)))
def test_a_repeated_query_gets_the_first_answer_back_whatever_came_between(segs, cap, order):
    """The scene keeps its clearance answers by query (`Scene._clearance`): asked again, in
    any order among other queries, each answer equals a fresh scene's, and the caller may
    write into what it got without changing a later answer."""
    p0 = np.array([s[0] for s in segs])
    p1 = np.array([s[1] for s in segs])
    path = np.vstack([p0, p1[-1:]])
    queries = [
        lambda sc: sc.segment_clearance(p0, p1),
        lambda sc: sc.segment_clearance(p0, p1, cap),
        lambda sc: sc.segments_clear(p0, p1, cap),
        lambda sc: np.array([sc.path_clearance(path, upto=cap)]),
    ]
    fresh = [q(Scene(OBS)) for q in queries]
    scene = Scene(OBS)
    for _ in range(2):
        for k in order:
            got = queries[k](scene)
            np.testing.assert_array_equal(got, fresh[k])
            got[...] = 0  # the caller's copy, not the kept answer


@settings(max_examples=40, deadline=None)
@given(segs=st.lists(st.tuples(pt, pt), min_size=2, max_size=12), cap=st.floats(0.1, 6.0),
       split=st.integers(1, 11), seed=st.integers(0, 2**16))
def test_a_segments_answer_is_its_own_whichever_query_asks_it(segs, cap, split, seed):
    """`segments_clear` answers each segment alone: the same booleans asked one by one, in two
    batches or shuffled into one (the walk reuses the answers its batched first-choice query
    got for the failing candidate `bypass_run` then starts from)."""
    p0 = np.array([s[0] for s in segs])
    p1 = np.array([s[1] for s in segs])
    whole = Scene(OBS).segments_clear(p0, p1, cap, 1e-9)
    alone = np.array([Scene(OBS).segments_clear(p0[i:i + 1], p1[i:i + 1], cap, 1e-9)[0]
                      for i in range(len(p0))])
    k = min(split, len(p0) - 1)
    scene = Scene(OBS)
    halves = np.concatenate([scene.segments_clear(p0[:k], p1[:k], cap, 1e-9),
                             scene.segments_clear(p0[k:], p1[k:], cap, 1e-9)])
    perm = np.random.default_rng(seed).permutation(len(p0))
    shuffled = np.empty(len(p0), dtype=bool)
    shuffled[perm] = Scene(OBS).segments_clear(p0[perm], p1[perm], cap, 1e-9)
    np.testing.assert_array_equal(alone, whole)
    np.testing.assert_array_equal(halves, whole)
    np.testing.assert_array_equal(shuffled, whole)


def test_the_kept_answers_stay_bounded(monkeypatch):
    """A long run of distinct queries keeps at most `_MEMO_QUERIES` answers, and every answer
    stays the brute-force one as the memo starts again."""
    from eaoa.scene import index

    monkeypatch.setattr(index, "_MEMO_QUERIES", 5)
    scene = Scene(OBS)
    rng = np.random.default_rng(3)
    for _ in range(17):
        p0, p1 = rng.uniform(-5, 75, (2, 3, 3))
        np.testing.assert_allclose(scene.segment_clearance(p0, p1), brute_segments(OBS, p0, p1),
                                   atol=1e-9)
        assert len(scene._memo) <= 5


def test_empty_scene():
    s = Scene([])
    assert np.all(np.isinf(s.segment_clearance(np.zeros((3, 3)), np.ones((3, 3)))))
    assert s.path_clearance(np.zeros((2, 3))) == math.inf
    assert s.near((0, 0, 0), (1, 1, 1), 5.0) == []
    assert s.in_corridor((0, 0), (1, 0), 0, 10, 2) == []


@settings(max_examples=20, deadline=None)
@given(a=pt, b=pt, radius=st.floats(0.0, 15.0))
def test_near_equals_brute_force(a, b, radius):
    p0, p1 = np.array([a]), np.array([b])
    ref = [j for j, o in enumerate(OBS) if o.segment_distance(p0, p1)[0] <= radius]
    assert SCENE.near(a, b, radius) == ref


def _exact_footprint_distance(o, strip: Polygon) -> float:
    """2-D distance from the strip to the obstacle's exact top view, from its fields."""
    if isinstance(o, Box):
        return strip.distance(Polygon(o.footprint_xy))
    if isinstance(o, Cylinder):
        return max(strip.distance(shapely.Point(o.x, o.y)) - o.radius, 0.0)
    if isinstance(o, Tree):
        return max(strip.distance(shapely.Point(o.x, o.y)) - max(o.trunk_radius, o.crown_radius),
                   0.0)
    a = math.radians(o.yaw)
    u = np.array([math.cos(a), math.sin(a)])
    n = np.array([-math.sin(a), math.cos(a)])
    c = np.array([o.x, o.y])
    board = Polygon([c - 3 * u - 0.1 * n, c + 3 * u - 0.1 * n, c + 3 * u + 0.1 * n,
                     c - 3 * u + 0.1 * n])
    d = strip.distance(board)
    for off in o.posts:
        d = min(d, max(strip.distance(shapely.Point(*(c + off * u))) - o.post_radius, 0.0))
    return d


@settings(max_examples=40, deadline=None)
@given(ox=xy, oy=xy, ang=st.floats(0, 2 * math.pi), t0=st.floats(-20, 20), w=st.floats(0, 40),
       hw=st.floats(0.1, 10))
def test_in_corridor_equals_brute_force(ox, oy, ang, t0, w, hw):
    d = np.array([math.cos(ang), math.sin(ang)])
    r = np.array([d[1], -d[0]])
    o = np.array([ox, oy])
    strip = Polygon([o + t0 * d - hw * r, o + (t0 + w) * d - hw * r, o + (t0 + w) * d + hw * r,
                     o + t0 * d + hw * r])
    dist = np.array([_exact_footprint_distance(ob, strip) for ob in OBS])
    got = set(SCENE.in_corridor((ox, oy), d, t0, t0 + w, hw))
    assert {j for j in range(len(OBS)) if dist[j] == 0.0} <= got
    assert got <= {j for j in range(len(OBS)) if dist[j] <= 1e-9}


def test_in_corridor_picks_the_obstacles_ahead():
    s = Scene([Cylinder(10.0, 0.0, 1.0, 0.0, 5.0), Cylinder(10.0, 4.0, 1.0, 0.0, 5.0),
               Cylinder(-10.0, 0.0, 1.0, 0.0, 5.0)])
    assert s.in_corridor((0.0, 0.0), (1.0, 0.0), 0.0, 20.0, 2.0) == [0]
    assert s.in_corridor((0.0, 0.0), (1.0, 0.0), 0.0, 20.0, 3.0) == [0, 1]
    assert s.in_corridor((0.0, 0.0), (-1.0, 0.0), 0.0, 20.0, 3.0) == [2]


def test_scene_with_a_mesh(tmp_path):
    trimesh = pytest.importorskip("trimesh")
    path = tmp_path / "b.stl"
    trimesh.creation.box(extents=(2.0, 2.0, 2.0)).export(path)
    mesh = Mesh(str(path), x=5.0, y=5.0, z=1.0)
    box = Box(((4, 4), (6, 4), (6, 6), (4, 6)), 0.0, 2.0)
    obs = [Cylinder(0.0, 0.0, 0.5, 0.0, 3.0), mesh]
    p0 = np.array([[5.0, 0.0, 1.0], [0.0, 5.0, 4.0]])
    p1 = np.array([[5.0, 10.0, 1.0], [10.0, 5.0, 4.0]])
    got = Scene(obs).segment_clearance(p0, p1)
    ref = np.minimum(obs[0].segment_distance(p0, p1), box.segment_distance(p0, p1))
    np.testing.assert_allclose(got, ref, atol=1e-6)
