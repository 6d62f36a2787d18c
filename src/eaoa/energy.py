"""Energy models of a UAV flying a path (SPEC §7; the paper's Eq. 12 and two models beyond it).

Every model answers one question through one method::

    model.breakdown(path, speed, rotation_rate) -> EnergyBreakdown

with the energy of the whole path [kJ] and its split per segment kind (``"sweep"``,
``"transition"``, ``"detour"``) plus ``"turn"`` (the energy of the turns, charged at the
vertices); a whole flight (SPEC §14) adds ``"takeoff"``, ``"transit"``, ``"return"`` and
``"landing"`` for the kinds it holds. The models live in the registry `MODELS` (name → class); `get_model` builds one from a
scenario's ``energy`` block.

- ``linear`` — Eq. 12 as the paper's tables use it: E = λ·T + γ·ΣΦ[deg].
- ``zeng`` — rotary-wing propulsion power P(V) of Zeng, Xu & Zhang (2019).
- ``difranco`` — the measured model of Di Franco & Buttazzo (3DR Iris+-class).

Turn angles are those of `eaoa.metrics.turn_angles` (Eq. 9–10, 3-D, zero-length segments merged).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field, fields
from types import MappingProxyType
from typing import Any, ClassVar, Protocol, runtime_checkable

import numpy as np

from eaoa.errors import UserInputError
from eaoa.path import Path, SegmentKind

__all__ = [
    "KINDS",
    "MODELS",
    "DiFrancoModel",
    "EnergyBreakdown",
    "EnergyModel",
    "LinearModel",
    "ZengModel",
    "get_model",
]

G = 9.80665  #: standard gravity [m/s²]

#: The keys of `EnergyBreakdown.by_kind`, in this order.
KINDS: tuple[str, ...] = ("sweep", "transition", "detour", "turn")
_KIND_NAMES = {int(SegmentKind.SWEEP): "sweep", int(SegmentKind.TRANSITION): "transition",
               int(SegmentKind.DETOUR): "detour"}
#: Kinds of the whole flight (SPEC §14): keys of `EnergyBreakdown.by_kind` only when present.
_FLIGHT_KIND_NAMES = {int(SegmentKind.TAKEOFF): "takeoff", int(SegmentKind.TRANSIT): "transit",
                      int(SegmentKind.RETURN): "return", int(SegmentKind.LANDING): "landing"}


@dataclass(frozen=True)
class EnergyBreakdown:
    """Energy of a path [kJ], total and per kind (keys `KINDS`; they sum to the total)."""

    total_kj: float
    by_kind: Mapping[str, float] = field(default_factory=dict)


@runtime_checkable
class EnergyModel(Protocol):
    """The interface of every energy model."""

    name: str

    def breakdown(self, path: Path, speed: float, rotation_rate: float) -> EnergyBreakdown:
        """Energy of flying `path` at `speed` [m/s], turning at `rotation_rate` [deg/s]. [kJ]"""
        ...


# ----------------------------------------------------------------------------------------------
# shared helpers


def _check_motion(speed: float, rotation_rate: float) -> None:
    if not (math.isfinite(speed) and speed > 0):
        raise UserInputError(f"speed must be a finite number > 0 m/s, got {speed!r}")
    if not (math.isfinite(rotation_rate) and rotation_rate > 0):
        raise UserInputError(f"rotation_rate must be a finite number > 0 deg/s, got {rotation_rate!r}")


def _segments(path: Path) -> tuple[Path, np.ndarray, np.ndarray, np.ndarray]:
    """The merged path, its 3-D lengths, horizontal lengths and height changes, per segment [m]."""
    p = path.merged()
    d = np.diff(p.points, axis=0)
    return p, np.linalg.norm(d, axis=1), np.hypot(d[:, 0], d[:, 1]), d[:, 2]


def _by_kind(kinds: np.ndarray, seg_kj: np.ndarray, turn_kj: float) -> EnergyBreakdown:
    out = dict.fromkeys(KINDS, 0.0)
    for code, name in _KIND_NAMES.items():
        out[name] = float(seg_kj[kinds == code].sum())
    out["turn"] = float(turn_kj)
    for code, name in _FLIGHT_KIND_NAMES.items():
        if (kinds == code).any():
            out[name] = float(seg_kj[kinds == code].sum())
    return EnergyBreakdown(total_kj=float(sum(out.values())), by_kind=MappingProxyType(out))


def _turn_sum_deg(points: np.ndarray) -> float:
    from eaoa.metrics import turn_angles

    return float(turn_angles(points).sum())


def _params(name: str, defaults: Mapping[str, float], given: Mapping[str, Any] | None) -> dict:
    """Defaults overridden by `given`, each checked to be a finite number > 0."""
    out = dict(defaults)
    for key, value in (given or {}).items():
        if key not in defaults:
            valid = ", ".join(sorted(defaults))
            raise UserInputError(
                f"energy.{key}: unknown parameter of model {name!r} (valid: {valid})"
            )
        try:
            v = float(value)
        except (TypeError, ValueError):
            raise UserInputError(f"energy.{key}: must be a number, got {value!r}") from None
        if not math.isfinite(v) or v < 0:
            raise UserInputError(f"energy.{key}: must be a finite number >= 0, got {value!r}")
        out[key] = v
    return out


# ----------------------------------------------------------------------------------------------
# linear (Eq. 12)


@dataclass(frozen=True)
class LinearModel:
    """Eq. 12: E = λ·T + γ·ΣΦ, T the 3-D path length [m], Φ the turn angles [deg].

    Parameters
    ----------
    lam : λ, energy per metre flown [kJ/m] (paper: 0.1164)
    gamma : γ, energy per degree turned [kJ/deg] (paper: 0.0173)
    """

    lam: float = 0.1164
    gamma: float = 0.0173
    name: ClassVar[str] = "linear"
    DEFAULTS: ClassVar[Mapping[str, float]] = MappingProxyType({"lambda": 0.1164, "gamma": 0.0173})

    @classmethod
    def from_params(cls, params: Mapping[str, Any] | None = None) -> LinearModel:
        p = _params(cls.name, cls.DEFAULTS, params)
        return cls(lam=p["lambda"], gamma=p["gamma"])

    def breakdown(self, path: Path, speed: float, rotation_rate: float) -> EnergyBreakdown:
        _check_motion(speed, rotation_rate)
        p, length, _, _ = _segments(path)
        return _by_kind(p.kinds, self.lam * length, self.gamma * _turn_sum_deg(p.points))


# ----------------------------------------------------------------------------------------------
# Zeng, Xu & Zhang (2019)


@dataclass(frozen=True)
class ZengModel:
    """Rotary-wing propulsion power of Zeng, Xu & Zhang (2019), SPEC §7.

    P(V) = P0·(1 + 3V²/U_tip²) + Pi·(√(1 + V⁴/(4v0⁴)) − V²/(2v0²))^½ + ½·d0·ρ·s·A·V³ [W], with
    P0 = (δ/8)·ρ·s·A·Ω³·R³, Pi = (1 + k)·W^1.5/√(2ρA), v0 = √(W/(2ρA)).

    A segment of 3-D length ℓ, horizontal length ℓh and height change Δz is flown in ℓ/v seconds
    along the straight line, at horizontal speed V = v·ℓh/ℓ: its energy is P(V)·ℓ/v plus
    m·g·Δz = W·Δz when it climbs (descents recover nothing). A turn of Φ [deg] is flown hovering
    for Φ/ω seconds: P(0)·Φ/ω.

    Attributes (SPEC §7 defaults): W weight [N]; rho air density [kg/m³]; R rotor radius [m];
    A rotor disc area [m²]; Omega blade angular velocity [rad/s]; U_tip tip speed [m/s];
    s rotor solidity; d0 fuselage drag ratio; k induced power correction; delta profile drag
    coefficient.
    """

    W: float = 20.0
    rho: float = 1.225
    R: float = 0.4
    A: float = 0.503
    Omega: float = 300.0
    U_tip: float = 120.0
    s: float = 0.05
    d0: float = 0.6
    k: float = 0.1
    delta: float = 0.012
    name: ClassVar[str] = "zeng"
    #: the parameters a scenario may set, with their defaults: every field above
    DEFAULTS: ClassVar[Mapping[str, float]]

    @classmethod
    def from_params(cls, params: Mapping[str, Any] | None = None) -> ZengModel:
        return cls(**_params(cls.name, cls.DEFAULTS, params))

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

    def breakdown(self, path: Path, speed: float, rotation_rate: float) -> EnergyBreakdown:
        _check_motion(speed, rotation_rate)
        p, length, horiz, dz = _segments(path)
        with np.errstate(invalid="ignore", divide="ignore"):
            v_h = np.where(length > 0, speed * horiz / length, 0.0)
        seg_j = self.power(v_h) * length / speed + self.W * np.maximum(dz, 0.0)
        turn_j = self.hover_power_w * _turn_sum_deg(p.points) / rotation_rate
        return _by_kind(p.kinds, seg_j / 1000.0, turn_j / 1000.0)


# ----------------------------------------------------------------------------------------------
# Di Franco & Buttazzo



ZengModel.DEFAULTS = MappingProxyType({f.name: f.default for f in fields(ZengModel)})

@dataclass(frozen=True)
class DiFrancoModel:
    """Measured model of Di Franco & Buttazzo (3DR Iris+-class quadrotor), SPEC §7.

    Cruise power P(v) = c4·v⁴ + c3·v³ + c2·v² + c1·v + c0 [W]; a turn costs
    ``rotation_j_per_deg`` per degree; climbing costs ``climb_power`` at ``climb_speed`` and
    descending ``descent_power`` at ``descent_speed``.

    A segment is split into its horizontal and vertical components flown one after the other (the
    model was measured for pure cruise, pure climb and pure descent): the horizontal length ℓh at
    cruise speed v costs P(v)·ℓh/v, the height change Δz costs climb_power·Δz/climb_speed
    (Δz > 0) or descent_power·|Δz|/descent_speed (Δz < 0). Turns cost
    rotation_j_per_deg·Φ[deg], whatever the rotation rate.
    """

    c4: float = 0.003684
    c3: float = 0.02254
    c2: float = -0.6962
    c1: float = 0.3298
    c0: float = 221.3
    rotation_j_per_deg: float = 6.117
    climb_power: float = 249.0
    climb_speed: float = 2.09
    descent_power: float = 212.5
    descent_speed: float = 1.28
    name: ClassVar[str] = "difranco"
    DEFAULTS: ClassVar[Mapping[str, float]] = MappingProxyType(
        {"rotation_j_per_deg": 6.117, "climb_power": 249.0, "climb_speed": 2.09,
         "descent_power": 212.5, "descent_speed": 1.28}
    )

    @classmethod
    def from_params(cls, params: Mapping[str, Any] | None = None) -> DiFrancoModel:
        p = _params(cls.name, cls.DEFAULTS, params)
        for key in ("climb_speed", "descent_speed"):
            if p[key] <= 0:
                raise UserInputError(f"energy.{key}: must be > 0 m/s, got {p[key]!r}")
        return cls(**p)

    def power(self, v) -> np.ndarray:
        """Cruise power at speed `v` [m/s] (array-like). [W]"""
        v = np.asarray(v, dtype=float)
        return (((self.c4 * v + self.c3) * v + self.c2) * v + self.c1) * v + self.c0

    def breakdown(self, path: Path, speed: float, rotation_rate: float) -> EnergyBreakdown:
        _check_motion(speed, rotation_rate)
        p, _, horiz, dz = _segments(path)
        cruise = float(self.power(speed)) * horiz / speed
        climb = self.climb_power * np.maximum(dz, 0.0) / self.climb_speed
        descent = self.descent_power * np.maximum(-dz, 0.0) / self.descent_speed
        turn_j = self.rotation_j_per_deg * _turn_sum_deg(p.points)
        return _by_kind(p.kinds, (cruise + climb + descent) / 1000.0, turn_j / 1000.0)


# ----------------------------------------------------------------------------------------------
# registry

#: name → model class (each has ``from_params(params)``).
MODELS: Mapping[str, Any] = MappingProxyType(
    {"linear": LinearModel, "zeng": ZengModel, "difranco": DiFrancoModel}
)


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
