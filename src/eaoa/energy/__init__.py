"""Energy models of a UAV flying a path (SPEC §7; the paper's Eq. 12 and two models beyond it).

Every model answers one question through one method (`EnergyModel`)::

    model.breakdown(path, speed, rotation_rate) -> EnergyBreakdown

with the energy of the whole path [kJ] and its split per segment kind plus ``"turn"``. One file
per model, registered in `MODELS` (name → class with ``from_params(params)``); `get_model`
builds one from a scenario's ``energy`` block. Parameter tables with units and sources:
`eaoa.energy.parameters`.

- ``linear`` — Eq. 12 as the paper's tables use it: E = λ·T + γ·ΣΦ[deg] (`PAPER_LINEAR`).
- ``zeng`` — rotary-wing propulsion power P(V) of Zeng, Xu & Zhang (2019).
- ``difranco`` — the measured model of Di Franco & Buttazzo (3DR Iris+-class).

Turn angles are those of `eaoa.kinematics.turn_angles` (Eq. 9–10, 3-D, zero-length segments
merged).
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType
from typing import Any

from eaoa.energy.base import KINDS, EnergyBreakdown, EnergyModel, SegmentModel
from eaoa.energy.difranco import DiFrancoModel
from eaoa.energy.flight import FlightEnergyModel
from eaoa.energy.linear import LinearModel
from eaoa.energy.parameters import ENERGY_MODEL_PARAMETERS, PAPER_LINEAR
from eaoa.energy.zeng import ZengModel
from eaoa.errors import UserInputError

__all__ = [
    "ENERGY_MODEL_PARAMETERS",
    "KINDS",
    "MODELS",
    "PAPER_LINEAR",
    "DiFrancoModel",
    "EnergyBreakdown",
    "EnergyModel",
    "LinearModel",
    "SegmentModel",
    "ZengModel",
    "get_model",
]

#: name → model class (each has ``from_params(params)``).
MODELS: Mapping[str, Any] = MappingProxyType({
    "linear": LinearModel,
    "zeng": ZengModel,
    "difranco": DiFrancoModel,
    "flight": FlightEnergyModel,
})


def get_model(name: str = "linear", params: Mapping[str, Any] | None = None) -> EnergyModel:
    """The energy model called `name`, its defaults overridden by `params`.

    Parameters
    ----------
    name : one of `MODELS` (``linear``, ``zeng``, ``difranco``)
    params : parameter overrides, e.g. ``{"lambda": 0.12, "gamma": 0.02}`` for ``linear``

    Raises
    ------
    UserInputError
        Unknown model name or parameter, or a value that is not a finite number >= 0.
    """
    try:
        cls = MODELS[name]
    except (KeyError, TypeError):
        valid = ", ".join(MODELS)
        raise UserInputError(f"energy.model: unknown model {name!r} (valid: {valid})") from None
    return cls.from_params(params)
