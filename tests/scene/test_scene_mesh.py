"""Mesh obstacles against the equivalent Box (a box mesh written by trimesh)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from eaoa.errors import ScenarioError
from eaoa.scene import Box, Mesh

trimesh = pytest.importorskip("trimesh")


@pytest.fixture(scope="module")
def pair(tmp_path_factory):
    """A 4 × 2 × 3 box mesh (centred at the origin in the file) and the same solid as a Box, after
    scale 1.5, yaw 30°, and a move to (10, −5, 2)."""
    path = tmp_path_factory.mktemp("mesh") / "box.stl"
    trimesh.creation.box(extents=(4.0, 2.0, 3.0)).export(path)
    mesh = Mesh(str(path), x=10.0, y=-5.0, z=2.0, scale=1.5, yaw=30.0)
    a = math.radians(30.0)
    rot = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
    corners = np.array([[-3.0, -1.5], [3.0, -1.5], [3.0, 1.5], [-3.0, 1.5]]) @ rot.T + [10.0, -5.0]
    box = Box(tuple(map(tuple, corners)), 2.0 - 2.25, 2.0 + 2.25)
    return mesh, box


def test_bounds_and_footprint(pair):
    mesh, box = pair
    np.testing.assert_allclose(mesh.bounds(), box.bounds(), atol=1e-9)
    assert mesh.footprint().symmetric_difference(box.footprint()).area < 1e-9
    assert mesh.footprint(0.5).area == pytest.approx(box.footprint(0.5).area, rel=1e-6)


def test_distance_and_contains(pair):
    mesh, box = pair
    rng = np.random.default_rng(11)
    p = rng.uniform([0, -15, -5], [20, 5, 9], (400, 3))
    np.testing.assert_allclose(mesh.distance(p), box.distance(p), atol=1e-9)
    np.testing.assert_array_equal(mesh.contains(p), box.contains(p))


def test_segment_distance(pair):
    mesh, box = pair
    rng = np.random.default_rng(12)
    p0 = rng.uniform([0, -15, -5], [20, 5, 9], (30, 3))
    p1 = p0 + rng.uniform(-6, 6, (30, 3))
    np.testing.assert_allclose(mesh.segment_distance(p0, p1), box.segment_distance(p0, p1),
                               atol=1e-6)


def test_silhouette_and_extent(pair):
    mesh, box = pair
    for ang in (0.0, 1.0, 2.5):
        d = (math.cos(ang), math.sin(ang))
        a = mesh.silhouette(d, (0.0, 0.0))
        b = box.silhouette(d, (0.0, 0.0))
        assert a.symmetric_difference(b).area < 1e-6
        np.testing.assert_allclose(mesh.along_extent(d, (0, 0)), box.along_extent(d, (0, 0)))
        assert mesh.silhouette(d, (0, 0), inflate=0.4).area == pytest.approx(
            box.silhouette(d, (0, 0), inflate=0.4).area, rel=1e-6)


def test_unreadable_mesh_is_a_scenario_error(tmp_path):
    bad = tmp_path / "bad.stl"
    bad.write_text("not a mesh")
    with pytest.raises(ScenarioError, match="mesh"):
        Mesh(str(bad)).bounds()
