"""SPEC §14 input sanity through the command line (`main([...])`): each mistake is refused with
one line on stderr and exit code 2 with nothing written, or planned with a warning in the JSON's
``warnings`` (and on stderr under the table)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from eaoa.cli.main import main
from eaoa.geo import LocalProjection

LON0, LAT0 = 10.4613, 43.7160  # Pisa
ORIGIN = {"lat": LAT0, "lon": LON0, "alt": 7.2}
UAV = {"altitude": 10.0, "max_altitude": 25.0}
GRID = {"cell_width": 15.0, "cell_length": 12.0}


def _field_lonlat(w: float = 200.0, h: float = 130.0) -> list[list[float]]:
    """A w × h [m] rectangle whose south-west corner is the origin, as [lon, lat]."""
    lon, lat = LocalProjection(LAT0, LON0).to_lonlat([0, w, w, 0, 0], [0, 0, h, h, 0])
    return [[a, b] for a, b in zip(lon.tolist(), lat.tolist(), strict=True)]


def _geojson(ring) -> str:
    return json.dumps({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon",
                                                          "coordinates": [ring]}}]})


def _kml(ring) -> str:
    coords = " ".join(f"{a!r},{b!r},0" for a, b in ring)
    return ('<?xml version="1.0" encoding="UTF-8"?>\n<kml xmlns="http://www.opengis.net/kml/2.2">'
            f"<Placemark><Polygon><outerBoundaryIs><LinearRing><coordinates>{coords}"
            "</coordinates></LinearRing></outerBoundaryIs></Polygon></Placemark></kml>\n")


def _scenario(tmp_path: Path, doc: dict, files: dict[str, str] | None = None) -> Path:
    for name, text in (files or {}).items():
        (tmp_path / name).write_text(text, encoding="utf-8")
    p = tmp_path / "s.yaml"
    p.write_text(yaml.safe_dump({"uav": UAV, "grid": GRID, **doc}, sort_keys=False))
    return p


def _run(capsys, *argv: str) -> tuple[int, str, str]:
    with pytest.raises(SystemExit) as ei:
        main(list(argv))
    cap = capsys.readouterr()
    return ei.value.code, cap.out, cap.err


def _refused(capsys, tmp_path: Path, scenario: Path) -> str:
    """Run `plan --out --json` on a bad scenario; the one stderr line (exit 2, nothing written)."""
    out = tmp_path / "out"
    code, stdout, stderr = _run(capsys, "plan", str(scenario), "--out", str(out), "--json")
    assert code == 2, stderr
    lines = stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("eaoa: error: "), stderr
    assert stdout == "" and not out.exists()
    return lines[0]


def _planned(capsys, scenario: Path, *extra: str) -> dict:
    code, stdout, stderr = _run(capsys, "plan", str(scenario), "--json", "-m", "basic", *extra)
    assert code == 0, stderr
    return json.loads(stdout)


# --------------------------------------------------------------------------- coordinates


@pytest.mark.parametrize("fmt", ["geojson", "kml"])
def test_swapped_area_file_is_refused_as_swapped(capsys, tmp_path, fmt):
    swapped = [[lat, lon] for lon, lat in _field_lonlat()]  # the Pisa field given as [lat, lon]
    text = _geojson(swapped) if fmt == "geojson" else _kml(swapped)
    sc = _scenario(tmp_path, {"area": {"file": f"field.{fmt}"}, "origin": ORIGIN},
                   {f"field.{fmt}": text})
    line = _refused(capsys, tmp_path, sc)
    assert "origin or area.file: the coordinates of one look swapped" in line
    order = "[lon, lat]" if fmt == "geojson" else "lon,lat[,alt]"
    assert f"read as {order} field.{fmt} lies" in line
    assert " km from origin, read the other way round 0.2 km" in line


def test_a_swapped_origin_is_not_blamed_on_the_area_file(capsys, tmp_path):
    """The field in the right order, origin with lat and lon exchanged: the line names origin
    first and gives its fix (the numbers cannot tell which of the two is swapped)."""
    swapped = {"lat": ORIGIN["lon"], "lon": ORIGIN["lat"], "alt": 7.2}
    sc = _scenario(tmp_path, {"area": {"file": "field.geojson"}, "origin": swapped},
                   {"field.geojson": _geojson(_field_lonlat())})
    line = _refused(capsys, tmp_path, sc)
    assert ": origin or area.file: the coordinates of one look swapped: read as [lon, lat] " \
        "field.geojson lies " in line, line
    assert f"write origin: {{lat: {ORIGIN['lat']:g}, lon: {ORIGIN['lon']:g}}} if field.geojson " \
        "is right, else each position of field.geojson as [lon, lat]" in line, line


def test_the_same_field_in_the_right_order_plans(capsys, tmp_path):
    sc = _scenario(tmp_path, {"area": {"file": "field.geojson"}, "origin": ORIGIN},
                   {"field.geojson": _geojson(_field_lonlat())})
    doc = _planned(capsys, sc)
    assert doc["warnings"] == [] and doc["methods"]["basic"]["coverage"] > 0.9


def test_area_more_than_50_km_from_origin_is_refused(capsys, tmp_path):
    far = {"lat": LAT0 + 0.6, "lon": LON0, "alt": 7.2}  # 67 km north of the field
    sc = _scenario(tmp_path, {"area": {"file": "field.geojson"}, "origin": far},
                   {"field.geojson": _geojson(_field_lonlat())})
    line = _refused(capsys, tmp_path, sc)
    assert "area.file: the area lies 67 km from origin, more than 50 km" in line
    assert "swapped" not in line


def test_local_area_more_than_50_km_from_origin_is_refused(capsys, tmp_path):
    sc = _scenario(tmp_path, {"area": {"polygon": [[0, 0], [60000, 0], [60000, 100], [0, 100]]},
                              "origin": ORIGIN})
    line = _refused(capsys, tmp_path, sc)
    assert "area.polygon[2]: vertex [60000, 100] m lies 60.0 km from origin, more than 50 km" in line


def test_latitude_beyond_90_is_refused_and_named_swapped(capsys, tmp_path):
    # a field near Shanghai (lon 121.5, lat 31.2) given as [lat, lon]: "latitude" 121.5
    ring = [[31.2, 121.5], [31.201, 121.5], [31.201, 121.501], [31.2, 121.5]]
    sc = _scenario(tmp_path, {"area": {"file": "field.geojson"}}, {"field.geojson": _geojson(ring)})
    line = _refused(capsys, tmp_path, sc)
    assert "latitude 121.5 is outside [-90, 90]; the coordinates look swapped" in line
    assert "[lon, lat]" in line


def test_latitude_beyond_90_without_a_swap_is_refused(capsys, tmp_path):
    ring = [[150.0, 95.0], [150.1, 95.0], [150.1, 95.1], [150.0, 95.0]]
    sc = _scenario(tmp_path, {"area": {"file": "field.geojson"}}, {"field.geojson": _geojson(ring)})
    line = _refused(capsys, tmp_path, sc)
    assert "latitude 95 is outside [-90, 90]" in line and "swapped" not in line


def test_origin_with_lat_and_lon_swapped_is_refused(capsys, tmp_path):
    sc = _scenario(tmp_path, {"area": {"polygon": [[0, 0], [100, 0], [100, 100], [0, 100]]},
                              "origin": {"lat": 121.47, "lon": 31.23}})
    line = _refused(capsys, tmp_path, sc)
    assert line.endswith("origin.lat: 121.47 is outside [-90, 90]: lat and lon look swapped "
                         "(lon 31.23)")


def test_inline_lonlat_area_beyond_90_is_named_swapped(capsys, tmp_path):
    ring = [[43.716, 100.4613], [43.717, 100.4613], [43.717, 100.4623]]
    sc = _scenario(tmp_path, {"area": {"polygon": ring, "lonlat": True}})
    line = _refused(capsys, tmp_path, sc)
    assert "area.polygon[0]: [43.716, 100.461] is not a lon/lat position; the coordinates look " \
           "swapped" in line


def test_swapped_no_fly_zone_file_is_refused(capsys, tmp_path):
    zone = [[lat, lon] for lon, lat in _field_lonlat(30, 30)]
    sc = _scenario(tmp_path, {"area": {"file": "field.geojson"}, "origin": ORIGIN,
                              "no_fly_zones": [{"file": "zone.geojson"}]},
                   {"field.geojson": _geojson(_field_lonlat()), "zone.geojson": _geojson(zone)})
    line = _refused(capsys, tmp_path, sc)
    assert "no_fly_zones[0].file: the coordinates look swapped" in line


# --------------------------------------------------------------------------- where x, y are


def test_local_obstacles_are_measured_from_origin_and_far_ones_warned(capsys, tmp_path):
    # origin at the field's south-west corner: x, y = (100, 65) is the middle of the field; if it
    # were measured from the area's centre it would stand outside it
    obstacles = [
        {"type": "cylinder", "name": "mast", "x": 100, "y": 65, "radius": 0.3, "top": 20},
        {"type": "cylinder", "name": "far", "x": -400, "y": -400, "radius": 0.3, "top": 20},
    ]
    sc = _scenario(tmp_path, {"area": {"file": "field.geojson"}, "origin": ORIGIN,
                              "obstacles": obstacles},
                   {"field.geojson": _geojson(_field_lonlat())})
    doc = _planned(capsys, sc)
    assert len(doc["warnings"]) == 1, doc["warnings"]
    w = doc["warnings"][0]
    assert w.startswith("obstacles[1] (cylinder 'far') lies wholly outside the area")
    assert "(local x, y are measured from origin)" in w
    # the mast in the middle of the field is met: the path keeps its clearance from it
    assert doc["methods"]["basic"]["min_clearance_m"] < 60


def test_zones_and_obstacles_within_one_cell_are_not_warned(capsys, tmp_path):
    sc = _scenario(tmp_path, {
        "area": {"polygon": [[0, 0], [100, 0], [100, 100], [0, 100]]},
        "no_fly_zones": [{"polygon": [[105, 0], [110, 0], [110, 10], [105, 10]]},  # 5 m off
                         {"polygon": [[300, 0], [310, 0], [310, 10], [300, 10]]}],  # 200 m off
        "obstacles": [{"type": "tree", "x": 110, "y": 50, "top": 8}]})  # crown 8 m from the edge
    doc = _planned(capsys, sc)
    assert doc["warnings"] == [
        "no_fly_zones[1] lies wholly outside the area, more than one cell (19.2 m) from it"]


def test_warnings_go_to_stderr_under_the_table(capsys, tmp_path):
    sc = _scenario(tmp_path, {
        "area": {"polygon": [[0, 0], [100, 0], [100, 100], [0, 100]]},
        "obstacles": [{"type": "cylinder", "x": 900, "y": 900, "radius": 1, "top": 5}]})
    code, stdout, stderr = _run(capsys, "plan", str(sc), "-m", "basic")
    assert code == 0, stderr
    assert "warning: obstacles[0] (cylinder) lies wholly outside the area" in stderr
    assert "E [kJ]" in stdout and "wholly outside" not in stdout


# --------------------------------------------------------------------------- obstacle keys


def test_tree_with_only_x_y_top_plans_with_its_documented_defaults(capsys, tmp_path):
    from eaoa.scenario import load_scenario

    sc = _scenario(tmp_path, {"area": {"polygon": [[0, 0], [100, 0], [100, 100], [0, 100]]},
                              "obstacles": [{"type": "tree", "x": 50, "y": 54, "top": 12}]})
    doc = _planned(capsys, sc)
    assert doc["methods"]["basic"]["min_clearance_m"] >= 0.5 - 1e-6
    (tree,) = load_scenario(sc).obstacles
    assert (tree.trunk_radius, tree.crown_radius, tree.crown_base) == pytest.approx((0.3, 3, 4.8))


def test_every_missing_obstacle_key_is_named_at_once(capsys, tmp_path):
    sc = _scenario(tmp_path, {"area": {"polygon": [[0, 0], [100, 0], [100, 100], [0, 100]]},
                              "obstacles": [{"type": "tree", "top": 12},
                                            {"type": "cylinder", "name": "pole"}]})
    line = _refused(capsys, tmp_path, sc)
    assert line.endswith("obstacles[0] (tree): required keys are missing: x, y")


def test_every_missing_key_of_the_second_obstacle(capsys, tmp_path):
    sc = _scenario(tmp_path, {"area": {"polygon": [[0, 0], [100, 0], [100, 100], [0, 100]]},
                              "obstacles": [{"type": "cylinder", "name": "pole"}]})
    line = _refused(capsys, tmp_path, sc)
    assert line.endswith("obstacles[0] (cylinder): required keys are missing: x, y, radius, top")


def test_missing_keys_are_named_after_a_bad_value(capsys, tmp_path):
    sc = _scenario(tmp_path, {"area": {"polygon": [[0, 0], [100, 0], [100, 100], [0, 100]]},
                              "obstacles": [{"type": "cylinder", "x": "ten", "radius": 1}]})
    line = _refused(capsys, tmp_path, sc)
    assert "obstacles[0].x: Input should be a valid number" in line
    assert line.endswith("; also missing: y, top")


def test_unknown_obstacle_source_is_named(capsys, tmp_path):
    sc = _scenario(tmp_path, {"area": {"polygon": [[0, 0], [100, 0], [100, 100], [0, 100]]},
                              "obstacles": [{"source": "radar", "file": "x.tif"}]})
    line = _refused(capsys, tmp_path, sc)
    assert "obstacles[0].source: 'radar' is not a valid obstacle source" in line


# --------------------------------------------------------------------------- messages in lon/lat


def test_self_intersecting_lonlat_polygon_is_located_in_lon_lat(capsys, tmp_path):
    r = _field_lonlat()
    bowtie = [r[0], r[2], r[1], r[3], r[0]]  # SW, NE, SE, NW: crosses itself in the middle
    sc = _scenario(tmp_path, {"area": {"file": "field.geojson"}, "origin": ORIGIN},
                   {"field.geojson": _geojson(bowtie)})
    line = _refused(capsys, tmp_path, sc)
    assert "area.file: invalid polygon: Self-intersection at lon 10.46" in line
    assert ", lat 43.71" in line and "local metres" not in line and " m," not in line
    lon = float(line.split("at lon ")[1].split(",")[0])
    lat = float(line.split(", lat ")[1].split()[0])
    assert lon == pytest.approx(LON0 + (r[2][0] - LON0) / 2, abs=2e-6)
    assert lat == pytest.approx(LAT0 + (r[2][1] - LAT0) / 2, abs=2e-6)


def test_self_intersecting_local_polygon_is_located_in_local_metres(capsys, tmp_path):
    sc = _scenario(tmp_path, {"area": {"polygon": [[0, 0], [10, 10], [10, 0], [0, 10]]}})
    line = _refused(capsys, tmp_path, sc)
    assert "Self-intersection at x 5.00 m, y 5.00 m (local metres)" in line


def test_export_of_a_lonlat_scenario_without_home_names_what_is_missing(capsys, tmp_path):
    sc = _scenario(tmp_path, {"area": {"file": "field.geojson"}},
                   {"field.geojson": _geojson(_field_lonlat())})
    out = tmp_path / "m.plan"
    code, _, stderr = _run(capsys, "export", str(sc), "--format", "plan", "--out", str(out))
    assert code == 2 and not out.exists()
    assert "is in lon/lat but has no home: add origin:" in stderr
    assert "local metres" not in stderr


# --------------------------------------------------------------------------- waypoint counts


def test_more_waypoints_than_a_ground_station_loads_is_warned(capsys, tmp_path):
    sc = _scenario(tmp_path, {"area": {"polygon": [[0, 0], [300, 0], [300, 300], [0, 300]]},
                              "grid": {"cell_width": 10, "cell_length": 10}})
    m = _planned(capsys, sc)["methods"]["basic"]
    assert m["waypoints"] == 900
    (w,) = [w for w in m["warnings"] if "waypoints" in w]
    assert w.startswith("900 waypoints are more than a ground station can load in one mission")
    assert "ArduPilot" in w and "700" in w and "PX4" not in w


def test_a_small_plan_has_no_waypoint_warning(capsys, tmp_path):
    sc = _scenario(tmp_path, {"area": {"polygon": [[0, 0], [100, 0], [100, 100], [0, 100]]}})
    assert _planned(capsys, sc)["methods"]["basic"]["warnings"] == []


def test_self_intersecting_box_of_an_obstacle_file_is_located_in_lon_lat(capsys, tmp_path):
    r = _field_lonlat(20, 20)
    bowtie = [r[0], r[2], r[1], r[3], r[0]]
    obstacles = json.dumps({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"top": 8},
         "geometry": {"type": "Polygon", "coordinates": [bowtie]}}]})
    sc = _scenario(tmp_path, {"area": {"file": "field.geojson"}, "origin": ORIGIN,
                              "obstacles": {"file": "obstacles.geojson"}},
                   {"field.geojson": _geojson(_field_lonlat()), "obstacles.geojson": obstacles})
    line = _refused(capsys, tmp_path, sc)
    assert "features[0].geometry: invalid polygon: Self-intersection at lon 10.4614" in line
    assert "local metres" not in line


def test_self_intersecting_local_box_is_located_where_it_was_written(capsys, tmp_path):
    box = {"type": "box", "footprint": [[0, 0], [10, 10], [10, 0], [0, 10]], "top": 5}
    sc = _scenario(tmp_path, {"area": {"file": "field.geojson"}, "origin": ORIGIN,
                              "obstacles": [box]},
                   {"field.geojson": _geojson(_field_lonlat())})
    line = _refused(capsys, tmp_path, sc)
    # measured from origin, so located from origin too (not in the area-centred frame)
    assert line.endswith("obstacles[0].footprint: invalid polygon: Self-intersection at "
                         "x 5.00 m, y 5.00 m (local metres)")


def test_obstacle_file_swapped_against_the_area_without_origin(capsys, tmp_path):
    r = _field_lonlat(20, 20)
    pts = json.dumps({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"type": "tree", "top": 8},
         "geometry": {"type": "Point", "coordinates": [r[2][1], r[2][0]]}}]})  # [lat, lon]
    sc = _scenario(tmp_path, {"area": {"file": "field.geojson"},
                              "obstacles": {"file": "obstacles.geojson"}},
                   {"field.geojson": _geojson(_field_lonlat()), "obstacles.geojson": pts})
    line = _refused(capsys, tmp_path, sc)
    assert "obstacles.file: the coordinates look swapped: read as [lon, lat] the obstacles of" in line
    assert "from the area's centre" in line and "(or the area's own order)" in line
