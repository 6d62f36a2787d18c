"""Strategy `paper` (Alg. 1–4): the paper's worked examples, the S′ search, brute-force oracles."""

from __future__ import annotations

import math

import numpy as np
import pytest
from avoid_oracles import (
    FIG7,
    cell_dist,
    grid_frame,
    heatmap_from_sub,
    paper_oracle,
    scenes,
    window_dist,
)
from hypothesis import given, settings
from hypothesis import strategies as st

from eaoa.avoidance import decide, ring_search, vector_search
from eaoa.avoidance.paper import boundary_cells, nearest_zero_cells
from eaoa.errors import UserInputError

# Scenario 1's frame Γ: 40 rows × 24 columns of 0.69 m × 0.375 m (the frame is 24·0.69 = 16.56 m
# wide so that the cells are exactly the paper's 0.69 m; its text rounds b to 16.66 m).
W, L, H = 0.69, 0.375, 11.5  # cell width, cell height, along-track distance A→P [m]
DRONE = (12 * W, 10.5)  # frame centre, 10.5 m: M = (12, 12)


def _scenario1_frame():
    return grid_frame(40, 24, W, L)


def _leg_from_m(d) -> float:
    """The paper's leg length: from M's centre to S_position, h ahead (its 'cuts a distance')."""
    mr, mc = d.drone_cell
    m_lat, m_alt = (mc + 0.5) * W, d.frame.h_max - (mr + 0.5) * L
    return math.hypot(H, math.hypot(d.position[0] - m_lat, d.position[1] - m_alt))


def _assert_free(d):
    sr, sc = d.solution_sub
    assert np.all(d.heatmap.sub[sr : sr + 2, sc : sc + 2] == 0)


def test_figure12_signboard_climbs_into_the_zero_rows_above():
    # Figure 12's G column: sub-rows 0, 0, 0.2392, 1 — two free sub-rows above the board's top
    # edge. The board (and the scene below it, within G) fills rows 4.. of Γ across the frame.
    f = _scenario1_frame()
    sub = np.ones((80, 48))
    sub[:8] = 0.0
    sub[8] = 0.2392
    d = decide(heatmap_from_sub(f, sub), *DRONE)
    assert d.blocked and d.found and d.drone_cell == (12, 12)
    assert d.s_prime == (3, 12) and d.s_n == ((3, 12),)
    assert d.b_m == ((4, 11), (4, 12), (4, 13))  # the paper's "nearest border cell" row
    assert d.solution_sub == (6, 24) and d.solution_cell == (3, 12)
    assert d.position[1] > d.drone[1] and d.position[0] == pytest.approx(d.drone[0] + W / 2)
    _assert_free(d)
    # The paper: "vertical upward turn by 16°, then cuts a distance of 11.985 m ... turn down of 33°".
    assert _leg_from_m(d) == pytest.approx(11.985, abs=1e-3)
    up = math.degrees(math.atan2(3.375, H))
    assert up == pytest.approx(16, abs=0.5) and 2 * up == pytest.approx(33, abs=0.5)


def test_figure16_building_moves_sideways_past_the_edge():
    # Figure 16's G rows: columns 0, 0, 0.4314, 1, 1, 1 — the building fills columns 4.. at all
    # heights; the free columns are past its left edge. The paper: solution cell (3, 13),
    # horizontal turn 28°, 13.07 m, then 57°.
    f = _scenario1_frame()
    sub = np.ones((80, 48))
    sub[:, :8] = 0.0
    sub[:, 8] = 0.4314
    d = decide(heatmap_from_sub(f, sub), *DRONE)
    assert d.found and d.s_prime == (12, 3) and d.solution_cell == (12, 3)
    assert d.b_m == ((11, 4), (12, 4), (13, 4))
    assert d.solution_sub == (24, 6)
    assert d.offset[1] == pytest.approx(-L / 2)  # same row as M (the drone is at its top edge)
    assert d.position[0] == pytest.approx(3.5 * W)  # 9 columns = 6.21 m left of M's centre
    _assert_free(d)
    assert _leg_from_m(d) == pytest.approx(13.07, abs=1e-3)
    side = math.degrees(math.atan2(9 * W, H))
    assert side == pytest.approx(28, abs=0.5) and 2 * side == pytest.approx(57, abs=0.5)


# Figure 14's subdivided G box (2 × 3 cells), the drone's cell M being its lower middle cell.
FIG14 = np.array(
    [
        [0, 0, 0, 0.1693, 0.3031, 0.252],
        [0, 0, 0, 0.2441, 0.4921, 0],
        [0, 0, 0, 0.2087, 0.2677, 0],
        [0, 0.3701, 0.3504, 0.08268, 0.189, 0.07087],
    ]
)


def test_figure14_tree_small_offset_at_half_a_cell():
    f = _scenario1_frame()
    sub = np.ones((80, 48))
    sub[:24, :24] = 0.0  # free space up-left of the crown (rows <= 11, cols <= 11)
    sub[22:26, 22:28] = FIG14  # G box at cells (11..12, 11..13); M = (12, 12)
    d = decide(heatmap_from_sub(f, sub), *DRONE)
    assert d.drone_cell == (12, 12) and d.s_prime == (11, 11)
    # The subdivision finds a window half a cell up-left, nearer than S′ (the point of step 3).
    assert d.solution_sub == (23, 23) and d.solution_cell == (11, 11)
    _assert_free(d)
    m = d.drone_cell
    assert window_dist(f, m, 23, 23) < cell_dist(f, (11, 11), m)
    lat, ver = d.position[0] - (m[1] + 0.5) * W, d.position[1] - (f.h_max - (m[0] + 0.5) * L)
    assert lat == pytest.approx(-W / 2) and ver == pytest.approx(L / 2)  # small: under one cell
    # The paper: ~2° horizontal and vertical turns, 11.506 m.
    assert _leg_from_m(d) == pytest.approx(11.506, abs=2e-3)


def test_figure7_solution_in_the_zero_region_at_the_bottom_left():
    f = grid_frame(3, 3, W, L)
    hm = heatmap_from_sub(f, FIG7)
    assert [tuple(x) for x in np.argwhere(hm.values == 0)] == [(1, 0), (2, 0), (2, 1)]
    d = decide(hm, *f.centre_of(1, 1))
    assert d.s_prime == (2, 1) and d.s_n == ((2, 1),)
    assert d.b_m == ((1, 1), (1, 2), (2, 2))
    assert d.solution_sub == (4, 2)
    cells = {((4 + i) // 2, (2 + j) // 2) for i in (0, 1) for j in (0, 1)}
    assert cells <= {(1, 0), (2, 0), (2, 1)}
    assert d.offset == pytest.approx((0.0, -L))  # one cell down (L′ < W′)


def test_ring_search_continues_past_the_first_ring_with_a_zero():
    # W′ = 0.5, L′ = 2: ring 1 holds (1, 0) at 2 m, ring 3 holds (2, 3) at 1.5 m.
    f = grid_frame(3, 4, 0.5, 2.0)
    v = np.ones((3, 4))
    v[1, 0] = 0.0
    v[2, 3] = 0.0
    for fn in (ring_search, vector_search):
        best, s_n = fn(v, f, (2, 0))
        assert s_n == ((2, 3),) and best == pytest.approx(1.5)


def test_ring_search_collects_ties_across_rings():
    # W′ = 1, L′ = 2: (1, 0) in ring 1 and (2, 2) in ring 2 are both 2 m from M = (2, 0).
    f = grid_frame(3, 3, 1.0, 2.0)
    v = np.ones((3, 3))
    v[1, 0] = v[2, 2] = 0.0
    expected = ((2, 2), (1, 0))  # the lateral move first (tie rule)
    assert ring_search(v, f, (2, 0)) == vector_search(v, f, (2, 0)) == (2.0, expected)


def test_algorithm2_skips_m_alone_not_its_row_and_column():
    # The only zero cells are in M's row and column: the literal `∧` test would skip them.
    f = grid_frame(5, 5, 1.0, 1.0)
    v = np.ones((5, 5))
    v[2, 4] = v[0, 2] = 0.0
    best, s_n = ring_search(v, f, (2, 2))
    assert best == 2.0 and set(s_n) == {(2, 4), (0, 2)} and s_n[0] == (2, 4)


def test_boundary_cells_are_the_nonzero_8_neighbours_of_s_prime():
    v = np.array([[0.5, 0, 0], [0, 0, 1.0], [0.2, 0, 0]])
    assert boundary_cells(v, (1, 1)) == ((0, 0), (1, 2), (2, 0))
    assert boundary_cells(v, (0, 2)) == ((1, 2),)  # clipped at the corner


def test_unknown_search_lists_the_choices():
    f = grid_frame(2, 2, 1.0, 1.0)
    with pytest.raises(UserInputError, match="valid choices: vector, ring"):
        nearest_zero_cells(np.ones((2, 2)), f, (0, 0), search="spiral")


@settings(max_examples=300, deadline=None)
@given(
    st.integers(1, 12),
    st.integers(1, 12),
    st.sampled_from([0.3, 0.5, 0.69, 1.0]),
    st.sampled_from([0.25, 0.375, 0.5, 1.0]),
    st.integers(0, 10**6),
    st.floats(0.0, 0.95),
)
def test_ring_and_vector_search_agree(rows, cols, w, lh, seed, p_free):
    rng = np.random.default_rng(seed)
    v = np.where(rng.random((rows, cols)) < p_free, 0.0, rng.random((rows, cols)) + 0.01)
    f = grid_frame(rows, cols, w, lh)
    m = (int(rng.integers(rows)), int(rng.integers(cols)))
    assert ring_search(v, f, m) == vector_search(v, f, m)


@settings(max_examples=250, deadline=None)
@given(scenes())
def test_paper_strategy_equals_brute_force(scene):
    hm, lat, alt = scene
    m = hm.frame.cell_of(lat, alt)
    for search in ("vector", "ring"):
        d = decide(hm, lat, alt, strategy="paper", search=search)
        assert d.drone_cell == m
        if hm.values[m] == 0:
            assert not d.blocked and d.found and d.position == (lat, alt) and d.solution_cell == m
            continue
        oracle = paper_oracle(hm, m)
        assert d.blocked
        if oracle is None:
            assert not d.found and d.position is None and d.s_n == ()
            continue
        sp, s_n, b_m, chosen = oracle
        assert (d.s_prime, d.s_n, d.b_m) == (sp, s_n, b_m)
        assert d.found == (chosen is not None)
        if chosen is None:
            assert d.position is None
            continue
        assert d.solution_sub == chosen
        _assert_free(d)
        # S′ is itself a candidate, so the subdivision never moves the drone farther.
        dpos = window_dist(hm.frame, m, *chosen)
        assert dpos <= cell_dist(hm.frame, sp, m) + 1e-9


@settings(max_examples=120, deadline=None)
@given(scenes())
def test_decisions_do_not_depend_on_the_arrays_memory_layout(scene):
    """A heatmap whose arrays are column-major (a transposed image, a Fortran reader) gets the
    decision of the same heatmap row-major (the strategies reshape and slice the sub-cells)."""
    from eaoa.frontal.types import Heatmap

    hm, lat, alt = scene
    fortran = Heatmap(hm.frame, np.asfortranarray(hm.values), np.asfortranarray(hm.sub))
    for strategy in ("paper", "optimal"):
        a = decide(hm, lat, alt, strategy=strategy)
        b = decide(fortran, lat, alt, strategy=strategy)
        assert (a.blocked, a.found, a.solution_sub, a.position, a.s_prime, a.s_n, a.b_m) == (
            b.blocked, b.found, b.solution_sub, b.position, b.s_prime, b.s_n, b.b_m)
