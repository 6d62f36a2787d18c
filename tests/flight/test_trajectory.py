"""The jerk-limited trajectory: closed forms against brute force, limits, holds, corners."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from eaoa.errors import UserInputError
from eaoa.flight.mission import (
    DO_CHANGE_SPEED,
    NAV_TAKEOFF,
    NAV_WAYPOINT,
    Mission,
    mission_from_path,
)
from eaoa.flight.power import hover_power_w
from eaoa.flight.scurve import ramp_dist, reach
from eaoa.flight.trajectory import build_route, solve
from eaoa.flight.vehicle import load_vehicle

IRIS = load_vehicle("iris-plus")
M100 = load_vehicle("m100")


def _line(L: float, v=M100, speed=8.0, hold=0.0):
    pts = np.array([[0.0, 0.0, 20.0], [L, 0.0, 20.0]])
    return solve(build_route(mission_from_path(pts, speed=speed, hold_s=hold, rtl=False), v), v)


@settings(max_examples=60, deadline=None)
@given(u=st.floats(0, 15), dist=st.floats(0.01, 300), a=st.floats(0.3, 5), j=st.floats(0.3, 20))
def test_reach_inverts_the_ramp_distance(u, dist, a, j):
    w = reach(u, dist, a, j)
    assert w >= u
    got = float(ramp_dist(np.array(u), np.array(w), np.array(a), np.array(j)))
    assert got == pytest.approx(dist, rel=1e-6, abs=1e-6)


def _brute_time(L, v, a, j, dt=1e-3):
    """Rest-to-rest along L under |speed| ≤ v, |accel| ≤ a, |jerk| ≤ j: time-stepped bang-bang
    jerk with the braking distance checked every step."""
    x = s = acc = t = 0.0
    while True:
        # braking distance from (s, acc) with a jerk-limited stop (conservative symmetric ramp)
        stop = float(ramp_dist(np.array(s), np.array(0.0), np.array(a), np.array(j)))
        if x + stop >= L and s > 0:
            break
        target = a if s < v - acc**2 / (2 * j) else 0.0
        acc = min(acc + j * dt, target) if acc < target else max(acc - j * dt, target)
        s = min(s + acc * dt, v)
        x += s * dt
        t += dt
    # then the symmetric stop
    return t + float(2 * math.sqrt(s / j) if s < a * a / j else s / a + a / j)


@pytest.mark.parametrize("L", [3.0, 20.0, 150.0])
def test_rest_to_rest_profile_is_feasible_and_not_slower_than_brute_force(L):
    tr = _line(L)
    leg = len(tr.length) - 1  # the level leg (the first is the take-off climb)
    assert tr.length[leg] == L
    from eaoa.flight.scurve import profile_at

    tau = np.linspace(0.0, tr.t_move[leg], 20001)
    spd, acc = profile_at(tau, 0.0, tr.v_peak[leg], 0.0, M100.accel, M100.jerk, L)
    dist = float(np.trapezoid(spd, tau))
    assert dist == pytest.approx(L, rel=1e-4)
    assert np.abs(acc).max() <= M100.accel + 1e-9
    jerk = np.abs(np.diff(acc) / np.diff(tau))
    assert jerk.max() <= M100.jerk * 1.001
    assert spd.max() <= 8.0 + 1e-9
    # a feasible time-stepped strategy never beats the closed form
    assert tr.t_move[leg] <= _brute_time(L, min(8.0, tr.v_peak[leg]), M100.accel, M100.jerk) * 1.001


def test_long_leg_closed_form():
    L = 400.0
    tr = _line(L, speed=8.0)
    leg = len(tr.length) - 1
    a, j, v = M100.accel, M100.jerk, 8.0
    assert tr.v_peak[leg] == pytest.approx(v)
    assert tr.t_move[leg] == pytest.approx(L / v + v / a + a / j, rel=1e-9)


def test_short_leg_never_reaches_cruise():
    tr = _line(4.0, speed=12.0)
    leg = len(tr.length) - 1
    assert tr.v_peak[leg] < 12.0
    assert tr.t_move[leg] > 4.0 / tr.v_peak[leg]


def test_samples_respect_limits_and_lengths():
    pts = np.array([[0, 0, 10.0], [60, 0, 10], [60, 3, 10], [0, 3, 14], [0, 40, 14]])
    for v in (IRIS, M100):
        tr = solve(build_route(mission_from_path(pts, speed=9.0), v), v, 0.3)
        s = tr.samples(0.05)
        assert np.all(s["speed"] >= -1e-9)
        for i in range(len(tr.length)):
            sel = s["leg"] == i
            assert s["speed"][sel].max() <= tr.v_peak[i] + 1e-6
        d = np.diff(tr.route.points, axis=0)
        fh = np.hypot(d[:, 0], d[:, 1]) / tr.length
        assert np.all(tr.v_peak * fh <= min(9.0, v.max_speed) + 1e-6)
        assert np.all(tr.v_peak * np.maximum(d[:, 2], 0) / tr.length <= v.climb_speed + 1e-6)
        xyz = np.column_stack([s["x"], s["y"], s["z"]])
        assert np.allclose(xyz[-1], tr.route.points[-1])
        assert s["t"][-1] == pytest.approx(tr.time_s)
        assert np.all(np.diff(s["t"]) >= -1e-9)


def test_quadrature_energy_matches_fine_sampling():
    pts = np.array([[0, 0, 10.0], [80, 0, 10], [80, 6, 10], [0, 6, 18]])
    tr = solve(build_route(mission_from_path(pts, speed=7.0), IRIS), IRIS, 0.2)
    s = tr.samples(0.01)
    e = float(np.trapezoid(s["power"], s["t"])) / 1000.0
    assert tr.energy_kj == pytest.approx(e, rel=2e-3)


def test_hold_adds_its_time_at_hover_power():
    a, b = _line(50.0), _line(50.0, hold=7.0)  # two waypoints, 7 s each
    assert b.time_s - a.time_s == pytest.approx(14.0, abs=1e-9)
    assert (b.energy_kj - a.energy_kj) * 1000 == pytest.approx(14.0 * hover_power_w(M100), rel=1e-9)


def test_pass_through_corner_speed_arc_law():
    """corner_law arc: a coordinated turn of radius r/tan(δ/2) at the lateral limit."""
    arc = dataclasses.replace(IRIS, corner_law="arc")
    pts = np.array([[0, 0, 10.0], [100, 0, 10], [100, 100, 10]])
    route = build_route(mission_from_path(pts, speed=8.0), arc)
    tr = solve(route, arc)
    k = int(np.flatnonzero((route.points == [100, 0, 10]).all(axis=1))[0])
    expect = math.sqrt(arc.accel * arc.corner_radius / math.tan(math.radians(45)))
    assert tr.v_out[k - 1] == pytest.approx(min(expect, 8.0))
    stop = solve(route.__class__(**{**route.__dict__, "stop": np.ones_like(route.stop)}), arc)
    assert stop.time_s > tr.time_s  # stopping at the corner costs time


def _corner(deg: float, v=IRIS, speed=6.0):
    """A level corner of deflection `deg` between two 150 m legs."""
    d = np.radians(deg)
    pts = np.array([[0, 0, 10.0], [150, 0, 10], [150 + 150 * np.cos(d), 150 * np.sin(d), 10]])
    route = build_route(mission_from_path(pts, speed=speed, rtl=False), v)
    tr = solve(route, v)
    k = int(np.flatnonzero((np.abs(route.points - [150, 0, 10]) < 1e-9).all(axis=1))[0])
    return tr, k


@pytest.mark.parametrize("deg", [20.0, 45.0, 90.0, 120.0, 160.0])
def test_wpnav3_corner_speed_follows_the_turn_angle(deg):
    """corner_law wpnav3: v·max(k + (1 − k)·cos δ, 0), and a sharp corner (δ > 90°) also pays
    the time to reverse the along-track overshoot, 2·v·|cos δ|/a (SPEC §13)."""
    tr, k = _corner(deg)
    keep = max(IRIS.corner_keep + (1 - IRIS.corner_keep) * math.cos(math.radians(deg)), 0.0)
    assert tr.v_out[k - 1] == pytest.approx(keep * 6.0, rel=1e-9)
    assert tr.v_in[k] == pytest.approx(tr.v_out[k - 1])
    back = max(-math.cos(math.radians(deg)), 0.0) * tr.v_peak[k - 1]
    assert tr.dwell[k - 1] == pytest.approx(2 * back / IRIS.accel, abs=1e-9)


def test_wpnav3_sharper_corners_cost_more_time():
    times = [_corner(d)[0].time_s for d in (10.0, 45.0, 90.0, 135.0, 170.0)]
    assert np.all(np.diff(times) > 0)


def _speed_mission(speeds, v):
    """Waypoints 200 m apart, each leg with its own DO_CHANGE_SPEED (as the EG-CPP missions)."""
    rows = [(1, NAV_TAKEOFF, 0, 0, 0.0, 0.0, 10.0)]
    seq = 2
    for i, s in enumerate(speeds):
        rows.append((seq, DO_CHANGE_SPEED, 1, s, np.nan, np.nan, np.nan))
        rows.append((seq + 1, NAV_WAYPOINT, 0, 0, 200.0 * (i + 1), 0.0, 10.0))
        seq += 2
    return Mission(np.array(rows, dtype=float))


def test_next_leg_speed_change_raises_on_the_leg_after():
    """speed_change next-leg (ArduCopter 3.x, measured in the EG-CPP logs): a raise takes
    effect one leg later, a cut at once; immediate: every leg at its own speed."""
    speeds = [5.0, 9.0, 7.0, 4.0, 8.0]
    lag = build_route(_speed_mission(speeds, IRIS), IRIS)
    mission = lag.phase == 1
    assert lag.speed[mission].tolist() == pytest.approx([5.0, 7.0, 4.0, 4.0])
    now = dataclasses.replace(IRIS, speed_change="immediate")
    assert build_route(_speed_mission(speeds, now), now).speed[mission].tolist() == \
        pytest.approx(speeds[1:])


def test_commanded_speed_is_flown_up_to_the_airframe_limit():
    """A long leg at a commanded 10 m/s is flown at 10 m/s (no fitted cap below it)."""
    route = build_route(_speed_mission([10.0, 10.0], IRIS), IRIS)
    tr = solve(route, IRIS)
    assert tr.v_peak[route.phase == 1].max() == pytest.approx(10.0)


def test_a_speed_the_vehicle_cannot_fly_is_refused():
    with pytest.raises(UserInputError, match="DO_CHANGE_SPEED 25 m/s is faster"):
        build_route(_speed_mission([5.0, 25.0], IRIS), IRIS)


def test_phases_cover_the_flight():
    pts = np.array([[30, 0, 15.0], [60, 0, 15], [60, 30, 15]])
    tr = solve(build_route(mission_from_path(pts, home=(0, 0), speed=6), M100), M100)
    assert sum(t for t, _ in tr.phases.values()) == pytest.approx(tr.time_s)
    assert sum(e for _, e in tr.phases.values()) == pytest.approx(tr.energy_kj)
    assert all(t > 0 for t, _ in tr.phases.values())
    assert tr.route.points[-1].tolist() == [0.0, 0.0, 0.0]  # RTL lands at home


def test_payload_costs_energy_not_time():
    a = _line(120.0)
    heavy = solve(a.route, M100, 1.0)
    assert heavy.time_s == pytest.approx(a.time_s)
    assert heavy.energy_kj > a.energy_kj * 1.2


def test_negative_payload():
    with pytest.raises(UserInputError, match="payload"):
        solve(_line(10.0).route, M100, -1.0)


def test_flown_path_cuts_pass_through_corners_only():
    from eaoa.flight.trajectory import flown_path

    pts = np.array([[0, 0, 10.0], [100, 0, 10], [100, 100, 10]])
    route = build_route(mission_from_path(pts, speed=6.0), IRIS)
    fp = flown_path(route, n_arc=9)
    corner = np.array([100.0, 0, 10])
    r = IRIS.corner_radius
    near = fp[np.linalg.norm(fp - corner, axis=1) <= r + 1e-9]
    assert len(near) == 9  # the arc replaced the vertex
    assert not np.any(np.all(np.isclose(fp, corner), axis=1))
    mid = near[4]  # Bézier middle: (A + 2P + C)/4, inside the corner
    assert mid == pytest.approx([100 - r / 4, r / 4, 10])
    assert np.all((fp[:, 0] <= 100 + 1e-9) & (fp[:, 1] >= -1e-9))  # never outside the corner
    stops = build_route(mission_from_path(pts, speed=6.0), M100)  # M100 stops: no cut
    assert len(flown_path(stops)) == len(stops.points)


@settings(max_examples=40, deadline=None)
@given(u=st.lists(st.floats(0, 15), min_size=1, max_size=5), dist=st.floats(0.0, 300),
       a=st.floats(0.3, 5), j=st.floats(0.3, 20))
def test_vectorised_reach_matches_the_scalar_one(u, dist, a, j):
    from eaoa.flight.scurve import reach_v

    n = len(u)
    got = reach_v(np.array(u), np.full(n, dist), np.full(n, a), np.full(n, j))
    assert got == pytest.approx([reach(x, dist, a, j) for x in u], rel=1e-9, abs=1e-9)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.lists(st.sampled_from([0.0, -0.0, 1.0, 2.5, np.inf]), min_size=3, max_size=3),
                min_size=1, max_size=40))
def test_kinds_of_legs_are_exact(rows):
    """`_kinds` (legs alike share their power samples): every row maps to a representative
    equal to it bit for bit, and no two representatives are alike."""
    from eaoa.flight.trajectory import _kinds

    key = np.array(rows, dtype=float)
    rep, inv = _kinds(key)
    assert key[rep][inv].tobytes() == key.tobytes()
    assert len({key[r].tobytes() for r in rep}) == len(rep)


@pytest.mark.parametrize("n", [1, 7, 5000])
def test_kinds_of_many_rows_are_numpys_unique_rows(n):
    """Thousands of kinds (two kinds share a bucket of the hash table hundreds of times): as
    many kinds as numpy's unique rows, each row mapped to a bit-equal representative."""
    from eaoa.flight.trajectory import _kinds

    rng = np.random.default_rng(n)
    base = rng.normal(size=(n, 3))
    key = base[rng.integers(0, n, 2 * n)]  # every kind at least once on average, some twice
    key[::5, 1] = -0.0
    rep, inv = _kinds(key)
    assert key[rep][inv].tobytes() == key.tobytes()
    assert len(rep) == len({r.tobytes() for r in key}) == len({key[r].tobytes() for r in rep})


@given(a=st.integers(0, 2**64 - 1), b=st.integers(0, 2**64 - 1), a2=st.integers(0, 2**64 - 1))
def test_kinds_survive_a_hash_collision(a, b, a2):
    """Two different rows of the same hash (built from the hash's own recurrence) are two
    kinds: the fast path's exactness check catches the collision."""
    from eaoa.flight.trajectory import _HASH_MUL, _kinds

    m = int(_HASH_MUL)
    b2 = ((a * m) ^ b ^ (a2 * m)) % 2**64  # (a·M) ^ b == (a2·M) ^ b2 (mod 2⁶⁴)
    bits = np.array([[a, b], [a2, b2], [a, b]], dtype=np.uint64)
    key = bits.view(float)
    rep, inv = _kinds(key)
    assert key[rep][inv].tobytes() == key.tobytes()
    assert len(rep) == (1 if (a, b) == (a2, b2) else 2)


@settings(max_examples=60, deadline=None)
@given(kinds=st.integers(1, 4), legs=st.integers(1, 30), m=st.sampled_from([14, 20]),
       seed=st.integers(0, 2**32 - 1))
def test_leg_energy_is_the_row_sum_to_the_last_bit(kinds, legs, m, seed):
    """`_leg_energy` (the kinds' products, each leg's cruise and dwell) is the row sum of
    the whole (legs, m) products bit for bit, in the solver's layout (14) and any other."""
    from eaoa.flight.trajectory import _leg_energy

    rng = np.random.default_rng(seed)
    p = rng.uniform(50, 900, (kinds, m))
    w = rng.uniform(0, 3, (kinds, m))
    cruise = (m - 2) // 2
    w[:, cruise] = w[:, -1] = 0.0
    inv = rng.integers(0, kinds, legs)
    t2, dwell = rng.uniform(0, 40, legs), rng.uniform(0, 5, legs)
    full = (p * w)[inv]
    full[:, cruise] = p[inv, cruise] * t2
    full[:, -1] = p[inv, -1] * dwell
    got = _leg_energy(p * w, p, inv, cruise, t2, dwell)
    assert got.tobytes() == full.sum(axis=1).tobytes()


@pytest.mark.parametrize("vehicle", [IRIS, M100], ids=["pass", "stop"])
def test_each_leg_of_a_survey_gets_its_own_energy(vehicle):
    """A lawnmower with legs of a few kinds, and one climbing leg: each leg's energy is the
    integral of its own fine samples (a wrong kind would give it another leg's)."""
    pts = [[0.0, 0.0, 10.0]]
    for i in range(6):
        x = 60.0 if i % 2 == 0 else 0.0
        pts += [[x, pts[-1][1], 10.0], [x, pts[-1][1] + 8.0 + 4.0 * (i % 3), 10.0]]
    pts += [[0.0, 0.0, 16.0]]
    tr = solve(build_route(mission_from_path(np.array(pts), speed=6.0), vehicle), vehicle, 0.2)
    s = tr.samples(0.005)
    for leg in range(len(tr.length)):
        m = s["leg"] == leg
        want = float(np.trapezoid(s["power"][m], s["t"][m]))
        assert tr.energy_j[leg] == pytest.approx(want, rel=3e-3, abs=1.0), leg


@pytest.mark.parametrize("vehicle", [IRIS, M100], ids=["pass", "stop"])
@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.floats(-60, 60), st.floats(-60, 60), st.floats(5, 40)),
                min_size=3, max_size=12))
def test_no_leg_asks_more_than_its_s_curve_can_give(vehicle, xyz):
    """Every leg's entry and exit speeds are within what the S-curve reaches over its length
    from the other end, forwards (accelerating) and backwards (braking): the corner passes'
    invariant, against the scalar closed form."""
    tr = solve(build_route(mission_from_path(np.array(xyz), speed=8.0), vehicle), vehicle)
    for k in range(len(tr.length)):
        u, w, L, a, j = tr.v_in[k], tr.v_out[k], tr.length[k], tr.accel[k], tr.jerk[k]
        assert w <= reach(u, L, a, j) * (1 + 1e-9) + 1e-9, k
        assert u <= reach(w, L, a, j) * (1 + 1e-9) + 1e-9, k
