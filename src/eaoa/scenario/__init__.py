"""Scenarios (SPEC §9): the file schema, the loader, the resolved frozen value, the built-ins."""

from eaoa.scenario.load import load_scenario, parse_scenario
from eaoa.scenario.types import UAV, Camera, EnergySpec, FrameSpec, GridSpec, Origin, Scenario

__all__ = [
    "UAV",
    "Camera",
    "EnergySpec",
    "FrameSpec",
    "GridSpec",
    "Origin",
    "Scenario",
    "load_scenario",
    "parse_scenario",
]
