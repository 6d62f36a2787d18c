"""Ground and obstacle files that do not say what they are (SPEC §16; issue 24 items 2, 4, 12):
a wrong CRS, a vertical unit in feet, a file of somewhere else — each refused in one line, exit 2,
through the command line, with no warning printed on the way."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
from terrain_helpers import write_scenario

from eaoa.cli.main import main
from eaoa.scenario.load import load_scenario

pytest.importorskip("rasterio")
pytest.importorskip("laspy")


def _refused(capsys, scenario: Path) -> str:
    """The one stderr line of `plan --json` on ``scenario`` (exit 2, no warning of any kind:
    warnings are errors here, so a numpy RuntimeWarning would end as an internal error)."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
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
