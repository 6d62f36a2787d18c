"""`eaoa.path.Path.merged`: duplicate waypoints dropped with their zero-length segments, the
kinds of the other segments kept in order; a path without any is returned as it is."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from eaoa.path import Path


@settings(max_examples=60, deadline=None)
@given(steps=st.lists(st.tuples(st.sampled_from([0.0, 0.0, 1.0, -2.5]),
                                st.sampled_from([0.0, 3.0]), st.integers(0, 6)),
                      min_size=1, max_size=15))
def test_merged_drops_exactly_the_zero_length_segments(steps):
    d = np.array([[dx, dy, 0.0] for dx, dy, _ in steps])
    start = np.array([[0.0, 0.0, 10.0]])
    pts = np.vstack([start, start + np.cumsum(d, axis=0)])
    path = Path(pts, np.array([k for *_, k in steps], dtype=np.int8))
    got = path.merged()
    moving = np.linalg.norm(d, axis=1) > 0
    np.testing.assert_array_equal(got.kinds, path.kinds[moving])
    np.testing.assert_array_equal(got.points, pts[np.concatenate([[True], moving])])
    assert np.all(got.segment_lengths > 0)
    assert (got is path) == bool(moving.all())  # nothing to drop: the (immutable) path itself
    assert got.merged() is got
