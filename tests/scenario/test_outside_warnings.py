"""SPEC §14: no-fly zones and obstacles wholly outside the area by more than one cell are warned
about (and only those), against a brute-force distance oracle; a .waypoints home row is the
origin the 50 km rule measures from."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import Point, Polygon

from eaoa.errors import ScenarioError
from eaoa.geo import LocalProjection
from eaoa.scenario import parse_scenario

AREA = [[0, 0], [120, 0], [120, 80], [60, 50], [0, 80]]  # a concave field [m]
GRID = {"cell_width": 15.0, "cell_length": 12.0}
CELL = math.hypot(15.0, 12.0)  # the cell's diagonal [m]

positions = st.tuples(st.floats(-200, 320), st.floats(-200, 280))


def _load(doc: dict, tmp: Path | None = None):
    return parse_scenario({"area": {"polygon": AREA}, "grid": GRID, **doc},
                          (tmp or Path.cwd()) / "s.yaml")


@settings(max_examples=60, deadline=None)
@given(positions, st.floats(1, 20))
def test_a_zone_is_warned_about_iff_more_than_one_cell_from_the_area(xy, size):
    x, y = xy
    ring = [[x, y], [x + size, y], [x + size, y + size], [x, y + size]]
    area = Polygon(AREA)
    zone = Polygon(ring)
    if area.difference(zone).area <= 0:  # pragma: no cover - a 20 m square cannot cover it
        return
    sc = _load({"no_fly_zones": [{"polygon": ring}]})
    d = area.distance(zone)  # the oracle: shapely's exact distance
    if abs(d - CELL) < 0.1:  # the buffer is a polygon: leave the razor's edge alone
        return
    warned = any(w.startswith("no_fly_zones[0] lies wholly outside") for w in sc.warnings)
    assert warned == (d > CELL), (d, sc.warnings)


@settings(max_examples=60, deadline=None)
@given(positions, st.floats(0.1, 5), st.floats(1, 30))
def test_an_obstacle_is_warned_about_iff_more_than_one_cell_from_the_area(xy, radius, top):
    x, y = xy
    sc = _load({"obstacles": [{"type": "cylinder", "x": x, "y": y, "radius": radius,
                               "top": top}]})
    d = Polygon(AREA).distance(Point(x, y).buffer(radius, 64))
    if abs(d - CELL) < 0.05:  # round outlines are polygons: leave the razor's edge alone
        return
    warned = any(w.startswith("obstacles[0] (cylinder) lies wholly outside") for w in sc.warnings)
    assert warned == (d > CELL), (d, sc.warnings)


def test_an_obstacle_off_a_corner_is_judged_by_its_footprint_not_its_box():
    # the tree's bounding box reaches within one cell of the area's corner, its crown does not
    r = 8.0
    off = (CELL + r) / math.sqrt(2) + 0.5  # on the diagonal, just beyond one cell from the crown
    sc = _load({"obstacles": [{"type": "tree", "x": -off, "y": -off, "top": 12,
                               "crown_radius": r, "trunk_radius": 0.3, "crown_base": 4}]})
    assert Polygon(AREA).distance(Point(-off, -off).buffer(r, 64)) > CELL
    assert Polygon(AREA).distance(Point(-off, -off).buffer(r, 64).envelope) < CELL
    assert len(sc.warnings) == 1 and sc.warnings[0].startswith("obstacles[0] (tree)")


def test_many_obstacles_outside_are_summed_up_in_one_line():
    far = [{"type": "cylinder", "x": 1000 + 10 * i, "y": 1000, "radius": 1, "top": 5}
           for i in range(8)]
    (w,) = _load({"obstacles": far}).warnings
    assert w.startswith("8 obstacles lie wholly outside the area, more than one cell")
    assert w.endswith("obstacles[0], obstacles[1], obstacles[2], obstacles[3], obstacles[4], ...")


def _wpl(home, ring) -> str:
    rows = ["QGC WPL 110"]
    for i, (lat, lon) in enumerate([home, *ring]):
        rows.append("\t".join(map(str, [i, int(i == 0), 0, 16, 0, 0, 0, 0, f"{lat:.8f}",
                                        f"{lon:.8f}", 10.0, 1])))
    return "\n".join(rows) + "\n"


def _ring_latlon(lat0, lon0):
    lon, lat = LocalProjection(lat0, lon0).to_lonlat([0, 200, 200, 0], [0, 0, 130, 130])
    return list(zip(lat.tolist(), lon.tolist(), strict=True))


def test_a_waypoints_home_row_far_from_its_polygon_is_refused(tmp_path):
    (tmp_path / "area.waypoints").write_text(_wpl((44.4, 10.46), _ring_latlon(43.716, 10.4613)))
    with pytest.raises(ScenarioError) as ei:
        parse_scenario({"area": {"file": "area.waypoints"}}, tmp_path / "s.yaml")
    assert "area.file: the area lies 76 km from the home in the area file, more than 50 km" \
        in str(ei.value)


def test_a_waypoints_home_row_near_its_polygon_is_home(tmp_path):
    (tmp_path / "area.waypoints").write_text(
        _wpl((43.7159, 10.4612), _ring_latlon(43.716, 10.4613)))
    sc = parse_scenario({"area": {"file": "area.waypoints"}, "grid": GRID}, tmp_path / "s.yaml")
    assert (sc.home.lat, sc.home.lon) == (43.7159, 10.4612) and sc.warnings == ()


def test_a_qgc_plan_survey_polygon_swapped_against_its_home_is_refused(tmp_path):
    import json

    ring = _ring_latlon(43.716, 10.4613)  # (lat, lon) pairs, the .plan order
    plan = {"fileType": "Plan", "version": 1, "groundStation": "QGroundControl",
            "mission": {"version": 2, "plannedHomePosition": [43.7159, 10.4612, 7.2],
                        "items": [{"type": "ComplexItem", "complexItemType": "survey",
                                   "polygon": [[lon, lat] for lat, lon in ring]}]},
            "geoFence": {"version": 2, "polygons": []}, "rallyPoints": {"version": 2,
                                                                          "points": []}}
    (tmp_path / "area.plan").write_text(json.dumps(plan))
    with pytest.raises(ScenarioError) as ei:
        parse_scenario({"area": {"file": "area.plan"}}, tmp_path / "s.yaml")
    msg = str(ei.value)
    assert "the coordinates look swapped: read as [lat, lon] the area lies" in msg
    assert "from the home in the area file" in msg
