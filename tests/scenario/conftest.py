"""Helpers for the scenario tests: write a scenario document to a temporary file."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml


@pytest.fixture
def write(tmp_path: Path):
    """write(doc, name="s.yaml") -> path; YAML or JSON by the suffix; a str is written as is."""

    def _write(doc, name: str = "s.yaml") -> Path:
        p = tmp_path / name
        p.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(doc, str):
            p.write_text(doc)
        elif p.suffix == ".json":
            p.write_text(json.dumps(doc))
        else:
            p.write_text(yaml.safe_dump(doc, sort_keys=False))
        return p

    return _write
