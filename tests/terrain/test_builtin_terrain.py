"""The built-in real-data scenarios: they plan, avoid (checked independently against the raster
cells and the OSM solids) and export; bad input through the CLI is one line, exit code 2."""

from __future__ import annotations

import itertools
import json

import numpy as np
import pytest
from terrain_helpers import write_scenario

from eaoa.cli.main import main
from eaoa.pipeline import compare
from eaoa.scenario.load import load_scenario
from eaoa.scene.raster import RasterBlock

REAL = ["ahn-suburb", "liechtenstein-farm", "autzen-stadium"]
STEP = 0.05  #: sampling step along the path [m]


def _cells(grid) -> tuple[np.ndarray, np.ndarray]:
    """(lo, hi) (K, 3) of EVERY obstacle cell of the raster, read from the grid itself (no
    blocks, no index): the closed box [x-range] × [y-range] × [base, top] of each cell."""
    with np.errstate(invalid="ignore"):
        ii, jj = np.nonzero(np.isfinite(grid.top) & (grid.top > grid.base))
    lo = np.column_stack([grid.x0 + jj * grid.res, grid.y0 + ii * grid.res, grid.base[ii, jj]])
    hi = np.column_stack([grid.x0 + (jj + 1) * grid.res, grid.y0 + (ii + 1) * grid.res,
                          grid.top[ii, jj]])
    return lo, hi


def _raster_clearance(lo: np.ndarray, hi: np.ndarray, points: np.ndarray, c: float) -> float:
    """Least distance [m] of the polyline to the cells, brute force: for every segment, every
    cell is tested (the gap between the segment's and the cell's bounding boxes, a lower bound
    of their distance); the cells within reach are measured at points every STEP metres along
    the segment (the distance from a point to a box is the norm of the point minus its clamp
    into the box). Cells farther than ``c`` + 1 m count as "far" (their value is not needed)."""
    best = np.inf
    for a, b in itertools.pairwise(points):
        slo, shi = np.minimum(a, b), np.maximum(a, b)
        gap = np.maximum(np.maximum(lo - shi, slo - hi), 0.0)
        near = np.sqrt((gap**2).sum(axis=1)) <= c + 1.0
        if not near.any():
            continue
        n = max(1, int(np.ceil(np.linalg.norm(b - a) / STEP)))
        p = a + (np.arange(n + 1)[:, None] / n) * (b - a)
        cl, ch = lo[near], hi[near]
        for s in range(0, len(p), 512):
            q = p[s:s + 512, None, :]
            d = np.sqrt(((q - np.clip(q, cl[None], ch[None])) ** 2).sum(axis=2))
            best = min(best, float(d.min()))
    return best


@pytest.mark.parametrize("name", REAL)
def test_real_scenario_plans_clear_of_every_raster_cell_and_solid(name):
    sc = load_scenario(name)
    comp = compare(sc, ["eaoa", "basic"], with_coverage=False)
    owners = {id(o.owner): o.owner for o in sc.obstacles if isinstance(o, RasterBlock)}
    solids = [o for o in sc.obstacles if not isinstance(o, RasterBlock)]
    c = sc.uav.clearance
    for method, out in comp.outcomes.items():
        pts = np.asarray(out.result.path.points, dtype=float)
        assert np.all(np.isfinite(pts)) and len(pts) >= 2
        assert pts[:, 2].min() >= sc.frame.h_min - 1e-9
        assert pts[:, 2].max() <= sc.uav.max_altitude + 1e-9
        for owner in owners.values():
            d = _raster_clearance(*_cells(owner.grid), pts, c)
            assert d >= c - 1e-9, f"{name}/{method}: {d:.3f} m from a raster cell"
        for ob in solids:  # each solid's own exact distance, no scene index
            d = ob.segment_distance(pts[:-1], pts[1:]).min()
            assert d >= c - 1e-7, f"{name}/{method}: {d:.3f} m from {ob.name}"
    # the real obstacles are in the way: EAOA had to avoid some of them
    assert comp.outcomes["eaoa"].result.path.points.shape[0] > 2
    assert len(sc.obstacles) >= 10


def test_ahn_suburb_plans_and_exports_through_the_cli(tmp_path, capsys):
    with pytest.raises(SystemExit) as e:
        main(["plan", "ahn-suburb", "--method", "eaoa", "--out", str(tmp_path), "--json"])
    assert e.value.code == 0
    doc = json.loads(capsys.readouterr().out)
    m = doc["methods"]["eaoa"]
    assert m["min_clearance_m"] >= 1.0 and m["coverage"] > 0.9
    assert (tmp_path / "eaoa.csv").read_text().startswith("x,y,z")
    out = tmp_path / "mission.geojson"
    with pytest.raises(SystemExit) as e:
        main(["export", "ahn-suburb", "--format", "geojson", "--out", str(out)])
    assert e.value.code == 0
    gj = json.loads(out.read_text())
    coords = np.array(gj["features"][0]["geometry"]["coordinates"]
                      if "features" in gj else gj["geometry"]["coordinates"])
    assert coords.shape[1] == 3 and np.all(np.abs(coords[:, 1] - 52.0457) < 0.01)


@pytest.mark.parametrize(
    "entry, message",
    [
        ({"source": "dsm", "file": "data/nocrs.tif"}, "has no coordinate reference system"),
        ({"source": "dsm", "file": "data/missing.tif"}, "no such file"),
        ({"source": "lidar", "file": "data/pdal-sample-quarter.las", "crs": "local"},
         "no points in the area"),
        ({"source": "osm", "file": "data/liechtenstein-farm.osm.pbf"},
         "nothing of building, tree, power"),
    ],
)
def test_bad_sources_are_one_line_and_exit_2(data_dir, tmp_path, capsys, entry, message):
    import rasterio
    from rasterio.transform import from_origin

    with rasterio.open(data_dir / "nocrs.tif", "w", driver="GTiff", width=8, height=8, count=1,
                       dtype="float32", transform=from_origin(0, 8, 1, 1)) as dst:
        dst.write(np.zeros((1, 8, 8), dtype=np.float32))
    path = write_scenario(data_dir.parent, [entry])
    out = tmp_path / "out"
    with pytest.raises(SystemExit) as e:
        main(["plan", str(path), "--out", str(out)])
    err = capsys.readouterr().err.strip()
    assert e.value.code == 2
    assert len(err.splitlines()) == 1 and message in err and "Traceback" not in err
    assert not out.exists() or not any(out.iterdir())
