"""The power model: momentum theory in hover, linear in its parameters, physical trends."""

from __future__ import annotations

import math

import numpy as np
import pytest

from eaoa.flight.power import G, hover_power_w, power_features, power_w, theta
from eaoa.flight.vehicle import load_vehicle

M100 = load_vehicle("m100")


def test_hover_induced_power_is_momentum_theory():
    v = M100.with_params(profile_power=0.0, avionics_power=0.0)
    for payload in (0.0, 0.5, 2.0):
        W = (v.mass + payload) * G
        ideal = W**1.5 / math.sqrt(2 * v.air_density * v.rotor_area)
        assert hover_power_w(v, payload) == pytest.approx(v.induced_factor * ideal, rel=1e-12)
    ratio = hover_power_w(v, 1.0) / hover_power_w(v, 0.0)
    assert ratio == pytest.approx(((v.mass + 1.0) / v.mass) ** 1.5, rel=1e-12)


def test_power_is_linear_in_theta():
    rng = np.random.default_rng(1)
    vh, ah, vz, az = rng.uniform(0, 12, 50), rng.uniform(-2, 2, 50), rng.uniform(-3, 3, 50), rng.uniform(-1, 1, 50)
    f = power_features(M100, 0.3, vh, ah, vz, az)
    assert np.allclose(np.maximum(f @ theta(M100), M100.avionics_power),
                       power_w(M100, 0.3, vh, ah, vz, az))


def test_climbing_costs_more_than_hovering_and_descending_less():
    p = power_w(M100, 0.0, 0.0, 0.0, np.array([-2.0, 0.0, 2.0]))
    assert p[0] < p[1] < p[2]


@pytest.mark.parametrize("vz", [0.5, 2.0, 3.0, 8.0])
def test_vertical_climb_rise_is_momentum_theory(vz):
    """In a vertical climb the induced velocity falls: the ideal rotor power rises by
    T·(vz/2 + √(vz²/4 + v_h²) − v_h) (closed form), about T·vz/2 when slow, not m·g·vz."""
    v = M100
    T = v.mass * G
    vh = math.sqrt(T / (2 * v.air_density * v.rotor_area))
    rise = T * (vz / 2 + math.sqrt(vz**2 / 4 + vh**2) - vh) / v.climb_efficiency
    got = power_w(v, 0.0, 0.0, 0.0, vz) - power_w(v, 0.0, 0.0, 0.0, 0.0)
    assert got == pytest.approx(rise, rel=1e-9)
    assert got < T * vz / v.climb_efficiency


def test_climb_in_fast_forward_flight_costs_the_potential_energy_rate():
    """With the air speed far above the induced velocity, a climb costs T·vz/η_c."""
    v = M100
    T = v.mass * G
    got = power_w(v, 0.0, 40.0, 0.0, 1.0) - power_w(v, 0.0, 40.0, 0.0, 0.0)
    assert got == pytest.approx(T * 1.0 / v.climb_efficiency, rel=0.03)


def test_air_speed_drives_drag_and_induced_power():
    """A head wind at the same ground speed is flown at a higher air speed: at 10 m/s the drag
    grows; hovering in wind relieves some induced power (β < 1) and adds drag."""
    v = M100
    calm = power_w(v, 0.0, 10.0, 0.0, 0.0)
    head = power_w(v, 0.0, 10.0, 0.0, 0.0, air_h=15.0)
    assert head > calm
    drag = 0.5 * v.air_density * v.drag_area * (15.0**3 - 10.0**3)
    rest = power_features(v, 0.0, 10.0, 0.0, 0.0, air_h=15.0) - power_features(v, 0.0, 10.0, 0.0, 0.0)
    assert rest[2] * v.drag_area == pytest.approx(drag, rel=1e-12)


def test_wake_share_keeps_induced_power_in_forward_flight():
    v0 = M100.with_params(wake_share=0.0)
    v1 = M100.with_params(wake_share=0.9)
    drop0 = power_w(v0, 0.0, 0.0, 0.0, 0.0) - power_w(v0, 0.0, 8.0, 0.0, 0.0)
    drop1 = power_w(v1, 0.0, 0.0, 0.0, 0.0) - power_w(v1, 0.0, 8.0, 0.0, 0.0)
    assert power_w(v0, 0.0, 0.0, 0.0, 0.0) == pytest.approx(power_w(v1, 0.0, 0.0, 0.0, 0.0))
    assert drop1 < drop0


def test_accelerating_costs_more_than_cruising():
    a = power_w(M100, 0.0, 5.0, 1.5, 0.0)
    c = power_w(M100, 0.0, 5.0, 0.0, 0.0)
    assert a > c


def test_fast_flight_drag_dominates():
    p = power_w(M100, 0.0, np.array([10.0, 20.0, 30.0]), 0.0, 0.0)
    assert p[0] < p[1] < p[2]
