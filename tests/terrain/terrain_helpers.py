"""Helpers of the terrain tests: the small data folder and scenario files written next to it."""

from __future__ import annotations

from pathlib import Path

import yaml

DATA = Path(__file__).resolve().parents[1] / "data" / "terrain"

#: The field of tests/data/terrain/ahn-60m.tif (its centre is the scenario's origin).
AHN_ORIGIN = {"lat": 52.045736726221875, "lon": 4.201266913323769, "alt": 0.0}

def write_scenario(folder: Path, obstacles: list, **extra) -> Path:
    """A scenario file in ``folder`` over the AHN sample's field (local metres, with origin)."""
    doc = {
        "name": "terrain-test",
        "area": {"polygon": [[-20, -15], [20, -15], [20, 15], [-20, 15]]},
        "origin": dict(AHN_ORIGIN),
        "uav": {"altitude": 12, "clearance": 1.0, "max_altitude": 40},
        "frame": {"h_min": 0, "h_max": 25},
        "grid": {"cell_width": 8.0, "cell_length": 6.0},
        "obstacles": obstacles,
    }
    doc.update(extra)
    doc = {k: v for k, v in doc.items() if v is not None}  # origin=None: a local-metre scenario
    path = folder / "scenario.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path
