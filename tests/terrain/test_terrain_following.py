"""Terrain following (SPEC §16, ``terrain: {dtm: FILE}``): the ground model, the ground-following
frame, the built-in ``autzen-slope`` checked in absolute 3-D against the DTM file and every
raster cell, the exports' altitude frames read back by third-party readers, and bad input."""

from __future__ import annotations

import csv
import io
import json
import math
import zipfile
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st
from lxml import etree
from pymavlink import mavwp
from pyproj import Transformer
from terrain_helpers import DATA

from eaoa.cli.main import main
from eaoa.export import MissionOptions, export_mission
from eaoa.geo import LocalProjection
from eaoa.pipeline import compare
from eaoa.scenario.builtin import builtin_path
from eaoa.scenario.load import load_scenario
from eaoa.terrain.ground import (
    FOLLOW_TOLERANCE_M,
    Ground,
    check_over_ground,
    densify,
    follow_ground,
    shear_sigma,
)
from eaoa.terrain.lidar import load_lidar
from eaoa.terrain.local import LocalGrid, local_crs

DTM = DATA / "autzen-slope-dtm.tif"
#: the field of autzen-slope (local metres from its origin)
SLOPE_ORIGIN = {"lat": 44.05035034889137, "lon": -123.07106638409968, "alt": 130.0}
SLOPE_AREA = [[-70, -5], [40, -5], [40, 95], [-70, 95]]


def _rough_ground(seed: int = 3) -> Ground:
    rng = np.random.default_rng(seed)
    grid = LocalGrid(-20.0, -20.0, 2.0, 20, 20)
    dtm = np.cumsum(rng.normal(0, 0.6, (20, 20)), axis=1) + 50.0
    return Ground.build(grid, dtm, (0.0, 0.0), "synthetic")


# --------------------------------------------------------------------------- the ground model


def test_ground_is_the_dtm_at_cell_centres_and_bilinear_between():
    g = _rough_ground()
    xc, yc = g.grid.centres()
    x, y = np.meshgrid(xc, yc)
    assert np.allclose(g.height(x, y) + g.datum, g.dtm, atol=1e-9)
    mid = g.height((xc[3] + xc[4]) / 2, yc[5]) + g.datum
    assert mid == pytest.approx((g.dtm[5, 3] + g.dtm[5, 4]) / 2, abs=1e-9)
    assert g.height(0.0, 0.0) == pytest.approx(0.0, abs=1e-12)  # relative to home's ground


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(-19.0, 19.0), min_size=4, max_size=4))
def test_the_slope_bound_bounds_every_rise(c):
    g = _rough_ground()
    t = np.linspace(0, 1, 401)
    x, y = c[0] + t * (c[2] - c[0]), c[1] + t * (c[3] - c[1])
    h = g.height(x, y)
    step = math.hypot(c[2] - c[0], c[3] - c[1]) / 400
    assert np.all(np.abs(np.diff(h)) <= g.max_slope * step + 1e-9)


def test_shear_sigma_is_the_least_singular_value_of_the_shear():
    for s in (0.0, 0.1, 0.5, 1.0, 3.0):
        a = np.array([[1.0, 0.0], [s, 1.0]])
        assert shear_sigma(s) == pytest.approx(np.linalg.svd(a, compute_uv=False).min())


def test_cell_floor_lies_below_the_ground_everywhere_in_each_cell():
    g = _rough_ground()
    other = LocalGrid(-13.3, -11.1, 0.7, 30, 30)  # another grid, not aligned
    floor = g.cell_floor(other)
    u = (np.arange(8) + 0.5) / 8
    ox, oy = np.meshgrid(u, u)
    for i in range(0, 30, 3):
        for j in range(0, 30, 3):
            x = other.x0 + (j + ox) * other.res
            y = other.y0 + (i + oy) * other.res
            assert (g.height(x, y) + g.datum).min() >= floor[i, j] - 1e-9


def test_follow_ground_legs_stay_within_the_tolerance_of_the_heights_above_the_dtm():
    g = _rough_ground()
    pts = np.array([[-18, -18, 10], [18, -15, 10], [18, -15, 14], [-10, 17, 12]], dtype=float)
    out, kinds = follow_ground(pts, np.array([1, 2, 3]), g)
    assert len(kinds) == len(out) - 1 and len(out) > len(pts)
    for p in pts:  # the path's own vertices are kept
        assert np.any(np.all(np.isclose(out, p), axis=1))
    lifted = out.copy()
    lifted[:, 2] += g.height(out[:, 0], out[:, 1])
    t = np.linspace(0, 1, 50)[:, None]
    for a, b, fa, fb in zip(lifted[:-1], lifted[1:], out[:-1], out[1:], strict=True):
        chord = a + t * (b - a)
        planned = (fa + t * (fb - fa))[:, 2] + g.height(chord[:, 0], chord[:, 1])
        assert np.all(np.abs(chord[:, 2] - planned) <= FOLLOW_TOLERANCE_M * 1.01 + 1e-6)


# --------------------------------------------------------------------------- flat DTM == flat world


def _flat_dtm(path: Path, value: float = 37.5) -> None:
    import rasterio
    from rasterio.transform import from_origin

    proj = LocalProjection(SLOPE_ORIGIN["lat"], SLOPE_ORIGIN["lon"])
    crs = local_crs(proj)
    with rasterio.open(path, "w", driver="GTiff", width=200, height=200, count=1,
                       dtype="float32", crs=crs.to_wkt(),
                       transform=from_origin(-200, 200, 2, 2)) as dst:
        dst.write(np.full((1, 200, 200), value, dtype=np.float32))
    del proj


def _boxes_scenario(folder: Path, terrain: dict | None) -> Path:
    doc = {
        "name": "boxes", "area": {"polygon": SLOPE_AREA}, "origin": dict(SLOPE_ORIGIN),
        "uav": {"altitude": 12, "clearance": 1.0, "max_altitude": 40},
        "frame": {"h_min": 0, "h_max": 25},
        "obstacles": [
            {"type": "box", "footprint": [[-30, 20], [-20, 20], [-20, 30], [-30, 30]], "top": 20},
            {"type": "tree", "x": 10, "y": 60, "top": 16},
        ],
    }
    if terrain is not None:
        doc["terrain"] = terrain
    path = folder / "boxes.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def test_a_flat_dtm_plans_exactly_the_flat_world_path(tmp_path):
    _flat_dtm(tmp_path / "flat.tif")
    flat = load_scenario(_boxes_scenario(tmp_path, None))
    over = load_scenario(_boxes_scenario(tmp_path, {"dtm": "flat.tif"}))
    assert over.terrain is not None and over.terrain.max_slope == 0.0
    assert over.uav.clearance == flat.uav.clearance
    a = compare(flat, ["eaoa"]).outcomes["eaoa"].result.path.points
    b = compare(over, ["eaoa"]).outcomes["eaoa"].result.path.points
    assert np.array_equal(a, b)


# --------------------------------------------------------------------------- autzen-slope, checked in 3-D


def _true_ground(proj: LocalProjection):
    """Ground [m, NAVD88] at local (x, y): the DTM file read with rasterio and interpolated
    bilinearly on its own UTM grid (not the planner's resampled local grid)."""
    import rasterio
    from scipy.interpolate import RegularGridInterpolator

    with rasterio.open(DTM) as src:
        z = src.read(1).astype(float)
        t = src.transform
        to_file = Transformer.from_crs(local_crs(proj), src.crs.to_wkt(), always_xy=True)
    e = t.c + (np.arange(z.shape[1]) + 0.5) * t.a
    n = t.f + (np.arange(z.shape[0]) + 0.5) * t.e  # north to south
    f = RegularGridInterpolator((n[::-1], e), z[::-1], method="linear")

    def ground(x, y):
        ex, ny = to_file.transform(np.asarray(x, float), np.asarray(y, float))
        return f(np.column_stack([ny, ex]))

    return ground


def _absolute_cells(sc, proj, datum: float) -> tuple[np.ndarray, np.ndarray]:
    """Every obstacle cell of the built-in's cloud as an absolute box [m above home's ground]
    from deep below the ground up to its surface (no prisms, no blocks, no frame)."""
    laz = builtin_path("autzen-slope").parent / "data" / "terrain" / "autzen-stadium.laz"
    s = load_lidar(laz, local_crs(proj), sc.area, classes=[1], margin=20, resolution=2.0)
    g = s.grid
    ii, jj = np.nonzero(s.dsm - s.dtm > 2.0)
    lo = np.column_stack([g.x0 + jj * g.res, g.y0 + ii * g.res, np.full(len(ii), -1e4)])
    hi = np.column_stack([g.x0 + (jj + 1) * g.res, g.y0 + (ii + 1) * g.res,
                          s.dsm[ii, jj] - datum])
    return lo, hi


@pytest.fixture(scope="module")
def slope():
    sc = load_scenario("autzen-slope")
    comp = compare(sc, ["eaoa", "basic"], with_coverage=False)
    proj = LocalProjection(sc.projection_origin.lat, sc.projection_origin.lon)
    ground = _true_ground(proj)
    datum = float(ground([0.0], [0.0])[0])
    return sc, comp, proj, ground, datum, _absolute_cells(sc, proj, datum)


def _clearance(p: np.ndarray, cells) -> float:
    lo, hi = cells
    best = np.inf
    for s in range(0, len(p), 200):
        q = p[s:s + 200, None, :]
        d = np.sqrt(((q - np.clip(q, lo[None], hi[None])) ** 2).sum(axis=2))
        best = min(best, float(d.min()))
    return best


def test_autzen_slope_has_real_relief_and_obstacles(slope):
    sc, comp, *_ = slope
    g = sc.terrain
    xc, yc = g.grid.centres()
    x, y = np.meshgrid(xc, yc)
    inside = np.asarray([sc.area.contains(__import__("shapely").Point(a, b))
                         for a, b in zip(x.ravel()[::37], y.ravel()[::37], strict=True)])
    h = g.height(x.ravel()[::37][inside], y.ravel()[::37][inside])
    assert h.max() - h.min() > 4.0  # the embankment
    assert len(sc.obstacles) >= 20
    assert sc.uav.clearance == pytest.approx(1.0 / shear_sigma(g.max_slope))
    assert comp.outcomes["eaoa"].result.path.points.shape[0] > 10


@pytest.mark.parametrize("method", ["eaoa", "basic"])
def test_autzen_slope_flies_its_band_above_the_real_ground_and_clears_every_cell(slope, method):
    """The planned path (and its whole flight) lifted onto the DTM FILE's own bilinear ground:
    every sample's height above the ground within [h_min, max_altitude] and its Euclidean
    distance to every raster cell (an absolute box from below the ground to the surface) at
    least the user's clearance (1 m) — without the ground-following frame or the prisms."""
    sc, comp, _, ground, datum, cells = slope
    out = comp.outcomes[method]
    c_user = 1.0
    for pts, h_lo in ((out.result.path.points, sc.frame.h_min), (out.flight.path.points, 0.0)):
        lifted = sc.terrain.lift(pts, step=0.5)
        p = densify(lifted, 0.25, vertical=True)
        agl = p[:, 2] - (ground(p[:, 0], p[:, 1]) - datum)
        assert agl.min() >= h_lo - 0.05 and agl.max() <= sc.uav.max_altitude + 0.05
        assert _clearance(p, cells) >= c_user, method
    # the library's own absolute check agrees (its ground, the same absolute cells)
    assert check_over_ground(sc.terrain, out.result.path.points, h_min=sc.frame.h_min,
                             h_max=sc.uav.max_altitude, cells=cells, clearance=c_user,
                             step=0.25) == []


def _wpl_points(f: Path, proj: LocalProjection):
    loader = mavwp.MAVWPLoader()
    loader.load(str(f))
    wps = [loader.wp(i) for i in range(1, loader.count()) if loader.wp(i).command == 16]
    lat = np.array([w.x for w in wps])
    lon = np.array([w.y for w in wps])
    x, y = proj.to_local(lon, lat)
    return np.column_stack([x, y, [w.z for w in wps]]), {w.frame for w in wps}


def test_exported_waypoints_fly_straight_legs_over_the_real_ground(slope, tmp_path):
    """The relative-altitude .waypoints (pymavlink's reader) flown as straight legs in
    (lat, lon, height above home): within the band over the DTM file's ground (give or take the
    export's ground-following tolerance) and clear of every raster cell."""
    sc, comp, proj, ground, datum, cells = slope
    path = comp.outcomes["eaoa"].flight.path
    f = tmp_path / "m.waypoints"
    export_mission(path, sc, "waypoints", f)
    pts, frames = _wpl_points(f, proj)
    assert frames == {3}
    p = densify(pts, 0.25, vertical=True)
    agl = p[:, 2] - (ground(p[:, 0], p[:, 1]) - datum)
    tol = FOLLOW_TOLERANCE_M + 0.05
    assert agl.min() >= -tol and agl.max() <= sc.uav.max_altitude + tol
    away = np.hypot(p[:, 0], p[:, 1]) > 0.5  # all but the vertical take-off and landing at home
    assert agl[away].min() >= sc.frame.h_min - tol
    assert _clearance(p, cells) >= 1.0
    # the vehicle's terrain frame: one waypoint per merged vertex, heights above the ground
    ft = tmp_path / "t.waypoints"
    export_mission(path, sc, "waypoints", ft,
                   options=MissionOptions(firmware="ardupilot", altitude="terrain"))
    tpts, tframes = _wpl_points(ft, proj)
    assert tframes == {10} and len(tpts) < len(pts)
    assert tpts[:, 2].max() <= sc.uav.max_altitude + 1e-6
    # AMSL .plan (json): AltitudeMode 2, frame 0, home.alt + the relative heights
    fp = tmp_path / "m.plan"
    export_mission(path, sc, "plan", fp, options=MissionOptions(altitude="amsl"))
    doc = json.loads(fp.read_text())
    wps = [it for it in doc["mission"]["items"] if it["command"] == 16]
    assert {it["frame"] for it in wps} == {0} and {it["AltitudeMode"] for it in wps} == {2}
    assert doc["mission"]["globalPlanAltitudeMode"] == 2
    amsl = np.array([it["Altitude"] for it in wps])
    assert np.allclose(amsl, sc.home.alt + pts[:, 2], atol=2e-3)


def test_dji_and_litchi_altitude_modes(slope, tmp_path):
    sc, comp = slope[:2]
    path = comp.outcomes["eaoa"].flight.path
    k = tmp_path / "m.kmz"
    export_mission(path, sc, "dji-wpml", k, options=MissionOptions(altitude="terrain"))
    with zipfile.ZipFile(k) as z:
        tpl = etree.fromstring(z.read("wpmz/template.kml"))
        wl = etree.fromstring(z.read("wpmz/waylines.wpml"))
    ns = {"wpml": "http://www.dji.com/wpmz/1.0.6", "k": "http://www.opengis.net/kml/2.2"}
    # DJI applies realTimeFollowSurface to mapping templates only: the waypoint template keeps
    # the heights above the take-off point over the DTM, the waylines follow the surface
    assert tpl.findtext(".//wpml:templateType", namespaces=ns) == "waypoint"
    assert tpl.findtext(".//wpml:heightMode", namespaces=ns) == "relativeToStartPoint"
    assert wl.findtext(".//wpml:executeHeightMode", namespaces=ns) == "realTimeFollowSurface"
    h = np.array([float(e.text) for e in wl.findall(".//wpml:executeHeight", namespaces=ns)])
    assert h.max() <= sc.uav.max_altitude + 1e-6 and np.median(h) == pytest.approx(15, abs=0.5)
    with pytest.raises(Exception, match="realTimeFollowSurface"):
        export_mission(path, sc, "dji-wpml", tmp_path / "x.kmz",
                       options=MissionOptions(altitude="terrain", drone="m300"))
    # relativeToStartPoint: heights over the DTM relative to home, legs cut on the slope
    kr = tmp_path / "r.kmz"
    export_mission(path, sc, "dji-wpml", kr)
    with zipfile.ZipFile(kr) as z:
        wl = etree.fromstring(z.read("wpmz/waylines.wpml"))
    assert wl.findtext(".//wpml:executeHeightMode", namespaces=ns) == "relativeToStartPoint"
    hr = np.array([float(e.text) for e in wl.findall(".//wpml:executeHeight", namespaces=ns)])
    assert len(hr) > len(h) and hr.min() < 15.0 - 3.0  # down the embankment: below 15 m
    # the wayline's distance is the flight's along the ground, as the plan's figures say
    flight_m = comp.outcomes["eaoa"].flight_figures.length_m
    assert float(wl.findtext(".//wpml:distance", namespaces=ns)) == pytest.approx(flight_m,
                                                                                  rel=5e-3)
    # Litchi: altitudemode 1 (above ground) or 0 (above take-off, over the DTM)
    for alt, mode in (("terrain", "1"), (None, "0")):
        f = tmp_path / f"l-{alt}.csv"
        export_mission(path, sc, "litchi", f, options=MissionOptions(altitude=alt))
        files = sorted(tmp_path.glob(f"l-{alt}*.csv"))
        rows = [r for x in files for r in csv.DictReader(io.StringIO(x.read_text()))]
        assert {r["altitudemode"] for r in rows} == {mode}
    with pytest.raises(Exception, match="mean sea level"):
        export_mission(path, sc, "litchi", tmp_path / "a.csv",
                       options=MissionOptions(altitude="amsl"))


def test_a_point_cloud_gives_the_ground_too(tmp_path):
    """terrain: {dtm: cloud.laz}: the lowest ground-class return per cell — close to the
    GeoTIFF derived (and smoothed) from the same cloud."""
    src = builtin_path("autzen-slope")
    doc = yaml.safe_load(src.read_text())
    data = src.parent / "data" / "terrain"
    doc["terrain"] = {"dtm": str(data / "autzen-stadium.laz"), "resolution": 2.0, "margin": 20}
    doc["obstacles"][0]["file"] = str(data / "autzen-stadium.laz")
    f = tmp_path / "cloud.yaml"
    f.write_text(yaml.safe_dump(doc))
    sc = load_scenario(f)
    ref = load_scenario("autzen-slope").terrain
    x, y = np.meshgrid(np.linspace(-60, 30, 30), np.linspace(0, 90, 30))
    diff = sc.terrain.height(x, y) - ref.height(x, y)
    assert np.median(np.abs(diff)) < 0.3


# --------------------------------------------------------------------------- bad input


def _bad_dtm(folder: Path, kind: str) -> str:
    import rasterio
    from rasterio.transform import from_origin

    name = f"{kind}.tif"
    kw = dict(driver="GTiff", count=1, dtype="float32", nodata=np.nan)
    proj = LocalProjection(SLOPE_ORIGIN["lat"], SLOPE_ORIGIN["lon"])
    if kind == "nocrs":
        kw.update(width=200, height=200, transform=from_origin(-200, 200, 2, 2))
        data = np.zeros((1, 200, 200), dtype=np.float32)
    elif kind == "small":
        kw.update(width=10, height=10, transform=from_origin(-10, 10, 2, 2),
                  crs=local_crs(proj).to_wkt())
        data = np.zeros((1, 10, 10), dtype=np.float32)
    else:  # all no-data
        kw.update(width=200, height=200, transform=from_origin(-200, 200, 2, 2),
                  crs=local_crs(proj).to_wkt())
        data = np.full((1, 200, 200), np.nan, dtype=np.float32)
    with rasterio.open(folder / name, "w", **kw) as dst:
        dst.write(data)
    return name


@pytest.mark.parametrize("kind, message", [
    ("nocrs", "has no coordinate reference system"),
    ("small", "does not cover the area"),
    ("nodata", "holds no data over the area"),
    ("missing", "no such file"),
])
def test_bad_dtm_is_one_line_exit_2_and_nothing_written(tmp_path, capsys, kind, message):
    name = "missing.tif" if kind == "missing" else _bad_dtm(tmp_path, kind)
    path = _boxes_scenario(tmp_path, {"dtm": name})
    out = tmp_path / "out"
    with pytest.raises(SystemExit) as e:
        main(["plan", str(path), "--out", str(out)])
    err = capsys.readouterr().err.strip()
    assert e.value.code == 2
    assert len(err.splitlines()) == 1 and message in err and "terrain.dtm" in err
    assert "Traceback" not in err
    assert not out.exists() or not any(out.iterdir())


def test_terrain_without_a_geographic_reference_is_refused(tmp_path, capsys):
    _flat_dtm(tmp_path / "flat.tif")
    doc = yaml.safe_load(_boxes_scenario(tmp_path, {"dtm": "flat.tif"}).read_text())
    del doc["origin"]
    f = tmp_path / "local.yaml"
    f.write_text(yaml.safe_dump(doc))
    with pytest.raises(SystemExit) as e:
        main(["plan", str(f), "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err.strip()
    assert e.value.code == 2 and "terrain.dtm" in err and len(err.splitlines()) == 1


def test_px4_terrain_frame_is_refused_before_planning(capsys, tmp_path):
    out = tmp_path / "m.waypoints"
    with pytest.raises(SystemExit) as e:
        main(["export", "autzen-slope", "--format", "waypoints", "--altitude", "terrain",
              "--out", str(out)])
    assert e.value.code == 2 and not out.exists()
    assert "ardupilot" in capsys.readouterr().err


def test_metrics_over_real_ground_fly_along_it(slope):
    """Length, time and energy of a plan over a DTM are those of the flight along the ground:
    the lifted path's, climbs priced (the frame's path would miss the embankment)."""
    from eaoa.energy import get_model
    from eaoa.metrics import evaluate

    sc, comp = slope[:2]
    path = comp.outcomes["eaoa"].result.path
    m = evaluate(path, sc, with_coverage=False)
    air = sc.ground.flown(path.merged())
    assert m.length_m == pytest.approx(air.merged().length_m)
    assert m.length_m > path.merged().length_m
    model = get_model(sc.energy.model, sc.energy.params)
    frame_kj = model.breakdown(path.merged(), sc.uav.speed, sc.uav.rotation_rate).total_kj
    assert m.energy_kj > frame_kj
    rise = np.diff(air.points[:, 2])
    assert rise.max() > 0 and rise.min() < 0  # up and down the embankment
    # the lifted flight stays at the planned heights above the ground
    agl = air.points[:, 2] - sc.terrain.height(air.points[:, 0], air.points[:, 1])
    assert agl.min() >= sc.frame.h_min - FOLLOW_TOLERANCE_M



def test_the_3d_view_draws_the_flight_over_the_real_ground(slope):
    """Over a DTM the 3-D view leaves the frame: the path drawn is the flight along the ground
    (its heights = the ground + the planned height), and the ground reaches below home."""
    from mpl_toolkits.mplot3d.art3d import Line3DCollection

    from eaoa.viz.view3d import plot_3d

    sc, comp = slope[:2]
    result = comp.outcomes["eaoa"].result
    fig = plot_3d(sc, result)
    ax = fig.axes[0]
    lines = [c for c in ax.collections if isinstance(c, Line3DCollection)]
    assert len(lines) == 1
    drawn = np.concatenate([np.asarray(s) for s in lines[0]._segments3d])
    air = sc.ground.flown(result.path).points
    assert np.allclose(np.unique(drawn[:, 2].round(6)), np.unique(air[:, 2].round(6)))
    assert ax.get_zlim()[0] < -3.0  # the embankment's foot lies below home
    import matplotlib.pyplot as plt

    plt.close(fig)


def test_an_origin_alt_far_from_the_dtm_is_warned_about(tmp_path):
    src = builtin_path("autzen-slope")
    doc = yaml.safe_load(src.read_text())
    data = src.parent / "data" / "terrain"
    doc["terrain"] = {"dtm": str(data / "autzen-slope-dtm.tif")}
    doc["obstacles"] = []
    doc["origin"]["alt"] = 0.0  # the DTM says about 130 m
    f = tmp_path / "alt.yaml"
    f.write_text(yaml.safe_dump(doc))
    sc = load_scenario(f)
    assert any("origin.alt" in w and "terrain.dtm" in w for w in sc.warnings)
    assert not any("origin.alt" in w for w in load_scenario("autzen-slope").warnings)


def test_the_top_view_draws_the_ground_as_contours(slope):
    import matplotlib.pyplot as plt
    from matplotlib.contour import ContourSet

    from eaoa.terrain.draw import draw_ground_contours

    sc = slope[0]
    fig, ax = plt.subplots()
    cs = draw_ground_contours(sc.terrain, sc.area.bounds, ax)
    assert isinstance(cs, ContourSet) and len(cs.levels) >= 4
    assert min(cs.levels) <= -4.0 <= 0.0 <= max(cs.levels)  # down the embankment from home
    assert draw_ground_contours(None, sc.area.bounds, ax) is None
    assert draw_ground_contours(load_scenario("demo").ground, sc.area.bounds, ax) is None
    plt.close(fig)
