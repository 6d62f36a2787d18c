"""Strategy `optimal`: equal to a brute-force search over every window, never worse than `paper`."""

from __future__ import annotations

import numpy as np
from avoid_oracles import (
    cell_dist,
    grid_frame,
    heatmap_from_sub,
    optimal_oracle,
    scenes,
    window_dist,
)
from hypothesis import given, settings
from hypothesis import strategies as st

from eaoa.avoidance import decide, free_windows


@settings(max_examples=200, deadline=None)
@given(st.integers(0, 9), st.integers(0, 9), st.integers(1, 3), st.integers(0, 10**6))
def test_free_windows_equals_loops(rows, cols, size, seed):
    free = np.random.default_rng(seed).random((rows, cols)) < 0.8
    expected = [
        (r, c)
        for r in range(rows - size + 1)
        for c in range(cols - size + 1)
        if all(free[r + i][c + j] for i in range(size) for j in range(size))
    ]
    rr, cc = free_windows(free, size)
    assert list(zip(rr.tolist(), cc.tolist(), strict=True)) == expected


@settings(max_examples=250, deadline=None)
@given(scenes())
def test_optimal_equals_brute_force_and_beats_paper(scene):
    hm, lat, alt = scene
    m = hm.frame.cell_of(lat, alt)
    d = decide(hm, lat, alt, strategy="optimal")
    if hm.values[m] == 0:
        assert not d.blocked and d.offset == (0.0, 0.0)
        return
    chosen = optimal_oracle(hm, m)
    assert d.found == (chosen is not None)
    if chosen is None:
        assert d.position is None and d.solution_cell is None
        return
    assert d.solution_sub == chosen
    sr, sc = chosen
    assert np.all(hm.sub[sr : sr + 2, sc : sc + 2] == 0)
    dopt = window_dist(hm.frame, m, sr, sc)
    zeros = np.argwhere(hm.values == 0)
    # Every zero cell is a candidate window, so the optimum is at least as near as any of them.
    assert all(dopt <= cell_dist(hm.frame, z, m) + 1e-9 for z in zeros)
    p = decide(hm, lat, alt, strategy="paper")
    if p.found:  # the paper's candidates are a subset of the optimal's
        assert dopt <= window_dist(hm.frame, m, *p.solution_sub) + 1e-9
    else:
        assert len(zeros) == 0 or p.s_n  # paper found S′ but no free window in G


def test_optimal_finds_a_half_cell_window_the_paper_misses():
    # A free 2×2 sub-block straddling four non-zero cells far from S′: only `optimal` sees it.
    f = grid_frame(4, 6, 1.0, 1.0)
    sub = np.ones((8, 12))
    sub[0:2, 10:12] = 0.0  # zero cell (0, 5), far from M = (2, 1)
    sub[3:5, 3:5] = 0.0  # straddles cells (1..2, 1..2), next to M
    hm = heatmap_from_sub(f, sub)
    p = decide(hm, *f.centre_of(2, 1))
    o = decide(hm, *f.centre_of(2, 1), strategy="optimal")
    assert p.s_prime == (0, 5) and p.solution_sub == (0, 10)
    assert o.solution_sub == (3, 3)
    assert o.offset == (0.5, 0.5) and o.solution_cell == (1, 2)  # the cell on the side of the move
