"""Fixtures of the export tests (builders in export_fixtures.py)."""

from __future__ import annotations

import pytest
from export_fixtures import make_path, make_scenario

from eaoa.path import Path
from eaoa.scenario.types import Scenario


@pytest.fixture
def scenario() -> Scenario:
    return make_scenario()


@pytest.fixture
def path() -> Path:
    return make_path()


@pytest.fixture
def metrics() -> dict:
    return {
        "length_m": 486.514,
        "turn_deg": 1107.0,
        "time_s": 97.714,
        "energy_kj": 75.782,
        "coverage": 0.9871,
        "min_clearance_m": 0.52,
    }
