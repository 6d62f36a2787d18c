"""Regression scenes of issue #10, each found with the real-field-like generator of
`test_random_scenarios.random_scenario` (its seed reproduces it) and kept here with what was
wrong and what must hold now.
"""

from __future__ import annotations

import sys
from pathlib import Path as FsPath

sys.path.insert(0, str(FsPath(__file__).resolve().parents[1]))
sys.path.insert(0, str(FsPath(__file__).resolve().parent))
from test_random_scenarios import _plan_all, random_scenario

from checkers import assert_plan_ok
from eaoa.errors import InfeasibleError
from eaoa.planners.types import PlanResult


def test_seed_188_zone_corner_inside_a_crown_is_climbed_over():
    """A no-fly zone's corner inside a tree's crown, under a 21 m ceiling, the tree 16.5 m: the
    phase-1 transition round the zone's corner is within clearance of the crown, and the visit
    point before it sits where its own column meets the crown's bulge. `eaoa`, `eaoa-optimal`
    and `flyover` failed with InfeasibleError ("cannot be re-routed") while a way exists:
    step aside, climb over the crown and go round the zone up there."""
    sc = random_scenario(188, auto=False)
    assert all(ob.bounds()[5] < sc.uav.max_altitude for ob in sc.obstacles)
    results = _plan_all(sc)
    for method in ("eaoa", "eaoa-optimal", "flyover", "discard"):
        res = results[method]
        assert isinstance(res, PlanResult), f"{method}: {res}"
        assert_plan_ok(sc, res.path, label=method)


def test_seed_188_message_never_claims_obstacles_above_the_ceiling():
    """`basic` on seed 188 still finds no way past the run (its virtual A″ lies in the no-fly
    zone and the vertex after it in the crown's clearance); its message used to say the
    obstacles "stand above uav.max_altitude", which is false here: every obstacle is below."""
    sc = random_scenario(188, auto=False)
    res = _plan_all(sc)["basic"]
    if isinstance(res, InfeasibleError):
        msg = str(res)
        assert "stand above" not in msg and "stands above" not in msg, msg
        assert "max_altitude" in msg and "\n" not in msg
    else:
        assert_plan_ok(sc, res.path, label="basic")


def test_seed_243_flyover_falls_back_beside_a_building_taller_than_the_ceiling():
    """A run between a 38 m box (above the 22 m ceiling) and a long 18 m building: `flyover`
    cannot climb over the tallest and raised InfeasibleError while `eaoa` and `basic` pass
    through the gap between them. SPEC §5: it falls back to the 2-D detour of `basic`."""
    sc = random_scenario(243, auto=False)
    results = _plan_all(sc)
    for method, res in results.items():
        assert isinstance(res, PlanResult), f"{method}: {res}"
        assert_plan_ok(sc, res.path, label=method)
    notes = [n for o in results["flyover"].runs for n in o.notes]
    assert any("too tall to fly over" in n for n in notes)
