"""The geographic readers: GeoJSON, KML and QGC WPL 110 polygons (lon/lat, holes kept)."""

from __future__ import annotations

import json

import pytest
from scenario_testdata import AREA_WPL, OBST_WPL

from eaoa.errors import ScenarioError
from eaoa.scenario.readers import (
    read_geojson_features,
    read_geojson_polygons,
    read_kml_polygons,
    read_polygon_file,
    read_wpl_polygon,
)

OUTER = [[10.0, 43.0], [10.01, 43.0], [10.01, 43.01], [10.0, 43.01], [10.0, 43.0]]
HOLE = [[10.004, 43.004], [10.006, 43.004], [10.006, 43.006], [10.004, 43.004]]


def _strip(ring):
    return tuple(tuple(p) for p in ring[:-1])


def test_wpl_paper2_area_has_11_vertices_and_the_home_row():
    pf = read_wpl_polygon(AREA_WPL)
    assert pf.home == (10.461304, 43.716004, 7.158435)  # lon, lat, alt AMSL of line 0
    (poly,) = pf.polygons
    assert len(poly.exterior) == 11
    assert poly.exterior[0] == (10.461301, 43.715946)
    assert poly.exterior[-1] == (10.461583, 43.715841)
    assert poly.holes == ()


def test_wpl_obstacle_region_has_4_vertices():
    pf = read_polygon_file(OBST_WPL)
    assert len(pf.polygons[0].exterior) == 4
    assert pf.home == (10.461304, 43.716004, 7.158435)


def test_wpl_skips_rows_without_position(tmp_path):
    rows = [
        "QGC WPL 110",
        "0\t1\t0\t16\t0\t0\t0\t0\t43.0\t10.0\t5.0\t1",
        "1\t0\t3\t16\t0\t0\t0\t0\t43.001\t10.0\t20\t1",
        "2\t0\t3\t16\t0\t0\t0\t0\t43.001\t10.001\t20\t1",
        "3\t0\t3\t16\t0\t0\t0\t0\t43.0\t10.001\t20\t1",
        "4\t0\t3\t20\t0\t0\t0\t0\t0\t0\t0\t1",  # return to launch: no position
    ]
    p = tmp_path / "a.waypoints"
    p.write_text("\n".join(rows) + "\n")
    assert read_wpl_polygon(p).polygons[0].exterior == (
        (10.0, 43.001),
        (10.001, 43.001),
        (10.001, 43.0),
    )


def test_geojson_polygon_feature_collection_and_multipolygon_keep_holes(tmp_path):
    geom = {"type": "Polygon", "coordinates": [OUTER, HOLE]}
    multi = {"type": "MultiPolygon", "coordinates": [[OUTER, HOLE], [OUTER]]}
    docs = {
        "geom.geojson": geom,
        "feat.json": {"type": "Feature", "geometry": geom, "properties": {}},
        "fc.geojson": {
            "type": "FeatureCollection",
            "features": [
                {
                    "type": "Feature",
                    "geometry": {"type": "Point", "coordinates": [10, 43]},
                    "properties": None,
                },
                {"type": "Feature", "geometry": geom, "properties": {"name": "f"}},
            ],
        },
    }
    for name, doc in docs.items():
        p = tmp_path / name
        p.write_text(json.dumps(doc))
        (poly,) = read_polygon_file(p).polygons  # the Point is skipped
        assert poly.exterior == _strip(OUTER)
        assert poly.holes == (_strip(HOLE),)
    p = tmp_path / "multi.geojson"
    p.write_text(json.dumps(multi))
    polys = read_geojson_polygons(p).polygons
    assert [len(q.holes) for q in polys] == [1, 0]


KML = """<?xml version="1.0" encoding="UTF-8"?>
<kml xmlns="http://www.opengis.net/kml/2.2"><Document><Placemark><name>field</name>
<Polygon><outerBoundaryIs><LinearRing><coordinates>
10.0,43.0,0 10.01,43.0,0 10.01,43.01,0 10.0,43.01,0 10.0,43.0,0
</coordinates></LinearRing></outerBoundaryIs>
<innerBoundaryIs><LinearRing><coordinates>10.004,43.004 10.006,43.004 10.006,43.006
10.004,43.004</coordinates></LinearRing></innerBoundaryIs></Polygon></Placemark>
</Document></kml>
"""


def test_kml_outer_and_inner_boundaries(tmp_path):
    p = tmp_path / "a.kml"
    p.write_text(KML)
    (poly,) = read_kml_polygons(p).polygons
    assert poly.exterior == _strip(OUTER)
    assert poly.holes == (_strip(HOLE),)
    assert read_kml_polygons(p).home is None


def test_geojson_features_points_and_polygons(tmp_path):
    doc = {
        "type": "FeatureCollection",
        "features": [
            {
                "type": "Feature",
                "geometry": {"type": "Point", "coordinates": [10.1, 43.2, 3]},
                "properties": {"type": "tree"},
            },
            {
                "type": "Feature",
                "geometry": {"type": "Polygon", "coordinates": [OUTER]},
                "properties": {"top": 5},
            },
        ],
    }
    p = tmp_path / "o.geojson"
    p.write_text(json.dumps(doc))
    pt, pg = read_geojson_features(p)
    assert (pt.geometry, pt.coordinates, pt.properties) == ("Point", (10.1, 43.2), {"type": "tree"})
    assert pg.geometry == "Polygon" and pg.coordinates.exterior == _strip(OUTER)


@pytest.mark.parametrize(
    ("name", "text", "needle"),
    [
        ("missing.geojson", None, "no such file"),
        ("empty.kml", "  \n", "empty file"),
        ("bad.geojson", "{not json", "not JSON (line 1"),
        ("nogeo.json", '{"a": 1}', "not GeoJSON"),
        (
            "few.geojson",
            json.dumps({"type": "Polygon", "coordinates": [[[0, 0], [1, 1], [0, 0]]]}),
            "at least 3 vertices, got 2",
        ),
        (
            "lat.geojson",
            json.dumps({"type": "Polygon", "coordinates": [[[0, 0], [1, 95], [1, 0]]]}),
            "latitude 95 is outside",
        ),
        ("nopoly.geojson", json.dumps({"type": "Point", "coordinates": [0, 0]}), "no Polygon"),
        ("bad.kml", "<kml><Polygon>", "not KML (XML error at line 1"),
        ("html.kml", "<html/>", "not KML (root element is <html>)"),
        ("none.kml", '<kml xmlns="http://www.opengis.net/kml/2.2"/>', "no <Polygon>"),
        ("hdr.waypoints", "hello\n", "not a QGC WPL file"),
        ("v.waypoints", "QGC WPL 120\n", "unsupported version"),
        ("cols.waypoints", "QGC WPL 110\n0\t1\t0\t16\n", "expected 12 tab-separated fields, got 4"),
        (
            "two.waypoints",
            "QGC WPL 110\n"
            + "".join(f"{i}\t0\t3\t16\t0\t0\t0\t0\t43.{i}\t10.0\t20\t1\n" for i in range(3)),
            "at least 3 vertices after the home row, got 2",
        ),
        ("x.shp", "", "unknown polygon file type '.shp'"),
    ],
)
def test_reader_errors_are_one_line_naming_the_file(tmp_path, name, text, needle):
    p = tmp_path / name
    if text is not None:
        p.write_text(text)
    with pytest.raises(ScenarioError) as ei:
        read_polygon_file(p)
    msg = str(ei.value)
    assert "\n" not in msg
    assert msg.startswith(f"{p}: ")
    assert needle in msg
