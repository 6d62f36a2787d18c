"""Without ``terrain:`` z is above home everywhere (SPEC §1, §16): an obstacle read from a point
cloud or a DSM reaches its surface minus the ground *at home*, so where the ground rises from
home it stands higher, never lower; where the source does not tell home's ground the plan is
refused with one line asking for ``terrain:``.

Every clearance here is measured independently of the planner's prisms: against the LiDAR
returns themselves (a KD-tree over the LAZ points read with laspy and moved with pyproj), and
against the DSM file's own cells read with rasterio on the file's grid.
"""

from __future__ import annotations

import laspy
import numpy as np
import pytest
import rasterio
import shapely
import yaml
from pyproj import CRS, Transformer
from rasterio.transform import from_origin
from scipy.spatial import cKDTree

from eaoa.cli.main import main
from eaoa.pipeline import compare
from eaoa.scenario.builtin import builtin_path
from eaoa.scenario.load import load_scenario
from eaoa.terrain.ground import densify

LAZ = builtin_path("autzen-slope").parent / "data" / "terrain" / "autzen-stadium.laz"
METHODS = ["eaoa", "basic", "flyover"]
CLEARANCE = 2.0


def _aeqd(origin) -> CRS:
    return CRS.from_proj4(f"+proj=aeqd +lat_0={origin.lat!r} +lon_0={origin.lon!r} +x_0=0 "
                          "+y_0=0 +datum=WGS84 +units=m +no_defs")


def _flown(outcome) -> list[np.ndarray]:
    """The coverage path and the whole flight (take-off, transit, coverage, return, landing)."""
    return [outcome.result.path.points, outcome.flight.path.points]


# --------------------------------------------------------------------------- a LiDAR cloud


def _slope_without_terrain(folder) -> tuple:
    """The built-in autzen-slope field (home on the low ground below an embankment, the field
    ~5 m higher) without its DTM: the issue's flight, 12 m above home, clearance 2 m."""
    doc = yaml.safe_load(builtin_path("autzen-slope").read_text())
    doc.pop("terrain")
    doc["uav"].update(altitude=12, clearance=CLEARANCE)
    doc["frame"]["h_min"] = 0
    doc["obstacles"][0]["file"] = str(LAZ)
    path = folder / "slope-flat.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path, doc


def _returns(origin, home=(0.0, 0.0)) -> tuple[np.ndarray, float]:
    """The cloud's class-1 returns in local metres [m above home's ground], and home's ground:
    the median of the ground (class-2) returns within 2 m of home, from the file alone."""
    las = laspy.read(LAZ)
    src = las.header.parse_crs()
    to_local = Transformer.from_crs(src, _aeqd(origin), always_xy=True)
    x, y = to_local.transform(np.asarray(las.x), np.asarray(las.y))
    unit = src.sub_crs_list[1].axis_info[0].unit_conversion_factor if src.sub_crs_list else (
        src.axis_info[0].unit_conversion_factor)
    z = np.asarray(las.z) * unit
    cls = np.asarray(las.classification)
    near = (cls == 2) & (np.hypot(x - home[0], y - home[1]) <= 2.0)
    assert near.sum() >= 3, "ground returns at home"
    g = float(np.median(z[near]))
    one = cls == 1
    return np.column_stack([x[one], y[one], z[one] - g]), g


@pytest.fixture(scope="module")
def slope(tmp_path_factory):
    path, _ = _slope_without_terrain(tmp_path_factory.mktemp("slope"))
    sc = load_scenario(path)
    comp = compare(sc, METHODS, with_coverage=False)
    pts, g_home = _returns(sc.projection_origin)
    return sc, comp, pts, g_home


def test_the_field_stands_above_home_and_its_trees_reach_the_flight(slope):
    """The premise: returns within the 12 m flight's clearance exist only measured from home's
    ground (the field's ground is higher than home's), so the old heights above each cell's own
    ground would have missed them."""
    sc, _, pts, _ = slope
    inside = shapely.covers(sc.area, shapely.points(pts[::7, :2]))
    tall = pts[::7][inside][:, 2]
    assert tall.max() > sc.uav.altitude - CLEARANCE


@pytest.mark.parametrize("method", METHODS)
def test_every_flown_sample_keeps_the_clearance_from_every_lidar_return(slope, method):
    """Every return that stands more than ``min_height`` (2 m) above home's ground — lower ones
    (the grass round home, beside the take-off column) are below the source's obstacle rule."""
    _, comp, pts, _ = slope
    tree = cKDTree(pts[pts[:, 2] > 2.0])
    for p in _flown(comp.outcomes[method]):
        d, _ = tree.query(densify(p, 0.1, vertical=True), k=1)
        assert d.min() >= CLEARANCE - 1e-6, (method, float(d.min()))


def test_obstacles_are_measured_from_the_ground_at_home(slope):
    """A raster cell's top is its surface above home's ground: at least the highest return in
    the cell above the file's own ground at home (the planner's ground at home is the lowest of
    home's 3 × 3 cells, at most the median of the returns there)."""
    sc, _, pts, _ = slope
    owner = next(o for o in sc.obstacles if o.kind == "lidar").owner
    g = owner.grid
    on = ((pts[:, 0] > g.x0) & (pts[:, 0] < g.x0 + g.shape[1] * g.res)
          & (pts[:, 1] > g.y0) & (pts[:, 1] < g.y0 + g.shape[0] * g.res))
    pts = pts[on]
    top = g.sample(pts[:, 0], pts[:, 1])
    covered = np.isfinite(top)
    # every return on the grid within the flight's reach lies in a prism that holds it
    high = pts[:, 2] > sc.uav.altitude - CLEARANCE
    assert high.sum() > 10 and np.all(covered[high])
    assert np.all(top[covered] >= pts[covered, 2] - 1e-6)


# --------------------------------------------------------------------------- a DSM GeoTIFF

_RD = "EPSG:28992"
_X0, _Y0, _RES = 85_000.0, 446_000.0, 0.5  # the Dutch RD grid, by Delft
_N = 200  # 100 m × 100 m of 0.5 m cells


def _ramp_dsm(path) -> tuple[np.ndarray, float, float]:
    """A DSM on a ground rising 6 m from west to east (NAP heights), with 9 m high houses of
    10 m × 10 m on the east half: (the true ground north-up, RD x, y of home)."""
    e = _X0 + (np.arange(_N) + 0.5) * _RES
    ground = 1.0 + 6.0 * (e - _X0) / (_N * _RES)
    z = np.tile(ground, (_N, 1))
    for cx, cy in ((65, 50), (85, 30), (85, 70)):  # house centres [m from the SW corner]
        i0, j0 = int((100 - cy - 5) / _RES), int((cx - 5) / _RES)  # rows run north to south
        z[i0:i0 + 20, j0:j0 + 20] += 9.0
    with rasterio.open(path, "w", driver="GTiff", width=_N, height=_N, count=1, dtype="float32",
                       crs=_RD, transform=from_origin(_X0, _Y0 + _N * _RES, _RES, _RES)) as dst:
        dst.write(z.astype(np.float32), 1)
    return np.tile(ground, (_N, 1)), _X0 + 6.0, _Y0 + 50.0


def _ramp_scenario(folder, home_rd=None, **uav) -> tuple:
    dsm = folder / "ramp.tif"
    z, hx, hy = _ramp_dsm(dsm)
    hx, hy = home_rd or (hx, hy)
    lon, lat = Transformer.from_crs(_RD, "EPSG:4326", always_xy=True).transform(hx, hy)
    doc = {
        "name": "ramp",
        # local metres from home: the field covers the ramp's east half, 44..94 m east of the
        # west edge, while home stands 6 m from that edge, 3.4 m lower
        "area": {"polygon": [[44 - 6, -40], [94 - 6, -40], [94 - 6, 40], [44 - 6, 40]]},
        "origin": {"lat": lat, "lon": lon, "alt": 0.0},
        "uav": {"altitude": 12, "clearance": CLEARANCE, "max_altitude": 40, **uav},
        "frame": {"h_min": 0, "h_max": 25},
        "grid": {"cell_width": 8.0, "cell_length": 6.0},
        "obstacles": [{"source": "dsm", "file": "ramp.tif", "min_height": 2}],
    }
    path = folder / "ramp.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path, z


def _dsm_cells(path, origin, ground) -> tuple[np.ndarray, np.ndarray]:
    """Every obstacle cell of the DSM file by the documented rule (its surface more than 2 m
    above the true ``ground``, or that ground more than 2 m above home's) as a box from far below
    up to its surface above home's ground (the file's value at home), in local metres: read on
    the file's own grid with rasterio, its corners moved with pyproj."""
    with rasterio.open(path) as src:
        z = src.read(1).astype(float)
        t = src.transform
        g_home = float(next(src.sample([(_X0 + 6.0, _Y0 + 50.0)]))[0])
    rows, cols = np.nonzero((z - ground > 2.0) | (ground - g_home > 2.0))
    z = z[rows, cols]
    e0, n1 = t @ (cols.ravel(), rows.ravel())
    e1, n0 = t @ (cols.ravel() + 1, rows.ravel() + 1)
    to_local = Transformer.from_crs(_RD, _aeqd(origin), always_xy=True)
    x0, y0 = to_local.transform(e0, n0)
    x1, y1 = to_local.transform(e1, n1)
    lo = np.column_stack([np.minimum(x0, x1), np.minimum(y0, y1), np.full(z.size, -1e4)])
    hi = np.column_stack([np.maximum(x0, x1), np.maximum(y0, y1), z.ravel() - g_home])
    return lo, hi


def _clearance(points: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> float:
    """Least distance from the path (densified to 0.1 m) to the cells' boxes [lo, hi], over
    every cell whose corner lies within 6 m (in x and in y) of a stretch of 64 points."""
    p = densify(points, 0.1, vertical=True)
    order = np.argsort(lo[:, 0])
    lo, hi = lo[order], hi[order]
    best = np.inf
    for s in range(0, len(p), 64):
        q = p[s:s + 64, None, :]
        i0, i1 = np.searchsorted(lo[:, 0], [q[:, 0, 0].min() - 6, q[:, 0, 0].max() + 6])
        y = lo[i0:i1, 1]
        idx = i0 + np.flatnonzero((y > q[:, 0, 1].min() - 6) & (y < q[:, 0, 1].max() + 6))
        if len(idx) == 0:
            continue
        d = np.sqrt(((q - np.clip(q, lo[None, idx], hi[None, idx])) ** 2).sum(axis=2))
        best = min(best, float(d.min()))
    return best


def test_dsm_over_a_rising_ground_keeps_the_clearance_from_the_files_cells(tmp_path):
    """Houses 9 m above a ground 3–6 m above home reach 12–15 m above home: a 12 m flight must go
    round or over them and keep 2 m from every cell of the file."""
    path, ground = _ramp_scenario(tmp_path)
    sc = load_scenario(path)
    lo, hi = _dsm_cells(tmp_path / "ramp.tif", sc.projection_origin, ground)
    comp = compare(sc, METHODS, with_coverage=False)
    for method in METHODS:
        for p in _flown(comp.outcomes[method]):
            assert _clearance(p, lo, hi) >= CLEARANCE - 1e-3, method


def test_a_home_off_the_source_is_refused_asking_for_terrain(tmp_path, capsys):
    """Home 30 m west of the DSM's west edge: the file does not tell the ground at home."""
    path, _ = _ramp_scenario(tmp_path, home_rd=(_X0 - 30.0, _Y0 + 50.0))
    doc = yaml.safe_load(path.read_text())
    doc["area"]["polygon"] = [[x + 36, y] for x, y in doc["area"]["polygon"]]
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    with pytest.raises(SystemExit) as e:
        main(["plan", str(path), "--method", "eaoa", "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err.strip().splitlines()
    assert e.value.code == 2
    assert len(err) == 1 and "ground at home" in err[0] and "terrain:" in err[0], err
    assert not (tmp_path / "out").exists()
