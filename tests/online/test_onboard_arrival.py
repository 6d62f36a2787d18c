"""When the onboard loop expects to reach each point of a path (`eaoa.online.onboard.arrival`),
against the flight model's own trajectory (`eaoa.flight.trajectory.solve`) as the oracle."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from eaoa.flight.trajectory import solve
from eaoa.flight.vehicle import load_vehicle
from eaoa.flown.predict import CHECK_VEHICLE
from eaoa.online.loop import _route
from eaoa.online.onboard import arrival

VEHICLE = load_vehicle(CHECK_VEHICLE)


def _solved_times(v0: float, v: float, length: float, s: np.ndarray) -> np.ndarray:
    """The solver's time at arclengths ``s`` of a level leg flown at ``v``, entered at ``v0``
    (a lead-in leg flown at v0 first, as the loop enters a route at speed)."""
    lead = 60.0 if v0 > 0 else 0.0
    pts = np.array([[-lead, 0.0, 5.0], [0.0, 0.0, 5.0], [length, 0.0, 5.0]])[(0 if lead else 1):]
    n = len(pts)
    route = _route(pts, stop=np.r_[True, np.zeros(n - 2, bool), True], hold=np.zeros(n),
                   radius=np.zeros(n), speed=np.r_[np.full(n - 2, v0), v] if lead else [v],
                   climb=np.full(n - 1, 2.0), descent=np.full(n - 1, 1.0),
                   phase=np.ones(n - 1, int), waypoint=np.zeros(n, bool))
    smp = solve(route, VEHICLE).samples(dt=0.01)
    x, t = smp["x"], smp["t"]
    t0 = np.interp(0.0, x, t)  # the time at the leg's start
    return np.interp(s, x, t) - t0


@settings(max_examples=25, deadline=None)
@given(v=st.floats(2.0, 10.0), frac=st.one_of(st.just(0.0), st.floats(0.1, 0.8)))
def test_from_a_given_speed_the_arrival_is_the_solver_s(v, frac):
    v0 = frac * v
    length = 120.0
    s = np.linspace(0.0, 0.5 * length, 41)
    want = _solved_times(v0, v, length, s)
    got = arrival(s, v0, v, VEHICLE)
    # exact after the speed change, within 0.2 s inside it (mean acceleration there)
    assert np.max(np.abs(got - want)) <= 0.2
    assert got[-1] == pytest.approx(want[-1], abs=0.05)


def test_from_rest_the_vehicle_arrives_later_than_at_cruise():
    s = np.array([2.0, 5.0, 20.0])
    late = arrival(s, 0.0, 4.0, VEHICLE) - s / 4.0
    assert np.all(late > 0.5)  # beyond the ± TIME_SLACK_S window the old s / v kept
    assert np.allclose(arrival(s, 4.0, 4.0, VEHICLE), s / 4.0)
