"""Vehicle profiles: built-ins, validation of user YAML (units, signs, completeness)."""

from __future__ import annotations

import math

import pytest
import yaml

from eaoa.errors import UserInputError
from eaoa.flight.vehicle import BUILTIN_VEHICLES, PARAMETERS, dump_vehicle, load_vehicle


@pytest.mark.parametrize("name", BUILTIN_VEHICLES)
def test_builtins_load_with_every_parameter_sourced(name):
    v = load_vehicle(name)
    assert v.name == name
    for key in PARAMETERS:
        value = getattr(v, key)
        assert math.isfinite(value) and value >= 0, key
        assert v.sources[key].strip(), f"{key} has no source"
    assert v.usable_energy_kj == pytest.approx(v.battery_capacity * 3.6 * v.usable_fraction)


def test_dump_and_load_round_trip(tmp_path):
    v = load_vehicle("m100")
    p = tmp_path / "v.yaml"
    p.write_text(dump_vehicle(v))
    w = load_vehicle(str(p))
    assert w.params() == pytest.approx(v.params(), rel=1e-5)
    assert w.waypoint_mode == v.waypoint_mode


def _write(tmp_path, mutate):
    doc = yaml.safe_load(dump_vehicle(load_vehicle("iris-plus")))
    mutate(doc)
    p = tmp_path / "bad.yaml"
    p.write_text(yaml.safe_dump(doc))
    return str(p)


def test_missing_parameter_is_named(tmp_path):
    p = _write(tmp_path, lambda d: d["parameters"].pop("mass"))
    with pytest.raises(UserInputError, match=r"missing parameter.*mass"):
        load_vehicle(p)


def test_negative_parameter_is_refused(tmp_path):
    p = _write(tmp_path, lambda d: d["parameters"]["drag_area"].update(value=-0.1))
    with pytest.raises(UserInputError, match="drag_area must be >= 0"):
        load_vehicle(p)


def test_zero_where_positive_needed(tmp_path):
    p = _write(tmp_path, lambda d: d["parameters"]["accel"].update(value=0))
    with pytest.raises(UserInputError, match="accel must be > 0"):
        load_vehicle(p)


def test_wrong_unit_is_refused(tmp_path):
    p = _write(tmp_path, lambda d: d["parameters"]["mass"].update(unit="g"))
    with pytest.raises(UserInputError, match="mass must be given in kg"):
        load_vehicle(p)


def test_missing_source_is_refused(tmp_path):
    p = _write(tmp_path, lambda d: d["parameters"]["mass"].update(source=" "))
    with pytest.raises(UserInputError, match="source"):
        load_vehicle(p)


def test_unknown_vehicle():
    with pytest.raises(UserInputError, match="unknown vehicle 'phantom'"):
        load_vehicle("phantom")


def test_with_params_checks_and_records_source():
    v = load_vehicle("iris-plus").with_params(source="test", mass=2.0)
    assert v.mass == 2.0 and v.sources["mass"] == "test"
    with pytest.raises(UserInputError):
        v.with_params(mass=-1.0)


def test_parameter_outside_its_profile_range_is_refused(tmp_path):
    """The profile's own physical range holds (efficiencies strictly inside (0, 1))."""
    p = _write(tmp_path, lambda d: d["parameters"]["climb_efficiency"].update(value=1.0))
    with pytest.raises(UserInputError, match=r"climb_efficiency = 1 1 is outside its physical range"):
        load_vehicle(p)


def test_prior_outside_the_range_is_refused(tmp_path):
    p = _write(tmp_path, lambda d: d["parameters"]["drag_area"].update(prior=5.0))
    with pytest.raises(UserInputError, match=r"drag_area = 5 m\^2 is outside"):
        load_vehicle(p)


def test_range_wider_than_physics_is_refused(tmp_path):
    p = _write(tmp_path, lambda d: d["parameters"]["climb_efficiency"].update(range=[0.5, 1.5]))
    with pytest.raises(UserInputError, match=r"climb_efficiency: range \[0.5, 1.5\] must be"):
        load_vehicle(p)


@pytest.mark.parametrize("name", ["iris-plus", "m100"])
def test_builtin_power_parameters_have_ranges_priors_and_fit_info(name):
    v = load_vehicle(name)
    for k in ("induced_factor", "profile_power", "drag_area", "climb_efficiency", "accel_factor"):
        lo, hi = v.range_of(k)
        assert lo <= getattr(v, k) <= hi and k in v.priors
        assert k in v.identified and k in v.intervals
    assert 0 < v.range_of("climb_efficiency")[0] and v.range_of("climb_efficiency")[1] < 1


def test_profile_without_wake_share_loads_with_the_isolated_rotor(tmp_path):
    """Profiles written before `wake_share` existed stay valid: β = 0, sourced as a default."""
    path = _write(tmp_path, lambda d: d["parameters"].pop("wake_share"))
    v = load_vehicle(path)
    assert v.wake_share == 0.0 and "default" in v.sources["wake_share"]


def test_wake_share_of_one_or_more_is_refused(tmp_path):
    path = _write(tmp_path, lambda d: d["parameters"]["wake_share"].update(value=1.0))
    with pytest.raises(UserInputError, match=r"wake_share = 1 1 is outside its physical range"):
        load_vehicle(path)
