"""Energy models (SPEC §7): golden numbers, analytic paths, the registry."""

from __future__ import annotations

import math
from dataclasses import fields

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from eaoa.energy import (
    ENERGY_MODEL_PARAMETERS,
    KINDS,
    MODELS,
    PAPER_LINEAR,
    DiFrancoModel,
    EnergyModel,
    LinearModel,
    SegmentModel,
    ZengModel,
    get_model,
)
from eaoa.errors import UserInputError
from eaoa.path import Path, SegmentKind

# a 100 m straight leg, a 90° horizontal turn, then 50 m
L_PATH = Path(np.array([[0, 0, 10], [100, 0, 10], [100, 50, 10]], float),
              np.array([SegmentKind.SWEEP, SegmentKind.TRANSITION]))


def test_zeng_hover_power_is_168_5_w():
    assert ZengModel().hover_power_w == pytest.approx(168.5, abs=0.5)


def test_zeng_power_formula_by_hand():
    # SPEC §7 defaults, evaluated term by term at V = 10 m/s
    W, rho, R, A, Om, Ut, s, d0, k, delta = 20, 1.225, 0.4, 0.503, 300, 120, 0.05, 0.6, 0.1, 0.012
    p0 = delta / 8 * rho * s * A * Om**3 * R**3
    pi = (1 + k) * W**1.5 / math.sqrt(2 * rho * A)
    v0 = math.sqrt(W / (2 * rho * A))
    V = 10.0
    expected = (p0 * (1 + 3 * V**2 / Ut**2)
                + pi * math.sqrt(math.sqrt(1 + V**4 / (4 * v0**4)) - V**2 / (2 * v0**2))
                + 0.5 * d0 * rho * s * A * V**3)
    assert float(ZengModel().power(V)) == pytest.approx(expected, rel=1e-12)


def test_zeng_breakdown_analytic():
    m = ZengModel()
    b = m.breakdown(L_PATH, 8.0, 30.0)
    p8 = float(m.power(8.0))
    assert b.by_kind["sweep"] == pytest.approx(p8 * 100 / 8 / 1000)
    assert b.by_kind["transition"] == pytest.approx(p8 * 50 / 8 / 1000)
    assert b.by_kind["turn"] == pytest.approx(m.hover_power_w * 90 / 30 / 1000)
    # a vertical climb of 10 m: hover for 10/v s plus m·g·Δz = W·Δz; descent recovers nothing
    up = m.breakdown(Path.from_points([[0, 0, 0], [0, 0, 10]]), 2.0, 30.0)
    assert up.total_kj == pytest.approx((m.hover_power_w * 5 + 20 * 10) / 1000)
    down = m.breakdown(Path.from_points([[0, 0, 10], [0, 0, 0]]), 2.0, 30.0)
    assert down.total_kj == pytest.approx(m.hover_power_w * 5 / 1000)


def test_difranco_analytic():
    m = DiFrancoModel()
    p8 = 0.003684 * 8**4 + 0.02254 * 8**3 - 0.6962 * 8**2 + 0.3298 * 8 + 221.3  # 206.011744 W
    assert p8 == pytest.approx(206.011744)
    b = m.breakdown(L_PATH, 8.0, 30.0)
    assert b.by_kind["sweep"] == pytest.approx(p8 * 100 / 8 / 1000)
    assert b.by_kind["turn"] == pytest.approx(6.117 * 90 / 1000)
    # 30 m horizontal + 10 m climb: cruise for the horizontal part, 249 W at 2.09 m/s for Δz
    climb = m.breakdown(Path.from_points([[0, 0, 0], [30, 0, 10]]), 8.0, 30.0)
    assert climb.total_kj == pytest.approx((p8 * 30 / 8 + 249 * 10 / 2.09) / 1000)
    desc = m.breakdown(Path.from_points([[0, 0, 10], [30, 0, 0]]), 8.0, 30.0)
    assert desc.total_kj == pytest.approx((p8 * 30 / 8 + 212.5 * 10 / 1.28) / 1000)


def test_linear_is_eq_12():
    b = LinearModel().breakdown(L_PATH, 8.0, 30.0)
    assert b.total_kj == pytest.approx(0.1164 * 150 + 0.0173 * 90)
    assert b.by_kind == {"sweep": pytest.approx(11.64), "transition": pytest.approx(5.82),
                         "detour": 0.0, "turn": pytest.approx(0.0173 * 90)}


@settings(max_examples=30, deadline=None)
@given(st.lists(st.tuples(*[st.floats(-50, 50)] * 3), min_size=2, max_size=12),
       st.sampled_from(sorted(MODELS)))
def test_kinds_sum_to_total(pts, name):
    pts = np.array(pts)
    kinds = np.arange(len(pts) - 1) % 3
    b = get_model(name).breakdown(Path(pts, kinds), 6.0, 25.0)
    assert tuple(b.by_kind) == KINDS
    assert sum(b.by_kind.values()) == pytest.approx(b.total_kj, rel=1e-12, abs=1e-12)
    assert all(v >= 0 for v in b.by_kind.values())


def test_registry_and_protocol():
    for name in MODELS:
        model = get_model(name)
        assert isinstance(model, EnergyModel) and model.name == name
    m = get_model("linear", {"lambda": 0.2, "gamma": 0.01})
    assert (m.lam, m.gamma) == (0.2, 0.01)


def test_registry_errors():
    with pytest.raises(UserInputError, match="valid: linear, zeng, difranco"):
        get_model("quadratic")
    with pytest.raises(UserInputError, match=r"energy\.beta.*valid: gamma, lambda"):
        get_model("linear", {"beta": 1})
    with pytest.raises(UserInputError, match=r"energy\.lambda"):
        get_model("linear", {"lambda": -1})
    with pytest.raises(UserInputError, match="speed"):
        LinearModel().breakdown(L_PATH, 0.0, 30.0)


def test_parameter_tables_are_the_models_defaults():
    assert set(ENERGY_MODEL_PARAMETERS) == {"linear", "zeng", "difranco"} <= set(MODELS)
    assert dict(PAPER_LINEAR) == {"lambda": 0.1164, "gamma": 0.0173}  # the paper, §4.1
    assert (LinearModel().lam, LinearModel().gamma) == (0.1164, 0.0173)
    for name, sets in ENERGY_MODEL_PARAMETERS.items():
        table = next(iter(sets.values()))  # the first set is the default
        model = get_model(name)
        for f in fields(model):
            key = {"lam": "lambda"}.get(f.name, f.name)
            assert getattr(model, f.name) == table[key], (name, f.name)
        assert set(MODELS[name].DEFAULTS) <= set(table)


def test_segment_models_price_legs_and_turns_as_breakdown_sums_them():
    # the vectorised pieces the energy objective uses add up to breakdown's total
    segment_models = [n for n, cls in MODELS.items() if issubclass(cls, SegmentModel)]
    assert {"linear", "zeng", "difranco"} <= set(segment_models)
    for name in segment_models:
        model = get_model(name)
        d = np.diff(L_PATH.points, axis=0)
        legs = model.leg_kj(np.linalg.norm(d, axis=1), np.hypot(d[:, 0], d[:, 1]), d[:, 2], 6.0)
        total = float(legs.sum() + model.turn_kj(90.0, 25.0))
        assert model.breakdown(L_PATH, 6.0, 25.0).total_kj == pytest.approx(total, rel=1e-12)
