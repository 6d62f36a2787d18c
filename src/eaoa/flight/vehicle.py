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
    """One profile parameter: its unit, meaning, whether it must be > 0 (else >= 0), and its
    default physical range [lo, hi] (a profile may state a narrower one as ``range``)."""

    unit: str
    doc: str
    positive: bool = True
    at_most_one: bool = False
    lo: float = 0.0
    hi: float = math.inf


#: name → spec of every profile parameter (the YAML must give all of them).
PARAMETERS: Mapping[str, ParamSpec] = MappingProxyType({
    # airframe
    "mass": ParamSpec("kg", "take-off mass without payload, battery included", lo=0.1, hi=50.0),
    "rotor_area": ParamSpec("m^2", "total rotor disc area A (all rotors)", lo=0.005, hi=5.0),
    "air_density": ParamSpec("kg/m^3", "air density rho", lo=0.9, hi=1.4),
    # kinematics
    "cruise_speed": ParamSpec("m/s", "horizontal speed when the mission sets none (WPNAV_SPEED)", lo=0.5, hi=30.0),
    "max_speed": ParamSpec("m/s", "highest horizontal speed the autopilot holds on a leg", lo=1.0, hi=30.0),
    "accel": ParamSpec("m/s^2", "horizontal acceleration limit (also the lateral limit in corners)", lo=0.2, hi=8.0),
    "jerk": ParamSpec("m/s^3", "horizontal jerk limit", lo=0.2, hi=30.0),
    "accel_z": ParamSpec("m/s^2", "vertical acceleration limit", lo=0.2, hi=8.0),
    "climb_speed": ParamSpec("m/s", "climb speed (take-off, RTL climb, climbing legs)", lo=0.3, hi=8.0),
    "descent_speed": ParamSpec("m/s", "descent speed (descending legs, RTL/land above land_slow_alt)", lo=0.3, hi=6.0),
    "land_speed": ParamSpec("m/s", "final landing speed below land_slow_alt", lo=0.1, hi=3.0),
    "land_slow_alt": ParamSpec("m", "height above home below which land_speed applies", positive=False, lo=0.0, hi=100.0),
    "takeoff_delay": ParamSpec(
        "s", "motors spinning on the ground before lift-off, inside the flight (window)", positive=False, lo=0.0, hi=30.0),
    "rtl_alt": ParamSpec("m", "RTL altitude: climb to it (if lower) before flying home", positive=False, lo=0.0, hi=500.0),
    "rtl_loiter": ParamSpec("s", "hover over home before the RTL descent", positive=False, lo=0.0, hi=120.0),
    "corner_radius": ParamSpec("m", "pass-through corners: distance from the corner where the turn starts", lo=0.05, hi=20.0),
    "corner_keep": ParamSpec(
        "1", "corner_law wpnav3: share k of the speed kept through a pass-through corner of "
        "deflection δ, v_corner = v·max(k + (1 − k)·cos δ, 0)", positive=False, at_most_one=True, lo=0.0, hi=1.0),
    "stop_settle": ParamSpec("s", "time spent settling at every stop (beyond the braking)", positive=False, lo=0.0, hi=10.0),
    "yaw_rate": ParamSpec("deg/s", "yaw rate when turning to the next leg at a stop", lo=10.0, hi=360.0),
    # power (electrical, at the battery)
    "induced_factor": ParamSpec(
        "1", "kappa: electrical induced power / ideal momentum-theory induced power T·v_i", lo=1.0, hi=6.0),
    "wake_share": ParamSpec(
        "1", "share beta of the induced power that forward flight (air speed) does not relieve: the "
        "rear rotors fly in the front rotors' wake", positive=False, at_most_one=True, lo=0.0, hi=0.95),
    "profile_power": ParamSpec("W", "blade profile power in hover (electrical)", positive=False, lo=0.0, hi=1000.0),
    "tip_speed": ParamSpec("m/s", "rotor blade tip speed U_tip (profile power grows as 1+3V²/U²)", lo=30.0, hi=250.0),
    "drag_area": ParamSpec("m^2", "parasitic drag area Cd·S (electrical, efficiency included)", positive=False, lo=0.0, hi=2.0),
    "accel_factor": ParamSpec("1", "share of the kinetic-energy rate m·a·v drawn from the battery", positive=False, lo=0.0, hi=4.0),
    "climb_efficiency": ParamSpec("1", "climb power = m·g·vz / climb_efficiency", at_most_one=False, lo=0.05, hi=0.95),
    "descent_factor": ParamSpec("1", "power saved in descent = descent_factor·m·g·|vz|", positive=False, at_most_one=True, lo=0.0, hi=0.95),
    "avionics_power": ParamSpec("W", "constant draw of avionics, payload electronics", positive=False, lo=0.0, hi=500.0),
    # battery
    "battery_capacity": ParamSpec("Wh", "battery capacity", lo=1.0, hi=5000.0),
    "usable_fraction": ParamSpec("1", "share of the capacity usable in flight", at_most_one=True, lo=0.05, hi=1.0),
    "reserve_fraction": ParamSpec("1", "share of the usable energy kept as reserve", positive=False, at_most_one=True, lo=0.0, hi=0.9),
})


class _Param(BaseModel):
    model_config = ConfigDict(extra="forbid")
    value: float
    unit: str
    source: str
    range: tuple[float, float] | None = None
    prior: float | None = None
    identified: bool | None = None
    interval: tuple[float, float] | None = None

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
    speed_change: Literal["immediate", "next-leg"] = "immediate"
    corner_law: Literal["arc", "wpnav3"] = "arc"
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
    corner_keep: float
    stop_settle: float
    yaw_rate: float
    induced_factor: float
    wake_share: float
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
    speed_change: str = "immediate"
    corner_law: str = "arc"
    #: physical range [lo, hi] of each parameter (the profile's ``range``, else `PARAMETERS`')
    ranges: Mapping[str, tuple[float, float]] = field(default_factory=dict, compare=False)
    #: fitted parameters: whether the data identify them, and their 95 % interval
    identified: Mapping[str, bool] = field(default_factory=dict, compare=False)
    intervals: Mapping[str, tuple[float, float]] = field(default_factory=dict, compare=False)
    #: the value a fit draws a parameter towards where the data say little (the profile's
    #: ``prior``, else the parameter's value): physics, never a fit on the flights
    priors: Mapping[str, float] = field(default_factory=dict, compare=False)

    def range_of(self, key: str) -> tuple[float, float]:
        """The physical range [lo, hi] of parameter `key`."""
        spec = PARAMETERS[key]
        return self.ranges.get(key, (spec.lo, spec.hi))

    @property
    def usable_energy_kj(self) -> float:
        """Usable battery energy: capacity·usable_fraction. [kJ]"""
        return self.battery_capacity * 3.6 * self.usable_fraction

    def with_params(self, source: str | None = None, **values: float) -> Vehicle:
        """A copy with some parameters replaced (checked like a profile), `source` recorded."""
        srcs = dict(self.sources)
        for key, v in values.items():
            _check_value(self.name, key, float(v), self.range_of(key) if key in PARAMETERS else None)
            if source:
                srcs[key] = source
        return replace(self, **{k: float(v) for k, v in values.items()},
                       sources=MappingProxyType(srcs))

    def with_fit_info(self, identified: Mapping[str, bool],
                      intervals: Mapping[str, tuple[float, float]]) -> Vehicle:
        """A copy recording which parameters the data identify and their intervals."""
        ident = {**self.identified, **identified}
        ivals = {**self.intervals, **intervals}
        return replace(self, identified=MappingProxyType(ident), intervals=MappingProxyType(ivals))

    def params(self) -> dict[str, float]:
        """Parameter name → value, in the order of `PARAMETERS`."""
        return {k: getattr(self, k) for k in PARAMETERS}


_FIELDS = {f.name for f in fields(Vehicle)}
assert set(PARAMETERS) <= _FIELDS

#: parameters a profile may leave out (profiles written before they existed): value, source
OPTIONAL: Mapping[str, tuple[float, str]] = MappingProxyType({
    "wake_share": (0.0, "default: forward flight relieves all induced power (Glauert's inflow)"),
})

#: names of the profiles shipped with the package
BUILTIN_VEHICLES: tuple[str, ...] = ("iris-plus", "m100")


def _check_value(name: str, key: str, v: float, rng: tuple[float, float] | None = None) -> None:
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
    lo, hi = rng if rng is not None else (spec.lo, spec.hi)
    if not lo - 1e-9 <= v <= hi + 1e-9:
        raise UserInputError(f"vehicle {name!r}: parameter {key} = {v:g} {spec.unit} is outside its "
                             f"physical range [{lo:g}, {hi:g}]")


def _check_range(name: str, key: str, rng: tuple[float, float]) -> None:
    """A profile's own range must be ordered and inside the parameter's physical range."""
    spec = PARAMETERS[key]
    lo, hi = rng
    if not (math.isfinite(lo) and math.isfinite(hi) and spec.lo <= lo <= hi <= spec.hi):
        raise UserInputError(f"vehicle {name!r}: parameter {key}: range [{lo:g}, {hi:g}] must be "
                             f"ordered and inside [{spec.lo:g}, {spec.hi:g}] {spec.unit}")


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
    for key, (value, source) in OPTIONAL.items():
        if key not in prof.parameters:
            prof.parameters[key] = _Param(value=value, unit=PARAMETERS[key].unit, source=source)
    missing = [k for k in PARAMETERS if k not in prof.parameters]
    if missing:
        raise UserInputError(f"{where}: vehicle {prof.name!r} is missing parameter(s) {', '.join(missing)}")
    values: dict[str, float] = {}
    ranges: dict[str, tuple[float, float]] = {}
    for key, p in prof.parameters.items():
        if key in PARAMETERS and p.range is not None:
            _check_range(prof.name, key, p.range)
            ranges[key] = p.range
        _check_value(prof.name, key, p.value, ranges.get(key))
        if p.prior is not None:
            _check_value(prof.name, key, p.prior, ranges.get(key))
        if p.unit != PARAMETERS[key].unit:
            raise UserInputError(
                f"{where}: parameter {key} must be given in {PARAMETERS[key].unit}, not {p.unit!r}")
        values[key] = p.value
    return Vehicle(
        name=prof.name, description=prof.description, waypoint_mode=prof.waypoint_mode,
        speed_change=prof.speed_change, corner_law=prof.corner_law,
        ranges=MappingProxyType(ranges),
        identified=MappingProxyType({k: p.identified for k, p in prof.parameters.items()
                                     if p.identified is not None}),
        intervals=MappingProxyType({k: p.interval for k, p in prof.parameters.items()
                                    if p.interval is not None}),
        priors=MappingProxyType({k: p.prior for k, p in prof.parameters.items() if p.prior is not None}),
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


def _param_doc(v: Vehicle, k: str) -> dict[str, Any]:
    doc: dict[str, Any] = {"value": _round(getattr(v, k)), "unit": PARAMETERS[k].unit,
                           "source": v.sources.get(k, "unknown")}
    if k in v.ranges:
        doc["range"] = [_round(x) for x in v.ranges[k]]
    if k in v.priors:
        doc["prior"] = _round(v.priors[k])
    if k in v.identified:
        doc["identified"] = bool(v.identified[k])
    if k in v.intervals:
        doc["interval"] = [_round(x) for x in v.intervals[k]]
    return doc


def dump_vehicle(v: Vehicle) -> str:
    """The YAML text of `v` (read back by `load_vehicle`)."""
    doc = {
        "name": v.name,
        "description": v.description,
        "waypoint_mode": v.waypoint_mode,
        "speed_change": v.speed_change,
        "corner_law": v.corner_law,
        "parameters": {k: _param_doc(v, k) for k in PARAMETERS},
    }
    return yaml.safe_dump(doc, sort_keys=False, allow_unicode=True, width=120)
