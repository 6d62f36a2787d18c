"""Paired gains and their bootstrap intervals against oracles: brute force and scipy."""

from __future__ import annotations

import json

import numpy as np
import pytest
from scipy import stats

from eaoa.batch.engine import table_of
from eaoa.batch.summary import LOSS_MARGIN, bootstrap_ci, paired, summarize
from eaoa.errors import NO_PLAN


def _naive_ci(x, resamples, seed, level=0.95):
    """The percentile bootstrap written out: one resample at a time, same draws."""
    rng = np.random.default_rng(seed)
    means = [x[rng.integers(0, len(x), size=(1, len(x)))[0]].mean() for _ in range(resamples)]
    a = (1 - level) / 2
    return tuple(np.quantile(means, [a, 1 - a]))


def test_bootstrap_equals_the_one_at_a_time_oracle():
    x = np.random.default_rng(3).normal(5.0, 2.0, 40)
    # the vectorised version draws block by block: same stream as one row at a time
    assert bootstrap_ci(x, 500, seed=9) == pytest.approx(_naive_ci(x, 500, 9), abs=1e-12)


def test_bootstrap_agrees_with_scipy_and_the_normal_theory():
    x = np.random.default_rng(4).exponential(3.0, 400)
    lo, hi = bootstrap_ci(x, 4000, seed=1)
    ref = stats.bootstrap((x,), np.mean, n_resamples=4000, method="percentile",
                          random_state=np.random.default_rng(2)).confidence_interval
    width = hi - lo
    assert abs(lo - ref.low) < 0.1 * width and abs(hi - ref.high) < 0.1 * width
    se = x.std(ddof=1) / np.sqrt(len(x))
    assert width == pytest.approx(2 * 1.96 * se, rel=0.1)


def test_bootstrap_of_constant_data_is_that_constant():
    assert bootstrap_ci(np.full(7, 2.5), 300) == (2.5, 2.5)


def _row(scene, method, energy, time, coverage, runs=()):
    return {"scenario": scene, "method": method, "energy_kj": energy, "time_s": time,
            "coverage": coverage, "error": "", "check_ok": True, "runs": json.dumps(list(runs))}


def test_paired_gains_by_hand():
    held = {"cells": [[1, 2]], "shape": "held", "obstacles": "box 'barn'"}
    rows = [
        _row("a", "eaoa", 90.0, 45.0, 0.99), _row("a", "basic", 100.0, 50.0, 0.97),
        _row("b", "eaoa", 103.0, 60.0, 0.98, [held, {"shape": "direct"}]),
        _row("b", "basic", 100.0, 50.0, 0.98),
        _row("c", "eaoa", 50.0, 10.0, 1.0), {**_row("c", "basic", 1, 1, 1), "error": "boom"},
    ]
    p = paired(table_of(rows), "eaoa", "basic", resamples=200)
    assert p["scenes"] == 2  # c: basic failed, not paired
    assert p["energy_gain_pct"]["mean"] == pytest.approx((10.0 - 3.0) / 2)
    assert p["time_gain_pct"]["mean"] == pytest.approx((10.0 - 20.0) / 2)
    assert p["coverage_gain_pp"]["mean"] == pytest.approx((2.0 + 0.0) / 2)
    # b: 103 > 100·(1 + 1 %): a loss, explained by its held bypass of the barn
    assert 103.0 > 100.0 * (1 + LOSS_MARGIN)
    assert p["eaoa_loses_share"] == 0.5
    assert p["eaoa_loses_covering_more_share"] == 0.0  # b: the same coverage, a real loss
    assert p["coverage_deficit_max_pp"] == 0.0  # eaoa never covers less here
    more = paired(table_of([*rows[:2], {**rows[2], "coverage": 0.99}, rows[3]]), "eaoa", "basic",
                  resamples=50)
    assert more["eaoa_loses_covering_more_share"] == 1.0  # b now sees a cell basic leaves
    less = paired(table_of([*rows[:2], {**rows[2], "coverage": 0.975}, rows[3]]), "eaoa", "basic",
                  resamples=50)
    assert less["coverage_deficit_max_pp"] == pytest.approx(0.5)
    assert less["eaoa_covers_less_share"] == 0.5
    assert p["loss_shapes"] == {"held": 1}
    assert p["losses"][0]["scenario"] == "b" and p["losses"][0]["runs"] == [held]


def test_summary_counts_errors_and_violations():
    rows = [_row("a", "eaoa", 1, 1, 1), {**_row("a", "basic", 1, 1, 1), "check_ok": False},
            {**_row("b", "eaoa", 1, 1, 1), "error": "no way", "check_ok": None},
            _row("b", "basic", 1, 1, 1)]
    s = summarize(table_of([*rows, {**_row("b", "discard", 1, 1, 1), "error": NO_PLAN + "none kept",
                                    "check_ok": None}]), resamples=100)
    assert s["violations"] == 1 and s["errors"] == 1  # a scene without a plan is no error
    assert s["no_plan"] == 1 and s["methods"]["discard"] == {**s["methods"]["discard"],
                                                              "errors": 0, "no_plan": 1}
    assert s["methods"]["eaoa"]["error_messages"] == {"no way": 1}
    assert s["paired"]["basic"]["scenes"] == 1
    one = summarize(table_of([{**_row("a", "discard", 0, 0, 0.02), "waypoints": 1},
                              {**_row("b", "discard", 1, 1, 0.5), "waypoints": 9}]), resamples=10)
    assert one["methods"]["discard"]["single_waypoint"] == 1


def test_coverage_deficits_by_cause():
    """Scenes where EAOA sees ≥ DEFICIT_PP less, each with the causes its rows show, largest
    first; the causes' meanings go into the summary beside them."""
    from eaoa.batch.summary import DEFICIT_CAUSES, DEFICIT_PP
    from eaoa.planners.walk import CHEAPER_2D_NOTE

    unseen = "cells [(1, 2)] not seen: the bypass passes them more than half a cell aside"
    at = {"shape": "direct", "altitude_m": 10.0, "notes": []}
    rows = [
        # flyover climbs to 30 m where EAOA stays at 10.2 m: the wider footprint
        _row("high", "eaoa", 1, 1, 0.90, [{**at, "altitude_m": 10.2}]),
        _row("high", "flyover", 1, 1, 0.99, [{**at, "altitude_m": 30.0}]),
        _row("cheap", "eaoa", 1, 1, 0.95, [{**at, "notes": [CHEAPER_2D_NOTE, unseen]}]),
        _row("cheap", "flyover", 1, 1, 0.97, [at]),
        _row("route", "eaoa", 1, 1, 0.94, [{"shape": "route-2d", "altitude_m": None,
                                            "notes": [unseen]}, {**at, "shape": "none"}]),
        _row("route", "flyover", 1, 1, 0.96, [at]),
        _row("aside", "eaoa", 1, 1, 0.96, [{**at, "shape": "held", "notes": [unseen]}]),
        _row("aside", "flyover", 1, 1, 0.97, [at]),
        _row("level", "eaoa", 1, 1, 0.96), _row("level", "flyover", 1, 1, 0.97),
        # less than DEFICIT_PP behind: not listed
        _row("tiny", "eaoa", 1, 1, 0.97, [{**at, "notes": [unseen]}]),
        _row("tiny", "flyover", 1, 1, 0.97 + 0.9 * DEFICIT_PP / 100, [at]),
        _row("ahead", "eaoa", 1, 1, 0.99), _row("ahead", "flyover", 1, 1, 0.90),
    ]
    table = table_of(rows)
    d = paired(table, "eaoa", "flyover", resamples=100)["coverage_deficits"]
    assert d["scenes"] == 5
    by_scene = {x["scenario"]: x["causes"] for x in d["largest"]}
    assert by_scene == {"high": ["higher_footprint"], "cheap": ["cheaper_2d_unseen"],
                        "route": ["route_2d_unseen", "cells_left"],
                        "aside": ["window_aside_unseen"], "level": ["unexplained"]}
    assert d["largest"][0]["scenario"] == "high"
    assert [x["deficit_pp"] for x in d["largest"]] == sorted(
        (x["deficit_pp"] for x in d["largest"]), reverse=True)
    assert d["largest"][0]["deficit_pp"] == pytest.approx(9.0)
    assert d["causes"] == {"cells_left": 1, "cheaper_2d_unseen": 1, "higher_footprint": 1,
                           "route_2d_unseen": 1, "unexplained": 1, "window_aside_unseen": 1}
    summary = summarize(table, resamples=100)
    assert set(summary["coverage_deficit_causes"]) == set(DEFICIT_CAUSES)
    assert set(d["causes"]) <= set(DEFICIT_CAUSES)


def test_the_energy_choice_guarantee_is_counted():
    def row(scene, method, energy, unseen):
        return {**_row(scene, method, energy, 1.0, 1.0), "uncovered_cells": unseen}

    rows = [
        row("a", "eaoa-energy", 10.0, 0), row("a", "eaoa", 10.005, 0), row("a", "basic", 9.0, 1),
        row("b", "eaoa-energy", 10.02, 0), row("b", "flyover", 10.0, 0),  # dearer: fails
        row("c", "eaoa-energy", 9.0, 1), row("c", "basic-edge", 12.0, 0),  # sees less: fails
        row("d", "eaoa-energy", 5.0, 0), row("d", "discard", 1.0, 3),  # no rival
    ]
    got = summarize(table_of(rows), resamples=10)["energy_choice"]
    assert got["scenes"] == 3 and got["failures"] == 2
    assert got["examples"] == [{"scenario": "b", "against": "flyover"},
                               {"scenario": "c", "against": "basic-edge"}]
