"""Fixtures of the terrain tests."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from terrain_helpers import DATA


@pytest.fixture
def data_dir(tmp_path: Path) -> Path:
    """A copy of tests/data/terrain in a temporary folder (scenario files go beside it)."""
    out = tmp_path / "data"
    shutil.copytree(DATA, out)
    return out
