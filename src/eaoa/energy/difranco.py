"""Energy model ``difranco``: the measured model of Di Franco & Buttazzo (3DR Iris+-class)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any, ClassVar

import numpy as np

from eaoa.energy.base import SegmentModel
from eaoa.energy.parameters import DIFRANCO_IRIS_PLUS as _P
from eaoa.errors import UserInputError

__all__ = ["DiFrancoModel"]


@dataclass(frozen=True)
class DiFrancoModel(SegmentModel):
    """Measured model of Di Franco & Buttazzo (3DR Iris+-class quadrotor), SPEC §7.

    Cruise power P(v) = c4·v⁴ + c3·v³ + c2·v² + c1·v + c0 [W]; a turn costs
    ``rotation_j_per_deg`` per degree; climbing costs ``climb_power`` at ``climb_speed`` and
    descending ``descent_power`` at ``descent_speed`` (defaults `DIFRANCO_IRIS_PLUS`).

    A segment is split into its horizontal and vertical components flown one after the other (the
    model was measured for pure cruise, pure climb and pure descent): the horizontal length ℓh at
    cruise speed v costs P(v)·ℓh/v, the height change Δz costs climb_power·Δz/climb_speed
    (Δz > 0) or descent_power·|Δz|/descent_speed (Δz < 0). Turns cost
    rotation_j_per_deg·Φ[deg], whatever the rotation rate. The polynomial's coefficients are the
    fit itself and not scenario parameters.
    """

    c4: float = _P["c4"]
    c3: float = _P["c3"]
    c2: float = _P["c2"]
    c1: float = _P["c1"]
    c0: float = _P["c0"]
    rotation_j_per_deg: float = _P["rotation_j_per_deg"]
    climb_power: float = _P["climb_power"]
    climb_speed: float = _P["climb_speed"]
    descent_power: float = _P["descent_power"]
    descent_speed: float = _P["descent_speed"]
    name: ClassVar[str] = "difranco"
    DEFAULTS: ClassVar[Mapping[str, float]] = MappingProxyType(
        {k: _P[k] for k in ("rotation_j_per_deg", "climb_power", "climb_speed", "descent_power",
                            "descent_speed")}
    )

    @classmethod
    def from_params(cls, params: Mapping[str, Any] | None = None) -> DiFrancoModel:
        model = super().from_params(params)
        for key in ("climb_speed", "descent_speed"):
            if getattr(model, key) <= 0:
                raise UserInputError(f"energy.{key}: must be > 0 m/s, got {getattr(model, key)!r}")
        return model

    def power(self, v) -> np.ndarray:
        """Cruise power at speed `v` [m/s] (array-like). [W]"""
        v = np.asarray(v, dtype=float)
        return (((self.c4 * v + self.c3) * v + self.c2) * v + self.c1) * v + self.c0

    def leg_kj(self, length, horizontal, dz, speed: float) -> np.ndarray:
        """Cruise over ℓh, then climb or descend Δz. [kJ]"""
        dz = np.asarray(dz, dtype=float)
        cruise = float(self.power(speed)) * np.asarray(horizontal, dtype=float) / speed
        climb = self.climb_power * np.maximum(dz, 0.0) / self.climb_speed
        descent = self.descent_power * np.maximum(-dz, 0.0) / self.descent_speed
        return (cruise + climb + descent) / 1000.0

    def turn_kj(self, turn_deg, rotation_rate: float) -> np.ndarray:
        """rotation_j_per_deg·Φ, whatever the rotation rate. [kJ]"""
        return self.rotation_j_per_deg * np.asarray(turn_deg, dtype=float) / 1000.0
