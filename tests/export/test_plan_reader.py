"""The area from a QGroundControl .plan survey polygon (SPEC §17), and our own .plan read back as
its area; a plan without home is refused with one line (library and CLI: exit 2, nothing written)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path as FsPath

import numpy as np
import pytest
from export_fixtures import make_path, make_scenario

from eaoa.errors import ScenarioError
from eaoa.export import export_mission
from eaoa.geo import LocalProjection
from eaoa.scenario.readers import read_plan_polygons, read_polygon_file

EAOA = FsPath(sys.executable).parent / "eaoa"

#: A survey as QGroundControl 4.x writes it (ComplexItem "survey", polygon [[lat, lon], ...]).
SURVEY = [[43.7155, 10.4605], [43.7155, 10.4621], [43.7165, 10.4621], [43.7165, 10.4605]]


def _qgc_survey_plan(home=(43.7160, 10.4613, 7.2)) -> dict:
    mission = {
        "cruiseSpeed": 15,
        "firmwareType": 12,
        "hoverSpeed": 5,
        "items": [
            {
                "autoContinue": True, "command": 22, "doJumpId": 1, "frame": 3,
                "params": [0, 0, 0, None, 43.7160, 10.4613, 20], "type": "SimpleItem",
                "AMSLAltAboveTerrain": None, "Altitude": 20, "AltitudeMode": 1,
            },
            {
                "type": "ComplexItem", "complexItemType": "survey", "version": 5,
                "polygon": SURVEY, "angle": 0, "entryLocation": 0, "flyAlternateTransects": False,
                "splitConcavePolygons": False,
                "TransectStyleComplexItem": {"CameraCalc": {}, "Items": [], "version": 2},
            },
        ],
        "vehicleType": 2,
        "version": 2,
    }  # fmt: skip
    if home is not None:
        mission["plannedHomePosition"] = list(home)
    return {
        "fileType": "Plan",
        "geoFence": {"circles": [], "polygons": [], "version": 2},
        "groundStation": "QGroundControl",
        "mission": mission,
        "rallyPoints": {"points": [], "version": 2},
        "version": 1,
    }


def test_survey_polygon_is_the_area(tmp_path):
    f = tmp_path / "survey.plan"
    f.write_text(json.dumps(_qgc_survey_plan()))
    pf = read_polygon_file(f)
    (poly,) = pf.polygons
    assert poly.exterior == tuple((lon, lat) for lat, lon in SURVEY)
    assert pf.home == pytest.approx((10.4613, 43.7160, 7.2))


def test_scenario_with_a_plan_area_loads(tmp_path):
    from eaoa.scenario.load import load_scenario

    (tmp_path / "survey.plan").write_text(json.dumps(_qgc_survey_plan()))
    (tmp_path / "s.yaml").write_text("name: from-plan\narea: {file: survey.plan}\n")
    sc = load_scenario(tmp_path / "s.yaml")
    # the survey is ~128 m x 111 m
    assert 1.3e4 < sc.area.area < 1.5e4
    assert sc.home.lat == pytest.approx(43.7160) and sc.home.alt == pytest.approx(7.2)


def test_our_own_plan_reads_back_as_its_area(tmp_path):
    sc = make_scenario()
    out = tmp_path / "m.plan"
    export_mission(make_path(), sc, "plan", out)
    pf = read_plan_polygons(out)
    assert len(pf.polygons) == 1  # the inclusion fence; the no-fly zone is an exclusion
    proj = LocalProjection(sc.projection_origin.lat, sc.projection_origin.lon)
    ll = np.array(pf.polygons[0].exterior)
    x, y = proj.to_local(ll[:, 0], ll[:, 1])
    from shapely.geometry import Polygon

    assert Polygon(np.column_stack([x, y])).symmetric_difference(sc.area).area < 1e-2
    assert pf.home[:2] == pytest.approx((sc.home.lon, sc.home.lat), abs=1e-9)


@pytest.mark.parametrize(
    ("doc", "message"),
    [
        (_qgc_survey_plan(home=None), "plannedHomePosition: missing"),
        ({"fileType": "Plan", "version": 1}, "mission: missing"),
        ({"fileType": "KML"}, "not a QGroundControl plan"),
    ],
)
def test_bad_plans_are_one_line_scenario_errors(tmp_path, doc, message):
    f = tmp_path / "bad.plan"
    f.write_text(json.dumps(doc))
    with pytest.raises(ScenarioError, match=message) as err:
        read_plan_polygons(f)
    assert "\n" not in str(err.value) and str(f) in str(err.value)


def test_plan_without_home_cli_exit_2_nothing_written(tmp_path):
    (tmp_path / "survey.plan").write_text(json.dumps(_qgc_survey_plan(home=None)))
    (tmp_path / "s.yaml").write_text("name: from-plan\narea: {file: survey.plan}\n")
    before = sorted(tmp_path.rglob("*"))
    proc = subprocess.run(
        [str(EAOA), "export", str(tmp_path / "s.yaml"), "-f", "plan", "-o", str(tmp_path / "m.plan")],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.splitlines()
    assert len(lines) == 1 and "plannedHomePosition" in lines[0]
    assert sorted(tmp_path.rglob("*")) == before
