"""A survey's camera in the exported missions (SPEC §17): the trigger distance (1 − F)·L, the
camera on from the first survey leg to the last only, gimbal −90° unless set — read back from the
QGC .plan (json), the DJI KMZ (lxml) and the Litchi CSV — and the --side-overlap refusal."""

from __future__ import annotations

import csv
import io
import json
import subprocess
import sys
import zipfile
from pathlib import Path as FsPath

import numpy as np
import pytest
from lxml import etree
from typer.testing import CliRunner

from eaoa.cli.main import app
from eaoa.geo import LocalProjection
from eaoa.path import SegmentKind
from eaoa.pipeline import compare
from eaoa.scenario.load import load_scenario

EAOA = str(FsPath(sys.executable).with_name("eaoa"))
NS = {"k": "http://www.opengis.net/kml/2.2", "wpml": "http://www.dji.com/wpmz/1.0.6"}
H = 30.0
W, L = H * 17.3 / 12.29, H * 13.0 / 12.29  # the Mavic 3E's image on the ground [m]

#: home (local 0, 0) 40 m south-west of the field: take-off, transit and return are long legs
SCENARIO = """name: sv
area: {polygon: [[40, 40], [140, 40], [140, 100], [40, 100]]}
origin: {lat: 44.05, lon: -123.07, alt: 130}
uav: {altitude: 30, max_altitude: 60}
frame: {h_max: 40}
camera: {model: mavic-3e}
survey: {side_overlap: 0.7, front_overlap: 0.8}
"""


@pytest.fixture(scope="module")
def field(tmp_path_factory):
    """(scenario file, its scenario, the lon/lat of the first and last survey vertices of the
    eaoa mission, as the whole flight flies it)."""
    f = tmp_path_factory.mktemp("survey") / "sv.yaml"
    f.write_text(SCENARIO)
    sc = load_scenario(f)
    flight = compare(sc, ["eaoa"]).outcomes["eaoa"].flight.airborne
    sweep = np.flatnonzero(flight.kinds == int(SegmentKind.SWEEP))
    first, last = flight.points[sweep[0]], flight.points[sweep[-1] + 1]
    assert sweep[0] > 0 and sweep[-1] + 1 < len(flight) - 1  # transit before, return after
    proj = LocalProjection(sc.projection_origin.lat, sc.projection_origin.lon)
    ends = [tuple(float(v) for v in proj.to_lonlat(p[0], p[1])) for p in (first, last)]
    return f, sc, ends


def _export(f, out, *args):
    res = CliRunner().invoke(app, ["export", str(f), "-q", "--out", str(out), *args])
    assert res.exit_code == 0, res.output
    return out


def _same(a, b):
    return abs(a[0] - b[0]) < 1e-7 and abs(a[1] - b[1]) < 1e-7


@pytest.mark.parametrize(("firmware", "gimbal_cmd"), [("px4", 1000), ("ardupilot", 205)])
def test_plan_triggers_on_the_survey_legs_only(field, tmp_path, firmware, gimbal_cmd):
    f, _, (first, last) = field
    doc = json.loads(_export(f, tmp_path / "m.plan", "--firmware", firmware).read_text())
    items = doc["mission"]["items"]
    cmds = [it["command"] for it in items]
    trig = [k for k, c in enumerate(cmds) if c == 206]
    assert len(trig) == 2
    on, off = (items[k] for k in trig)
    assert on["params"][0] == pytest.approx(0.2 * L, abs=1e-6) and on["params"][2] == 1
    assert off["params"][0] == 0
    # the waypoint before each trigger item is where it happens
    wp_on = items[max(k for k in range(trig[0]) if cmds[k] == 16)]["params"]
    wp_off = items[max(k for k in range(trig[1]) if cmds[k] == 16)]["params"]
    assert _same((wp_on[5], wp_on[4]), first) and _same((wp_off[5], wp_off[4]), last)
    # waypoints flown before the camera is on (above home, transit) and after it is off (the
    # return's end above home)
    assert cmds[:trig[0]].count(16) >= 2 and cmds[trig[1]:].count(16) >= 1
    gimbal = [it for it in items if it["command"] == gimbal_cmd]
    assert len(gimbal) == 1 and gimbal[0]["params"][0] == -90  # nadir by default


def test_gimbal_pitch_when_set(field, tmp_path):
    f, _, _ = field
    doc = json.loads(_export(f, tmp_path / "m.plan", "--gimbal-pitch", "-70").read_text())
    gimbal = [it for it in doc["mission"]["items"] if it["command"] == 1000]
    assert [g["params"][0] for g in gimbal] == [-70]


def test_wpml_photos_on_the_survey_legs_only(field, tmp_path):
    f, _, (first, last) = field
    with zipfile.ZipFile(_export(f, tmp_path / "m.kmz")) as z:
        wl = etree.fromstring(z.read("wpmz/waylines.wpml"))
    pms = wl.findall(".//k:Placemark", NS)
    lonlat = [tuple(map(float, pm.findtext("k:Point/k:coordinates", namespaces=NS).split(",")))
              for pm in pms]
    groups = wl.findall(".//wpml:actionGroup", NS)
    photo = [g for g in groups if g.findtext(".//wpml:actionActuatorFunc", namespaces=NS)
             == "takePhoto"]
    assert len(photo) == 1
    g = photo[0]
    a = int(g.findtext("wpml:actionGroupStartIndex", namespaces=NS))
    b = int(g.findtext("wpml:actionGroupEndIndex", namespaces=NS))
    assert 0 < a < b < len(pms) - 1
    assert _same(lonlat[a], first) and _same(lonlat[b], last)
    assert g.getparent() is pms[a]  # the group sits on the waypoint where it starts
    assert g.findtext(".//wpml:actionTriggerType", namespaces=NS) == "multipleDistance"
    assert float(g.findtext(".//wpml:actionTriggerParam", namespaces=NS)) == pytest.approx(
        0.2 * L, abs=0.005)
    rot = [x for x in groups if x.findtext(".//wpml:actionActuatorFunc", namespaces=NS)
           == "gimbalRotate"]
    assert rot[0].findtext(".//wpml:gimbalPitchRotateAngle", namespaces=NS) == "-90"


def test_litchi_photo_interval_on_the_survey_legs_only(field, tmp_path):
    f, _, (first, last) = field
    rows = list(csv.DictReader(io.StringIO(_export(f, tmp_path / "m.csv", "-f", "litchi")
                                           .read_text())))
    d = np.array([float(r["photo_distinterval"]) for r in rows])
    at = [(float(r["longitude"]), float(r["latitude"])) for r in rows]
    on = np.flatnonzero(d > 0)
    assert np.allclose(d[on], round(0.2 * L, 2))
    assert np.array_equal(on, np.arange(on[0], on[-1] + 1))  # one stretch
    assert _same(at[on[0]], first) and _same(at[on[-1] + 1], last)
    assert on[0] > 0 and on[-1] + 1 < len(rows) - 1
    assert {r["gimbalpitchangle"] for r in rows} == {"-90.0"}


def test_side_overlap_option_names_the_survey(field, tmp_path):
    f, _, _ = field
    ok = CliRunner().invoke(app, ["export", str(f), "-q", "--side-overlap", "0.6",
                                  "--out", str(tmp_path / "a.plan")])
    assert ok.exit_code == 0, ok.output
    proc = subprocess.run([EAOA, "export", str(f), "--side-overlap", "0.8", "--out",
                           str(tmp_path / "b.plan")], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 2
    assert "set survey.side_overlap to 0.8" in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1 and not (tmp_path / "b.plan").exists()


def test_side_overlap_without_survey_says_how_to_get_it(tmp_path):
    proc = subprocess.run([EAOA, "export", "paper-2", "--side-overlap", "0.7", "--out",
                           str(tmp_path / "p.plan")], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 2
    line = proc.stderr.strip()
    assert "add survey: {side_overlap: 0.7} and a survey camera, camera: {model: NAME}" in line
    assert "grid.cell_width" not in line and not (tmp_path / "p.plan").exists()


def test_plan_prices_the_photos_the_export_takes(field, tmp_path):
    """`plan --json`'s survey object (its coverage's photos) and the exported .plan are the same
    camera: the trigger distance written is ``trigger_m``, and the photos the autopilot takes
    over the survey legs it writes — one when the trigger goes on, then one every d of distance
    flown up to where it goes off, counted from the file — are ``photos``."""
    from eaoa.geo import LocalProjection

    f, sc, _ = field
    res = CliRunner().invoke(app, ["plan", str(f), "--json", "-m", "eaoa"])
    assert res.exit_code == 0, res.output
    survey = json.loads(res.stdout)["survey"]
    items = json.loads(_export(f, tmp_path / "m.plan").read_text())["mission"]["items"]
    cmds = [it["command"] for it in items]
    on, off = (k for k, c in enumerate(cmds) if c == 206)
    d = items[on]["params"][0]
    assert d == pytest.approx(survey["trigger_m"], abs=1e-6)
    proj = LocalProjection(sc.projection_origin.lat, sc.projection_origin.lon)
    wps = [items[k]["params"] for k in range(on - 1, off) if cmds[k] == 16]
    x, y = proj.to_local(np.array([p[5] for p in wps]), np.array([p[4] for p in wps]))
    flown = float(np.hypot(np.diff(x), np.diff(y)).sum())
    assert int(np.floor(flown / d + 1e-9)) + 1 == survey["photos"]
