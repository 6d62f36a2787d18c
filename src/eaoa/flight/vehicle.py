"""Vehicle profiles: what a multirotor can do and what it draws (SPEC §13).

A profile is a small YAML file::

    name: iris-plus
    description: 3DR Iris+ ...
    waypoint_mode: pass          # stop | pass (corner radius)
    parameters:
      mass:        {value: 1.37, unit: kg, source: "datasheet ..."}
      ...

Every parameter of `PARAMETERS` must be present, be a finite number >= 0 (> 0 where marked)
and carry the unit written there and a source (the flights it was fitted on, or a datasheet).
The built-in profiles `iris-plus` and `m100` ship in ``eaoa/flight/profiles/``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field, fields, replace
from importlib import resources
from pathlib import Path as FsPath
from types import MappingProxyType
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, ValidationError, field_validator

from eaoa.errors import UserInputError
from eaoa.safeio import yaml_compose_checked

__all__ = [
    "BUILTIN_VEHICLES",
    "PARAMETERS",
    "ParamSpec",
    "Vehicle",
    "dump_vehicle",
    "load_vehicle",
]


@dataclass(frozen=True)
class ParamSpec:
    """One profile parameter: its unit, meaning and whether it must be > 0 (else >= 0)."""

    unit: str
    doc: str
    positive: bool = True
    at_most_one: bool = False


#: name → spec of every profile parameter (the YAML must give all of them).
PARAMETERS: Mapping[str, ParamSpec] = MappingProxyType({
    # airframe
    "mass": ParamSpec("kg", "take-off mass without payload, battery included"),
    "rotor_area": ParamSpec("m^2", "total rotor disc area A (all rotors)"),
    "air_density": ParamSpec("kg/m^3", "air density rho"),
    # kinematics
    "cruise_speed": ParamSpec("m/s", "horizontal speed when the mission sets none (WPNAV_SPEED)"),
    "max_speed": ParamSpec("m/s", "highest horizontal speed the autopilot holds on a leg"),
    "accel": ParamSpec("m/s^2", "horizontal acceleration limit (also the lateral limit in corners)"),
    "jerk": ParamSpec("m/s^3", "horizontal jerk limit"),
    "accel_z": ParamSpec("m/s^2", "vertical acceleration limit"),
    "climb_speed": ParamSpec("m/s", "climb speed (take-off, RTL climb, climbing legs)"),
    "descent_speed": ParamSpec("m/s", "descent speed (descending legs, RTL/land above land_slow_alt)"),
    "land_speed": ParamSpec("m/s", "final landing speed below land_slow_alt"),
    "land_slow_alt": ParamSpec("m", "height above home below which land_speed applies", positive=False),
    "takeoff_delay": ParamSpec(
        "s", "motors spinning on the ground before lift-off, inside the flight (window)", positive=False),
    "rtl_alt": ParamSpec("m", "RTL altitude: climb to it (if lower) before flying home", positive=False),
    "rtl_loiter": ParamSpec("s", "hover over home before the RTL descent", positive=False),
    "corner_radius": ParamSpec("m", "pass-through corners: distance from the corner where the turn starts"),
    "stop_settle": ParamSpec("s", "time spent settling at every stop (beyond the braking)", positive=False),
    "yaw_rate": ParamSpec("deg/s", "yaw rate when turning to the next leg at a stop"),
    # power (electrical, at the battery)
    "induced_factor": ParamSpec(
        "1", "kappa: electrical induced power / ideal momentum-theory induced power T·v_i"),
    "profile_power": ParamSpec("W", "blade profile power in hover (electrical)", positive=False),
    "tip_speed": ParamSpec("m/s", "rotor blade tip speed U_tip (profile power grows as 1+3V²/U²)"),
    "drag_area": ParamSpec("m^2", "parasitic drag area Cd·S (electrical, efficiency included)", positive=False),
    "accel_factor": ParamSpec("1", "share of the kinetic-energy rate m·a·v drawn from the battery", positive=False),
    "climb_efficiency": ParamSpec("1", "climb power = m·g·vz / climb_efficiency", at_most_one=False),
    "descent_factor": ParamSpec("1", "power saved in descent = descent_factor·m·g·|vz|", positive=False, at_most_one=True),
    "avionics_power": ParamSpec("W", "constant draw of avionics, payload electronics", positive=False),
    # battery
    "battery_capacity": ParamSpec("Wh", "battery capacity"),
    "usable_fraction": ParamSpec("1", "share of the capacity usable in flight", at_most_one=True),
    "reserve_fraction": ParamSpec("1", "share of the usable energy kept as reserve", positive=False, at_most_one=True),
})


class _Param(BaseModel):
    model_config = ConfigDict(extra="forbid")
    value: float
    unit: str
    source: str

    @field_validator("source")
    @classmethod
    def _source_given(cls, v: str) -> str:
        if not v.strip():
            raise ValueError("source must name where the value comes from")
        return v


class _Profile(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str
    description: str = ""
    waypoint_mode: Literal["stop", "pass"] = "pass"
    parameters: dict[str, _Param]


@dataclass(frozen=True)
class Vehicle:
    """A validated vehicle profile; attribute units as in `PARAMETERS`.

    ``sources`` maps each parameter to where its value comes from.
    """

    name: str
    description: str
    waypoint_mode: str
    mass: float
    rotor_area: float
    air_density: float
    cruise_speed: float
    max_speed: float
    accel: float
    jerk: float
    accel_z: float
    climb_speed: float
    descent_speed: float
    land_speed: float
    land_slow_alt: float
    takeoff_delay: float
    rtl_alt: float
    rtl_loiter: float
    corner_radius: float
    stop_settle: float
    yaw_rate: float
    induced_factor: float
    profile_power: float
    tip_speed: float
    drag_area: float
    accel_factor: float
    climb_efficiency: float
    descent_factor: float
    avionics_power: float
    battery_capacity: float
    usable_fraction: float
    reserve_fraction: float
    sources: Mapping[str, str] = field(default_factory=dict, compare=False)

    @property
    def usable_energy_kj(self) -> float:
        """Usable battery energy: capacity·usable_fraction. [kJ]"""
        return self.battery_capacity * 3.6 * self.usable_fraction

    def with_params(self, source: str | None = None, **values: float) -> Vehicle:
        """A copy with some parameters replaced (checked like a profile), `source` recorded."""
        srcs = dict(self.sources)
        for key, v in values.items():
            _check_value(self.name, key, float(v))
            if source:
                srcs[key] = source
        return replace(self, **{k: float(v) for k, v in values.items()},
                       sources=MappingProxyType(srcs))

    def params(self) -> dict[str, float]:
        """Parameter name → value, in the order of `PARAMETERS`."""
        return {k: getattr(self, k) for k in PARAMETERS}


_FIELDS = {f.name for f in fields(Vehicle)}
assert set(PARAMETERS) <= _FIELDS

#: names of the profiles shipped with the package
BUILTIN_VEHICLES: tuple[str, ...] = ("iris-plus", "m100")


def _check_value(name: str, key: str, v: float) -> None:
    spec = PARAMETERS.get(key)
    if spec is None:
        raise UserInputError(f"vehicle {name!r}: unknown parameter {key!r}")
    if not math.isfinite(v):
        raise UserInputError(f"vehicle {name!r}: parameter {key} must be a finite number, got {v!r}")
    if v < 0 or (spec.positive and v == 0):
        bound = "> 0" if spec.positive else ">= 0"
        raise UserInputError(f"vehicle {name!r}: parameter {key} must be {bound} {spec.unit}, got {v!r}")
    if spec.at_most_one and v > 1:
        raise UserInputError(f"vehicle {name!r}: parameter {key} must be <= 1, got {v!r}")


def vehicle_from_dict(doc: Any, where: str) -> Vehicle:
    """Validate a profile document (the parsed YAML) into a `Vehicle`."""
    if not isinstance(doc, Mapping):
        raise UserInputError(f"{where}: a vehicle profile must be a mapping with 'name' and 'parameters'")
    try:
        prof = _Profile.model_validate(doc)
    except ValidationError as exc:
        err = exc.errors()[0]
        loc = ".".join(str(p) for p in err["loc"])
        raise UserInputError(f"{where}: {loc}: {err['msg']}") from None
    missing = [k for k in PARAMETERS if k not in prof.parameters]
    if missing:
        raise UserInputError(f"{where}: vehicle {prof.name!r} is missing parameter(s) {', '.join(missing)}")
    values: dict[str, float] = {}
    for key, p in prof.parameters.items():
        _check_value(prof.name, key, p.value)
        if p.unit != PARAMETERS[key].unit:
            raise UserInputError(
                f"{where}: parameter {key} must be given in {PARAMETERS[key].unit}, not {p.unit!r}")
        values[key] = p.value
    return Vehicle(
        name=prof.name, description=prof.description, waypoint_mode=prof.waypoint_mode,
        sources=MappingProxyType({k: p.source for k, p in prof.parameters.items()}), **values,
    )


def load_vehicle(spec: str | Vehicle) -> Vehicle:
    """The vehicle called `spec` (a built-in name) or read from the YAML file `spec`.

    Raises
    ------
    UserInputError
        Unknown name, unreadable file, or a missing, negative or mis-united parameter.
    """
    if isinstance(spec, Vehicle):
        return spec
    if spec in BUILTIN_VEHICLES:
        text = resources.files("eaoa.flight").joinpath(f"profiles/{spec}.yaml").read_text("utf-8")
        where = f"built-in vehicle {spec}"
    else:
        p = FsPath(spec)
        if not p.is_file():
            valid = ", ".join(BUILTIN_VEHICLES)
            raise UserInputError(
                f"unknown vehicle {spec!r}: neither a built-in ({valid}) nor a profile file")
        try:
            text = p.read_text("utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise UserInputError(f"{spec}: cannot read the vehicle profile ({exc})") from None
        where = str(spec)
    try:
        doc = yaml_compose_checked(text, yaml.SafeLoader, where)
    except yaml.YAMLError as exc:
        raise UserInputError(f"{where}: not valid YAML ({str(exc).splitlines()[0]})") from None
    return vehicle_from_dict(doc, where)


def _round(x: float) -> float:
    return 0.0 if abs(x) < 1e-9 else float(f"{x:.6g}")


def dump_vehicle(v: Vehicle) -> str:
    """The YAML text of `v` (read back by `load_vehicle`)."""
    doc = {
        "name": v.name,
        "description": v.description,
        "waypoint_mode": v.waypoint_mode,
        "parameters": {
            k: {"value": _round(getattr(v, k)), "unit": spec.unit,
                "source": v.sources.get(k, "unknown")}
            for k, spec in PARAMETERS.items()
        },
    }
    return yaml.safe_dump(doc, sort_keys=False, allow_unicode=True, width=120)
