"""Fixtures of the terrain tests."""

from __future__ import annotations

import logging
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


@pytest.fixture
def terrain_log(caplog):
    """The warnings of eaoa.terrain, captured even when the CLI has set its own handlers on the
    eaoa logger (which then need not propagate to the root)."""
    logger = logging.getLogger("eaoa.terrain")
    logger.addHandler(caplog.handler)
    old = logger.level
    logger.setLevel(logging.WARNING)
    yield caplog
    logger.setLevel(old)
    logger.removeHandler(caplog.handler)
