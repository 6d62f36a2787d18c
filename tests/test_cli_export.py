"""`eaoa export` (SPEC §10): the built-in paper-2 field near Pisa in the five formats, read back
with third-party readers (pymavlink, fastkml + the KML 2.2 schema, shapely, QGroundControl's
loading rules), the formats against each other, and the bad inputs (exit 2, one line, no file)."""

from __future__ import annotations

import csv
import json
import pathlib
import subprocess
import sys
from pathlib import Path as FsPath

import fastkml
import numpy as np
import pytest
from fastkml import validator
from lxml import etree
from pymavlink import mavutil, mavwp
from pyproj import Geod
from shapely.geometry import LineString, shape
from typer.testing import CliRunner

from eaoa.cli.main import app
from eaoa.errors import ExportError, UserInputError
from eaoa.export.merge import merge_straight_runs

sys.path.insert(0, str(FsPath(__file__).parent / "export"))
from qgc_rules import plan_errors

runner = CliRunner()
EAOA = FsPath(sys.executable).parent / "eaoa"
MAV = mavutil.mavlink
FORMATS = ("plan", "waypoints", "kml", "geojson", "csv")
KML_SCHEMA = pathlib.Path(fastkml.__file__).parent / "schema" / "ogckml22.xsd"
WGS84 = Geod(ellps="WGS84")


@pytest.fixture(scope="module")
def reference():
    """The mission `eaoa export paper-2` must hold: planned here through the library."""
    from eaoa.pipeline import compare
    from eaoa.scenario.load import load_scenario

    sc = load_scenario("paper-2")
    outcome = compare(sc, ["eaoa"]).outcomes["eaoa"]
    return sc, outcome


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    """paper-2 exported in every format by the CLI, the format taken from the suffix."""
    out = tmp_path_factory.mktemp("export")
    files, stdout = {}, {}
    for fmt in FORMATS:
        target = out / f"mission.{fmt}"
        res = runner.invoke(app, ["export", "paper-2", "--out", str(target)])
        assert res.exit_code == 0, res.output
        files[fmt], stdout[fmt] = target, res.stdout
    return files, stdout


def _mission(outcome):
    """The waypoints a mission holds: the whole flight from above home back to above home
    (SPEC §14) with its straight runs merged."""
    return merge_straight_runs(outcome.flight.airborne).points


def _last_command(outcome):
    """The whole flight (SPEC §14) ends over home: the mission lands there (NAV_LAND); a
    coverage path alone returns to launch."""
    if getattr(outcome, "flight", None) is not None:
        return MAV.MAV_CMD_NAV_LAND
    return MAV.MAV_CMD_NAV_RETURN_TO_LAUNCH


def _wpl(file):
    loader = mavwp.MAVWPLoader()
    loader.load(str(file))
    return [loader.wp(i) for i in range(loader.count())]


def _kml_line(file):
    doc = fastkml.KML.parse(file)

    def marks(feature):
        for f in getattr(feature, "features", []) or []:
            if isinstance(f, fastkml.Placemark):
                yield f
            yield from marks(f)

    (line,) = [p.kml_geometry for p in marks(doc) if isinstance(p.kml_geometry, fastkml.LineString)]
    return np.array(line.geometry.coords)


def _geojson_line(file):
    doc = json.loads(file.read_text(encoding="utf-8"))
    (feature,) = doc["features"]
    return shape(feature["geometry"]), feature["properties"]


def _csv_rows(file):
    with open(file, newline="", encoding="utf-8") as fh:
        rows = list(csv.reader(fh))
    assert rows[0] == ["x", "y", "z", "lon", "lat", "alt"]
    return np.array(rows[1:], dtype=float)


def _plan_waypoints(file):
    doc = json.loads(file.read_text(encoding="utf-8"))
    items = doc["mission"]["items"]
    wps = [it for it in items if it["command"] == MAV.MAV_CMD_NAV_WAYPOINT]
    return doc, np.array([[it["params"][5], it["params"][4], it["params"][6]] for it in wps])


def test_every_format_written_with_a_one_line_summary(exported, reference):
    files, stdout = exported
    n, vertices = len(_mission(reference[1])), len(reference[1].flight.airborne)
    assert n < vertices / 2  # straight runs merged
    for fmt in FORMATS:
        assert files[fmt].stat().st_size > 0
        lines = stdout[fmt].strip().splitlines()
        assert len(lines) == 1, stdout[fmt]
        assert f"{n} waypoints ({vertices} path vertices)" in lines[0]
        assert str(files[fmt]) in lines[0]
    assert not list(files["plan"].parent.glob(".*"))  # no temporary file left behind


def test_waypoints_read_back_by_pymavlink(exported, reference):
    sc, outcome = reference
    pts = _mission(outcome)
    wps = _wpl(exported[0]["waypoints"])
    # home, takeoff, speed, one per mission waypoint, landing at home (the whole flight ends
    # over home, SPEC §14)
    assert len(wps) == len(pts) + 4
    assert wps[0].frame == MAV.MAV_FRAME_GLOBAL
    assert (wps[0].x, wps[0].y) == pytest.approx((sc.home.lat, sc.home.lon), abs=1e-8)
    assert wps[0].z == pytest.approx(sc.home.alt, abs=1e-3)  # AMSL, millimetres
    assert wps[1].command == MAV.MAV_CMD_NAV_TAKEOFF
    assert wps[2].command == MAV.MAV_CMD_DO_CHANGE_SPEED and wps[2].param2 == sc.uav.speed
    assert wps[-1].command == _last_command(outcome)
    body = wps[3:-1]
    assert all(w.command == MAV.MAV_CMD_NAV_WAYPOINT for w in body)
    assert all(w.frame == MAV.MAV_FRAME_GLOBAL_RELATIVE_ALT for w in body)
    np.testing.assert_allclose([w.z for w in body], pts[:, 2], atol=1e-3)  # relative to home


def test_kml_valid_against_the_schema_and_read_by_fastkml(exported, reference):
    sc, outcome = reference
    file = exported[0]["kml"]
    assert validator.validate(schema=KML_SCHEMA, file_to_validate=file) is True
    schema = etree.XMLSchema(etree.parse(str(KML_SCHEMA)))
    assert schema.validate(etree.parse(str(file))), schema.error_log
    coords = _kml_line(file)
    pts = _mission(outcome)
    assert coords.shape == pts.shape
    np.testing.assert_allclose(coords[:, 2], sc.home.alt + pts[:, 2], atol=1e-3)  # AMSL


def test_geojson_read_by_shapely_with_the_metrics(exported, reference):
    _, outcome = reference
    line, props = _geojson_line(exported[0]["geojson"])
    assert isinstance(line, LineString) and line.has_z and line.is_valid
    pts = _mission(outcome)
    assert len(line.coords) == len(pts)
    np.testing.assert_allclose(np.array(line.coords)[:, 2], pts[:, 2], atol=1e-3)
    lon, lat = np.array(line.coords)[:, 0], np.array(line.coords)[:, 1]
    assert np.all((-180 <= lon) & (lon <= 180)) and np.all((-90 <= lat) & (lat <= 90))
    m = outcome.summary()
    for key in ("length_m", "turn_deg", "time_s", "energy_kj", "coverage", "uncovered_cells"):
        assert props[key] == pytest.approx(m[key], rel=1e-9), key
    assert props["method"] == "eaoa" and props["scenario"] == "paper-2"
    assert props["waypoints"] == len(pts)


def test_plan_obeys_qgroundcontrol_rules(exported, reference):
    sc, outcome = reference
    doc, wps = _plan_waypoints(exported[0]["plan"])
    assert plan_errors(doc) == []
    pts = _mission(outcome)
    assert len(wps) == len(pts)
    items = doc["mission"]["items"]
    assert items[0]["command"] == MAV.MAV_CMD_NAV_TAKEOFF
    assert items[-1]["command"] == _last_command(outcome)
    home = doc["mission"]["plannedHomePosition"]
    assert home[:2] == pytest.approx([sc.home.lat, sc.home.lon], abs=1e-9)
    assert home[2] == pytest.approx(sc.home.alt, abs=1e-3)
    np.testing.assert_allclose(wps[:, 2], pts[:, 2], atol=1e-3)


def test_csv_holds_the_planned_path(exported, reference):
    rows = _csv_rows(exported[0]["csv"])
    pts = _mission(reference[1])
    assert rows.shape == (len(pts), 6)
    np.testing.assert_allclose(rows[:, :3], pts, atol=1e-3)


def test_formats_agree_to_1e7_degrees(exported, reference):
    sc, _ = reference
    files = exported[0]
    wpl = np.array([[w.y, w.x, w.z] for w in _wpl(files["waypoints"])[1:] if w.command == 16])
    kml = _kml_line(files["kml"])
    geo = np.array(_geojson_line(files["geojson"])[0].coords)
    plan = _plan_waypoints(files["plan"])[1]
    csv_ = _csv_rows(files["csv"])[:, 3:]
    lonlat = [wpl[:, :2], kml[:, :2], geo[:, :2], plan[:, :2], csv_[:, :2]]
    for other in lonlat[1:]:
        np.testing.assert_allclose(other, lonlat[0], rtol=0, atol=1e-7)
    rel = [wpl[:, 2], geo[:, 2], plan[:, 2], kml[:, 2] - sc.home.alt, csv_[:, 2] - sc.home.alt]
    for other in rel[1:]:
        np.testing.assert_allclose(other, rel[0], rtol=0, atol=2e-3)


def test_geodesic_lengths_match_the_local_path(exported, reference):
    """The WGS84 geodesics between the exported waypoints (with the height changes) have the
    local path's segment lengths: the projection keeps distances over a 200 m field."""
    pts = _mission(reference[1])
    geo = np.array(_geojson_line(exported[0]["geojson"])[0].coords)
    _, _, horiz = WGS84.inv(geo[:-1, 0], geo[:-1, 1], geo[1:, 0], geo[1:, 1])
    seg = np.hypot(horiz, np.diff(geo[:, 2]))
    local = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    keep = local > 1.0  # sub-metre segments are dominated by the 9-decimal rounding
    np.testing.assert_allclose(seg[keep], local[keep], rtol=1e-3)
    assert seg.sum() == pytest.approx(local.sum(), rel=1e-3)


def test_format_option_overrides_the_suffix_and_stdout(tmp_path, reference):
    out = tmp_path / "mission.txt"
    res = runner.invoke(
        app, ["export", "paper-2", "--format", "waypoints", "--out", str(out), "-q"]
    )
    assert res.exit_code == 0 and res.stdout == ""
    assert out.read_text().startswith("QGC WPL 110\n")
    res = runner.invoke(app, ["export", "paper-2", "-f", "geojson", "-o", "-", "-q"])
    assert res.exit_code == 0
    line, _ = _geojson_line_text(res.stdout)
    assert len(line.coords) == len(_mission(reference[1]))


def _geojson_line_text(text):
    doc = json.loads(text)
    return shape(doc["features"][0]["geometry"]), doc["features"][0]["properties"]


def test_other_method_exports_its_own_path(tmp_path):
    from eaoa.pipeline import compare
    from eaoa.scenario.load import load_scenario

    out = tmp_path / "basic.csv"
    res = runner.invoke(app, ["export", "paper-2", "--method", "basic", "--out", str(out), "-q"])
    assert res.exit_code == 0
    pts = _mission(compare(load_scenario("paper-2"), ["basic"]).outcomes["basic"])
    np.testing.assert_allclose(_csv_rows(out)[:, :3], pts, atol=1e-3)


def test_help_has_an_example():
    res = runner.invoke(app, ["export", "--help"])
    assert res.exit_code == 0
    assert "Example:" in res.stdout and "eaoa export" in res.stdout and "--format" in res.stdout


LOCAL_SCENARIO = """\
name: local-only
area: {polygon: [[0, 0], [60, 0], [60, 50], [0, 50]]}
"""


@pytest.mark.parametrize(
    ("case", "args", "message"),
    [
        ("unknown-format", ["paper-2", "--format", "gpx", "--out", "{d}/m.gpx"], "gpx"),
        ("no-format", ["paper-2", "--out", "{d}/m.txt"], "--format"),
        ("unknown-method", ["paper-2", "--method", "astar", "--out", "{d}/m.plan"], "astar"),
        ("all-methods", ["paper-2", "--method", "all", "--out", "{d}/m.plan"], "one method"),
        ("missing-scenario", ["{d}/nope.yaml", "--out", "{d}/m.plan"], "nope.yaml"),
        ("no-origin", ["{d}/local.yaml", "--out", "{d}/m.plan"], "origin"),
        ("no-folder", ["paper-2", "--out", "{d}/missing/m.plan"], "does not exist"),
        ("out-is-folder", ["paper-2", "-f", "kml", "--out", "{d}/sub"], "folder"),
        (
            "unknown-firmware",
            ["paper-2", "--firmware", "inav", "--out", "{d}/m.plan"],
            "choose one of ardupilot, px4",
        ),
        (
            "unknown-drone",
            ["paper-2", "-f", "dji-wpml", "--drone", "p4", "--out", "{d}/m.kmz"],
            "--drone 'p4' is unknown: choose one of m300",
        ),
        (
            "limit-unmet",
            ["paper-2", "-f", "litchi", "--max-waypoints", "1", "--out", "{d}/m.csv"],
            "cannot be met",
        ),
        (
            "side-overlap",
            ["paper-2", "--side-overlap", "0.6", "--out", "{d}/m.plan"],
            "add survey: {side_overlap: 0.6}",
        ),
        (
            "unknown-vehicle",
            ["paper-2", "--vehicle", "zeppelin", "--out", "{d}/m.plan"],
            "unknown vehicle 'zeppelin'",
        ),
        (
            "split-to-stdout",
            ["paper-2", "-f", "litchi", "--max-waypoints", "4", "--out", "-"],
            "write it to a file",
        ),
    ],
)
def test_bad_input_exit_2_one_line_no_file(tmp_path, case, args, message):
    (tmp_path / "local.yaml").write_text(LOCAL_SCENARIO)
    (tmp_path / "sub").mkdir()
    before = sorted(tmp_path.rglob("*"))
    argv = [a.format(d=tmp_path) for a in args]
    proc = subprocess.run([str(EAOA), "export", *argv], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2, (case, proc.stderr)
    assert proc.stdout == ""
    lines = proc.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("eaoa: error: "), proc.stderr
    assert message in lines[0]
    assert sorted(tmp_path.rglob("*")) == before  # nothing written


def test_no_origin_is_an_export_error_before_planning(tmp_path, monkeypatch):
    (tmp_path / "local.yaml").write_text(LOCAL_SCENARIO)
    import eaoa.pipeline

    def boom(*a, **k):  # planning must not even start
        raise AssertionError("planned a scenario that cannot be exported")

    monkeypatch.setattr(eaoa.pipeline, "compare", boom)
    res = runner.invoke(
        app, ["export", str(tmp_path / "local.yaml"), "-o", str(tmp_path / "m.kml")]
    )
    assert isinstance(res.exception, ExportError) and isinstance(res.exception, UserInputError)
    assert "local-only" in str(res.exception) and "origin" in str(res.exception)
    assert not (tmp_path / "m.kml").exists()
