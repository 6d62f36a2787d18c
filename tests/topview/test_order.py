"""Phase 1's optimised order of the sweep-line pieces (`eaoa.topview.order`, SPEC §18): the
exact search against brute-force enumeration, OR-tools never better than the exact optimum,
and the order's plan kept only when the whole flight costs less."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import Polygon, box

from eaoa.energy import get_model
from eaoa.scenario.types import UAV, GridSpec, Scenario
from eaoa.topview import order as order_mod
from eaoa.topview.assemble import visit_grid
from eaoa.topview.costs import edge_costs, flight_cost
from eaoa.topview.grid import build_grid
from eaoa.topview.order import (
    OrderProblem,
    brute_force_order,
    column_pieces,
    order_cost,
    solve_order,
)
from eaoa.topview.ordered import order_problem, ordered_candidate
from eaoa.topview.plan import plan_coverage
from eaoa.topview.router import NoFlyRouter
from eaoa.topview.sweep import sweep_candidates


@st.composite
def problems(draw, p_min=1, p_max=5, home=True):
    """Random pieces on a line-spaced grid (the geometry of real link costs) or free costs."""
    p = draw(st.integers(p_min, p_max))
    n = 2 * p
    seed = draw(st.integers(0, 2**31 - 1))
    rng = np.random.default_rng(seed)
    link = rng.uniform(0.1, 10.0, (n, n))
    piece = np.arange(n) // 2
    link[piece[:, None] == piece[None, :]] = np.inf
    with_home = home and draw(st.booleans())
    first = rng.uniform(0.1, 10.0, n) if with_home else np.zeros(n)
    last = rng.uniform(0.1, 10.0, n) if with_home else np.zeros(n)
    return OrderProblem(link, first, last)


def _valid(problem, order):
    return sorted(k // 2 for k in order) == list(range(problem.n_pieces))


@settings(max_examples=40, deadline=None)
@given(problems())
def test_exact_order_is_the_brute_force_optimum(problem):
    got = order_mod._held_karp(problem)
    want = brute_force_order(problem)
    assert _valid(problem, got)
    assert order_cost(problem, got) == pytest.approx(order_cost(problem, want), rel=1e-12)


@settings(max_examples=8, deadline=None)
@given(problems(p_min=4, p_max=7))
def test_ortools_order_is_valid_and_never_below_the_optimum(problem):
    pytest.importorskip("ortools")
    got = order_mod._ortools(problem)
    assert got is not None and _valid(problem, got)
    best = order_cost(problem, order_mod._held_karp(problem))
    assert order_cost(problem, got) >= best - 1e-6  # integer costs: to the mJ


def test_solve_order_switches_to_ortools_above_the_exact_size(monkeypatch):
    rng = np.random.default_rng(3)
    p = order_mod.EXACT_MAX_PIECES + 1
    link = rng.uniform(1, 5, (2 * p, 2 * p))
    piece = np.arange(2 * p) // 2
    link[piece[:, None] == piece[None, :]] = np.inf
    prob = OrderProblem(link, np.zeros(2 * p), np.zeros(2 * p))
    calls = []
    monkeypatch.setattr(order_mod, "_ortools", lambda q: calls.append(q) or None)
    assert solve_order(prob) is None and calls == [prob]


def test_column_pieces_split_at_gaps():
    kept = np.array([[1, 0, 1], [1, 0, 0], [0, 0, 1], [1, 0, 1]], bool)
    got = [(q.col, q.r0, q.r1) for q in column_pieces(kept)]
    assert got == [(0, 0, 1), (0, 3, 3), (2, 0, 0), (2, 2, 3)]


def test_link_costs_are_the_models_energy_of_the_links():
    # straight links: λ·d + γ·(turn in + turn out), the model's own per metre and per degree
    grid = build_grid(box(0, 0, 30, 40), (), 10.0, 10.0, 90.0)
    pieces = column_pieces(grid.kept)
    router = NoFlyRouter(())
    costs = edge_costs(get_model("zeng"), 7.0, 40.0)
    prob = order_problem(grid, pieces, visit_grid(grid, router), router, (50.0, -10.0), costs)
    # piece 0 flown +u (north along x = 25) then piece 1 flown −u (south along x = 15):
    # the link joins (25, 35) to (15, 35): 10 m west, a right angle in and a right angle out
    assert prob.link[0, 3] == pytest.approx(10 * costs.per_m + 180 * costs.per_deg)
    # from home (50, −10) to the entry (25, 5) of piece 0 flown north
    d = np.array([25.0 - 50.0, 5.0 + 10.0])
    turn = math.degrees(math.atan2(abs(d[0]), d[1]))  # from the link's heading to north
    assert prob.first[0] == pytest.approx(np.hypot(*d) * costs.per_m + turn * costs.per_deg)


U_FIELD = Polygon([(0, 0), (60, 0), (60, 50), (40, 50), (40, 15), (20, 15), (20, 50), (0, 50)])


def test_optimised_order_beats_the_boustrophedon_on_a_u_field_and_is_priced_by_the_model():
    # the boustrophedon goes round the U's bay once per column (it may not cross it: the
    # fence); the optimised order flies one arm, then the base, then the other arm
    grid = build_grid(U_FIELD, (), 10.0, 10.0, 0.0)  # columns across the arms
    router = NoFlyRouter((), keep_in=U_FIELD.buffer(6.5))
    model = get_model("linear")
    boust = min(flight_cost(p.path, None, 10.0, router, model, 8.0, 30.0)
                for p in sweep_candidates(grid, 10.0, router=router))
    cand = ordered_candidate(grid, 10.0, router=router, costs=edge_costs(model, 8.0, 30.0))
    assert cand is not None
    e = flight_cost(cand.path, None, 10.0, router, model, 8.0, 30.0)
    assert e < boust
    # every kept cell visited once, at its own vertex
    assert len(cand.cells) == int(grid.kept.sum())
    assert len({tuple(c) for c in cand.cells.tolist()}) == len(cand.cells)
    np.testing.assert_allclose(cand.path.points[cand.cell_vertex, :2],
                               grid.centres(cand.cells[:, 0], cand.cells[:, 1]))


def test_auto_flies_the_optimised_order_only_when_it_costs_less():
    sc = Scenario(name="u", area=U_FIELD, uav=UAV(altitude=10.0),
                  grid=GridSpec(cell_width=10, cell_length=10, sweep_angle="auto"))
    auto = plan_coverage(sc)
    longest = plan_coverage(sc, sweep_angle="longest")
    model = get_model("linear")
    router = NoFlyRouter(())

    def e(p):
        return flight_cost(p.path, None, 10.0, router, model, 8.0, 30.0)

    assert e(auto) <= e(longest) + 1e-9
    # a given angle keeps the paper's boustrophedon: column after column
    cols = longest.cells[:, 1]
    assert (np.diff(cols[np.r_[True, np.diff(longest.line) != 0]]) != 0).all()


def test_unflyable_links_are_never_taken_and_a_shut_in_start_has_no_order():
    pytest.importorskip("ortools")
    rng = np.random.default_rng(5)
    p = 6
    link = rng.uniform(1, 5, (2 * p, 2 * p))
    piece = np.arange(2 * p) // 2
    link[piece[:, None] == piece[None, :]] = np.inf
    link[0, 2:] = np.inf  # piece 0 flown +u may only be left for piece 1 flown either way
    prob = OrderProblem(link, rng.uniform(1, 5, 2 * p), rng.uniform(1, 5, 2 * p))
    for got in (order_mod._ortools(prob), order_mod._held_karp(prob)):
        assert got is not None and math.isfinite(order_cost(prob, got))
    shut = OrderProblem(link, np.full(2 * p, np.inf), np.zeros(2 * p))  # home in a zone
    assert order_mod._ortools(shut) is None and order_mod._held_karp(shut) == []
