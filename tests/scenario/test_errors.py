"""Malformed scenarios: each raises one ScenarioError line "<file>: <key path>: <problem>"."""

from __future__ import annotations

import json

import pytest
from scenario_testdata import SQUARE

from eaoa.errors import ScenarioError, UserInputError
from eaoa.scenario import load_scenario

AREA = {"area": {"polygon": SQUARE}}


def _msg(path) -> str:
    with pytest.raises(ScenarioError) as ei:
        load_scenario(path)
    msg = str(ei.value)
    assert "\n" not in msg, msg
    assert isinstance(ei.value, UserInputError)
    return msg


# (id, document overriding AREA, key path named, words of the problem)
CASES = [
    ("unknown-key-suggests", {"uav": {"sped": 8}}, "uav.sped", "did you mean 'speed'?"),
    ("unknown-top-key", {"obstacle": []}, "obstacle", "did you mean 'obstacles'?"),
    ("unknown-key-no-match", {"camera": {"zzz": 1}}, "camera.zzz", "unknown key; valid keys:"),
    ("negative-speed", {"uav": {"speed": -3}}, "uav.speed", "greater than 0 (got -3)"),
    ("zero-width", {"uav": {"width": 0}}, "uav.width", "greater than 0"),
    ("speed-not-a-number", {"uav": {"speed": "fast"}}, "uav.speed", "valid number (got 'fast')"),
    ("speed-bool", {"uav": {"speed": True}}, "uav.speed", "valid number"),
    ("hmin-eq-hmax", {"frame": {"h_min": 15, "h_max": 15}}, "frame.h_max", "must be < h_max"),
    ("hmin-gt-hmax", {"frame": {"h_min": 16, "h_max": 15}}, "frame.h_max", "must be < h_max"),
    ("hmax-above-max-alt", {"frame": {"h_max": 40}}, "frame.h_max", "above uav.max_altitude"),
    ("alt-above-max", {"uav": {"altitude": 40}}, "uav.altitude", "above max_altitude"),
    (
        "alt-below-hmin",
        {"uav": {"altitude": 4}, "frame": {"h_min": 5}},
        "uav.altitude",
        "below frame.h_min",
    ),
    (
        "bad-model",
        {"energy": {"model": "zheng"}},
        "energy.model",
        "did you mean 'zeng'?); valid: linear, zeng, difranco",
    ),
    ("bad-energy-param", {"energy": {"lamda": 0.1}}, "energy.lamda", "did you mean 'lambda'?"),
    (
        "param-of-other-model",
        {"energy": {"model": "difranco", "lambda": 1}},
        "energy.lambda",
        "not a parameter of energy model 'difranco'",
    ),
    ("negative-param", {"energy": {"gamma": -1}}, "energy.gamma", ">= 0"),
    (
        "self-intersecting",
        {"area": {"polygon": [[0, 0], [10, 10], [10, 0], [0, 10]]}},
        "area.polygon",
        "invalid polygon: Self-intersection",
    ),
    (
        "two-points",
        {"area": {"polygon": [[0, 0], [10, 10]]}},
        "area.polygon",
        "at least 3 distinct vertices, got 2",
    ),
    (
        "repeated-vertex",
        {"area": {"polygon": [[0, 0], [10, 0], [10, 0], [0, 0]]}},
        "area.polygon",
        "at least 3 distinct vertices, got 2",
    ),
    ("zero-area", {"area": {"polygon": [[0, 0], [5, 5], [10, 10]]}}, "area.polygon", "zero area"),
    (
        "bad-hole",
        {"area": {"polygon": SQUARE, "holes": [[[-10, -10], [50, 0], [50, 50]]]}},
        "area.polygon",
        "invalid polygon",
    ),
    (
        "vertex-three-numbers",
        {"area": {"polygon": [[0, 0, 1], [1, 0], [1, 1]]}},
        "area.polygon[0]",
        "at most 2 items",
    ),
    ("area-is-list", {"area": SQUARE}, "area", "must be a mapping"),
    (
        "area-both-forms",
        {"area": {"polygon": SQUARE, "file": "a.kml"}},
        "area",
        "exactly one of 'polygon'",
    ),
    ("area-missing", {"area": None}, "area", "must be a mapping"),
    ("area-file-missing", {"area": {"file": "nope.kml"}}, "area.file", "nope.kml: no such file"),
    (
        "nfz-bad-polygon",
        {"no_fly_zones": [{"polygon": [[0, 0], [1, 1]]}]},
        "no_fly_zones[0].polygon",
        "at least 3",
    ),
    (
        "nfz-covers-area",
        {"no_fly_zones": [{"polygon": [[-1, -1], [101, -1], [101, 116], [-1, 116]]}]},
        "no_fly_zones",
        "cover the whole area",
    ),
    (
        "nfz-file-needs-geo",
        {"no_fly_zones": [{"file": "z.geojson"}]},
        "no_fly_zones[0].file",
        "no such file",
    ),
    ("fov-180", {"camera": {"footprint_fov": 180}}, "camera.footprint_fov", "less than 180"),
    ("aspect-negative", {"camera": {"aspect": -1}}, "camera.aspect", "greater than 0"),
    ("coverage-zero", {"grid": {"min_coverage": 0}}, "grid.min_coverage", "greater than 0"),
    ("coverage-above-1", {"grid": {"min_coverage": 1.5}}, "grid.min_coverage", "less than or"),
    ("sweep-word", {"grid": {"sweep_angle": "north"}}, "grid.sweep_angle", "'auto' or null"),
    ("one-cell-size", {"grid": {"cell_width": 5}}, "grid.cell_length", "give both"),
    ("bad-start", {"grid": {"start": "south"}}, "grid.start", "not one of sw, se, nw, ne"),
    ("lat-range", {"origin": {"lat": 95, "lon": 120}}, "origin.lat", "less than or equal to 90"),
    ("lon-range", {"origin": {"lat": 0, "lon": -181}}, "origin.lon", "greater than or equal"),
    ("origin-missing-lat", {"origin": {"lon": 0}}, "origin.lat", "required key is missing"),
    ("growth-float", {"frame": {"max_growth": 1.5}}, "frame.max_growth", "valid integer"),
    ("nan", {"uav": {"speed": float("nan")}}, "uav.speed", "finite"),
    (
        "obstacle-bad-type",
        {"obstacles": [{"type": "bush", "x": 1}]},
        "obstacles[0].type",
        "'bush' is not a valid obstacle type; valid: box, cylinder",
    ),
    (
        "obstacle-typo-type",
        {"obstacles": [{"type": "cylindre", "x": 1}]},
        "obstacles[0].type",
        "did you mean 'cylinder'?",
    ),
    ("obstacle-no-type", {"obstacles": [{"x": 1}]}, "obstacles[0].type", "missing 'type'"),
    (
        "obstacle-missing-field",
        {"obstacles": [{"type": "cylinder", "x": 1, "y": 2, "top": 5}]},
        "obstacles[0].radius",
        "required key is missing",
    ),
    (
        "obstacle-unknown-field",
        {"obstacles": [{"type": "cylinder", "x": 1, "y": 2, "top": 5, "raduis": 1}]},
        "obstacles[0].raduis",
        "did you mean 'radius'?",
    ),
    (
        "tree-crown-above-top",
        {
            "obstacles": [
                {
                    "type": "tree",
                    "x": 1,
                    "y": 2,
                    "top": 5,
                    "trunk_radius": 0.2,
                    "crown_radius": 1,
                    "crown_base": 6,
                }
            ]
        },
        "obstacles[0].crown_base",
        "must be < top",
    ),
    (
        "plate-bottom-above-top",
        {
            "obstacles": [
                {
                    "type": "plate",
                    "x": 1,
                    "y": 2,
                    "width": 2,
                    "thickness": 0.1,
                    "bottom": 5,
                    "top": 4,
                }
            ]
        },
        "obstacles[0].top",
        "must be > bottom",
    ),
    (
        "plate-post-outside",
        {
            "obstacles": [
                {
                    "type": "plate",
                    "x": 1,
                    "y": 2,
                    "width": 2,
                    "thickness": 0.1,
                    "bottom": 2,
                    "top": 4,
                    "posts": [0, 3],
                }
            ]
        },
        "obstacles[0].posts[1]",
        "beyond the board's half width",
    ),
    (
        "box-top-below-base",
        {
            "obstacles": [
                {"type": "box", "footprint": [[0, 0], [1, 0], [1, 1]], "base": 3, "top": 2}
            ]
        },
        "obstacles[0].top",
        "must be > base",
    ),
    (
        "box-both-forms",
        {"obstacles": [{"type": "box", "x": 1, "footprint": [[0, 0], [1, 0], [1, 1]], "top": 5}]},
        "obstacles[0].x",
        "not both",
    ),
    (
        "box-half-centre-form",
        {"obstacles": [{"type": "box", "x": 1, "y": 1, "top": 5}]},
        "obstacles[0]",
        "missing length, width: give 'footprint' or all of",
    ),
    (
        "palm-too-low",
        {"obstacles": [{"type": "palm", "x": 1, "y": 2, "top": 2}]},
        "obstacles[0].crown_base",
        "give crown_base",
    ),
    (
        "second-obstacle",
        {
            "obstacles": [
                {"type": "cylinder", "x": 1, "y": 2, "radius": 1, "top": 5},
                {"type": "cylinder", "x": 1, "y": 2, "radius": -1, "top": 5},
            ]
        },
        "obstacles[1].radius",
        "greater than 0",
    ),
    (
        "mesh-file-missing",
        {"obstacles": [{"type": "mesh", "file": "rock.stl"}]},
        "obstacles[0].file",
        "rock.stl: no such file",
    ),
    (
        "obstacles-file-typo",
        {"obstacles": {"fil": "o.geojson"}},
        "obstacles.fil",
        "did you mean 'file'?",
    ),
    ("obstacles-wrong-type", {"obstacles": 5}, "obstacles", "valid list"),
    ("name-not-text", {"name": 5}, "name", "valid string"),
    ("extra-not-mapping", {"extra": 5}, "extra", "must be a mapping"),
]


@pytest.mark.parametrize(
    ("override", "key", "words"), [c[1:] for c in CASES], ids=[c[0] for c in CASES]
)
def test_malformed_scenario_names_the_key(write, override, key, words):
    path = write({**AREA, **override})
    msg = _msg(path)
    assert msg.startswith(f"{path}: {key}: "), msg
    assert words in msg, msg


def test_yaml_syntax_error_gives_the_line(write):
    msg = _msg(write("name: x\narea: {polygon: [[0, 0], [1, 0]\nuav: {speed: 8}\n"))
    assert "YAML syntax error at line" in msg


def test_duplicate_key_is_refused_with_its_line(write):
    msg = _msg(write("area: {polygon: [[0, 0], [1, 0], [1, 1]]}\nuav: {}\nuav: {speed: 2}\n"))
    assert "line 3" in msg and "duplicate key 'uav'" in msg


def test_json_syntax_error_gives_the_line(write):
    msg = _msg(write('{"area":\n {"polygon": [[0, 0]]\n', "s.json"))
    assert "JSON syntax error at line" in msg


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("", "empty file"),
        ("# only a comment\n", "empty file"),
        ("- 1\n- 2\n", "mapping"),
        ("just text", "mapping"),
        ("\xff\xfe", None),
    ],
)
def test_empty_or_not_a_mapping(write, tmp_path, text, words):
    if words is None:  # not UTF-8
        p = tmp_path / "bin.yaml"
        p.write_bytes(b"\xff\xfe\x00\x81")
        assert "not a text file" in _msg(p)
        return
    p = write(text)
    assert words in _msg(p)


def test_missing_file_and_unknown_builtin(tmp_path):
    missing = tmp_path / "nope.yaml"
    assert _msg(missing) == f"{missing}: no such file"
    msg = _msg("dmo")
    assert "did you mean 'demo'?" in msg and "built-ins: " in msg
    assert "is a directory" in _msg(tmp_path)


def test_geojson_obstacles_need_a_geographic_reference(write, tmp_path):
    (tmp_path / "o.geojson").write_text(
        json.dumps(
            {
                "type": "Feature",
                "properties": {"type": "cylinder", "radius": 1, "top": 3},
                "geometry": {"type": "Point", "coordinates": [10, 43]},
            }
        )
    )
    msg = _msg(write({**AREA, "obstacles": {"file": "o.geojson"}}))
    assert ": obstacles.file: " in msg and "give origin" in msg


@pytest.mark.parametrize(
    ("props", "geometry", "words"),
    [
        (
            {"type": "cylinder", "radius": -1, "top": 3},
            "Point",
            "features[0].radius: Input should be greater than 0",
        ),
        ({"radius": 1, "top": 3}, "Point", "features[0].properties.type: required"),
        ({"type": "tree"}, "Point", "features[0].top: required"),
        ({"type": "plate", "top": 3}, "Point", "required keys are missing: width, bottom"),
        (
            {"type": "cylinder", "radius": 1, "top": 3, "colour": "red"},
            "Point",
            "features[0].colour: unknown key",
        ),
        ({"type": "cylinder", "radius": 1, "top": 3, "height": 3}, "Point", "not both"),
        ({"type": "tree", "top": 3}, "Polygon", "a Polygon feature is a 'box' footprint"),
        ({"type": "cylinder", "radius": 1, "top": 3}, "LineString", "not an obstacle"),
    ],
)
def test_geojson_obstacle_errors(write, tmp_path, props, geometry, words):
    coords = {
        "Point": [10.4613, 43.716],
        "Polygon": [[[10.4613, 43.716], [10.4614, 43.716], [10.4614, 43.7161], [10.4613, 43.716]]],
        "LineString": [[10.4613, 43.716], [10.4614, 43.716]],
    }[geometry]
    (tmp_path / "o.geojson").write_text(
        json.dumps(
            {
                "type": "FeatureCollection",
                "features": [
                    {
                        "type": "Feature",
                        "properties": props,
                        "geometry": {"type": geometry, "coordinates": coords},
                    }
                ],
            }
        )
    )
    msg = _msg(
        write(
            {**AREA, "origin": {"lat": 43.716, "lon": 10.4613}, "obstacles": {"file": "o.geojson"}}
        )
    )
    assert ": obstacles.file: " in msg and str(tmp_path / "o.geojson") in msg
    assert words in msg, msg


def test_area_file_with_two_polygons_is_refused(write, tmp_path):
    ring = [[10, 43], [10.001, 43], [10.001, 43.001], [10, 43]]
    (tmp_path / "two.geojson").write_text(
        json.dumps({"type": "MultiPolygon", "coordinates": [[ring], [ring]]})
    )
    msg = _msg(write({"area": {"file": "two.geojson"}}))
    assert ": area.file: " in msg and "holds 2 polygons" in msg


def test_invalid_wpl_polygon_is_explained(write, tmp_path):
    rows = ["QGC WPL 110", "0\t1\t0\t16\t0\t0\t0\t0\t43.0\t10.0\t5\t1"]
    for i, (lat, lon) in enumerate([(43, 10), (43.001, 10.001), (43, 10.001), (43.001, 10)]):
        rows.append(f"{i + 1}\t0\t3\t16\t0\t0\t0\t0\t{lat}\t{lon}\t20\t1")
    (tmp_path / "bow.waypoints").write_text("\n".join(rows) + "\n")
    msg = _msg(write({"area": {"file": "bow.waypoints"}}))
    assert ": area.file: invalid polygon: Self-intersection" in msg


def test_self_intersecting_box_footprint(write):
    box = {"type": "box", "footprint": [[0, 0], [10, 10], [10, 0], [0, 10]], "top": 5}
    msg = _msg(write({**AREA, "obstacles": [box]}))
    assert ": obstacles[0].footprint: invalid polygon: Self-intersection" in msg
