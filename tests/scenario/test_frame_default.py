"""SPEC §14: frame defaults follow the flight — with no ``frame:`` (or no ``frame.h_max``) the
frontal frame spans the ground to ``uav.max_altitude``; a frame given keeps its meaning."""

from __future__ import annotations

import json

import pytest
import yaml
from typer.testing import CliRunner

from eaoa.cli.main import app
from eaoa.errors import ScenarioError
from eaoa.scenario import load_scenario
from eaoa.scenario.builtin import BUILTIN_DIR, builtin_names

PISA = {"lat": 43.7160, "lon": 10.4613, "alt": 7.2}
# a 100 m x 100 m field north-east of PISA, in lon/lat (1e-3 deg lat ~ 111 m)
LONLAT = [[10.4613, 43.7160], [10.46254, 43.7160], [10.46254, 43.7169], [10.4613, 43.7169]]


def _field(**over) -> dict:
    doc = {
        "name": "lonlat-field",
        "area": {"polygon": LONLAT, "lonlat": True},
        "origin": PISA,
        "uav": {"altitude": 18, "max_altitude": 45},
        # a box in the middle of the track (local x, y from origin), taller than the flight
        # and below the ceiling: the walk decides a bypass in the frontal frame
        "obstacles": [{"type": "box", "footprint": [[40, 40], [60, 40], [60, 60], [40, 60]],
                       "base": 0, "top": 25}],
    }
    doc.update(over)
    return doc


def _write(tmp_path, doc, name="s.yaml"):
    p = tmp_path / name
    p.write_text(yaml.safe_dump(doc, sort_keys=False))
    return p


def test_no_frame_spans_ground_to_max_altitude(tmp_path):
    sc = load_scenario(_write(tmp_path, _field()))
    assert (sc.frame.h_min, sc.frame.h_max) == (0.0, 45.0)
    partial = load_scenario(_write(tmp_path, _field(frame={"h_min": 2, "max_growth": 1})))
    assert (partial.frame.h_min, partial.frame.h_max, partial.frame.max_growth) == (2.0, 45.0, 1)
    given = load_scenario(_write(tmp_path, _field(frame={"h_min": 0, "h_max": 30})))
    assert given.frame.h_max == 30.0  # a frame given keeps its meaning


def test_lonlat_field_flying_above_15_m_without_a_frame_plans(tmp_path):
    """The issue's field: altitude 18 m, ceiling 45 m, no frame — refused before ("drone
    altitude 18.0 m is outside the frame [0, 15]"), a frame the user never set."""
    f = _write(tmp_path, _field())
    res = CliRunner().invoke(app, ["plan", str(f), "-m", "eaoa", "--json", "--quiet"])
    assert res.exit_code == 0, res.output
    entry = json.loads(res.stdout)["methods"]["eaoa"]
    assert entry["min_clearance_m"] >= load_scenario(f).uav.clearance - 1e-6
    # the box is bypassed, not flown through: the walk decided at least one run
    from eaoa.pipeline import compare

    result = compare(load_scenario(f), ["eaoa"]).outcomes["eaoa"].result
    assert len(result.runs) >= 1
    z = result.path.points[:, 2]
    assert z.max() <= 45.0 + 1e-9 and z.min() >= 0.0


def test_h_min_above_the_ceiling_names_the_key(tmp_path):
    doc = _field(uav={"altitude": 20, "max_altitude": 20}, frame={"h_min": 20})
    with pytest.raises(ScenarioError, match=r"frame\.h_min.*uav\.max_altitude"):
        load_scenario(_write(tmp_path, doc))


@pytest.mark.parametrize("name", builtin_names())
def test_builtin_scenarios_set_their_frame(name):
    """The built-in (paper) scenarios give their frame explicitly, so the default that follows
    the flight leaves their plans — and `eaoa reproduce` — unchanged."""
    doc = yaml.safe_load((BUILTIN_DIR / f"{name}.yaml").read_text())
    assert "h_max" in doc["frame"], name
