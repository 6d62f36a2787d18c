"""The true world (SPEC §19): the map displaced by --map-error, pop-ups, moving obstacles, and
collisions counted against it with each solid's own distance (moving ones at their time)."""

from __future__ import annotations

import numpy as np
import pytest

from eaoa.errors import ScenarioError
from eaoa.online.run import _figures
from eaoa.online.world import MovingObstacle, World, build_world, read_obstacle_file
from eaoa.scenario import load_scenario
from eaoa.scene.solids import Box, Cylinder

from .scenes import obstacle_file, scenario_file


def test_collisions_are_the_samples_within_clearance_of_a_true_solid_at_their_time():
    box = Box(((10, -1), (12, -1), (12, 1), (10, 1)), 0, 8)
    mover = MovingObstacle(Cylinder(20, -10, 0.5, 0, 8), velocity=(0.0, 1.0))  # y = -10 + t
    world = World((box,), (mover,))
    t = np.arange(0.0, 30.0, 0.05)
    samples = np.column_stack([t, t, np.zeros_like(t), np.full_like(t, 4.0)])  # x = t, y = 0
    own = np.minimum(box.distance(samples[:, 1:]),
                     Cylinder(20, -10, 0.5, 0, 8).distance(samples[:, 1:] - np.column_stack(
                         [np.zeros_like(t), t, np.zeros_like(t)])))
    np.testing.assert_allclose(world.clearance(samples), own, atol=1e-9)
    fig = _figures(_Sc(), None, world, samples, np.ones(len(t)), 0, [])
    assert fig.collisions == int(np.sum(own < 0.5 - 1e-6))
    assert fig.collisions > 0  # the box (x in [10, 12]) is flown through
    # the mover crosses y = 0 at t = 10, when the vehicle is at x = 10, not 20: it never meets it
    assert Cylinder(20, 0, 0.5, 0, 8).distance(samples[:, 1:]).min() < 0.5  # had it stood still
    assert mover.distance(samples[:, 1:], samples[:, 0]).min() > 0.5


class _Sc:
    class uav:
        clearance = 0.5


def test_a_track_is_followed_and_held_at_its_ends():
    m = MovingObstacle(Box(((0, 0), (2, 0), (2, 2), (0, 2)), 0, 3),
                       track=np.array([[2.0, 1.0, 1.0], [4.0, 5.0, 1.0]]))
    np.testing.assert_allclose(m.offset([0.0, 2.0, 3.0, 4.0, 9.0]),
                               [[0, 0], [0, 0], [2, 0], [4, 0], [4, 0]])


def test_map_error_moves_each_mapped_obstacle_by_its_own_seeded_offset(tmp_path):
    sc = load_scenario(scenario_file(tmp_path, [
        {"type": "cylinder", "x": 10, "y": 2, "radius": 0.5, "base": 0, "top": 8},
        {"type": "cylinder", "x": 25, "y": 2, "radius": 0.5, "base": 0, "top": 8}]))
    a = build_world(sc, map_error=0.5, seed=4)
    b = build_world(sc, map_error=0.5, seed=4)
    c = build_world(sc, map_error=0.5, seed=5)
    xy = np.array([[o.x, o.y] for o in a.static])
    np.testing.assert_allclose(xy - [[10, 2], [25, 2]], a.map_offsets)
    assert np.array_equal(a.map_offsets, b.map_offsets)
    assert not np.array_equal(a.map_offsets, c.map_offsets)
    assert np.all(a.map_offsets[0] != a.map_offsets[1])
    assert np.array_equal(build_world(sc).map_offsets, np.zeros((2, 2)))


@pytest.mark.parametrize(("items", "moving", "says"), [
    ([{"type": "box", "x": 1, "y": 1, "length": 1, "width": 1, "base": 0, "top": -1}], False, "top"),
    ([{"type": "cylindre", "x": 1, "y": 1}], False, "obstacles[0]"),
    ([{"type": "cylinder", "x": 1, "y": 1, "radius": 1, "base": 0, "top": 3}], True,
     "velocity: [vx, vy] or track"),
    ([{"type": "cylinder", "x": 1, "y": 1, "radius": 1, "base": 0, "top": 3, "velocity": [1]}],
     True, "velocity"),
    ([{"type": "cylinder", "x": 1, "y": 1, "radius": 1, "base": 0, "top": 3,
       "track": [[0, 1, 1], [0, 2, 2]]}], True, "increase"),
    ([{"type": "cylinder", "x": 1, "y": 1, "radius": 1, "base": 0, "top": 3,
       "velocity": [1, 0]}], False, "does not move"),
    ([{"source": "dsm", "file": "x.tif"}], False, "source"),
])
def test_a_malformed_obstacle_file_is_one_line_naming_the_file_and_the_key(tmp_path, items, moving, says):
    f = obstacle_file(tmp_path, items, "bad")
    with pytest.raises(ScenarioError) as err:
        read_obstacle_file(f, moving=moving)
    msg = str(err.value)
    assert str(f) in msg and says in msg and "\n" not in msg
