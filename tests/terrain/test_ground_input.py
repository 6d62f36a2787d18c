"""Ground and obstacle files that do not say what they are (SPEC §16; issue 24 items 2, 4, 12):
a wrong CRS, a vertical unit in feet, a file of somewhere else — each refused in one line, exit 2,
through the command line, with no warning printed on the way."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest
from terrain_helpers import DATA, write_scenario

from eaoa.cli.main import main
from eaoa.scenario.load import load_scenario

pytest.importorskip("rasterio")
pytest.importorskip("laspy")


def _refused(capsys, scenario: Path) -> str:
    """The one stderr line of `plan --json` on ``scenario`` (exit 2, no warning of any kind:
    warnings are errors here, so a numpy RuntimeWarning would end as an internal error)."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        # rasterio's own (its Affine * in from_origin), whatever the input
        warnings.filterwarnings("ignore", category=PendingDeprecationWarning, module="rasterio")
        with pytest.raises(SystemExit) as ei:
            main(["plan", str(scenario), "--json", "-m", "basic"])
    cap = capsys.readouterr()
    lines = cap.err.strip().splitlines()
    assert ei.value.code == 2, cap.err
    assert len(lines) == 1 and lines[0].startswith("eaoa: error: "), cap.err
    assert cap.out == ""
    return lines[0]


def _restamp(src: Path, dst: Path, crs: str, scale: float = 1.0) -> Path:
    """A copy of the GeoTIFF ``src`` with its CRS replaced by ``crs`` (the same numbers: a file
    stamped with the wrong CRS) and its values multiplied by ``scale``."""
    import rasterio

    with rasterio.open(src) as s:
        prof = s.profile
        data = s.read(1, masked=True)
    prof.update(crs=crs)
    with rasterio.open(dst, "w", **prof) as d:
        d.write(np.ma.filled(data * scale, prof.get("nodata") or 0).astype(prof["dtype"]), 1)
    return dst


# ------------------------------------------------------------------ item 4: a wrong CRS


@pytest.mark.parametrize("crs, says", [
    ("EPSG:4326", "are not coordinates of its CRS EPSG:4326: wrong CRS?"),
    ("EPSG:32631", "km south of the area in its CRS EPSG:32631: wrong CRS?"),
])
@pytest.mark.parametrize("as_dtm", [False, True])
def test_a_geotiff_stamped_with_the_wrong_crs_is_one_line(data_dir, capsys, crs, says, as_dtm):
    bad = _restamp(data_dir / "ahn-60m.tif", data_dir / "wrong.tif", crs)
    if as_dtm:
        scenario = write_scenario(data_dir.parent, [], terrain={"dtm": "data/wrong.tif"})
        key = "terrain.dtm"
    else:
        scenario = write_scenario(data_dir.parent, [{"source": "dsm", "file": "data/wrong.tif"}])
        key = "obstacles[0].file"
    line = _refused(capsys, scenario)
    assert f": {key}: wrong.tif" in line and says in line, line
    assert bad.exists()


def test_the_same_files_with_their_own_crs_pass_the_check(data_dir):
    """The oracle of the tests above: the same raster with its own CRS is read, as DSM and DTM."""
    sc = load_scenario(write_scenario(data_dir.parent, [
        {"source": "dsm", "file": "data/ahn-60m.tif"}], terrain={"dtm": "data/ahn-60m.tif"}))
    assert sc.obstacles and sc.terrain is not None


@pytest.mark.parametrize("crs, says", [
    ("EPSG:4326", "are not coordinates of EPSG:4326 (the crs: key): wrong CRS?"),
    ("EPSG:3857", "km south of the area in EPSG:3857 (the crs: key): wrong CRS?"),
])
def test_a_cloud_with_a_wrong_crs_key_is_one_line(data_dir, capsys, crs, says):
    scenario = write_scenario(data_dir.parent, [
        {"source": "lidar", "file": "data/pdal-sample-quarter.las", "crs": crs}])
    line = _refused(capsys, scenario)
    assert ": obstacles[0].file: pdal-sample-quarter.las" in line and says in line, line
    assert "inf" not in line


# ------------------------------------------------------------------ item 2: a DTM in feet

SLOPE_DTM = DATA / "autzen-slope-dtm.tif"  # the DTM of the built-in autzen-slope (UTM 10N, m)


def _slope_scenario(folder: Path, dtm: Path, alt: float = 130.0, **terrain) -> Path:
    """autzen-slope's field and home over ``dtm``, without its obstacles (origin.alt 130 m: the
    ground at home is about that in the metre DTM)."""
    return write_scenario(
        folder, [], origin={"lat": 44.05035034889137, "lon": -123.07106638409968, "alt": alt},
        area={"polygon": [[-70, -5], [40, -5], [40, 95], [-70, 95]]},
        uav={"altitude": 15, "clearance": 1.0, "max_altitude": 45},
        frame={"h_min": 2, "h_max": 35}, terrain={"dtm": str(dtm), **terrain})


def _ground(scenario: Path) -> np.ndarray:
    """The ground of the scenario's DTM above home's ground [m], on a 5 m lattice of the area."""
    sc = load_scenario(scenario)
    x, y = np.meshgrid(np.arange(-70, 41, 5.0), np.arange(-5, 96, 5.0))
    return sc.terrain.height(x, y)


@pytest.fixture(scope="module")
def metre_ground(tmp_path_factory) -> np.ndarray:
    return _ground(_slope_scenario(tmp_path_factory.mktemp("m"), SLOPE_DTM))


def test_the_metre_dtm_has_a_relief_of_metres(metre_ground):
    """The oracle: the embankment drops about 6 m (it would be ~20 m read in feet as metres)."""
    assert 5.0 < float(np.ptp(metre_ground)) < 9.0


@pytest.mark.parametrize("crs, per_unit", [("EPSG:26910+6360", 1200 / 3937),  # NAVD88 ftUS
                                           ("EPSG:26910+8228", 0.3048)])  # NAVD88 ft
def test_a_dtm_whose_crs_says_feet_is_read_in_feet(tmp_path, metre_ground, crs, per_unit):
    feet = _restamp(SLOPE_DTM, tmp_path / "ft.tif", crs, scale=1 / per_unit)
    got = _ground(_slope_scenario(tmp_path, feet))
    assert np.allclose(got, metre_ground, atol=0.01)


@pytest.mark.parametrize("units, per_unit", [("ft", 0.3048), ("us-ft", 1200 / 3937)])
def test_terrain_units_declares_the_dtm_in_feet(tmp_path, metre_ground, units, per_unit):
    feet = _restamp(SLOPE_DTM, tmp_path / "ft.tif", "EPSG:26910", scale=1 / per_unit)
    got = _ground(_slope_scenario(tmp_path, feet, units=units))
    assert np.allclose(got, metre_ground, atol=0.01)


def test_a_dtm_in_feet_that_does_not_say_so_is_refused(tmp_path, capsys):
    """The ground at home reads 3.28 times origin.alt; in feet it is origin.alt."""
    home = load_scenario(_slope_scenario(tmp_path, SLOPE_DTM)).terrain.datum  # [m]
    assert abs(home - 130.0) < 15.0  # origin.alt of _slope_scenario
    feet = _restamp(SLOPE_DTM, tmp_path / "ft.tif", "EPSG:26910", scale=1 / 0.3048)
    line = _refused(capsys, _slope_scenario(tmp_path, feet))
    read = home / 0.3048
    assert (f": terrain.dtm: ft.tif: the ground at home reads {read:.1f} m (the file names no "
            f"vertical unit: taken as metres) but origin.alt is 130 m, as if the heights were in "
            f"feet ({read:.1f} ft = {home:.1f} m): give units: ft") in line, line


def test_an_origin_alt_in_feet_over_a_metre_dtm_is_refused(tmp_path, capsys):
    home = load_scenario(_slope_scenario(tmp_path, SLOPE_DTM)).terrain.datum
    line = _refused(capsys, _slope_scenario(tmp_path, SLOPE_DTM, alt=round(home / 0.3048)))
    assert f"as if origin.alt were in feet ({round(home / 0.3048)} ft = " in line, line
    assert "origin.alt is in metres above mean sea level" in line, line


def test_a_declared_unit_is_trusted_and_a_datum_offset_only_warned(tmp_path):
    """units: m over the same numbers: the user's word (the origin.alt warning stays); and
    origin.alt 0 (not given) against a metre DTM: a datum, not a unit (no ratio explains it)."""
    sc = load_scenario(_slope_scenario(tmp_path, SLOPE_DTM, alt=round(130 / 0.3048), units="m"))
    assert any("origin.alt" in w for w in sc.warnings)
    sc = load_scenario(_slope_scenario(tmp_path, SLOPE_DTM, alt=0.0))
    assert any("origin.alt" in w for w in sc.warnings)


def test_a_dtm_in_an_unknown_unit_is_one_line(tmp_path, capsys):
    import rasterio

    odd = _restamp(SLOPE_DTM, tmp_path / "odd.tif", "EPSG:26910")
    with rasterio.open(odd, "r+") as d:
        d.units = ("furlong",)
    line = _refused(capsys, _slope_scenario(tmp_path, odd))
    assert "terrain.dtm: odd.tif: its heights are in 'furlong'" in line, line
    assert "give units: (m, ft, us-ft)" in line, line


def test_a_dsm_source_reads_units_too(data_dir):
    """The AHN DSM in feet with units: ft gives the same obstacles as the metre file."""
    feet = _restamp(data_dir / "ahn-60m.tif", data_dir / "ahn-ft.tif", "EPSG:28992",
                    scale=1 / 0.3048)
    assert feet.exists()
    tops = []
    for entry in ({"file": "data/ahn-60m.tif"}, {"file": "data/ahn-ft.tif", "units": "ft"}):
        sc = load_scenario(write_scenario(data_dir.parent, [
            {"source": "dsm", "min_height": 30, **entry}], terrain={"dtm": "data/ahn-60m.tif"}))
        tops.append(sorted(round(float(o.top), 2) for o in sc.obstacles))
    assert tops[0] == tops[1]


def test_a_cloud_declared_in_feet_is_scaled(data_dir):
    """units: ft on a cloud: every height of its surface and ground is 0.3048 of the same cloud
    read in metres (the gridding takes maxima and minima per cell: it commutes with the scale)."""
    from shapely.geometry import box

    from eaoa.terrain.lidar import load_lidar

    args = (data_dir / "pdal-sample-quarter.las", None, box(-20, -15, 20, 15))
    kw = dict(crs="local", offset=(674563.6, 1206777.5), resolution=1.0)
    m, ft = load_lidar(*args, **kw), load_lidar(*args, **kw, units="ft")
    assert np.ptp(m.dsm) > 5.0
    assert np.allclose(ft.dsm, 0.3048 * m.dsm) and np.allclose(ft.dtm, 0.3048 * m.dtm)


# ------------------------------------------------------------------ item 6: OSM roofs

#: (tags, expected top [m], rule) of the buildings of `_osm_file`, by OSM's Simple 3D Buildings
#: with 3 m storeys: walls = levels × 3 m, the roof above them by roof:height, roof:levels, a flat
#: roof:shape, else 2 m.
BUILDINGS = [
    ({"building:levels": "1", "roof:levels": "0", "roof:shape": "gabled"}, 5.0,
     "levels+roof allowance"),
    ({"building:levels": "1", "roof:levels": "0"}, 5.0, "levels+roof allowance"),
    ({"building:levels": "2", "roof:shape": "flat"}, 6.0, "levels, flat roof"),
    ({"building:levels": "2", "roof:height": "4", "roof:levels": "1"}, 10.0, "levels+roof:height"),
    ({"building:levels": "1", "roof:levels": "1", "roof:shape": "gabled"}, 6.0,
     "levels+roof:levels"),
    ({"height": "7.5", "building:levels": "1"}, 7.5, "height"),
    ({}, 10.0, "default"),
]
OSM_ORIGIN = {"lat": 47.1735, "lon": 9.4905, "alt": 452.0}


def _osm_file(path: Path) -> Path:
    """A .osm.pbf (pyosmium's writer) with the `BUILDINGS`, 6 m squares 10 m apart east of home."""
    osmium = pytest.importorskip("osmium")
    from eaoa.geo import LocalProjection

    proj = LocalProjection(OSM_ORIGIN["lat"], OSM_ORIGIN["lon"])
    w = osmium.SimpleWriter(str(path))
    nid = 1
    for k, (tags, _, _) in enumerate(BUILDINGS):
        x0, y0 = 12.0 + 10.0 * k, 10.0
        lon, lat = proj.to_lonlat(np.array([x0, x0 + 6, x0 + 6, x0]),
                                  np.array([y0, y0, y0 + 6, y0 + 6]))
        ids = []
        for a, b in zip(lon.tolist(), lat.tolist(), strict=True):
            w.add_node(osmium.osm.mutable.Node(id=nid, location=(a, b), tags={}))
            ids.append(nid)
            nid += 1
        w.add_way(osmium.osm.mutable.Way(id=100 + k, nodes=[*ids, ids[0]],
                                         tags={"building": "house", **tags}))
    w.close()
    return path


def _osm_scenario(folder: Path) -> Path:
    _osm_file(folder / "houses.osm.pbf")
    return write_scenario(folder, [{"source": "osm", "file": "houses.osm.pbf",
                                    "kinds": ["building"]}], origin=OSM_ORIGIN,
                          area={"polygon": [[5, 0], [90, 0], [90, 30], [5, 30]]})


def test_osm_roofs_follow_simple_3d_buildings(tmp_path):
    """A one-storey gabled house with roof:levels=0 keeps its 2 m roof (it was 3.0 m)."""
    sc = load_scenario(_osm_scenario(tmp_path))
    tops = {int(o.name.split()[-1]): o.top for o in sc.obstacles}
    assert len(tops) == len(BUILDINGS)
    for k, (_, top, _) in enumerate(BUILDINGS):
        assert tops[100 + k] == pytest.approx(top), BUILDINGS[k]


def test_plan_says_how_many_buildings_each_rule_gave(tmp_path, capsys):
    """One line per OSM file in the text output, the counts under building_heights in --json
    (counted here from the table above, by rule)."""
    from collections import Counter

    scenario = _osm_scenario(tmp_path)
    by_rule = Counter(r for _, _, r in BUILDINGS)
    with pytest.raises(SystemExit) as ei:
        main(["plan", str(scenario), "--json", "-m", "basic"])
    cap = capsys.readouterr()
    assert ei.value.code == 0, cap.err
    doc = json.loads(cap.out)
    assert doc["building_heights"] == [{
        "source": "obstacles[0]", "file": "houses.osm.pbf", "buildings": len(BUILDINGS),
        "rules": {r: by_rule.get(r, 0) for r in doc["building_heights"][0]["rules"]},
        "default_m": 10.0}]
    assert set(doc["building_heights"][0]["rules"]) >= set(by_rule)
    with pytest.raises(SystemExit) as ei:
        main(["plan", str(scenario), "-m", "basic"])
    cap = capsys.readouterr()
    lines = [ln for ln in cap.out.splitlines() if ln.startswith("building heights:")]
    assert lines == ["building heights: obstacles[0]: houses.osm.pbf: 7 buildings: 1 from height, "
                     "1 from building:levels + roof:height, 1 from building:levels + roof:levels, "
                     "1 from building:levels with roof:shape=flat, 2 from building:levels + 2 m "
                     "of roof, 1 the default 10 m"], cap.out
    assert "building" not in cap.err


def test_plan_json_lists_no_building_heights_without_osm(capsys):
    with pytest.raises(SystemExit):
        main(["plan", "paper-1", "--json", "-m", "basic"])
    assert json.loads(capsys.readouterr().out)["building_heights"] == []


# ------------------------------------------------------------------ item 12: messages


def _cli(*argv: str, cwd: Path) -> subprocess.CompletedProcess:
    """The real command line in a child process: what a user's terminal shows (log records
    included, which pytest would otherwise capture)."""
    import eaoa

    env = {**os.environ, "PYTHONPATH": str(Path(eaoa.__file__).resolve().parents[1]),
           "MPLBACKEND": "Agg"}
    return subprocess.run([sys.executable, "-c", "from eaoa.cli.main import main; main()", *argv],
                          cwd=cwd, env=env, capture_output=True, text=True, timeout=300)


@pytest.mark.parametrize("command", [["plan"], ["export", "--format", "plan", "--out", "m.plan"],
                                     ["plot", "--out", "m.plan"]])
def test_home_inside_a_dsm_obstacle_prints_only_the_error(data_dir, command):
    """The DSM's reader warns twice on this field (margin outside the file, gaps); the planner
    then refuses the home: the terminal shows the one error line, not the warnings first."""
    scenario = write_scenario(data_dir.parent, [{"source": "dsm", "file": "data/ahn-60m.tif"}])
    r = _cli(command[0], str(scenario), *command[1:], "-m", "basic", cwd=data_dir.parent)
    assert r.returncode == 2, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "no vertical take-off" in lines[0], r.stderr
    assert not (data_dir.parent / "m.plan").exists()


def test_reader_warnings_are_the_scenarios_and_printed_once(data_dir):
    """The same DSM with home moved off the roofs plans; the reader's warnings are printed once
    each (after the plan) and listed in plan --json's warnings."""
    scenario = write_scenario(data_dir.parent, [{"source": "dsm", "file": "data/ahn-60m.tif",
                                                 "min_height": 30}])
    r = _cli("plan", str(scenario), "-m", "basic", "--quiet", cwd=data_dir.parent)
    assert r.returncode == 0, r.stderr
    margin = "cells of the 30 m margin round the area lie outside the file"
    assert r.stderr.count(margin) == 1, r.stderr
    r = _cli("plan", str(scenario), "-m", "basic", "--json", cwd=data_dir.parent)
    assert r.returncode == 0 and r.stderr == "", r.stderr
    assert sum(margin in w for w in json.loads(r.stdout)["warnings"]) == 1


def test_an_osm_file_of_somewhere_else_says_where_it_lies(data_dir, capsys):
    """The Liechtenstein extract over the Dutch field: it covers a place 650 km south-east."""
    scenario = write_scenario(data_dir.parent, [
        {"source": "osm", "file": "data/liechtenstein-farm.osm.pbf"}])
    line = _refused(capsys, scenario)
    assert "obstacles[0].file: " in line and "nothing of building, tree, power within 30 m of " \
        "the area: the file covers somewhere else, " in line, line
    from eaoa.scenario.sanity import farthest_distance_m

    km = farthest_distance_m(4.2013, 52.0457, [9.5], [47.19]) / 1000  # the farm from the field
    said = int(line.split("somewhere else, ")[1].split(" km")[0])
    assert abs(said - km) < 15 and " km south-east of the area (lon 9." in line, line


def test_an_osm_file_of_the_place_without_the_kinds_says_only_that(tmp_path, capsys):
    _osm_file(tmp_path / "houses.osm.pbf")  # buildings only, beside home
    scenario = write_scenario(tmp_path, [{"source": "osm", "file": "houses.osm.pbf",
                                          "kinds": ["tree"]}], origin=OSM_ORIGIN)
    line = _refused(capsys, scenario)
    assert line.endswith("houses.osm.pbf: nothing of tree within 30 m of the area"), line


def test_the_sign_of_a_lidar_offset_is_documented_and_kept(data_dir):
    """crs: local: local = file − offset — the schema's description says so, and the cloud's
    highest return lands in the cell of (its file x, y) − offset."""
    import laspy
    from shapely.geometry import box

    from eaoa.scenario.schema import LidarSourceSpec
    from eaoa.terrain.lidar import load_lidar

    doc = LidarSourceSpec.model_json_schema()["properties"]["offset"]["description"]
    assert "file (x, y) minus offset" in doc, doc
    las = laspy.read(data_dir / "pdal-sample-quarter.las")
    k = int(np.argmax(las.z))
    top = (float(las.x[k]), float(las.y[k]))
    offset = (top[0] - 5.0, top[1] - 3.0)  # so the top lies at local (5, 3)
    sm = load_lidar(data_dir / "pdal-sample-quarter.las", None, box(-20, -15, 20, 15),
                    crs="local", offset=offset, resolution=1.0, classes=list(range(256)))
    i, j = np.unravel_index(int(np.argmax(sm.dsm)), sm.dsm.shape)
    xc, yc = sm.grid.centres()
    assert abs(xc[j] - 5.0) <= 0.5 and abs(yc[i] - 3.0) <= 0.5


# ------------------------------------------------------------------ item 5: EGM96 offline


def test_dji_altitude_amsl_exports_without_any_proj_grid(tmp_path):
    """eaoa export --format dji-wpml --altitude amsl with PROJ pointed at an empty folder and
    its network off: exit 0 (it was exit 2 naming --height-mode, a flag not given)."""
    empty = tmp_path / "no-proj-data"
    empty.mkdir()
    scenario = write_scenario(tmp_path, [])
    import eaoa

    env = {**os.environ, "PYTHONPATH": str(Path(eaoa.__file__).resolve().parents[1]),
           "PROJ_NETWORK": "OFF", "PROJ_DATA": str(empty), "PROJ_LIB": str(empty)}
    r = subprocess.run([sys.executable, "-c", "from eaoa.cli.main import main; main()", "export",
                        str(scenario), "--format", "dji-wpml", "--altitude", "amsl", "--out",
                        str(tmp_path / "m.kmz")], env=env, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    assert "height-mode" not in r.stderr and (tmp_path / "m.kmz").stat().st_size > 0

