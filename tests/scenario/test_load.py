"""load_scenario: every accepted form, frames and projections, defaults, obstacles."""

from __future__ import annotations

import json
import logging
import math
import shutil

import numpy as np
import pytest
import yaml
from scenario_testdata import AREA_WPL, DATA_DIR, OBST_WPL, SQUARE

from eaoa import energy
from eaoa.errors import ScenarioError
from eaoa.geo import LocalProjection
from eaoa.scenario import load_scenario, parse_scenario
from eaoa.scenario import types as T
from eaoa.scenario.builtin import BUILTIN_DIR, builtin_descriptions, builtin_names
from eaoa.scenario.readers import read_wpl_polygon
from eaoa.scene.solids import Box, Cylinder, Mesh, Palm, Plate, Tree

PISA = {"lat": 43.7160, "lon": 10.4613, "alt": 7.2}


def _ring_xy(poly):
    return [tuple(p) for p in poly.exterior.coords[:-1]]


def test_inline_minimal_gets_the_defaults_of_types(write):
    s = load_scenario(write({"area": {"polygon": SQUARE}}, "field.yaml"))
    assert s.name == "field"  # the file's stem when no name is given
    assert s.uav == T.UAV() and s.camera == T.Camera() and s.grid == T.GridSpec()
    # the frame spans the ground to the ceiling (SPEC §14), its other keys the types' defaults
    assert s.frame == T.FrameSpec(h_max=s.uav.max_altitude) and s.energy == T.EnergySpec()
    assert s.area.area == pytest.approx(100 * 115)
    assert s.projection_origin is None and s.home is None and s.obstacles == ()


def test_the_spec_example_as_yaml_and_as_json(write):
    doc = {
        "name": "orchard-demo",
        "area": {"polygon": SQUARE},
        "no_fly_zones": [{"polygon": [[80, 0], [100, 0], [100, 20], [80, 20]]}],
        "origin": PISA,
        "uav": {
            "altitude": 10.5,
            "speed": 8,
            "rotation_rate": 30,
            "width": 0.69,
            "height": 0.375,
            "clearance": 0.5,
            "max_altitude": 30,
        },
        "camera": {"footprint_fov": 62, "aspect": 1.45, "front_fov": 62},
        "grid": {
            "cell_width": 16.667,
            "cell_length": 11.5,
            "sweep_angle": None,
            "min_coverage": 0.1,
        },
        "frame": {"h_min": 0, "h_max": 15, "width": None, "max_growth": 3},
        "energy": {"model": "linear", "lambda": 0.1164, "gamma": 0.0173},
        "obstacles": [
            {
                "type": "palm",
                "x": 25,
                "y": 34.5,
                "top": 15,
                "trunk_radius": 0.3,
                "crown_radius": 3,
                "crown_base": 12,
            },
            {
                "type": "box",
                "footprint": [[60, 80], [75, 80], [75, 95], [60, 95]],
                "base": 0,
                "top": 20,
            },
            {
                "type": "plate",
                "x": 41.7,
                "y": 57.5,
                "width": 6,
                "thickness": 0.2,
                "yaw": 0,
                "bottom": 9,
                "top": 13,
            },
        ],
    }
    a = load_scenario(write(doc, "a.yaml"))
    b = load_scenario(write(doc, "b.json"))
    for s in (a, b):
        assert s.name == "orchard-demo"
        assert s.grid.cell_width == 16.667 and s.grid.cell_length == 11.5
        assert s.energy == T.EnergySpec("linear", {"lambda": 0.1164, "gamma": 0.0173})
        assert [o.kind for o in s.obstacles] == ["palm", "box", "plate"]
        assert s.obstacles[0] == Palm(25, 34.5, 15, 0.3, 3, 12)
        assert s.obstacles[1] == Box(((60, 80), (75, 80), (75, 95), (60, 95)), 0, 20)
        assert s.obstacles[2] == Plate(41.7, 57.5, 6, 0.2, 0, 9, 13)
        assert len(s.no_fly_zones) == 1 and s.no_fly_zones[0].area == pytest.approx(400)
        # local metres with an origin: the origin is (0, 0), the home and the projection centre
        assert s.home == s.projection_origin == T.Origin(43.7160, 10.4613, 7.2)
        assert s.home_xy == (0.0, 0.0)


def test_polygons_are_oriented_counter_clockwise_and_holes_kept(write):
    cw = SQUARE[::-1]
    hole = [[40, 40], [60, 40], [60, 60], [40, 60]]
    s = load_scenario(write({"area": {"polygon": cw, "holes": [hole]}}))
    assert s.area.exterior.is_ccw
    assert len(s.area.interiors) == 1
    assert s.area.area == pytest.approx(100 * 115 - 400)


def test_box_centre_form_is_rotated_by_yaw(write):
    box = {"type": "box", "x": 10, "y": 20, "length": 8, "width": 2, "yaw": 90, "top": 5}
    s = load_scenario(write({"area": {"polygon": SQUARE}, "obstacles": [box]}))
    (b,) = s.obstacles
    xs = sorted(p[0] for p in b.footprint_xy)
    ys = sorted(p[1] for p in b.footprint_xy)
    # length along yaw = north: 8 m in y, 2 m in x, centred at (10, 20)
    assert xs[0] == pytest.approx(9) and xs[-1] == pytest.approx(11)
    assert ys[0] == pytest.approx(16) and ys[-1] == pytest.approx(24)
    assert (b.base, b.top) == (0.0, 5.0)


def test_palm_defaults_and_other_solids(write, tmp_path):
    (tmp_path / "rock.stl").write_text(
        "solid rock\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
        "vertex 0 1 1\nendloop\nendfacet\nendsolid rock\n"
    )
    obstacles = [
        {"type": "palm", "x": 1, "y": 2, "top": 15},
        {
            "type": "tree",
            "x": 3,
            "y": 4,
            "top": 11.6,
            "trunk_radius": 0.3,
            "crown_radius": 2,
            "crown_base": 4,
            "name": "oak",
        },
        {"type": "cylinder", "x": 5, "y": 6, "radius": 0.2, "top": 9},
        {
            "type": "plate",
            "x": 7,
            "y": 8,
            "width": 6,
            "thickness": 0.2,
            "bottom": 9,
            "top": 13,
            "posts": [-2.5, 2.5],
        },
        {"type": "mesh", "file": "rock.stl", "x": 50, "y": 50},
    ]
    s = load_scenario(write({"area": {"polygon": SQUARE}, "obstacles": obstacles}))
    palm, tree, cyl, plate, mesh = s.obstacles
    assert palm == Palm(1, 2, 15, 0.25, 3.0, 12.5)
    assert tree == Tree(3, 4, 11.6, 0.3, 2, 4, name="oak")
    assert cyl == Cylinder(5, 6, 0.2, 0, 9)
    assert plate.posts == (-2.5, 2.5) and plate.post_radius == 0.05
    assert isinstance(mesh, Mesh) and mesh.file == str(tmp_path / "rock.stl")


def test_wpl_area_projection_home_and_size(write):
    s = load_scenario(write({"area": {"file": str(AREA_WPL)}}))
    ll = read_wpl_polygon(AREA_WPL).polygons[0]
    assert len(_ring_xy(s.area)) == 11
    # centred on the lon/lat centroid of the area polygon
    from shapely.geometry import Polygon

    c = Polygon(ll.exterior).centroid
    assert (s.projection_origin.lon, s.projection_origin.lat) == pytest.approx((c.x, c.y))
    # home is the file's line 0, projected
    assert s.home == T.Origin(lat=43.716004, lon=10.461304, alt=7.158435)
    proj = LocalProjection(c.y, c.x)
    hx, hy = proj.to_local(10.461304, 43.716004)
    assert s.home_xy == pytest.approx((float(hx), float(hy)), abs=1e-9)
    # SPEC §11: the file's bounding box is about 212 m x 172 m
    x0, y0, x1, y1 = s.area.bounds
    assert x1 - x0 == pytest.approx(212, abs=1.0)
    assert y1 - y0 == pytest.approx(172, abs=1.0)


def test_geographic_area_with_origin_uses_the_origin_as_home(write):
    s = load_scenario(write({"area": {"file": str(AREA_WPL)}, "origin": PISA}))
    assert s.home == T.Origin(**PISA)
    assert s.projection_origin != s.home  # still centred on the area's centroid
    proj = LocalProjection(s.projection_origin.lat, s.projection_origin.lon)
    lon, lat = proj.to_lonlat(*s.home_xy)
    assert (float(lon), float(lat)) == pytest.approx((PISA["lon"], PISA["lat"]), abs=1e-9)


def test_paper2_form_relative_to_the_scenario_folder(tmp_path):
    (tmp_path / "data").mkdir()
    for f in (AREA_WPL, OBST_WPL):
        shutil.copy(f, tmp_path / "data" / f.name)
    p = tmp_path / "p2.yaml"
    p.write_text(
        yaml.safe_dump(
            {
                "name": "paper-2",
                "area": {"file": "data/real_flight_area.waypoints"},
                "no_fly_zones": [{"file": "data/real_flight_obstacles.waypoints"}],
            }
        )
    )
    s = load_scenario(p)
    assert len(_ring_xy(s.area)) == 11 and len(s.no_fly_zones) == 1
    assert s.area.contains(s.no_fly_zones[0])
    # the very form paper-2.yaml will use, resolved against the built-in folder
    s2 = parse_scenario(
        {"area": {"file": "data/real_flight_area.waypoints"}}, BUILTIN_DIR / "paper-2.yaml"
    )
    assert s2.area.equals_exact(s.area, 1e-9)
    assert DATA_DIR.joinpath("real_flight_area.waypoints").is_file()


def _fc(features):
    return json.dumps({"type": "FeatureCollection", "features": features})


def _feat(geometry, **props):
    return {"type": "Feature", "geometry": geometry, "properties": props}


def test_geojson_area_kml_nfz_and_geojson_obstacles(write, tmp_path):
    lon0, lat0 = 10.4613, 43.7160
    d = 0.001  # about 111 m north, 80 m east
    outer = [[lon0, lat0], [lon0 + d, lat0], [lon0 + d, lat0 + d], [lon0, lat0 + d], [lon0, lat0]]
    (tmp_path / "area.geojson").write_text(json.dumps({"type": "Polygon", "coordinates": [outer]}))
    q = 0.0002
    kml_ring = " ".join(
        f"{lon0 + a},{lat0 + b}"
        for a, b in ((q, q), (2 * q, q), (2 * q, 2 * q), (q, 2 * q), (q, q))
    )
    (tmp_path / "nfz.kml").write_text(
        '<kml xmlns="http://www.opengis.net/kml/2.2"><Placemark><Polygon><outerBoundaryIs>'
        f"<LinearRing><coordinates>{kml_ring}</coordinates></LinearRing></outerBoundaryIs>"
        "</Polygon></Placemark></kml>"
    )
    tree_ll = (lon0 + 0.0003, lat0 + 0.0006)
    foot = [
        [lon0 + 0.0007, lat0 + 0.0007],
        [lon0 + 0.0008, lat0 + 0.0007],
        [lon0 + 0.0008, lat0 + 0.0008],
        [lon0 + 0.0007, lat0 + 0.0007],
    ]
    (tmp_path / "obs.geojson").write_text(
        _fc(
            [
                _feat(
                    {"type": "Point", "coordinates": list(tree_ll)},
                    type="tree",
                    height=4,
                    trunk_radius=0.2,
                    crown_radius=1.5,
                    crown_base=1.5,
                    **{"marker-color": "#0f0"},
                ),
                _feat({"type": "Polygon", "coordinates": [foot]}, top=6, name="shed"),
                _feat(
                    {"type": "Point", "coordinates": [lon0 + 0.0002, lat0 + 0.0009]},
                    type="palm",
                    top=9,
                ),
            ]
        )
    )
    s = load_scenario(
        write(
            {
                "area": {"file": "area.geojson"},
                "no_fly_zones": [{"file": "nfz.kml"}],
                "obstacles": {"file": "obs.geojson"},
            }
        )
    )
    proj = LocalProjection(s.projection_origin.lat, s.projection_origin.lon)
    tree, shed, palm = s.obstacles
    tx, ty = proj.to_local(*tree_ll)
    assert isinstance(tree, Tree)
    assert (tree.x, tree.y) == pytest.approx((float(tx), float(ty)), abs=1e-9)
    assert tree.top == 4 and tree.crown_base == 1.5
    assert isinstance(shed, Box) and shed.name == "shed" and shed.top == 6
    fx, fy = proj.to_local([p[0] for p in foot[:-1]], [p[1] for p in foot[:-1]])
    assert np.allclose(shed.footprint_xy, np.column_stack([fx, fy]), rtol=0, atol=1e-9)
    assert isinstance(palm, Palm) and palm.crown_base == 6.5
    assert s.home is None  # a GeoJSON area has no home and no origin was given
    assert s.area.area == pytest.approx(111.1 * 80.5, rel=0.01)
    assert s.area.contains(s.no_fly_zones[0])


def test_geojson_obstacles_in_a_local_scenario_use_the_origin(write, tmp_path):
    (tmp_path / "obs.geojson").write_text(
        _fc(
            [
                _feat(
                    {"type": "Point", "coordinates": [PISA["lon"], PISA["lat"]]},
                    type="cylinder",
                    radius=0.3,
                    top=8,
                )
            ]
        )
    )
    s = load_scenario(
        write(
            {
                "area": {"polygon": [[-50, -50], [50, -50], [50, 50], [-50, 50]]},
                "origin": PISA,
                "obstacles": {"file": "obs.geojson"},
            }
        )
    )
    (c,) = s.obstacles
    assert (c.x, c.y) == pytest.approx((0, 0), abs=1e-6)


def test_inline_lonlat_area(write):
    ll = [[10.0, 43.0], [10.001, 43.0], [10.001, 43.001], [10.0, 43.001]]
    s = load_scenario(write({"area": {"polygon": ll, "lonlat": True}}))
    assert s.projection_origin.lat == pytest.approx(43.0005)
    assert s.area.area == pytest.approx(111.1 * 81.3, rel=0.01)


def test_single_nfz_mapping_energy_models_sweep_auto_and_extra(write):
    s = load_scenario(
        write(
            {
                "area": {"polygon": SQUARE},
                "no_fly_zones": {"polygon": [[10, 10], [20, 10], [20, 20]]},
                "energy": {"model": "zeng", "W": 25, "params": {"rho": 1.2}},
                "grid": {"sweep_angle": "auto"},
                "extra": {"note": "kept"},
                "x-author": "me",
            }
        )
    )
    assert len(s.no_fly_zones) == 1
    assert s.energy == T.EnergySpec("zeng", {"rho": 1.2, "W": 25.0})
    assert s.grid.sweep_angle == "auto"
    assert s.extra == {"note": "kept", "x-author": "me"}
    assert (
        load_scenario(
            write({"area": {"polygon": SQUARE}, "grid": {"sweep_angle": 30}})
        ).grid.sweep_angle
        == 30.0
    )
    assert load_scenario(
        write({"area": {"polygon": SQUARE}, "energy": {"model": "difranco"}})
    ).energy == T.EnergySpec("difranco", {})


def test_outside_nfz_and_obstacle_only_warn(write, caplog):
    with caplog.at_level(logging.WARNING, logger="eaoa.scenario.load"):
        s = load_scenario(
            write(
                {
                    "area": {"polygon": SQUARE},
                    "no_fly_zones": [{"polygon": [[200, 0], [210, 0], [210, 10]]}],
                    "obstacles": [{"type": "cylinder", "x": 500, "y": 500, "radius": 1, "top": 3}],
                }
            )
        )
    assert len(s.no_fly_zones) == 1 and len(s.obstacles) == 1
    assert len(s.warnings) == 2
    assert s.warnings[0].startswith("no_fly_zones[0] lies wholly outside the area")
    assert s.warnings[1].startswith("obstacles[0] (cylinder) lies wholly outside the area")
    for w in s.warnings:  # logged as well, for library users
        assert w in caplog.text


def test_demo_builtin_loads_and_is_listed():
    assert "demo" in builtin_names()
    assert builtin_descriptions()["demo"].startswith("Demo field near Pisa")
    s = load_scenario("demo")
    assert s.name == "demo"
    assert s.home == s.projection_origin == T.Origin(43.7160, 10.4613, 7.2)
    assert {o.kind for o in s.obstacles} == {"tree", "cylinder", "box", "plate"}
    assert (s.grid.cell_width, s.grid.cell_length) == (15.0, 12.0)
    # every obstacle stands on a sweep line: y at a column centre 7.5 + 15 k
    for o in s.obstacles:
        y = o.y if hasattr(o, "y") else sum(p[1] for p in o.footprint_xy) / 4
        assert math.isclose((y - 7.5) / 15, round((y - 7.5) / 15), abs_tol=1e-9)
        assert s.area.contains(_point(o))


def _point(o):
    from shapely.geometry import Point

    if hasattr(o, "x"):
        return Point(o.x, o.y)
    return Point(sum(p[0] for p in o.footprint_xy) / 4, sum(p[1] for p in o.footprint_xy) / 4)


def test_every_energy_parameter_of_every_model_is_taken_and_no_other(write):
    """The schema reads the parameters from the energy registry: each model's every default is
    accepted under ``energy.params`` and reaches the model; a name it does not have is refused."""
    for name, cls in energy.MODELS.items():
        params = dict(cls.DEFAULTS)
        sc = load_scenario(write({"area": {"polygon": SQUARE},
                                  "energy": {"model": name, "params": params}}))
        assert sc.energy == T.EnergySpec(name, params)
        assert sc.energy_model == cls.from_params(params)
        with pytest.raises(ScenarioError, match="nope"):
            load_scenario(write({"area": {"polygon": SQUARE},
                                 "energy": {"model": name, "params": {"nope": 1.0}}}))


def test_every_obstacle_kind_has_a_builder_and_a_tag():
    from eaoa.scenario import schema as S
    from eaoa.scenario.load import OBSTACLE_BUILDERS

    assert set(OBSTACLE_BUILDERS) == set(S.OBSTACLE_KINDS.values())
    for tag, cls in S.OBSTACLE_KINDS.items():
        field = "source" if tag.startswith("source=") else "type"
        assert field in cls.model_fields, (tag, cls)
