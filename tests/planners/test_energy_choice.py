"""Method `eaoa-energy` (SPEC §18): it chooses by energy, jointly, and it responds to the vehicle.

- the DP of `eaoa.planners.choose` over a real scene's candidate tables equals brute force;
- the pieces' prices (`eaoa.planners.pricing`) add up to the path's energy;
- the guarantee: at equal coverage its whole flight costs at most each bypassing method's
  (+0.1 %), under linear, zeng, difranco and the flight model (Iris+, M100 + payload), on
  built-in scenes and hypothesis-generated ones;
- a payload that makes going round dearer than climbing flips the decision;
- `plan --json` lists each run's candidates and the one taken.
"""

from __future__ import annotations

import itertools
import sys
from dataclasses import replace
from functools import cache
from pathlib import Path as FsPath

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from eaoa.energy import get_model
from eaoa.errors import InfeasibleError, ScenarioError
from eaoa.path import Path
from eaoa.pipeline import compare
from eaoa.planners import eaoa_energy
from eaoa.planners.choose import choose
from eaoa.planners.pricing import Piece, price_pieces
from eaoa.scenario import load_scenario
from eaoa.scenario.types import EnergySpec, FrameSpec
from eaoa.scene.solids import Box

sys.path.insert(0, str(FsPath(__file__).resolve().parent))
from planner_scenes import H, field, plan, rect
from test_random_scenarios import random_scenario, with_home

#: the bypassing methods the guarantee is stated against (SPEC §18)
RIVALS = ("eaoa", "eaoa-optimal", "basic", "basic-edge", "flyover")
MODELS = {
    "linear": EnergySpec("linear", {}),
    "zeng": EnergySpec("zeng", {}),
    "difranco": EnergySpec("difranco", {}),
    "iris-plus": EnergySpec("flight", {"vehicle": "iris-plus"}),
    "m100+1kg": EnergySpec("flight", {"vehicle": "m100", "payload": 1.0}),
}


def _assert_guarantee(sc, label: str) -> None:
    """At equal coverage (cells unseen), eaoa-energy's whole flight ≤ each rival's + 0.1 %;
    it never leaves more cells unseen than one of them."""
    try:
        res = compare(sc, [*RIVALS, "eaoa-energy"], with_coverage=False)
    except (InfeasibleError, ScenarioError):
        return
    if "eaoa-energy" not in res.outcomes:
        assert res.no_plan, label
        return
    mine = res.outcomes["eaoa-energy"]
    u0 = len(mine.result.uncovered_cells)
    e0 = mine.flight_figures.energy_kj if mine.flight_figures else mine.metrics.energy_kj
    for m, o in res.outcomes.items():
        u = len(o.result.uncovered_cells)
        e = o.flight_figures.energy_kj if o.flight_figures else o.metrics.energy_kj
        assert u0 <= u, f"{label}: eaoa-energy leaves {u0} cells unseen, {m} {u}"
        if u0 == u:
            assert e0 <= e * 1.001 + 1e-9, f"{label}: eaoa-energy {e0:.4f} kJ > {m} {e:.4f} kJ"


@pytest.mark.parametrize(("scene", "model"), [
    ("demo", "linear"), ("demo", "m100+1kg"), ("paper-1", "zeng"), ("paper-1", "difranco"),
    ("paper-1", "iris-plus"),
])
def test_the_guarantee_on_built_in_scenes(scene, model):
    sc = replace(load_scenario(scene), energy=MODELS[model])
    _assert_guarantee(sc, f"{scene}/{model}")


@settings(max_examples=3, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 2**32 - 1), st.sampled_from(sorted(MODELS)))
def test_the_guarantee_on_generated_scenes(seed, model):
    sc = replace(with_home(random_scenario(seed)), energy=MODELS[model])
    _assert_guarantee(sc, f"seed {seed}/{model}")


#: seeds × models where the guarantee once failed: the 2-D route flyover flies when its climb
#: does not fit (seed 5), the M100 passing a low obstacle the way basic does (seed 1)
@pytest.mark.parametrize(("seed", "model"), [(5, "linear"), (1, "m100+1kg")])
def test_the_guarantee_where_it_once_failed(seed, model):
    sc = replace(with_home(random_scenario(seed)), energy=MODELS[model])
    _assert_guarantee(sc, f"seed {seed}/{model}")


#: scenes of the wide batch run (tests/data/batch/README.md) where eaoa-energy once cost more
#: than a rival at equal coverage: its own plan broke SPEC §8 on a leg its checks did not look
#: at, and mend's 2-D re-routing (which the DP never priced) made it dearer than flyover
#: (gen-0108-demo: 66.8 kJ against flyover's 56.0) or basic (gen-0007-paper-1, +5.3 %); and
#: where basic's detour round an obstacle below the flight, which no frontal method sees,
#: cut a corner of the sweep (gen-0373-paper-1, +0.22 %); where a frontal method flew a way
#: the DP never offered: flyover's side of a crown too tall to climb, its leg mended
#: (gen-0142-ahn-suburb, +1.3 %), eaoa's 2-D route on a run sharing a vertex with the next
#: (gen-0442-ahn-suburb, +0.4 %); and basic-edge's edge on a chained run, its leg mended, never
#: searched: one cell unseen that basic-edge sees (gen-0747-liechtenstein-farm); the route,
#: flown by one method where another found a shape, never offered (gen-0207-liechtenstein-farm);
#: a way more than half a cell aside counted as leaving the cells unseen where its legs see
#: them as the walk counts them (gen-1458-demo +2.2 % against eaoa, gen-1783-paper-1 +0.44 %)
@pytest.mark.parametrize("name", ["gen-0108-demo", "gen-0007-paper-1", "gen-0373-paper-1",
                                  "gen-0142-ahn-suburb", "gen-0442-ahn-suburb",
                                  "gen-0747-liechtenstein-farm", "gen-0207-liechtenstein-farm",
                                  "gen-1458-demo", "gen-1783-paper-1"])
def test_the_guarantee_holds_on_the_plan_as_mended(name):
    data = FsPath(__file__).resolve().parents[1] / "data" / "batch"
    _assert_guarantee(load_scenario(data / f"{name}.yaml"), name)


def test_the_route_is_a_candidate_where_one_method_flies_it():
    """gen-0207-liechtenstein-farm: at run (5, 1) no target has an admissible way; `eaoa`'s
    search finds a shape that `mend` routes, `basic`'s finds none and it flies the level 2-D
    route. The DP built the route only when no method's search found anything, so its own plan
    cost 125.2 kJ against basic's 114.8 (and the safeguard flew basic's); with the route among
    the candidates it costs less than basic's, without the safeguard."""
    from eaoa.pipeline import prepare
    from eaoa.planners.eaoa_energy import _energy_of, plan_energy
    from eaoa.planners.registry import get_planner

    data = FsPath(__file__).resolve().parents[1] / "data" / "batch"
    p = prepare(load_scenario(data / "gen-0207-liechtenstein-farm.yaml"))
    ctx, cov = p.context, p.coverage
    mine = plan_energy(ctx, cov)
    basic = get_planner("basic").plan(ctx, cov)
    assert len(mine.uncovered_cells) <= len(basic.uncovered_cells)
    assert _energy_of(ctx, mine) <= _energy_of(ctx, basic)
    assert any(c.taken and c.label == "route-2d" for o in mine.runs for c in o.choices)


def test_a_way_is_priced_as_it_is_flown():
    """gen-0108-demo: the DP's chosen way has a leg to a phase-1 vertex through an obstacle
    (kept because mend routes it). Priced straight, the DP took it at 52.2 kJ and the plan
    flew 66.8 kJ once mended; priced with the leg mended, the DP's own plan costs less as
    flown than flyover's (56.0 kJ), the cheapest rival."""
    from eaoa.pipeline import prepare
    from eaoa.planners.eaoa_energy import _energy_of, plan_energy
    from eaoa.planners.registry import get_planner

    data = FsPath(__file__).resolve().parents[1] / "data" / "batch"
    p = prepare(load_scenario(data / "gen-0108-demo.yaml"))
    ctx, cov = p.context, p.coverage
    mine = _energy_of(ctx, plan_energy(ctx, cov))
    assert mine < _energy_of(ctx, get_planner("flyover").plan(ctx, cov))


@cache
def _paper1_tables():
    """The DP's stages on paper-1 (a real scene): (unseen, price) per run."""
    sc = load_scenario("paper-1")
    ctx, cov = plan(sc)
    seen = {}
    real = eaoa_energy.choose

    def spy(unseen, price):
        seen["tables"] = (unseen, price)
        return real(unseen, price)

    eaoa_energy.choose = spy
    try:
        eaoa_energy.plan_energy(ctx, cov)
    finally:
        eaoa_energy.choose = real
    return seen["tables"]


def test_the_dp_is_the_brute_force_optimum_on_a_real_scene():
    unseen, price = _paper1_tables()
    assert len(unseen) >= 2
    k = min(len(unseen), 6)
    # the first k runs, at most 4 candidates each (the tables cut to fit)
    cut_u, cut_p, prev = [], [], [0]
    for s in range(k):
        keep = list(range(min(4, len(unseen[s]))))
        cut_u.append(np.asarray(unseen[s])[keep])
        cut_p.append(np.asarray(price[s])[np.ix_(prev, keep)])
        prev = keep
    got = choose(cut_u, cut_p)
    best = None
    for picks in itertools.product(*(range(len(u)) for u in cut_u)):
        e = sum(cut_p[s][0 if s == 0 else picks[s - 1], j] for s, j in enumerate(picks))
        u = sum(int(cut_u[s][j]) for s, j in enumerate(picks))
        if np.isfinite(e) and (best is None or (u, e) < best):
            best = (u, e)
    assert (got.unseen, got.price) == (best[0], pytest.approx(best[1], rel=1e-12))


@pytest.mark.parametrize("model", sorted(MODELS))
def test_a_piece_priced_with_its_neighbours_is_its_share_of_the_path(model):
    """Changing one vertex changes the path's energy by exactly the change of the price of
    the piece around it (the neighbours as context): the DP's sums are the path's energy."""
    m = get_model(MODELS[model].model, MODELS[model].params)
    rng = np.random.default_rng(3)
    base = np.cumsum(rng.normal(size=(7, 3)) * [6, 6, 1], axis=0) + np.array([0.0, 0.0, 20.0])
    alt = base.copy()
    alt[3] += [3.0, -2.0, 1.5]

    def whole(p):
        return m.breakdown(Path.from_points(p), 8.0, 30.0).total_kj

    got = price_pieces(m, [Piece(base[1:6], 1, 3), Piece(alt[1:6], 1, 3)], 8.0, 30.0)
    if model != "iris-plus":  # a vehicle that passes its waypoints: not additive (module doc)
        assert got[1] - got[0] == pytest.approx(whole(alt) - whole(base), rel=1e-9)
    # the whole polyline as one piece is its energy
    whole_piece = price_pieces(m, [Piece(base, 0, len(base) - 1, False, False)], 8.0, 30.0)
    assert whole_piece[0] == pytest.approx(whole(base), rel=1e-9)


def _pole_run(payload: float):
    """A 1 m × 0.2 m post 5.5 m above the flight on the unit field, flown by the M100."""
    post = Box(footprint_xy=rect(24.5, 54.9, 25.5, 55.1), base=0.0, top=H + 5.5, name="post")
    sc = field([post], energy=EnergySpec("flight", {"vehicle": "m100", "payload": payload}))
    sc = replace(sc, frame=FrameSpec(h_min=0.0, h_max=22.0, width=10.0))
    ctx, cov = plan(sc)
    (run,) = eaoa_energy.plan_energy(ctx, cov).runs
    return run


def test_a_heavy_payload_flips_round_to_over():
    """The M100's hover power grows as m^1.5 and its climb as m: a heavier load makes the
    level detour (more time at hover) dearer than the climb, and the choice follows."""
    light, heavy = _pole_run(0.0), _pole_run(4.0)
    assert light.altitude_m == pytest.approx(H) and abs(light.lateral_m) > 0.5  # round
    assert heavy.altitude_m > H + 5.5 and abs(heavy.lateral_m) < 0.5  # over
    for run in (light, heavy):
        taken = [c for c in run.choices if c.taken]
        assert len(taken) == 1 and taken[0].admissible
        # the one taken is the cheapest admissible at that coverage
        assert all(c.price_kj >= taken[0].price_kj - 1e-12 for c in run.choices
                   if c.admissible and c.unseen <= taken[0].unseen)


def test_plan_json_lists_the_candidates_and_the_one_taken(tmp_path, capsys):
    from planner_scenes import plan_cli_json

    doc = {"name": "post", "area": {"polygon": [[0, 0], [40, 0], [40, 100], [0, 100]]},
           "uav": {"altitude": 10, "clearance": 0.5, "max_altitude": 30},
           "grid": {"cell_width": 10, "cell_length": 10, "sweep_angle": 90},
           "frame": {"h_min": 0, "h_max": 22, "width": 10},
           "obstacles": [{"type": "box", "footprint": [[24.5, 54.9], [25.5, 54.9], [25.5, 55.1],
                                                        [24.5, 55.1]], "top": 15.5}]}
    out = plan_cli_json(tmp_path, capsys, doc, ["eaoa", "eaoa-energy"])
    mine = out["methods"]["eaoa-energy"]
    for key in ("length_m", "turn_deg", "time_s", "energy_kj", "coverage", "min_clearance_m",
                "uncovered_cells"):  # SPEC §10's keys stay
        assert key in mine
    (run,) = mine["decisions"]
    cands = run["candidates"]
    assert len(cands) >= 3 and sum(c["taken"] for c in cands) == 1
    taken = next(c for c in cands if c["taken"])
    assert run["taken"] == taken["label"] and taken["admissible"] is True
    assert {"label", "shape", "price_kj", "unseen_cells", "admissible"} <= set(taken)
    assert out["methods"]["eaoa"]["decisions"][0]["candidates"] == []


def test_the_safeguard_reuses_the_walks_of_the_same_job(monkeypatch):
    """gen-0142-ahn-suburb needs the safeguard (its top-view runs are not the frontal ones):
    planned beside `basic` and `basic-edge` in one `compare`, each is walked once, and
    eaoa-energy's plan is the one it makes alone; a context with other options walks anew."""
    from eaoa.pipeline import prepare
    from eaoa.planners import walk as walk_module
    from eaoa.planners.registry import run_method

    sc = load_scenario(FsPath(__file__).resolve().parents[1] / "data" / "batch"
                       / "gen-0142-ahn-suburb.yaml")
    alone = compare(sc, ["eaoa-energy"], with_coverage=False).outcomes["eaoa-energy"]
    walked: list[str] = []
    real = walk_module.walk

    def counted(ctx, coverage, policy):
        walked.append(policy.name)
        return real(ctx, coverage, policy)

    monkeypatch.setattr(walk_module, "walk", counted)
    res = compare(sc, ["basic", "basic-edge", "eaoa-energy"], with_coverage=False)
    assert sorted(n for n in walked if n.startswith("basic")) == ["basic", "basic-edge"]
    np.testing.assert_array_equal(res.outcomes["eaoa-energy"].result.path.points,
                                  alone.result.path.points)
    p = prepare(sc)
    run_method(p.context, p.coverage, "basic")
    walked.clear()
    other = p.with_options({"egcpp_node_budget": 1000})
    run_method(other.context, other.coverage, "basic")
    run_method(p.context, p.coverage, "basic")
    assert walked == ["basic"]


@pytest.mark.parametrize("name", ["gen-1458-demo", "gen-1783-paper-1", "gen-0142-ahn-suburb"])
def test_the_dp_counts_the_cells_a_way_leaves_unseen_as_the_walk_does(name):
    """Every way the DP ranks (`_options`) leaves unseen exactly the run's cells the walk would
    count unseen were that way flown (`passed_aside`, as `walk_result` reports them): a way
    more than half a cell aside whose legs still pass the cells' centres sees them."""
    from eaoa.pipeline import prepare
    from eaoa.planners.runs import blocked_runs, blocked_visits
    from eaoa.planners.walk import _anchor_vertices, _steps, passed_aside

    p = prepare(load_scenario(FsPath(__file__).resolve().parents[1] / "data" / "batch"
                              / f"{name}.yaml"))
    ctx, cov = p.context, p.coverage
    policy = eaoa_energy.EnergyChoicePolicy()
    H = ctx.scenario.uav.altitude
    blocked = blocked_visits(cov, ctx.scene, H, ctx.checker.clearance, mode=policy.mode)
    steps = _steps(ctx, cov, policy, blocked_runs(cov, blocked))
    anchors = _anchor_vertices(steps, ctx.checker, cov.path.points)
    far = 0
    for step, (before, after) in zip(steps, anchors, strict=True):
        for w in eaoa_energy._options(step, ctx, cov, H, before, after, None):
            walk_count = int(passed_aside(cov, step.run, w.bypass, H, before, after).sum())
            assert w.unseen == walk_count, (w.label, w.bypass.shape)
            far += abs(w.bypass.target.s) > 0.5 * cov.grid.cell_width
    assert far > 0, "the scene has ways more than half a cell aside"
