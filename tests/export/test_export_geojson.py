"""GeoJSON (RFC 7946): read back by shapely."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest
from shapely.geometry import shape

from eaoa.export import MissionOptions, export_mission, mission_geodetic

VERTEX = MissionOptions(merge=False)


@pytest.fixture
def gjfile(tmp_path, path, scenario, metrics):
    out = tmp_path / "mission.geojson"
    export_mission(
        path, scenario, "geojson", out, method="eaoa-optimal", metrics=metrics, options=VERTEX
    )
    return out


def test_geojson_linestring_reads_back(gjfile, path, scenario):
    doc = json.loads(gjfile.read_text())
    assert doc["type"] == "FeatureCollection" and "crs" not in doc
    (feature,) = doc["features"]
    assert feature["type"] == "Feature" and "crs" not in feature
    line = shape(feature["geometry"])
    assert line.geom_type == "LineString" and line.has_z
    coords = np.array(line.coords)
    assert coords.shape == (len(path), 3)
    lon, lat, alt_rel, _ = mission_geodetic(path, scenario)
    np.testing.assert_allclose(coords[:, 0], lon, atol=1e-9)
    np.testing.assert_allclose(coords[:, 1], lat, atol=1e-9)
    np.testing.assert_allclose(coords[:, 2], alt_rel, atol=1e-3)
    # RFC 7946 §3.1.1: [longitude, latitude, altitude]; Pisa is at lon 10.46, lat 43.72
    assert np.all((coords[:, 0] > 10) & (coords[:, 0] < 11) & (coords[:, 1] > 43))


def test_geojson_properties(gjfile, metrics):
    props = json.loads(gjfile.read_text())["features"][0]["properties"]
    for key, value in metrics.items():
        assert props[key] == pytest.approx(value)
    assert props["method"] == "eaoa-optimal" and props["scenario"] == "pisa-test"
    assert props["waypoints"] == 30
    assert "relative to home" in props["altitude_reference"]
    assert "7.200" in props["altitude_reference"]


def test_geojson_numbers_have_8_decimals_and_no_exponent(gjfile):
    text = gjfile.read_text()
    assert not re.search(r"\d[eE][+-]?\d", text)
    coords = json.loads(text)["features"][0]["geometry"]["coordinates"]
    raw = re.findall(r"\[(-?\d+\.\d+), (-?\d+\.\d+), (-?\d+\.\d+)\]", text)
    assert len(raw) >= len(coords)
    for lon, lat, _ in raw:
        assert len(lon.split(".")[1]) >= 8 and len(lat.split(".")[1]) >= 8


def test_geojson_without_metrics_still_has_the_length(tmp_path, path, scenario):
    out = tmp_path / "m.geojson"
    export_mission(path, scenario, "geojson", out, options=VERTEX)
    props = json.loads(out.read_text())["features"][0]["properties"]
    assert props["length_m"] == pytest.approx(path.length_m, abs=1e-6)
    assert props["energy_kj"] is None and props["method"] == "eaoa"


def test_geojson_nan_metric_becomes_null(tmp_path, path, scenario):
    out = tmp_path / "m.geojson"
    export_mission(
        path, scenario, "geojson", out, metrics={"coverage": float("nan")}, options=VERTEX
    )
    text = out.read_text()
    assert "NaN" not in text
    assert json.loads(text)["features"][0]["properties"]["coverage"] is None
