"""CSV x,y,z,lon,lat,alt."""

from __future__ import annotations

import csv

import numpy as np

from eaoa.export import MissionOptions, export_mission, mission_geodetic

VERTEX = MissionOptions(merge=False)


def test_csv_columns(tmp_path, path, scenario):
    out = tmp_path / "mission.csv"
    export_mission(path, scenario, "csv", out, options=VERTEX)
    with out.open(newline="") as fh:
        rows = list(csv.reader(fh))
    assert rows[0] == ["x", "y", "z", "lon", "lat", "alt"]
    data = np.array(rows[1:], dtype=float)
    assert data.shape == (len(path), 6)
    np.testing.assert_allclose(data[:, :3], path.points, atol=5e-4)
    lon, lat, _, alt_amsl = mission_geodetic(path, scenario)
    np.testing.assert_allclose(data[:, 3], lon, atol=1e-9)
    np.testing.assert_allclose(data[:, 4], lat, atol=1e-9)
    np.testing.assert_allclose(data[:, 5], alt_amsl, atol=5e-4)
    np.testing.assert_allclose(data[:, 5], 7.2 + path.points[:, 2], atol=1e-3)
    assert "\r" not in out.read_text()
