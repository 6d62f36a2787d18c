"""`PlanContext.memo`: what one stage computes for another of the same job, once."""

from __future__ import annotations

from dataclasses import replace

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
