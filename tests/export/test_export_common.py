"""Across formats: agreement, geodesy, round trip, determinism, atomic writes, errors."""

from __future__ import annotations

import csv
import io
import json
import os

import numpy as np
import pytest
from export_fixtures import HOME, make_path, make_scenario
from hypothesis import given, settings
from hypothesis import strategies as st
from pymavlink import mavwp
from pyproj import Geod

import eaoa.atomic as atomic
from eaoa.errors import ExportError, UserInputError
from eaoa.export import (
    EXPORT_FORMATS,
    MissionOptions,
    export_mission,
    format_for_suffix,
    mission_geodetic,
    render_mission,
)
from eaoa.export.common import fixed
from eaoa.geo import LocalProjection
from eaoa.path import Path
from eaoa.scenario.types import Origin

ALL = ("dji-wpml", "litchi", "plan", "waypoints", "kml", "geojson", "csv")
COMPARED = ("litchi", "plan", "waypoints", "kml", "geojson", "csv")
VERTEX = MissionOptions(merge=False)  #: one waypoint per path vertex


def _read_all(folder, path, scenario):
    """(lon, lat) read back from every format by its own reader, shape (N, 2) each."""
    import fastkml

    out = {}
    for fmt in COMPARED:
        f = folder / f"m-{fmt}{EXPORT_FORMATS[fmt].suffix}"
        export_mission(path, scenario, fmt, f, options=VERTEX)
        if fmt == "plan":
            items = json.loads(f.read_text())["mission"]["items"]
            out[fmt] = np.array(
                [[it["params"][5], it["params"][4]] for it in items if it["command"] == 16]
            )
        elif fmt == "waypoints":
            loader = mavwp.MAVWPLoader()
            loader.load(str(f))
            wps = [loader.wp(i) for i in range(1, loader.count()) if loader.wp(i).command == 16]
            out[fmt] = np.array([[w.y, w.x] for w in wps])
        elif fmt == "litchi":
            rows = list(csv.DictReader(f.open(newline="")))
            out[fmt] = np.array([[float(r["longitude"]), float(r["latitude"])] for r in rows])
        elif fmt == "kml":
            doc = fastkml.KML.parse(f)
            mark = next(p for p in doc.features[0].features if p.name == "mission (eaoa)")
            out[fmt] = np.array(mark.kml_geometry.geometry.coords)[:, :2]
        elif fmt == "geojson":
            coords = json.loads(f.read_text())["features"][0]["geometry"]["coordinates"]
            out[fmt] = np.array(coords)[:, :2]
        else:
            rows = list(csv.DictReader(f.open(newline="")))
            out[fmt] = np.array([[float(r["lon"]), float(r["lat"])] for r in rows])
    return out


def test_formats_agree_to_1e7_degree(tmp_path, path, scenario):
    got = _read_all(tmp_path, path, scenario)
    lon, lat, _, _ = mission_geodetic(path, scenario)
    ref = np.column_stack([lon, lat])
    for fmt, ll in got.items():
        assert ll.shape == ref.shape, fmt
        assert np.max(np.abs(ll - ref)) < 1e-7, fmt
        assert np.max(np.abs(ll - got["csv"])) < 1e-7, fmt


def test_formats_agree_with_home_away_from_projection_origin(tmp_path, path):
    centre = Origin(43.7165, 10.4620, 7.2)
    proj = LocalProjection(centre.lat, centre.lon)
    hx, hy = proj.to_local(HOME.lon, HOME.lat)
    sc = make_scenario(projection_origin=centre, home=HOME, home_xy=(float(hx), float(hy)))
    got = _read_all(tmp_path, path, sc)
    lon, lat = proj.to_lonlat(path.points[:, 0], path.points[:, 1])
    for fmt, ll in got.items():
        assert np.max(np.abs(ll - np.column_stack([lon, lat]))) < 1e-7, fmt
    plan = json.loads((tmp_path / "m-plan.plan").read_text())["mission"]
    assert plan["plannedHomePosition"][:2] == pytest.approx([HOME.lat, HOME.lon], abs=1e-9)
    assert plan["items"][0]["params"][4:6] == pytest.approx([HOME.lat, HOME.lon], abs=1e-9)


def test_geodesic_segment_lengths_match_the_local_path(tmp_path, path, scenario):
    """WGS84 geodesic between exported lon/lat, with the altitude change, = local 3-D length."""
    f = tmp_path / "m.geojson"
    export_mission(path, scenario, "geojson", f, options=VERTEX)
    c = np.array(json.loads(f.read_text())["features"][0]["geometry"]["coordinates"])
    _, _, dist = Geod(ellps="WGS84").inv(c[:-1, 0], c[:-1, 1], c[1:, 0], c[1:, 1])
    geo_len = np.hypot(dist, np.diff(c[:, 2]))
    local = path.segment_lengths
    assert np.all(local > 1.0)
    np.testing.assert_allclose(geo_len, local, rtol=1e-3)
    assert abs(geo_len.sum() - path.length_m) < 1e-3 * path.length_m


@settings(max_examples=40, deadline=None)
@given(
    xy=st.lists(
        st.tuples(st.floats(-3000, 3000, allow_nan=False), st.floats(-3000, 3000, allow_nan=False)),
        min_size=2,
        max_size=6,
    ),
    lat0=st.floats(-70, 70),
    lon0=st.floats(-179, 179),
)
def test_round_trip_local_lonlat_local_within_1cm(xy, lat0, lon0):
    """local -> exported lon/lat text (9 decimals) -> local again: < 1 cm (SPEC §1)."""
    origin = Origin(lat0, lon0, 12.0)
    sc = make_scenario(projection_origin=origin, home=origin)
    pts = np.array([[x, y, 10.0] for x, y in xy])
    text = render_mission(Path.from_points(pts), sc, "csv", options=VERTEX)
    rows = np.array([r.split(",") for r in text.strip().split("\n")[1:]], dtype=float)
    proj = LocalProjection(lat0, lon0)
    x, y = proj.to_local(rows[:, 3], rows[:, 4])
    err = np.hypot(x - pts[:, 0], y - pts[:, 1])
    assert np.max(err) < 0.01
    assert np.all(np.abs(rows[:, 5] - 22.0) < 1e-3)  # AMSL = 12 + 10


@settings(max_examples=200, deadline=None)
@given(v=st.floats(-1e6, 1e6, allow_nan=False), d=st.integers(0, 12))
def test_fixed_is_fixed_notation(v, d):
    text = fixed(v, d)
    assert "e" not in text.lower()
    assert not (float(text) == 0 and text.startswith("-"))  # never "-0.000"
    assert abs(float(text) - v) <= 0.5 * 10.0**-d + 1e-9 * max(1.0, abs(v))
    assert (len(text.split(".")[1]) if "." in text else 0) == d


def test_fixed_refuses_nan():
    with pytest.raises(ExportError):
        fixed(float("nan"), 3)


@pytest.mark.parametrize("fmt", ALL)
def test_exports_are_byte_identical(tmp_path, fmt, metrics):
    a, b = tmp_path / f"a.{fmt}", tmp_path / f"b.{fmt}"
    export_mission(make_path(), make_scenario(), fmt, a, metrics=metrics)
    export_mission(make_path(), make_scenario(), fmt, b, metrics=dict(metrics))
    assert a.read_bytes() == b.read_bytes()
    assert len(a.read_bytes()) > 100


def test_no_origin_is_an_export_error_and_writes_nothing(tmp_path, path):
    sc = make_scenario(name="local-only", projection_origin=None, home=None)
    out = tmp_path / "m.plan"
    with pytest.raises(ExportError) as err:
        export_mission(path, sc, "plan", out)
    assert isinstance(err.value, UserInputError)
    assert "scenario 'local-only' has no origin" in str(err.value)
    assert "origin: {lat, lon, alt}" in str(err.value)
    assert list(tmp_path.iterdir()) == []


def test_unknown_format_lists_the_choices(tmp_path, path, scenario):
    with pytest.raises(ExportError) as err:
        export_mission(path, scenario, "gpx", tmp_path / "m.gpx")
    msg = str(err.value)
    assert "'gpx'" in msg and all(f in msg for f in ALL)
    assert "\n" not in msg
    assert list(tmp_path.iterdir()) == []


def test_failed_replace_leaves_old_file_and_no_temp(tmp_path, path, scenario, monkeypatch):
    out = tmp_path / "m.waypoints"
    out.write_text("old content\n")

    def boom(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(atomic.os, "replace", boom)
    with pytest.raises(OSError, match="disk full"):
        export_mission(path, scenario, "waypoints", out)
    assert out.read_text() == "old content\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.waypoints"]


def test_failed_render_creates_no_file(tmp_path, scenario, monkeypatch):
    import eaoa.export.kml as kml

    def boom(*a, **k):
        raise RuntimeError("renderer failed")

    monkeypatch.setattr(kml.KML, "to_string", boom)
    with pytest.raises(RuntimeError):
        export_mission(make_path(), scenario, "kml", tmp_path / "m.kml")
    assert list(tmp_path.iterdir()) == []


def test_overwrite_keeps_the_file_mode(tmp_path, path, scenario):
    out = tmp_path / "m.csv"
    out.write_text("x\n")
    os.chmod(out, 0o640)
    export_mission(path, scenario, "csv", out)
    assert out.stat().st_mode & 0o777 == 0o640
    assert out.read_text().startswith("x,y,z,lon,lat,alt\n")


def test_missing_folder_and_empty_path_are_export_errors(tmp_path, path, scenario):
    with pytest.raises(ExportError, match="does not exist"):
        export_mission(path, scenario, "csv", tmp_path / "nope" / "m.csv")
    with pytest.raises(ExportError, match="empty"):
        export_mission(Path.empty(), scenario, "csv", tmp_path / "m.csv")
    assert list(tmp_path.iterdir()) == []


def test_stream_output_equals_file_output(tmp_path, path, scenario):
    buf = io.StringIO()
    export_mission(path, scenario, "geojson", buf)
    f = tmp_path / "m.geojson"
    export_mission(path, scenario, "geojson", f)
    assert buf.getvalue() == f.read_text(encoding="utf-8")


def test_registry_and_suffixes():
    assert tuple(EXPORT_FORMATS) == ALL
    for name, spec in EXPORT_FORMATS.items():
        if name != "litchi":  # .csv names the plain CSV; Litchi's is asked for by name
            assert format_for_suffix(f"out/mission{spec.suffix}") == name
    assert format_for_suffix("m.csv") == "csv"
    assert format_for_suffix("x.JSON") == "geojson" and format_for_suffix("x.txt") is None
    with pytest.raises(TypeError):
        EXPORT_FORMATS["gpx"] = None  # read-only registry


def test_mission_geodetic_heights(path, scenario):
    lon, lat, alt_rel, alt_amsl = mission_geodetic(path, scenario)
    assert lon.shape == lat.shape == alt_rel.shape == alt_amsl.shape == (len(path),)
    np.testing.assert_array_equal(alt_rel, path.points[:, 2])
    np.testing.assert_allclose(alt_amsl, 7.2 + path.points[:, 2])
    # the first vertex is 41.667 m west and 51.75 m south of home (local (0, 0))
    g = Geod(ellps="WGS84")
    az, _, d = g.inv(HOME.lon, HOME.lat, lon[0], lat[0])
    assert d == pytest.approx(np.hypot(41.667, 51.75), rel=1e-6)
    assert az == pytest.approx(np.degrees(np.arctan2(-41.667, -51.75)), abs=1e-3)
