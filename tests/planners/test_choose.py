"""The joint choice (`eaoa.planners.choose`) against brute-force enumeration (SPEC §18)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from eaoa.planners.choose import choose


def _brute(unseen, price):
    """Every sequence enumerated: the least (unseen, price) [and its picks]."""
    best = None
    for picks in itertools.product(*(range(len(u)) for u in unseen)):
        e, u, prev = 0.0, 0, 0
        for k, j in enumerate(picks):
            e += price[k][prev, j]
            u += int(unseen[k][j])
            prev = j
        if not np.isfinite(e):
            continue
        if best is None or (u, e) < best[:2]:
            best = (u, e, picks)
    return best


@st.composite
def _tables(draw):
    n = draw(st.integers(1, 6))
    sizes = [draw(st.integers(1, 4)) for _ in range(n)]
    unseen, price = [], []
    prev = 1
    for m in sizes:
        unseen.append(np.array(draw(st.lists(st.integers(0, 2), min_size=m, max_size=m))))
        cells = draw(st.lists(
            st.one_of(st.floats(0.0, 10.0), st.just(np.inf), st.sampled_from([1.0, 2.0])),
            min_size=prev * m, max_size=prev * m))
        price.append(np.array(cells, dtype=float).reshape(prev, m))
        prev = m
    return unseen, price


@settings(max_examples=80, deadline=None)
@given(_tables())
def test_the_choice_is_the_brute_force_optimum(tables):
    unseen, price = tables
    want = _brute(unseen, price)
    if want is None:
        with pytest.raises(ValueError):
            choose(unseen, price)
        return
    got = choose(unseen, price)
    assert got.unseen == want[0]
    assert got.price == pytest.approx(want[1], rel=1e-12, abs=1e-12)
    # the picks are a sequence of that value
    e, u, prev = 0.0, 0, 0
    for k, j in enumerate(got.picks):
        e += price[k][prev, j]
        u += int(unseen[k][j])
        prev = j
    assert (u, e) == (got.unseen, pytest.approx(got.price, rel=1e-12, abs=1e-12))


def test_coverage_comes_before_energy_and_the_greedy_choice_is_beaten():
    # stage 0: a cheap candidate (0) whose end makes stage 1 dear, and a dearer one (1)
    unseen = [np.array([0, 0]), np.array([0, 1])]
    price = [np.array([[1.0, 2.0]]), np.array([[5.0, 0.0], [0.5, 0.0]])]
    got = choose(unseen, price)
    assert got.picks == (1, 0) and got.price == pytest.approx(2.5) and got.unseen == 0


def test_ties_take_the_first_candidate():
    unseen = [np.zeros(3, dtype=int)] * 2
    price = [np.ones((1, 3)), np.ones((3, 3))]
    assert choose(unseen, price).picks == (0, 0)
