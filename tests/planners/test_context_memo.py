"""`PlanContext.memo`: what one stage computes for another of the same job, once."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from eaoa.planners.context import PlanContext
from eaoa.scenario import load_scenario


def _ctx() -> PlanContext:
    return PlanContext.build(load_scenario("paper-1"))


def test_a_value_is_computed_once_per_key_and_owner():
    ctx = _ctx()
    calls: list[int] = []

    def compute():
        calls.append(1)
        return len(calls)

    owner = object()
    assert ctx.memo(("k", 1), (owner,), compute) == 1
    assert ctx.memo(("k", 1), (owner,), compute) == 1  # kept
    assert ctx.memo(("k", 2), (owner,), compute) == 2  # another key
    assert ctx.memo(("k", 1), (object(),), compute) == 3  # another owner
    assert calls == [1, 1, 1]


def test_an_owner_is_held_so_a_new_object_at_its_id_is_not_mistaken_for_it():
    ctx = _ctx()
    first = [1.0]
    ctx.memo("walk", (first,), lambda: "first's")
    ident = id(first)
    del first  # the memo holds it: its id cannot be taken by a new object
    fresh = [[2.0] for _ in range(1000)]
    assert all(id(f) != ident for f in fresh)
    assert {ctx.memo("walk", (f,), lambda: "fresh") for f in fresh[:3]} == {"fresh"}


def test_a_context_with_other_options_starts_empty():
    ctx = _ctx()
    ctx.memo("k", (), lambda: "old")
    other = replace(ctx, options={"egcpp_node_budget": 10})
    assert other.memo("k", (), lambda: "new") == "new"
    assert ctx.memo("k", (), lambda: "new") == "old"


def test_methods_that_plan_the_same_path_are_measured_once_with_the_same_figures(monkeypatch):
    """`compare` measures a path by value: on paper-1 eaoa and eaoa-optimal plan the same
    path, so its metrics and whole flight are computed once, and each method's figures are
    those it gets compared alone."""
    from eaoa import pipeline
    from eaoa.pipeline import compare

    sc = load_scenario("paper-1")
    alone = {m: compare(sc, [m]).outcomes[m] for m in ("eaoa", "eaoa-optimal", "basic")}
    calls = {"evaluate": 0, "plan_flight": 0}

    def counted(name):
        real = getattr(pipeline, name)

        def wrapper(*a, **k):
            calls[name] += 1
            return real(*a, **k)
        return wrapper

    for name in calls:
        monkeypatch.setattr(pipeline, name, counted(name))
    both = compare(sc, list(alone))
    a, b = both.outcomes["eaoa"], both.outcomes["eaoa-optimal"]
    assert np.array_equal(a.result.path.points, b.result.path.points)
    assert calls == {"evaluate": 2, "plan_flight": 2 if sc.home is not None else 0}
    for m, one in alone.items():
        got = both.outcomes[m]
        assert got.result.method == m
        assert got.metrics == one.metrics and got.min_clearance_m == one.min_clearance_m
        assert got.flight_figures == one.flight_figures
