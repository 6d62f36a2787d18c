"""DSM, LiDAR and OSM sources: what they read, the documented rules, and bad input."""

from __future__ import annotations

import numpy as np
import pytest
import rasterio
from rasterio.transform import from_origin
from terrain_helpers import write_scenario

from eaoa.errors import ScenarioError
from eaoa.scenario.load import load_scenario
from eaoa.scene.raster import RasterBlock
from eaoa.terrain.osm import DEFAULT_HEIGHT_M, building_height, parse_height


def _blocks(scenario):
    return [o for o in scenario.obstacles if isinstance(o, RasterBlock)]


# --------------------------------------------------------------------------- DSM


def test_dsm_cells_above_min_height_become_prisms(data_dir, terrain_log):
    path = write_scenario(data_dir.parent, [{"source": "dsm", "file": "data/ahn-60m.tif",
                                             "min_height": 2}])
    sc = load_scenario(path)
    blocks = _blocks(sc)
    assert blocks, "the suburb has houses and trees"
    owner = blocks[0].owner
    top = owner.grid.top[np.isfinite(owner.grid.top)]
    # heights above the ground at home (SPEC §16), NAP −0.4 … 16 m over a flat suburb
    assert np.all(top > 0.0) and top.max() < 20.0
    assert np.median(top) > 2.0
    assert owner.grid.res == pytest.approx(0.5, rel=1e-3)  # the file's own cell size
    # the margin reaches beyond the 60 m sample: reported, never silent
    assert any("lie outside the file; taken as bare ground" in r.getMessage()
               for r in terrain_log.records)


def test_dsm_min_height_filters_low_cells(data_dir):
    low = load_scenario(write_scenario(data_dir.parent, [
        {"source": "dsm", "file": "data/ahn-60m.tif", "min_height": 1}]))
    high = load_scenario(write_scenario(data_dir.parent, [
        {"source": "dsm", "file": "data/ahn-60m.tif", "min_height": 8}]))
    n_low = sum(b.cell_count for b in _blocks(low))
    n_high = sum(b.cell_count for b in _blocks(high))
    assert 0 < n_high < n_low


def test_dsm_combines_with_listed_obstacles(data_dir):
    sc = load_scenario(write_scenario(data_dir.parent, [
        {"source": "dsm", "file": "data/ahn-60m.tif"},
        {"type": "cylinder", "x": 0, "y": 0, "radius": 1, "top": 30},
    ]))
    kinds = {o.kind for o in sc.obstacles}
    assert kinds == {"dsm", "cylinder"}


def test_dsm_with_a_given_dtm(data_dir, tmp_path):
    """A DTM file replaces the derived ground: a flat DTM 5 m below NAP 0 makes every cell taller
    by the difference to the derived ground."""
    with rasterio.open(data_dir / "ahn-60m.tif") as src:
        prof = src.profile.copy()
        flat = np.full((src.height, src.width), -5.0, dtype=np.float32)
    with rasterio.open(data_dir / "dtm.tif", "w", **prof) as dst:
        dst.write(flat, 1)
    sc = load_scenario(write_scenario(data_dir.parent, [
        {"source": "dsm", "file": "data/ahn-60m.tif", "dtm": "data/dtm.tif", "min_height": 2}]))
    g = _blocks(sc)[0].owner.grid
    # every cell of the DSM is ≥ −0.5 m NAP, so ≥ 4.5 m above this ground: all obstacles
    x, y = np.meshgrid(np.linspace(-19, 19, 39), np.linspace(-14, 14, 29))
    assert np.isfinite(g.sample(x, y)).mean() > 0.95
    assert np.nanmin(g.top) > 4.0


def _geotiff(path, data, crs="EPSG:28992", nodata=np.nan, x0=73615.0, y0=451518.5, res=0.5):
    prof = dict(driver="GTiff", width=data.shape[1], height=data.shape[0], count=1,
                dtype="float32", transform=from_origin(x0, y0, res, res), nodata=nodata)
    if crs is not None:
        prof["crs"] = crs
    with rasterio.open(path, "w", **prof) as dst:
        dst.write(data.astype(np.float32), 1)


def test_dsm_without_crs_is_refused(data_dir):
    _geotiff(data_dir / "nocrs.tif", np.zeros((120, 120)), crs=None)
    with pytest.raises(ScenarioError, match=r"obstacles\[0\]\.file: .*has no coordinate reference "
                       r"system; give crs:"):
        load_scenario(write_scenario(data_dir.parent, [{"source": "dsm",
                                                        "file": "data/nocrs.tif"}]))


def test_dsm_without_crs_accepts_crs_key(data_dir):
    data = np.zeros((120, 120))
    data[50:60, 50:70] = 9.0  # one house
    _geotiff(data_dir / "nocrs.tif", data, crs=None)
    sc = load_scenario(write_scenario(data_dir.parent, [
        {"source": "dsm", "file": "data/nocrs.tif", "crs": "EPSG:28992"}]))
    assert sum(b.cell_count for b in _blocks(sc)) >= 200


def test_dsm_that_does_not_cover_the_area_is_refused(data_dir):
    _geotiff(data_dir / "small.tif", np.zeros((20, 20)))  # 10 m × 10 m in a corner
    with pytest.raises(ScenarioError, match=r"does not cover the area \(\d+\.\d % covered\)"):
        load_scenario(write_scenario(data_dir.parent, [{"source": "dsm",
                                                        "file": "data/small.tif"}]))


def test_dsm_of_nodata_only_is_refused(data_dir):
    _geotiff(data_dir / "empty.tif", np.full((120, 120), np.nan))
    with pytest.raises(ScenarioError, match="holds no data over the area"):
        load_scenario(write_scenario(data_dir.parent, [{"source": "dsm",
                                                        "file": "data/empty.tif"}]))


def test_dsm_nodata_value_is_masked_and_reported(data_dir, terrain_log):
    data = np.zeros((120, 120))
    data[55:65, 55:65] = -9999.0  # declared no-data, must not become a 10 km pit or tower
    _geotiff(data_dir / "nd.tif", data, nodata=-9999.0)
    sc = load_scenario(write_scenario(data_dir.parent, [{"source": "dsm",
                                                         "file": "data/nd.tif"}]))
    assert not _blocks(sc)
    assert any("have no data" in r.getMessage() for r in terrain_log.records)


def test_nodata_gaps_next_to_a_roof_are_warned_about_and_may_take_the_ground(data_dir,
                                                                           terrain_log):
    """A no-data hole beside a house: filled from the nearest cells it becomes roof (possibly a
    false obstacle), named in one warning; ``nodata: ground`` takes the ground there instead."""
    data = np.zeros((120, 120))
    data[50:60, 50:70] = 9.0  # one house
    data[50:60, 70:80] = np.nan  # no return just east of it
    _geotiff(data_dir / "hole.tif", data)
    near = load_scenario(write_scenario(data_dir.parent, [
        {"source": "dsm", "file": "data/hole.tif"}]))
    said = {r.getMessage() for r in terrain_log.records
            if "may be false obstacles" in r.getMessage()}
    assert len(said) == 1 and "hole.tif" in said.pop()
    terrain_log.clear()
    ground = load_scenario(write_scenario(data_dir.parent, [
        {"source": "dsm", "file": "data/hole.tif", "nodata": "ground"}]))
    assert not [r for r in terrain_log.records if "may be false obstacles" in r.getMessage()]
    n_near = sum(b.cell_count for b in _blocks(near))
    n_ground = sum(b.cell_count for b in _blocks(ground))
    assert n_ground >= 200 and n_near >= n_ground + 20


def test_not_a_raster_is_one_line(data_dir):
    (data_dir / "junk.tif").write_text("not a tiff")
    with pytest.raises(ScenarioError, match="not a raster rasterio can read"):
        load_scenario(write_scenario(data_dir.parent, [{"source": "dsm",
                                                        "file": "data/junk.tif"}]))


def test_unknown_source_names_the_valid_ones(data_dir):
    with pytest.raises(ScenarioError, match=r"obstacles\[0\]\.source: 'dem' is not a valid "
                       r"obstacle source.*; valid: dsm, lidar, osm"):
        load_scenario(write_scenario(data_dir.parent, [{"source": "dem", "file": "x.tif"}]))


def test_typo_in_a_source_key_is_refused(data_dir):
    with pytest.raises(ScenarioError, match=r"obstacles\[0\]\.min_heigth: unknown key"):
        load_scenario(write_scenario(data_dir.parent, [
            {"source": "dsm", "file": "data/ahn-60m.tif", "min_heigth": 2}]))


# --------------------------------------------------------------------------- LiDAR

# PDAL's sample has no CRS: its x, y are taken as local metres after an offset that puts the
# cloud's centre at the origin.
PDAL_OFFSET = [674563.6, 1206777.5]


def _lidar_scenario(folder, **entry):
    e = {"source": "lidar", "file": "data/pdal-sample-quarter.las", "crs": "local",
         "offset": PDAL_OFFSET, "resolution": 1.0}
    e.update(entry)
    return write_scenario(folder, [e], origin=None)


def _strip_origin(path):
    import yaml

    doc = yaml.safe_load(path.read_text())
    doc.pop("origin", None)
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def test_lidar_grids_the_highest_return_over_the_ground_class(data_dir):
    # home (the area's centre) on the open ground west of the building, whose returns tell the
    # ground there: heights are above that ground (SPEC §16)
    off = [PDAL_OFFSET[0] - 32.6, PDAL_OFFSET[1] + 2.8]
    path = _strip_origin(_lidar_scenario(data_dir.parent, classes=[6], offset=off))
    sc = load_scenario(path)
    blocks = _blocks(sc)
    assert blocks and {b.kind for b in blocks} == {"lidar"}
    import laspy

    las = laspy.read(data_dir / "pdal-sample-quarter.las")
    z = np.asarray(las.z)
    cls = np.asarray(las.classification)
    g = blocks[0].owner.grid
    # the roofs stand above the ground by at most the cloud's building-to-ground range
    assert np.nanmax(g.top) <= z[cls == 6].max() - z[cls == 2].min() + 1e-6
    assert np.nanmax(g.top) > 5.0


def test_lidar_without_crs_is_refused(data_dir):
    path = write_scenario(data_dir.parent, [{"source": "lidar",
                                             "file": "data/pdal-sample-quarter.las"}])
    with pytest.raises(ScenarioError, match="has no coordinate reference system; give crs:"):
        load_scenario(path)


def test_lidar_with_no_points_in_the_area_is_refused(data_dir):
    path = _strip_origin(_lidar_scenario(data_dir.parent, offset=[0.0, 0.0]))
    with pytest.raises(ScenarioError, match="no points in the area"):
        load_scenario(path)


def test_lidar_with_no_points_of_the_classes_is_refused(data_dir):
    path = _strip_origin(_lidar_scenario(data_dir.parent, classes=[17]))
    with pytest.raises(ScenarioError, match=r"no points of classes \[17\] in the area \(classes "
                       r"present: \["):
        load_scenario(path)


# --------------------------------------------------------------------------- OSM


def test_parse_height_reads_the_osm_forms():
    assert parse_height("12") == 12.0
    assert parse_height("12.5 m") == 12.5
    assert parse_height("7,5") == 7.5
    assert parse_height("40'") == pytest.approx(12.192)
    assert parse_height("40 ft") == pytest.approx(12.192)
    assert parse_height("3'6\"") == pytest.approx(1.0668)
    assert parse_height("tall") is None
    assert parse_height(None) is None


def test_building_height_rules_in_order():
    assert building_height({"height": "14", "building:levels": "2"}) == (14.0, "height")
    assert building_height({"building:levels": "2"}) == (2 * 3.0 + 2.0, "levels+roof allowance")
    assert building_height({"building:levels": "2", "roof:levels": "1"}) == (
        9.0, "levels+roof:levels")
    assert building_height({"building:levels": "3"}, storey=2.5) == (9.5, "levels+roof allowance")
    assert building_height({"building": "yes"}) == (DEFAULT_HEIGHT_M["building"], "default")


def _osm_scenario(folder, **entry):
    e = {"source": "osm", "file": "data/liechtenstein-farm.osm.pbf"}
    e.update(entry)
    return write_scenario(
        folder, [e], origin={"lat": 47.1735, "lon": 9.4905, "alt": 452.0},
        area={"polygon": [[10, 20], [150, 20], [150, 190], [10, 190]]},
    )


def test_osm_reads_buildings_trees_and_power(data_dir):
    sc = load_scenario(_osm_scenario(data_dir.parent))
    kinds = {}
    for o in sc.obstacles:
        kinds.setdefault(o.kind, []).append(o)
    assert set(kinds) == {"box", "tree", "cylinder"}
    towers = kinds["cylinder"]
    assert all(o.top == DEFAULT_HEIGHT_M["tower"] for o in towers)
    walls = [o for o in kinds["box"] if "power line" in o.name]
    assert len(walls) == 2 and all(o.top == DEFAULT_HEIGHT_M["tower"] for o in walls)
    houses = [o for o in kinds["box"] if "building" in o.name]
    assert houses and all(o.top == DEFAULT_HEIGHT_M["building"] for o in houses)


def test_osm_kinds_and_heights_are_honoured(data_dir):
    sc = load_scenario(_osm_scenario(data_dir.parent, kinds=["tree"], heights={"tree": 14}))
    assert {o.kind for o in sc.obstacles} == {"tree"}
    assert all(o.top == 14 for o in sc.obstacles)


def test_osm_with_nothing_in_the_area_is_refused(data_dir):
    path = write_scenario(
        data_dir.parent, [{"source": "osm", "file": "data/liechtenstein-farm.osm.pbf"}],
        origin={"lat": 47.25, "lon": 9.55, "alt": 452.0},
    )
    with pytest.raises(ScenarioError, match="nothing of building, tree, power within 30 m of "
                       "the area"):
        load_scenario(path)


def test_osm_needs_a_geographic_reference(data_dir):
    path = _strip_origin(_osm_scenario(data_dir.parent))
    with pytest.raises(ScenarioError, match="no geographic reference"):
        load_scenario(path)
