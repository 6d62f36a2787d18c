"""The depth camera against each solid's own distance (SPEC §19): every hit lies on the solid's
surface, the ray is outside it just before, and a ray without a hit meets nothing within range."""

from __future__ import annotations

import math

import numpy as np
import pytest

from eaoa.online.camera import _rays_world, render_depth, sensor
from eaoa.online.types import CameraSpec
from eaoa.scene.raster import HeightGrid, RasterPrisms
from eaoa.scene.solids import Box, Cylinder, Mesh, Palm, Plate, Tree

CAM = CameraSpec(80, 60, 87.0, 20.0, 10.0)
POSE = (np.array([0.0, 0.3, 5.0]), math.radians(8.0))


def _mesh(tmp_path):
    trimesh = pytest.importorskip("trimesh")
    f = tmp_path / "tower.stl"
    m = trimesh.creation.cylinder(radius=1.0, height=6.0, sections=12)
    m.export(f)
    return Mesh(str(f), x=9.0, y=-4.0, z=3.0)


def _raster():
    top = np.array([[0.0, 4.0, 6.0], [3.0, 0.0, 7.0]])
    grid = HeightGrid(top=top, base=np.zeros_like(top), x0=11.0, y0=2.0, res=1.5)
    return RasterPrisms(grid, "dsm", block_cells=2).blocks


SOLIDS = {
    "box (non-convex)": lambda tmp: [Box(((6, -3), (9, -3), (9, 3), (7.5, 0.5), (6, 3)), 0, 12)],
    "cylinder": lambda tmp: [Cylinder(5, 2.5, 0.3, 0, 15)],
    "tree": lambda tmp: [Tree(10, -5, 12, 0.3, 2.5, 4)],
    "palm": lambda tmp: [Palm(8, 4, 9, 0.2, 2.0, 7.5)],
    "plate": lambda tmp: [Plate(7, 1.5, 3, 0.2, 30, 3, 6, (-1, 1))],
    "mesh": lambda tmp: [_mesh(tmp)],
    "raster prisms": lambda tmp: list(_raster()),
}


@pytest.mark.parametrize("kind", list(SOLIDS))
def test_every_ray_depth_agrees_with_the_solids_own_distance(kind, tmp_path):
    solids = SOLIDS[kind](tmp_path)
    o, yaw = POSE
    depth = render_depth(CAM, o, yaw, [(s, (0.0, 0.0)) for s in solids])
    dirs = _rays_world(CAM, yaw)
    lam = depth.reshape(-1)
    hit = np.isfinite(lam)
    assert hit.sum() > 20, "the solid is in view"

    def dist(p):
        return np.min([s.distance(p) for s in solids], axis=0)

    on = o + lam[hit, None] * dirs[hit]
    assert dist(on).max() < 1e-6  # the hit is on the surface
    before = o + (lam[hit, None] - 1e-3) * dirs[hit]
    assert dist(before).min() > 0.0  # and the ray was outside just before it
    # a ray without a hit stays out of every solid up to the range (sampled every 10 cm:
    # the thinnest part, the plate, is 20 cm thick)
    miss = np.flatnonzero(~hit)[:: 25 if kind == "mesh" else 5]
    steps = np.arange(0.05, CAM.range_m, 0.1)
    pts = o + steps[None, :, None] * dirs[miss][:, None, :]
    assert dist(pts.reshape(-1, 3)).min() > 0.0


def test_a_moving_solid_is_rendered_where_its_offset_puts_it():
    c = Cylinder(8, 0.3, 0.5, 0, 10)
    o, yaw = POSE
    moved = render_depth(CAM, o, yaw, [(c, (0.0, 3.0))])
    there = render_depth(CAM, o, yaw, [(Cylinder(8, 3.3, 0.5, 0, 10), (0.0, 0.0))])
    np.testing.assert_allclose(moved, there, atol=1e-9)


def test_the_sensor_adds_noise_growing_with_the_square_of_depth():
    cam = CameraSpec(200, 150, 87.0, 30.0, 10.0, noise=0.002, dropout=0.0, quantum=0.0)
    exact = np.full((150, 200), 10.0)
    exact[:, 100:] = 20.0
    got = sensor(exact, cam, np.random.default_rng(3))
    err_near = (got[:, :100] - 10.0).std()
    err_far = (got[:, 100:] - 20.0).std()
    assert err_near == pytest.approx(0.002 * 100, rel=0.1)
    assert err_far == pytest.approx(0.002 * 400, rel=0.1)


def test_dropouts_and_quantisation():
    cam = CameraSpec(100, 100, 87.0, 30.0, 10.0, noise=0.0, dropout=0.1, quantum=0.01)
    exact = np.full((100, 100), 7.123456)
    got = sensor(exact, cam, np.random.default_rng(0))
    gone = ~np.isfinite(got)
    assert 0.05 < gone.mean() < 0.15
    np.testing.assert_allclose(got[~gone], 7.12, atol=1e-5)


def test_meshes_cast_by_embree_and_by_the_own_kernel_agree(tmp_path):
    from eaoa.online.camera import embree_available

    if not embree_available():
        pytest.skip("embreex is not installed")
    (mesh,) = SOLIDS["mesh"](tmp_path)
    o, yaw = POSE
    a = render_depth(CAM, o, yaw, [(mesh, (0.0, 0.0))], embree=True)
    b = render_depth(CAM, o, yaw, [(mesh, (0.0, 0.0))], embree=False)
    assert np.array_equal(np.isfinite(a), np.isfinite(b))
    np.testing.assert_allclose(a[np.isfinite(a)], b[np.isfinite(b)], atol=1e-6)
