"""The onboard loop flown closed-loop (SPEC §19): pop-ups on the path, moving obstacles head-on
and from the side, a pop-up right behind a known obstacle, and one too close to stop for. Every
collision is counted against the true world with each solid's own distance (`scenes`)."""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from .scenes import fly, independent_clearance

C = 0.5  # the scenes' clearance [m]
POPUP = {"type": "box", "x": 20, "y": 2.0, "length": 2, "width": 3, "yaw": 0, "base": 0, "top": 8}


def _safe(run) -> None:
    clear = independent_clearance(run)
    assert run.online.figures.collisions == int(np.sum(clear < C - 1e-6)) == 0
    assert run.online.figures.min_clearance_m >= C
    assert run.online.completed  # back home on the ground
    assert run.online.samples[-1, 3] == 0.0


def test_a_popup_on_the_path_is_avoided_and_the_mission_completed(tmp_path):
    run = fly(tmp_path, unknown=[POPUP])
    assert _blind_clearance(run) == 0.0  # flown blind, the plan goes through it
    _safe(run)
    assert run.online.figures.replans >= 1
    assert any(e.kind == "detour" for e in run.online.events)
    assert run.offline.figures.collisions == 0
    # SPEC §19: coverage within 2 points of the offline plan that knew the pop-up
    assert abs(run.online.figures.coverage - run.offline.figures.coverage) <= 0.02


def test_moving_head_on_is_avoided(tmp_path):
    mover = {"type": "cylinder", "x": 38, "y": 2.0, "radius": 0.4, "base": 0, "top": 8,
             "velocity": [-1.5, 0.0]}
    run = fly(tmp_path, moving=[mover])
    _safe(run)
    assert run.offline.figures.collisions > 0  # the plan that does not see it is hit


def test_moving_from_the_side_is_avoided(tmp_path):
    mover = {"type": "cylinder", "x": 20, "y": -9.0, "radius": 0.4, "base": 0, "top": 8,
             "velocity": [0.0, 1.0]}
    run = fly(tmp_path, moving=[mover])
    _safe(run)
    assert run.offline.figures.collisions > 0


def test_a_popup_right_behind_a_known_obstacle_is_avoided(tmp_path):
    # the plan goes round the known box (x 15..17) at y = 0 and back to y = 2 by x = 22: the
    # pop-up stands on that way back, hidden behind the box until the vehicle is beside it
    known = {"type": "box", "x": 16, "y": 2.0, "length": 2, "width": 2, "yaw": 0, "base": 0, "top": 7}
    hidden = {"type": "cylinder", "x": 20, "y": 1.0, "radius": 0.5, "base": 0, "top": 9}
    run = fly(tmp_path, known=[known], unknown=[hidden])
    assert _blind_clearance(run) < C  # the map's plan, flown blind, would hit it
    _safe(run)
    assert run.online.figures.replans >= 1


def _blind_clearance(run) -> float:
    """The least clearance of the plan made on the map, flown open-loop in the true world."""
    from eaoa.flight.trajectory import solve
    from eaoa.flight.vehicle import load_vehicle
    from eaoa.flown.predict import CHECK_VEHICLE
    from eaoa.online.run import _route_of

    v = load_vehicle(CHECK_VEHICLE)
    route, _ = _route_of(run.scenario, "eaoa", v)
    s = solve(route, v).samples(dt=0.05)
    return float(run.world.clearance(np.column_stack([s["t"], s["x"], s["y"], s["z"]])).min())


def test_a_popup_too_close_to_stop_for_is_said_and_hovered_not_flown_into_silently(tmp_path):
    # a pole that appears 2.5 m ahead of the vehicle flying at 4 m/s (braking takes ~5 m)
    pole = {"type": "cylinder", "x": 100, "y": 100, "radius": 0.5, "base": 0, "top": 9,
            "track": [[0, 100, 100], [12.0, 100, 100], [12.05, 25, 2]]}
    run = fly(tmp_path, moving=[pole])
    said = [e for e in run.online.events if e.kind == "hover" and "stopping distance" in e.note]
    assert said and said[0].t >= 12.0
    clear = independent_clearance(run)
    bad = run.online.samples[clear < C - 1e-6, 0]
    assert run.online.figures.collisions == len(bad)  # counted, not hidden
    if len(bad):
        assert said[0].t <= bad[0]  # it said so before the first sample too close
    assert run.online.completed


def test_an_obstacle_the_map_has_in_the_wrong_place_is_avoided(tmp_path):
    from eaoa.online.run import simulate
    from eaoa.online.world import build_world
    from eaoa.scenario import load_scenario

    from .scenes import CAMERA, scenario_file

    pole = {"type": "cylinder", "x": 20, "y": 3.0, "radius": 0.4, "base": 0, "top": 9}
    sc = load_scenario(scenario_file(tmp_path, [pole]))
    world = build_world(sc, map_error=1.0, seed=3)  # this seed moves it 0.4 m onto the line
    run = simulate(sc, world, camera=CAMERA, seed=3, baselines=False)
    assert _blind_clearance(run) < C  # the plan made on the map, flown blind, comes too close
    _safe(run)


@settings(max_examples=2, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(x=st.floats(14.0, 30.0), y=st.floats(1.0, 3.0), r=st.floats(0.2, 1.0),
       box=st.booleans(), top=st.floats(6.0, 10.0))
# braked to a hover past a cell centre, then a detour: it rejoined the plan at that centre,
# behind it and inside the box, hovered 20 s and gave the mission up
@example(x=15.25, y=3.0, r=0.875, box=True, top=8.0)
def test_generated_popups_on_the_path_are_avoided(tmp_path, x, y, r, box, top):
    if box:
        ob = {"type": "box", "x": x, "y": y, "length": 2 * r, "width": 3 * r, "yaw": 20.0,
              "base": 0, "top": top}
    else:
        ob = {"type": "cylinder", "x": x, "y": y, "radius": r, "base": 0, "top": top}
    _safe(fly(tmp_path, unknown=[ob], seed=1))


def test_with_depth_noise_the_popup_is_still_avoided(tmp_path):
    _safe(fly(tmp_path, unknown=[POPUP], noise=0.002, seed=2))


def test_a_wall_with_no_way_past_is_hovered_at_then_the_mission_given_up_and_flown_home(tmp_path):
    """A pop-up wall across the line, wider and higher than any detour the loop may fly: it
    hovers before it for `hover_limit_s`, then abandons the mission and flies home at the
    return altitude (or higher) and lands there, the flight marked not completed."""
    from eaoa.flight.vehicle import load_vehicle
    from eaoa.flown.predict import CHECK_VEHICLE

    wall = {"type": "box", "x": 20, "y": 2.0, "length": 1, "width": 80, "yaw": 0, "base": 0,
            "top": 40}
    run = fly(tmp_path, unknown=[wall])
    events = run.online.events
    abort = [e for e in events if e.kind == "abort"]
    assert len(abort) == 1 and "abandoned" in abort[0].note
    assert abort[0].note in run.online.warnings and not run.online.completed
    hovered = [e.t for e in events if e.kind == "hover" and e.t < abort[0].t]
    assert hovered and abort[0].t - hovered[0] >= 20.0  # the default hover_limit_s
    s = run.online.samples
    home = s[0, 1:3]
    np.testing.assert_allclose(s[-1, 1:3], home, atol=1e-6)  # down at home
    assert s[-1, 3] == 0.0
    back = s[s[:, 0] > abort[0].t]
    rtl = max(float(load_vehicle(CHECK_VEHICLE).rtl_alt), abort[0].position[2])
    assert rtl > abort[0].position[2]  # (the line is flown below the return altitude)
    # straight up where it hovered, home at the return altitude, straight down
    crossing = ((np.linalg.norm(back[:, 1:3] - home, axis=1) > 0.1)
                & (np.linalg.norm(back[:, 1:3] - back[0, 1:3], axis=1) > 0.1))
    assert crossing.any() and np.all(back[crossing, 3] >= rtl - 1e-6)
    clear = independent_clearance(run)
    assert run.online.figures.collisions == int(np.sum(clear < C - 1e-6)) == 0
