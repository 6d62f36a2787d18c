"""Energy model ``linear``: the paper's Eq. 12 as its tables use it, E = λ·T + γ·ΣΦ[deg]."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from eaoa.energy.base import SegmentModel, model_params
from eaoa.energy.parameters import PAPER_LINEAR

__all__ = ["LinearModel"]


@dataclass(frozen=True)
class LinearModel(SegmentModel):
    """Eq. 12: E = λ·T + γ·ΣΦ, T the 3-D path length [m], Φ the turn angles [deg].

    Parameters
    ----------
    lam : λ, energy per metre flown [kJ/m] (`PAPER_LINEAR`: 0.1164)
    gamma : γ, energy per degree turned [kJ/deg] (`PAPER_LINEAR`: 0.0173)

    Examples
    --------
    150 m and one 90° turn: 0.1164·150 + 0.0173·90 = 19.017 kJ.
    """

    lam: float = PAPER_LINEAR["lambda"]
    gamma: float = PAPER_LINEAR["gamma"]
    name: ClassVar[str] = "linear"
    DEFAULTS: ClassVar[Mapping[str, float]] = PAPER_LINEAR

    @classmethod
    def from_params(cls, params: Mapping[str, Any] | None = None) -> LinearModel:
        p = model_params(cls.name, cls.DEFAULTS, params)
        return cls(lam=p["lambda"], gamma=p["gamma"])

    def leg_kj(self, length, horizontal, dz, speed: float) -> np.ndarray:
        """λ·ℓ for each segment of 3-D length ℓ [m]. [kJ]"""
        return self.lam * np.asarray(length, dtype=float)

    def turn_kj(self, turn_deg, rotation_rate: float) -> np.ndarray:
        """γ·Φ, whatever the rotation rate. [kJ]"""
        return self.gamma * np.asarray(turn_deg, dtype=float)
