"""Energy model ``zeng``: rotary-wing propulsion power of Zeng, Xu & Zhang (2019), SPEC §7."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from eaoa.energy.base import SegmentModel
from eaoa.energy.parameters import ZENG_2019

__all__ = ["ZengModel"]


@dataclass(frozen=True)
class ZengModel(SegmentModel):
    """Rotary-wing propulsion power of Zeng, Xu & Zhang (2019), SPEC §7.

    P(V) = P0·(1 + 3V²/U_tip²) + Pi·(√(1 + V⁴/(4v0⁴)) − V²/(2v0²))^½ + ½·d0·ρ·s·A·V³ [W], with
    P0 = (δ/8)·ρ·s·A·Ω³·R³, Pi = (1 + k)·W^1.5/√(2ρA), v0 = √(W/(2ρA)).

    A segment of 3-D length ℓ, horizontal length ℓh and height change Δz is flown in ℓ/v seconds
    along the straight line, at horizontal speed V = v·ℓh/ℓ: its energy is P(V)·ℓ/v plus
    m·g·Δz = W·Δz when it climbs (descents recover nothing). A turn of Φ [deg] is flown hovering
    for Φ/ω seconds: P(0)·Φ/ω.

    Attributes (defaults `ZENG_2019`, units there): W weight [N]; rho air density [kg/m³];
    R rotor radius [m]; A rotor disc area [m²]; Omega blade angular velocity [rad/s]; U_tip tip
    speed [m/s]; s rotor solidity; d0 fuselage drag ratio; k induced power correction; delta
    profile drag coefficient. Hover power with the defaults: 168.5 W.
    """

    W: float = ZENG_2019["W"]
    rho: float = ZENG_2019["rho"]
    R: float = ZENG_2019["R"]
    A: float = ZENG_2019["A"]
    Omega: float = ZENG_2019["Omega"]
    U_tip: float = ZENG_2019["U_tip"]
    s: float = ZENG_2019["s"]
    d0: float = ZENG_2019["d0"]
    k: float = ZENG_2019["k"]
    delta: float = ZENG_2019["delta"]
    name: ClassVar[str] = "zeng"
    #: the parameters a scenario may set, with their defaults: every field above
    DEFAULTS: ClassVar[Mapping[str, float]] = ZENG_2019

    @property
    def p0(self) -> float:
        """Blade profile power in hover P0. [W]"""
        return self.delta / 8 * self.rho * self.s * self.A * self.Omega**3 * self.R**3

    @property
    def pi(self) -> float:
        """Induced power in hover Pi. [W]"""
        return (1 + self.k) * self.W**1.5 / math.sqrt(2 * self.rho * self.A)

    @property
    def v0(self) -> float:
        """Mean rotor induced velocity in hover v0. [m/s]"""
        return math.sqrt(self.W / (2 * self.rho * self.A))

    @property
    def hover_power_w(self) -> float:
        """P(0) = P0 + Pi. [W]"""
        return self.p0 + self.pi

    def power(self, v) -> np.ndarray:
        """Propulsion power at horizontal speed `v` [m/s] (array-like). [W]"""
        v = np.asarray(v, dtype=float)
        v0 = self.v0
        induced = np.sqrt(np.sqrt(1 + v**4 / (4 * v0**4)) - v**2 / (2 * v0**2))
        return (
            self.p0 * (1 + 3 * v**2 / self.U_tip**2)
            + self.pi * induced
            + 0.5 * self.d0 * self.rho * self.s * self.A * v**3
        )

    def leg_kj(self, length, horizontal, dz, speed: float) -> np.ndarray:
        """P(V)·ℓ/v + W·max(Δz, 0) per segment, V = v·ℓh/ℓ. [kJ]"""
        length = np.asarray(length, dtype=float)
        with np.errstate(invalid="ignore", divide="ignore"):
            v_h = np.where(length > 0, speed * np.asarray(horizontal) / length, 0.0)
        seg_j = self.power(v_h) * length / speed + self.W * np.maximum(dz, 0.0)
        return seg_j / 1000.0

    def turn_kj(self, turn_deg, rotation_rate: float) -> np.ndarray:
        """Hovering through the turn: P(0)·Φ/ω. [kJ]"""
        return self.hover_power_w * np.asarray(turn_deg, dtype=float) / rotation_rate / 1000.0
