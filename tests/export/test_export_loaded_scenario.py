"""End to end with the scenario loader: lon/lat in -> local metres -> lon/lat out (SPEC §1)."""

from __future__ import annotations

import json

import numpy as np
import pytest

import eaoa.scenario as scenario_mod
from eaoa.export import export_mission
from eaoa.path import Path

FIELD = [  # a field near Pisa, lon/lat, counter-clockwise
    [10.46050, 43.71540],
    [10.46190, 43.71545],
    [10.46185, 43.71660],
    [10.46045, 43.71655],
]


def test_geographic_area_comes_back_to_the_same_lonlat(tmp_path):
    gj = {
        "type": "FeatureCollection",
        "features": [
            {
                "type": "Feature",
                "properties": {},
                "geometry": {"type": "Polygon", "coordinates": [[*FIELD, FIELD[0]]]},
            }
        ],
    }
    (tmp_path / "field.geojson").write_text(json.dumps(gj))
    (tmp_path / "s.yaml").write_text(
        "name: field\narea: {file: field.geojson}\norigin: {lat: 43.7154, lon: 10.4605, alt: 7.2}\n"
    )
    sc = scenario_mod.load_scenario(tmp_path / "s.yaml")
    assert sc.projection_origin is not None and sc.home is not None
    # fly the area's own corners at 10 m: the export must give back the input lon/lat
    corners = np.asarray(sc.area.exterior.coords)[:-1]
    path = Path.from_points(np.column_stack([corners, np.full(len(corners), 10.0)]))
    out = tmp_path / "m.geojson"
    export_mission(path, sc, "geojson", out)
    coords = np.array(json.loads(out.read_text())["features"][0]["geometry"]["coordinates"])
    field = np.array(FIELD)
    # the loader may start or orient the ring differently: match each corner to its nearest
    d = np.abs(coords[:, None, :2] - field[None, :, :]).max(axis=2)
    assert np.all(d.min(axis=1) < 1e-7)
    assert sorted(d.argmin(axis=1).tolist()) == [0, 1, 2, 3]
    plan = tmp_path / "m.plan"
    export_mission(path, sc, "plan", plan)
    home = json.loads(plan.read_text())["mission"]["plannedHomePosition"]
    assert home == pytest.approx([43.7154, 10.4605, 7.2], abs=1e-9)


def test_local_scenario_with_origin_exports(tmp_path):
    (tmp_path / "s.yaml").write_text(
        "name: local\narea: {polygon: [[0, 0], [100, 0], [100, 115], [0, 115]]}\n"
        "origin: {lat: 43.7160, lon: 10.4613, alt: 7.2}\n"
    )
    sc = scenario_mod.load_scenario(tmp_path / "s.yaml")
    path = Path.from_points([[0, 0, 10.5], [0, 115, 10.5]])
    out = tmp_path / "m.csv"
    export_mission(path, sc, "csv", out)
    rows = [r.split(",") for r in out.read_text().strip().split("\n")[1:]]
    assert [float(v) for v in rows[0][3:5]] == pytest.approx([10.4613, 43.7160], abs=1e-9)
    # one degree of latitude at 43.716° N: 111132.954 - 559.822 cos 2φ + 1.175 cos 4φ ≈ 111106.7 m
    phi = np.radians(43.716)
    m_per_deg = 111132.954 - 559.822 * np.cos(2 * phi) + 1.175 * np.cos(4 * phi)
    assert float(rows[1][4]) - 43.7160 == pytest.approx(115 / m_per_deg, rel=1e-4)
