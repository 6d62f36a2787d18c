"""The interface of every energy model, and the machinery the segment-wise models share.

Every model answers one question through one method::

    model.breakdown(path, speed, rotation_rate) -> EnergyBreakdown

with the energy of the whole path [kJ] and its split per segment kind (``"sweep"``,
``"transition"``, ``"detour"``) plus ``"turn"`` (the energy of the turns, charged at the
vertices). A model that prices each straight segment on its own and each turn by its angle
derives from `SegmentModel` and writes two pure, vectorised functions — ``leg_kj`` and
``turn_kj`` — which also let the avoidance's `energy` objective price thousands of candidate
detours in one call (`eaoa.avoidance.objective.model_detour_cost`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any, Protocol, runtime_checkable

import numpy as np

from eaoa.errors import UserInputError
from eaoa.kinematics import check_motion, lengths, turn_angles
from eaoa.path import Path, SegmentKind

__all__ = ["KINDS", "EnergyBreakdown", "EnergyModel", "SegmentModel", "model_params"]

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


def _by_kind(kinds: np.ndarray, seg_kj: np.ndarray, turn_kj: float) -> EnergyBreakdown:
    out = dict.fromkeys(KINDS, 0.0)
    for code, name in _KIND_NAMES.items():
        out[name] = float(seg_kj[kinds == code].sum())
    out["turn"] = float(turn_kj)
    for code, name in _FLIGHT_KIND_NAMES.items():
        if (kinds == code).any():
            out[name] = float(seg_kj[kinds == code].sum())
    return EnergyBreakdown(total_kj=float(sum(out.values())), by_kind=MappingProxyType(out))


class SegmentModel:
    """Base of the models that price each segment by its lengths and each turn by its angle.

    A subclass defines

    - ``leg_kj(length, horizontal, dz, speed)``: energy of straight segments of 3-D length,
      horizontal length and height change (arrays of one shape) [m], flown at ``speed`` [m/s];
      [kJ], same shape;
    - ``turn_kj(turn_deg, rotation_rate)``: energy of turning by ``turn_deg`` [deg] (array) at
      ``rotation_rate`` [deg/s]; [kJ], same shape.

    and gets `breakdown` (zero-length segments merged, turns of Eq. 9–10) and `from_params`
    (its ``DEFAULTS`` — the parameters a scenario may set, named as its fields — overridden by a
    scenario's ``energy`` block).
    """

    name: str
    DEFAULTS: Mapping[str, float] = MappingProxyType({})

    @classmethod
    def from_params(cls, params: Mapping[str, Any] | None = None):
        """The model with `DEFAULTS` overridden by ``params``; `UserInputError` naming a bad key."""
        return cls(**model_params(cls.name, cls.DEFAULTS, params))

    def leg_kj(self, length, horizontal, dz, speed: float) -> np.ndarray:  # pragma: no cover
        raise NotImplementedError

    def turn_kj(self, turn_deg, rotation_rate: float) -> np.ndarray:  # pragma: no cover
        raise NotImplementedError

    def breakdown(self, path: Path, speed: float, rotation_rate: float) -> EnergyBreakdown:
        """Energy of flying `path` at `speed` [m/s], turning at `rotation_rate` [deg/s]. [kJ]"""
        check_motion(speed, rotation_rate)
        p = path.merged()
        d = np.diff(p.points, axis=0)
        length, horiz, dz = lengths(d), np.hypot(d[:, 0], d[:, 1]), d[:, 2]
        turns = float(turn_angles(p.points).sum())
        return _by_kind(p.kinds, self.leg_kj(length, horiz, dz, speed),
                        self.turn_kj(turns, rotation_rate))


def model_params(name: str, defaults: Mapping[str, float], given: Mapping[str, Any] | None) -> dict:
    """``defaults`` overridden by ``given`` (a scenario's ``energy`` block), each checked to be a
    known key and a finite number >= 0; `UserInputError` naming the key otherwise."""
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
