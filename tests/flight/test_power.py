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
    assert p[2] - p[1] >= M100.mass * G * 2.0 - 1e-9  # at least the potential energy rate


def test_accelerating_costs_more_than_cruising():
    a = power_w(M100, 0.0, 5.0, 1.5, 0.0)
    c = power_w(M100, 0.0, 5.0, 0.0, 0.0)
    assert a > c


def test_fast_flight_drag_dominates():
    p = power_w(M100, 0.0, np.array([10.0, 20.0, 30.0]), 0.0, 0.0)
    assert p[0] < p[1] < p[2]
