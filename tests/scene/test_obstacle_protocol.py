"""The obstacle contract (`eaoa.scene.common.Obstacle` and its extra protocols): every solid
family fulfils it with the protocol's own signatures, and a solid written outside the package
that offers only the contract is indexed and measured exactly by `eaoa.scene.Scene`."""

from __future__ import annotations

import inspect
from dataclasses import dataclass

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import Point, Polygon

from eaoa.scene import Box, Cylinder, Mesh, Palm, Plate, Scene, Tree
from eaoa.scene.common import (
    BandFootprint,
    BatchedSolid,
    ConvexUnion,
    Obstacle,
    SilhouettePieces,
    as_points,
    conforms,
    label,
    track_frame,
)
from eaoa.scene.raster import HeightGrid, RasterBlock, RasterPrisms

PROTOCOLS = (Obstacle, ConvexUnion, SilhouettePieces, BatchedSolid, BandFootprint)


def _raster_block() -> RasterBlock:
    top = np.full((3, 4), np.nan)
    top[1, 1:3] = 6.0
    return RasterPrisms(HeightGrid(top, np.zeros_like(top), 0.0, 0.0, 1.0), kind="dsm").blocks[0]


SOLIDS = {
    "box": (Box(((0, 0), (2, 0), (2, 1), (0, 1)), 0.0, 3.0), {Obstacle, ConvexUnion, SilhouettePieces}),
    "cylinder": (Cylinder(0.0, 0.0, 0.3, 0.0, 4.0), {Obstacle, ConvexUnion, SilhouettePieces}),
    "tree": (Tree(0.0, 0.0, 9.0, 0.2, 2.0, 5.0), {Obstacle, ConvexUnion, SilhouettePieces}),
    "palm": (Palm(0.0, 0.0, 8.0, 0.2, 2.0, 1.0), {Obstacle, ConvexUnion, SilhouettePieces}),
    "plate": (Plate(0.0, 0.0, 3.0, 0.1, 20.0, 1.0, 2.0, (-0.5, 0.5), 0.05), {Obstacle, ConvexUnion, SilhouettePieces}),
    # a mesh conforms by its class: the file is not read here
    "mesh": (Mesh("never-read.stl"), {Obstacle, SilhouettePieces}),
    "raster block": (_raster_block(), {Obstacle, BatchedSolid, BandFootprint}),
}


@pytest.mark.parametrize("name", SOLIDS)
def test_every_family_fulfils_exactly_its_protocols(name):
    solid, expected = SOLIDS[name]
    for proto in PROTOCOLS:
        assert isinstance(solid, proto) == (proto in expected), (name, proto.__name__)
        assert conforms(solid, proto) == (proto in expected), (name, proto.__name__)


def _members(proto: type) -> dict[str, inspect.Signature]:
    out = {}
    for klass in proto.__mro__:
        if klass in (object,) or not getattr(klass, "_is_protocol", False):
            continue
        for key, value in vars(klass).items():
            if inspect.isfunction(value) and not key.startswith("_"):
                out.setdefault(key, inspect.signature(value))
    return out


@pytest.mark.parametrize("name", SOLIDS)
def test_every_family_takes_the_protocols_arguments(name):
    """Same parameter names, order and defaults as the protocol: a caller written against the
    contract (keywords included) works with every solid."""
    solid, expected = SOLIDS[name]
    for proto in expected:
        for key, want in _members(proto).items():
            got = inspect.signature(getattr(type(solid), key))
            strip = [(p.name, p.default) for p in want.parameters.values()]
            have = [(p.name, p.default) for p in got.parameters.values()]
            assert have == strip, f"{name}.{key}{got} differs from {proto.__name__}.{key}{want}"


SHAPES = {k: v[0] for k, v in SOLIDS.items() if k != "mesh"}  # (a mesh needs its file)
unit = st.floats(-1, 1, allow_nan=False).filter(lambda x: abs(x) > 0.05)


def _same(a, b, tol=1e-9) -> bool:
    return a.symmetric_difference(b).area <= tol * max(a.area, b.area, 1.0)


@pytest.mark.parametrize("name", SHAPES)
@settings(max_examples=40, deadline=None)
@given(dx=unit, dy=unit, ox=st.floats(-3, 3), oy=st.floats(-3, 3),
       t0=st.floats(-4, 4), width=st.floats(0, 6), c=st.floats(0, 1.5))
def test_silhouette_contract_the_heatmap_relies_on(name, dx, dy, ox, oy, t0, width, c):
    """silhouette(c, span) is silhouette(0, span widened by c) buffered by c; where a solid
    offers pieces, their union is its plain silhouette."""
    solid = SHAPES[name]
    d, o, span = (dx, dy), (ox, oy), (t0, t0 + width)
    wide = (t0 - c, t0 + width + c)
    plain = solid.silhouette(d, o, 0.0, wide)
    inflated = solid.silhouette(d, o, c, span)
    assert _same(inflated, plain.buffer(c, quad_segs=16) if c > 0 else plain)
    if conforms(solid, SilhouettePieces):
        pieces = solid.silhouette_pieces(d, o, wide)
        assert _same(shapely.union_all(pieces) if pieces else Polygon(), plain)


def test_label_names_a_solid_by_kind_and_name():
    assert label(Cylinder(0, 0, 1, 0, 2, name="pole 3")) == "cylinder 'pole 3'"
    assert label(Cylinder(0, 0, 1, 0, 2)) == "cylinder"


@dataclass(frozen=True)
class Ball:
    """A sphere written only against the contract (no parts, no owner): exact closed forms."""

    x: float
    y: float
    z: float
    r: float
    name: str = ""
    kind: str = "ball"

    @property
    def _c(self) -> np.ndarray:
        return np.array([self.x, self.y, self.z])

    def bounds(self):
        return (self.x - self.r, self.y - self.r, self.z - self.r,
                self.x + self.r, self.y + self.r, self.z + self.r)

    def footprint(self, inflate=0.0):
        return Point(self.x, self.y).buffer(self.r + inflate, quad_segs=64)

    def distance(self, points):
        return np.maximum(np.linalg.norm(as_points(points) - self._c, axis=1) - self.r, 0.0)

    def contains(self, points):
        return np.linalg.norm(as_points(points) - self._c, axis=1) <= self.r

    def segment_distance(self, p0, p1):
        a, b = as_points(p0), as_points(p1)
        ab = b - a
        den = np.einsum("ij,ij->i", ab, ab)
        t = np.where(den > 0, np.einsum("ij,ij->i", self._c - a, ab) / np.where(den > 0, den, 1), 0)
        q = a + np.clip(t, 0.0, 1.0)[:, None] * ab
        return np.maximum(np.linalg.norm(q - self._c, axis=1) - self.r, 0.0)

    def along_extent(self, direction_xy, origin_xy):
        d, _, o = track_frame(direction_xy, origin_xy)
        t = float((np.array([self.x, self.y]) - o) @ d)
        return t - self.r, t + self.r

    def silhouette(self, direction_xy, origin_xy, inflate=0.0, span=None):
        _, r, o = track_frame(direction_xy, origin_xy)
        s = float((np.array([self.x, self.y]) - o) @ r)
        return Point(s, self.z).buffer(self.r + inflate, quad_segs=64)


def test_a_solid_written_against_the_contract_is_an_obstacle():
    ball = Ball(0.0, 0.0, 5.0, 2.0)
    assert isinstance(ball, Obstacle)
    assert not conforms(ball, ConvexUnion) and not conforms(ball, BatchedSolid)


coord = st.floats(-15, 15, allow_nan=False, allow_infinity=False)


@settings(max_examples=150, deadline=None)
@given(a=st.tuples(coord, coord, st.floats(0, 12)), b=st.tuples(coord, coord, st.floats(0, 12)))
def test_the_scene_measures_a_contract_only_solid_exactly(a, b):
    """Beside packed convex solids and a raster block, the scene's least distance is the least
    of every solid's own segment distance (brute force over the solids)."""
    solids = [Ball(3.0, -2.0, 5.0, 2.0, name="ball"), SOLIDS["tree"][0], SOLIDS["box"][0],
              _raster_block()]
    scene = Scene(solids)
    p0, p1 = np.array([a]), np.array([b])
    want = min(float(s.segment_distance(p0, p1)[0]) for s in solids)
    got = float(scene.segment_clearance(p0, p1)[0])
    assert got == pytest.approx(want, abs=1e-6)
    reach = 3.0
    capped = float(scene.segment_clearance(p0, p1, max_distance=reach)[0])
    assert capped == (pytest.approx(want, abs=1e-6) if want <= reach else np.inf)


class OwnParts:
    """A `ConvexUnion` written outside the package: the contract and ``parts()``, delegated
    to a built-in solid, and nothing private of the package's classes."""

    def __init__(self, inner):
        self._inner = inner
        self.kind, self.name = inner.kind, "own"

    def parts(self):
        return self._inner.parts()

    def bounds(self):
        return self._inner.bounds()

    def footprint(self, inflate=0.0):
        return self._inner.footprint(inflate)

    def distance(self, points):
        return self._inner.distance(points)

    def contains(self, points):
        return self._inner.contains(points)

    def segment_distance(self, p0, p1):
        return self._inner.segment_distance(p0, p1)

    def along_extent(self, direction_xy, origin_xy):
        return self._inner.along_extent(direction_xy, origin_xy)

    def silhouette(self, direction_xy, origin_xy, inflate=0.0, span=None):
        return self._inner.silhouette(direction_xy, origin_xy, inflate, span)


@settings(max_examples=60, deadline=None)
@given(o=st.tuples(coord, coord), ang=st.floats(0, 2 * np.pi), t0=st.floats(-10, 10),
       w=st.floats(0, 20), hw=st.floats(0.1, 6))
def test_the_corridor_of_an_outside_convex_union_is_the_built_in_ones(o, ang, t0, w, hw):
    """The corridor reads a packed solid's top view from its parts alone: a solid written
    against `ConvexUnion` is found exactly where the built-in solid it copies is."""
    built_in = [SOLIDS[k][0] for k in ("tree", "plate", "box", "cylinder")]
    outside = [OwnParts(s) for s in built_in]
    assert all(conforms(s, ConvexUnion) for s in outside)
    d = (float(np.cos(ang)), float(np.sin(ang)))
    want = Scene(built_in).in_corridor(o, d, t0, t0 + w, hw)
    assert Scene(outside).in_corridor(o, d, t0, t0 + w, hw) == want
