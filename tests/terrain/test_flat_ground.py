"""`FlatGround`, the null object of `Ground` (`Scenario.ground` without a ``terrain:``): against a
real `Ground` built on a level DTM, which must fly every path exactly as the flat one does."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from eaoa.path import Path
from eaoa.scenario import load_scenario
from eaoa.terrain.ground import FLAT_GROUND, Ground
from eaoa.terrain.local import LocalGrid


def _level(datum: float) -> Ground:
    grid = LocalGrid(-60.0, -60.0, 2.0, 60, 60)
    return Ground.build(grid, np.full((60, 60), datum), (0.0, 0.0), "level")


_points = arrays(np.float64, st.tuples(st.integers(2, 8), st.just(3)),
                 elements=st.floats(-50.0, 50.0, allow_nan=False, width=32))


@settings(max_examples=60, deadline=None)
@given(_points, st.floats(-20.0, 300.0, allow_nan=False))
def test_flat_ground_flies_a_path_as_a_level_dtm_does(pts, datum):
    path = Path(pts, np.zeros(len(pts) - 1, dtype=np.int8))
    level = _level(datum)
    assert level.max_slope == FLAT_GROUND.max_slope == 0.0
    assert level.clearance_factor == FLAT_GROUND.clearance_factor == 1.0
    assert np.allclose(FLAT_GROUND.height(pts[:, 0], pts[:, 1]),
                       level.height(pts[:, 0], pts[:, 1]), rtol=0, atol=1e-9)
    assert FLAT_GROUND.height(pts[:, :1], pts[None, :, 1]).shape == (len(pts), len(pts))
    flat, real = FLAT_GROUND.flown(path), level.flown(path)
    assert flat is path
    assert np.allclose(real.points, path.points, atol=1e-9)
    assert np.array_equal(real.kinds, path.kinds)
    fp, fk = FLAT_GROUND.follow(path.points, path.kinds)
    rp, rk = level.follow(path.points, path.kinds)
    assert np.allclose(fp, rp, atol=1e-9) and np.array_equal(fk, rk)
    assert fp is not path.points  # a copy: the caller may change it
    assert np.allclose(FLAT_GROUND.lift(pts), pts)


def test_a_scenario_without_terrain_stands_on_flat_ground_and_one_with_it_on_its_dtm():
    assert load_scenario("demo").ground is FLAT_GROUND
    assert FLAT_GROUND.flat and not _level(0.0).flat
    from dataclasses import replace

    sc = replace(load_scenario("demo"), terrain=_level(12.0))
    assert sc.ground is sc.terrain
