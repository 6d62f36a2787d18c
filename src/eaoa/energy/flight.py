"""The ``flight`` energy model: a scenario's path flown by a real vehicle profile (SPEC §13,
`eaoa.flight`).

Scenario block: ``energy: {model: flight, vehicle: NAME|FILE, payload: KG}``. The path is flown
from rest to rest through its waypoints at the scenario's speed under the vehicle's limits
(`eaoa.flight.trajectory`) and its energy integrated from the physical power model; each leg's
energy goes to its segment kind. ``turn`` is 0: what a turn costs (braking, re-accelerating,
yawing at a stop) is inside the legs around it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any, ClassVar

from eaoa.energy.base import KINDS, EnergyBreakdown
from eaoa.errors import UserInputError
from eaoa.flight.trajectory import path_route, solve
from eaoa.flight.vehicle import Vehicle, load_vehicle
from eaoa.path import SegmentKind

__all__ = ["FlightEnergyModel"]


@dataclass(frozen=True)
class FlightEnergyModel:
    """Energy of a path flown by `vehicle` carrying `payload` [kg]."""

    vehicle: Vehicle
    payload: float = 0.0
    name: ClassVar[str] = "flight"
    #: the parameters a scenario may set, with their defaults
    DEFAULTS: ClassVar[Mapping[str, Any]] = MappingProxyType({"vehicle": "iris-plus", "payload": 0.0})

    @classmethod
    def from_params(cls, params: Mapping[str, Any] | None = None) -> FlightEnergyModel:
        p = dict(params or {})
        unknown = set(p) - {"vehicle", "payload"}
        if unknown:
            raise UserInputError(
                f"energy.{sorted(unknown)[0]}: unknown parameter of model 'flight' (valid: payload, vehicle)")
        vehicle = p.get("vehicle", cls.DEFAULTS["vehicle"])
        if not isinstance(vehicle, str):
            raise UserInputError(f"energy.vehicle: a vehicle name or profile file, got {vehicle!r}")
        try:
            payload = float(p.get("payload", 0.0))
        except (TypeError, ValueError):
            raise UserInputError(f"energy.payload: must be a number [kg], got {p.get('payload')!r}") from None
        if not (math.isfinite(payload) and payload >= 0):
            raise UserInputError(f"energy.payload: must be a finite number >= 0 kg, got {payload!r}")
        return cls(load_vehicle(vehicle), payload)

    def breakdown(self, path, speed: float, rotation_rate: float):
        """Energy of `path` at `speed` [m/s] [kJ], per segment kind (``turn`` = 0)."""
        if not (math.isfinite(speed) and speed > 0):
            raise UserInputError(f"speed must be a finite number > 0 m/s, got {speed!r}")
        p = path.merged()
        out = dict.fromkeys(KINDS, 0.0)
        if len(p.points) >= 2:
            tr = solve(path_route(p.points, speed, self.vehicle), self.vehicle, self.payload)
            seg_kj = tr.energy_j / 1000.0
            for kind in SegmentKind:
                name = kind.name.lower()
                if name in out:
                    out[name] = float(seg_kj[p.kinds == int(kind)].sum())
        return EnergyBreakdown(total_kj=float(sum(out.values())), by_kind=MappingProxyType(out))
