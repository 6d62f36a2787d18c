"""Benchmarks of SPEC §12: `python bench/run.py [--quick] [--json]`.

Every measurement is a function registered in `MEASUREMENTS` under the key it reports; only the
registered keys are measured and printed, so a new figure (``plan_2km_s``, ``paper_all_s``,
``scaling``…) is one more ``@measurement("key")`` function. All figures are medians of repeated
calls (fewer with ``--quick``), timed with ``time.perf_counter`` after a warm-up.

``plan_2km_energy`` (SPEC §12, §18): the same square planned by ``eaoa-energy``, its time and
ratio to ``plan_2km_s`` (target ≤ 3). ``plan_2km_dsm`` (SPEC §16) is the 2 km square with real DSM patches instead of the solids:
its time, and its ratio to ``plan_2km_s`` (target ≤ 2); ``plan_2km_terrain`` the same square over
rolling ground (terrain following) and the time to cut its path to follow the ground. Targets (SPEC §12): avoid ≤ 1 ms median and ≤ 2 × read_ms; heatmap ≤ 3 ms; the 2 km × 2 km
square with 1 000 obstacles (``plan_2km_s``, method eaoa) ≤ 1.5 s, ``eaoa-energy`` ≤ 3 × that; both
paper scenarios with every method but egcpp (``paper_all_s``) ≤ 0.2 s; flying 10 000 waypoints ≤ 25 ms; ``scaling`` reports [kept cells, obstacles, seconds]
over four squares (0.5, 1, 1.5, 2 km); ``pictures_1km_s`` (every picture of ``plan --out`` for
the 1 km square with 200 obstacles) ≤ 5 s (issue #13). Mission figures are medians of 7 calls (3 with
``--quick``; ``paper_all_s`` 21 / 9) after one warm-up call; scenario generation and loading
are not timed. ``plan_lidar_85x75_s``: an 85 m × 75 m field over the Autzen LiDAR sample of
``../shared/data`` (issue 24), eaoa and flyover each, wall and CPU seconds. ``--only KEY``
(repeatable) measures a subset. ``--compare REF [--rounds N]`` runs REF's own bench and this
tree's in turn and prints the ratios (`bench/compare.py`).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))  # bench/scenarios.py


@dataclass(frozen=True)
class Options:
    repeats: int  #: timed calls per figure
    warmup: int  #: untimed calls first


#: key of the JSON document -> function(options) -> value
MEASUREMENTS: dict[str, Callable[[Options], Any]] = {}


def measurement(key: str) -> Callable[[Callable[[Options], Any]], Callable[[Options], Any]]:
    """Register a measurement under the JSON key it reports."""

    def deco(fn: Callable[[Options], Any]) -> Callable[[Options], Any]:
        MEASUREMENTS[key] = fn
        return fn

    return deco


def median_ms(fn: Callable[[], Any], opts: Options) -> float:
    """Median wall time of ``fn()`` over ``opts.repeats`` calls [ms]."""
    for _ in range(opts.warmup):
        fn()
    times = []
    for _ in range(opts.repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times) * 1e3


# --- the frontal frame shared by the avoid / read figures ------------------------------------

# The paper's Scenario 1 frame: b = 16.66 m, a = 15 m, Γ 40 × 24 cells of the 0.69 m × 0.375 m
# UAV; the drone at the frame centre, 10.5 m (M = (12, 12)).
FRAME_ARGS = (16.66, 0.0, 15.0, 0.69, 0.375)
DRONE = (16.66 / 2, 10.5)
IMAGE_SHAPE = (480, 640)  # rows (height) × columns (width) [px]


def frame_image() -> np.ndarray:
    """A 640 × 480 grayscale frame (float occupancy in [0, 1], as `load_frame_image` returns):
    a tree crown and trunk in front of the drone, anti-aliased edges, so M is blocked."""
    h, w = IMAGE_SHAPE
    b, a = FRAME_ARGS[0], FRAME_ARGS[2]
    y = (np.arange(w) + 0.5) * b / w  # lateral from the left edge [m]
    z = a - (np.arange(h) + 0.5) * a / h  # altitude [m]
    yy, zz = np.meshgrid(y, z)
    crown = ((yy - 8.0) / 3.2) ** 2 + ((zz - 11.0) / 2.4) ** 2
    img = np.clip((1.0 - crown) * 8.0, 0.0, 1.0)  # soft edge over a few pixels
    trunk = (np.abs(yy - 8.0) < 0.35) & (zz < 9.0)
    img[trunk] = 1.0
    return np.round(img * 255.0) / 255.0  # 8-bit grey levels


@measurement("avoid_ms")
def avoid_ms(opts: Options) -> dict[str, float]:
    """One decision on the 640 × 480 image, resampling to Γ and its sub-cells included."""
    from eaoa.avoidance import decide
    from eaoa.frontal.frame import make_frame
    from eaoa.frontal.image import heatmap_from_array

    frame = make_frame(*FRAME_ARGS)
    img = frame_image()  # validated once, as `heatmap_from_file` does after reading
    out = {}
    for strategy in ("paper", "optimal"):

        def once(strategy=strategy):
            hm = heatmap_from_array(img, frame, check=False)
            return decide(hm, *DRONE, strategy=strategy, max_growth=0)

        d = once()
        assert d.blocked and d.found, "the benchmark frame must need a detour"
        out[strategy] = median_ms(once, opts)
    return out


@measurement("read_ms")
def read_ms(opts: Options) -> float:
    """One full read of the same image (``np.sum``), the yardstick of the avoid target."""
    img = frame_image()
    return median_ms(lambda: np.sum(img), opts)


@measurement("resample_ms")
def resample_ms(opts: Options) -> float:
    """`area_resample` of the same image onto Γ's sub-cells alone: the part of ``avoid_ms``
    that reads the image (the rest is the decision on Γ, whatever the image's size)."""
    from eaoa.frontal.frame import make_frame
    from eaoa.frontal.image import area_resample

    frame = make_frame(*FRAME_ARGS)
    img = frame_image()
    return median_ms(lambda: area_resample(img, 2 * frame.rows, 2 * frame.cols), opts)


def _scene_obstacles() -> list:
    """Ten obstacles in view of a frame on P = the plane y = 0, the track along +y through x = 0:
    the paper's four kinds (palm, signboard, tree, building) and six more."""
    from eaoa.scene.solids import Box, Cylinder, Palm, Plate, Tree

    return [
        Palm(x=0.5, y=2.0, top=15.0, trunk_radius=0.3, crown_radius=3.0, crown_base=12.0),
        Plate(
            x=-3.0,
            y=5.0,
            width=6.0,
            thickness=0.2,
            yaw=0.0,
            bottom=9.0,
            top=13.0,
            posts=(-2.5, 2.5),
        ),
        Tree(x=4.0, y=-3.0, top=11.6, trunk_radius=0.25, crown_radius=2.0, crown_base=6.0),
        Box(footprint_xy=((5.0, 6.0), (12.0, 6.0), (12.0, 14.0), (5.0, 14.0)), base=0.0, top=20.0),
        Cylinder(x=-6.0, y=-5.0, radius=0.15, base=0.0, top=9.0),
        Cylinder(x=-1.5, y=8.0, radius=0.2, base=0.0, top=7.0),
        Tree(x=-7.0, y=3.0, top=8.0, trunk_radius=0.2, crown_radius=1.5, crown_base=4.0),
        Palm(x=6.5, y=-8.0, top=12.0, trunk_radius=0.25, crown_radius=2.5, crown_base=10.0),
        Box(
            footprint_xy=((-8.0, -10.0), (-5.0, -10.0), (-5.0, -7.0), (-8.0, -7.0)),
            base=0.0,
            top=5.0,
        ),
        Plate(x=2.0, y=-6.0, width=3.0, thickness=0.1, yaw=10.0, bottom=2.0, top=4.0),
    ]


@measurement("heatmap_ms")
def heatmap_ms(opts: Options) -> float:
    """One heatmap rendered from the scene (10 obstacles in view, 2×2 sub-cells, exact areas)."""
    from eaoa.frontal.frame import make_frame
    from eaoa.frontal.heatmap import heatmap_from_scene

    frame = make_frame(*FRAME_ARGS)
    obstacles = _scene_obstacles()
    args = dict(origin_xy=(0.0, 0.0), direction_xy=(0.0, 1.0), span=(-11.5, 11.5), clearance=0.5)
    hm = heatmap_from_scene(frame, obstacles, **args)
    assert np.count_nonzero(hm.values) > 0, "the obstacles must be in view"
    return median_ms(lambda: heatmap_from_scene(frame, obstacles, **args), opts)


# --- whole missions ------------------------------------------------------------------------

PAPER_METHODS = ("eaoa", "eaoa-optimal", "basic", "discard", "flyover")  #: all but egcpp
SCALING = ((500.0, 62), (1000.0, 250), (1500.0, 562), (2000.0, 1000))  #: (side [m], obstacles)
SEED = 2020


def median_s(fn: Callable[[], Any], repeats: int, warmup: int = 1) -> float:
    """Median wall time of ``fn()`` over ``repeats`` calls after ``warmup`` calls [s]."""
    return median_ms(fn, Options(repeats=repeats, warmup=warmup)) / 1e3


def _mission_repeats(opts: Options) -> int:
    return 3 if opts.repeats < 100 else 7


_SQUARE_S: dict[tuple, float] = {}  #: (side, obstacles, repeats, method) -> seconds


def _square_s(side: float, count: int, repeats: int, method: str = "eaoa") -> tuple[int, float]:
    """(kept cells, median seconds) of `compare(square, [method])`, measured once per run."""
    from scenarios import square_scenario

    sc = square_scenario(side, count, SEED)
    res = _plan(sc, [method])
    assert res.outcomes[method].result.blocked_cells > 0, "the obstacles must be met"
    key = (side, count, repeats, method)
    if key not in _SQUARE_S:
        _SQUARE_S[key] = median_s(lambda: _plan(sc, [method]), repeats)
    return int(res.coverage.grid.kept.sum()), _SQUARE_S[key]


def _plan(scenario, methods) -> Any:
    from eaoa.pipeline import compare

    return compare(scenario, list(methods))


@measurement("plan_2km_s")
def plan_2km_s(opts: Options) -> float:
    """`compare(scenario, ["eaoa"])` on the 2 km × 2 km square, 20 m cells, 1 000 obstacles:
    phase 1 + planning + metrics with coverage (scenario generation excluded)."""
    return _square_s(2000.0, 1000, _mission_repeats(opts))[1]


@measurement("plan_2km_energy")
def plan_2km_energy(opts: Options) -> dict[str, float]:
    """SPEC §12/§18: `compare(scenario, ["eaoa-energy"])` on the 2 km square of `plan_2km_s`:
    ``seconds`` (median) and ``ratio`` to `plan_2km_s` measured in the same run (target ≤ 3)."""
    secs = _square_s(2000.0, 1000, _mission_repeats(opts), "eaoa-energy")[1]
    analytic = _square_s(2000.0, 1000, _mission_repeats(opts))[1]
    return {"seconds": secs, "ratio": secs / analytic}


@measurement("plan_2km_dsm")
def plan_2km_dsm(opts: Options) -> dict[str, float]:
    """SPEC §16: the 2 km square of `plan_2km_s` with its 1 000 solids replaced by 1 000 real
    surface patches (AHN DSM, 1 m cells, exact raster prisms) at the same points:
    ``seconds`` (`compare(scenario, ["eaoa"])`, median), ``ratio`` to `plan_2km_s` (target ≤ 2),
    ``blocks`` and ``cells`` of the raster."""
    from scenarios import dsm_square_scenario

    sc, blocks, cells = dsm_square_scenario(2000.0, 1000, SEED)
    res = _plan(sc, ["eaoa"])
    assert res.outcomes["eaoa"].result.blocked_cells > 0, "the patches must be met"
    secs = median_s(lambda: _plan(sc, ["eaoa"]), _mission_repeats(opts))
    analytic = _square_s(2000.0, 1000, _mission_repeats(opts))[1]
    return {"seconds": secs, "ratio": secs / analytic, "blocks": float(blocks),
            "cells": float(cells)}


@measurement("plan_2km_terrain")
def plan_2km_terrain(opts: Options) -> dict[str, float]:
    """SPEC §16 terrain following: the 2 km square of `plan_2km_s` over rolling ground (a smooth
    synthetic DTM of 2 m cells, 1 001 × 1 001, hills of ±15 m, slopes up to about 0.25):
    ``seconds`` (`compare(scenario, ["eaoa"])`: the planner works in the ground-following frame,
    with the clearance grown by 1/σ(slope)), ``ratio`` to `plan_2km_s`, ``follow_s`` (the
    eaoa path cut to follow the ground within 0.1 m, `eaoa.terrain.ground.follow_ground`),
    ``vertices`` and ``followed`` (its vertex count before and after)."""
    from dataclasses import replace

    from eaoa.terrain.ground import Ground, follow_ground
    from eaoa.terrain.local import LocalGrid
    from scenarios import square_scenario

    sc = square_scenario(2000.0, 1000, SEED)
    x0, y0 = sc.area.bounds[:2]
    grid = LocalGrid(x0 - 1.0, y0 - 1.0, 2.0, 1001, 1001)
    xc, yc = grid.centres()
    X, Y = np.meshgrid(xc, yc)
    dtm = 100.0 + 15.0 * np.sin(X / 190.0) * np.cos(Y / 230.0) + 4.0 * np.sin((X + Y) / 60.0)
    ground = Ground.build(grid, dtm, sc.home_xy, "synthetic hills")
    sc = replace(sc, terrain=ground, uav=replace(
        sc.uav, clearance=sc.uav.clearance * ground.clearance_factor))
    res = _plan(sc, ["eaoa"])
    path = res.outcomes["eaoa"].result.path.merged()
    secs = median_s(lambda: _plan(sc, ["eaoa"]), _mission_repeats(opts))
    follow = median_s(lambda: follow_ground(path.points, path.kinds, ground),
                      _mission_repeats(opts))
    followed = len(follow_ground(path.points, path.kinds, ground)[0])
    analytic = _square_s(2000.0, 1000, _mission_repeats(opts))[1]
    return {"seconds": secs, "ratio": secs / analytic, "follow_s": follow,
            "vertices": float(len(path)), "followed": float(followed),
            "max_slope": ground.max_slope}


@measurement("paper_all_s")
def paper_all_s(opts: Options) -> float:
    """Both built-in paper scenarios, every method but egcpp, each `compare` call including
    phase 1 and the metrics with coverage (loading the scenario files excluded)."""
    from eaoa.scenario.load import load_scenario

    scenarios = [load_scenario("paper-1"), load_scenario("paper-2")]

    def once():
        for sc in scenarios:
            _plan(sc, PAPER_METHODS)

    return median_s(once, 3 * _mission_repeats(opts), warmup=2)


@measurement("scaling")
def scaling(opts: Options) -> list[list[float]]:
    """[kept cells, obstacles, seconds] of `plan_2km_s`'s job over squares of growing side,
    obstacles scaled with the area (the 2 km figure is `plan_2km_s`'s own)."""
    out = []
    for side, count in SCALING:
        cells, secs = _square_s(side, count, _mission_repeats(opts))
        out.append([cells, count, secs])
    return out


@measurement("scaling_energy")
def scaling_energy(opts: Options) -> list[list[float]]:
    """`scaling` for `eaoa-energy` (issue #23): [kept cells, obstacles, seconds, ratio to
    `eaoa` on the same square in the same run]; the 2 km row is `plan_2km_energy`'s."""
    out = []
    for side, count in SCALING:
        cells, secs = _square_s(side, count, _mission_repeats(opts), "eaoa-energy")
        out.append([cells, count, secs, secs / _square_s(side, count, _mission_repeats(opts))[1]])
    return out


@measurement("pictures_1km_s")
def pictures_1km_s(opts: Options) -> float:
    """Every picture and ``index.html`` of `plan --out` (`write_pictures`) for the 1 km × 1 km
    square with 200 obstacles, method eaoa (planning excluded; issue #13: ≤ 5 s)."""
    import tempfile

    from eaoa.app.outputs import write_pictures
    from scenarios import square_scenario

    comparison = _plan(square_scenario(1000.0, 200, SEED), ["eaoa"])
    cpu: list[float] = []

    def once(tmp: str) -> None:
        t0 = time.process_time()
        write_pictures(tmp, comparison)
        cpu.append(time.process_time() - t0)

    with tempfile.TemporaryDirectory() as tmp:
        wall = median_s(lambda: once(tmp), 1 if opts.repeats < 100 else 3)
    _PICTURES_CPU.append(statistics.median(cpu[1:]))  # the warm-up call left out
    return wall


_PICTURES_CPU: list[float] = []


@measurement("pictures_1km_cpu_s")
def pictures_1km_cpu_s(opts: Options) -> float:
    """The CPU time of `pictures_1km_s`'s calls (this process only: on a machine shared with
    other jobs it is the figure that stays comparable) [s]."""
    if not _PICTURES_CPU:
        pictures_1km_s(opts)
    return _PICTURES_CPU[-1]


#: The LiDAR sample of ``shared/data`` beside the checkout or further up (laspy's Autzen trim,
#: about 110 k points).
AUTZEN_TRIM = next((p / "shared" / "data" / "terrain" / "autzen_trim.laz"
                    for p in Path(__file__).resolve().parents[1:]
                    if (p / "shared" / "data" / "terrain" / "autzen_trim.laz").is_file()),
                   Path("shared/data/terrain/autzen_trim.laz"))


def lidar_field_scenario():
    """An 85 m × 75 m field on the plateau by Autzen Stadium over the `AUTZEN_TRIM` cloud
    (class 1 at 2 m cells), home on the river bank 30 m south of it (issue 24, item 10): the
    take-off transit and the detours are routed round the cloud's blocks. None without the file."""
    from eaoa.scenario.load import parse_scenario

    if not AUTZEN_TRIM.is_file():
        return None
    doc = {
        "name": "autzen-85x75",
        "area": {"polygon": [[-100, 30], [-15, 30], [-15, 105], [-100, 105]]},
        "origin": {"lat": 44.05035034889137, "lon": -123.07106638409968, "alt": 125.3},
        "uav": {"altitude": 12, "speed": 8, "rotation_rate": 30, "width": 0.69, "height": 0.375,
                "clearance": 2.0, "max_altitude": 50},
        "frame": {"h_min": 0, "h_max": 30, "max_growth": 3},
        "obstacles": [{"source": "lidar", "file": str(AUTZEN_TRIM.resolve()), "classes": [1],
                       "resolution": 2.0}],
    }
    return parse_scenario(doc, Path(__file__).resolve().parent / "autzen-85x75.yaml")


@measurement("plan_lidar_85x75_s")
def plan_lidar_85x75_s(opts: Options) -> dict[str, float] | None:
    """`compare` per method (eaoa, flyover) on `lidar_field_scenario` [s], wall and CPU
    (``*_cpu``; the machine may be shared); None without ``../shared/data``."""
    sc = lidar_field_scenario()
    if sc is None:
        return None
    out: dict[str, float] = {}
    repeats = 1 if opts.repeats < 100 else 3
    for m in ("eaoa", "flyover"):
        cpu: list[float] = []

        def once(m=m, cpu=cpu):
            t = time.process_time()
            _plan(sc, [m])
            cpu.append(time.process_time() - t)

        out[m] = round(median_s(once, repeats, warmup=0), 3)
        out[f"{m}_cpu"] = round(statistics.median(cpu), 3)
    return out


def _survey_wpl(path: Path, n: int = 10_000) -> None:
    """A QGC WPL 110 lawnmower survey of `n` waypoints (200 m sweeps 5 m apart, 30 m up)
    near Pisa, with take-off, one speed change and RTL."""
    k = np.arange(n)
    east = np.where((k // 2) % 2 == 0, np.where(k % 2 == 0, 0.0, 200.0), np.where(k % 2 == 0, 200.0, 0.0))
    north = (k // 2) * 5.0
    lat0, lon0 = 43.7159, 10.4613
    lat = lat0 + np.degrees(north / 6_371_008.8)
    lon = lon0 + np.degrees(east / (6_371_008.8 * np.cos(np.radians(lat0))))
    lines = ["QGC WPL 110", f"0\t1\t0\t16\t0\t0\t0\t0\t{lat0:.8f}\t{lon0:.8f}\t0\t1",
             "1\t0\t3\t22\t0\t0\t0\t0\t0\t0\t30\t1", "2\t0\t3\t178\t1\t8\t-1\t0\t0\t0\t0\t1"]
    lines += [f"{i + 3}\t0\t3\t16\t0\t0\t0\t0\t{a:.8f}\t{b:.8f}\t30\t1" for i, (a, b) in enumerate(zip(lat, lon, strict=True))]
    lines.append(f"{n + 3}\t0\t3\t20\t0\t0\t0\t0\t0\t0\t0\t1")
    path.write_text("\n".join(lines) + "\n")


_FLY_CPU: dict[str, float] = {}


@measurement("fly_10k_ms")
def fly_10k_ms(opts: Options) -> dict[str, float]:
    """`eaoa fly` on a 10 000-waypoint mission (SPEC §12 target ≤ 25 ms): reading the WPL file,
    the route, the jerk-limited trajectory, the energy integral and the JSON document, per
    built-in vehicle (pass-through iris-plus, stop-at-waypoints m100). The file is written once.
    Wall time; `fly_10k_cpu_ms` is the same calls' CPU time (comparable on a shared machine)."""
    import tempfile

    from eaoa.flight.fly import fly_mission
    from eaoa.flight.mission import read_mission
    from eaoa.flight.vehicle import load_vehicle

    repeats = max(5, opts.repeats // 20)
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        wpl = Path(tmp) / "survey.waypoints"
        _survey_wpl(wpl)
        for name in ("iris-plus", "m100"):
            v = load_vehicle(name)
            fly_mission(read_mission(wpl), v).as_json()  # warm-up
            wall, cpu = [], []
            for _ in range(repeats):
                t0, c0 = time.perf_counter(), time.process_time()
                fly_mission(read_mission(wpl), v).as_json()
                wall.append(time.perf_counter() - t0)
                cpu.append(time.process_time() - c0)
            out[name] = 1000.0 * statistics.median(wall)
            _FLY_CPU[name] = 1000.0 * statistics.median(cpu)
    return out


@measurement("fly_10k_cpu_ms")
def fly_10k_cpu_ms(opts: Options) -> dict[str, float]:
    """CPU time [ms] of `fly_10k_ms`'s calls (measured with it)."""
    if not _FLY_CPU:
        fly_10k_ms(opts)
    return dict(_FLY_CPU)


def run(quick: bool = False, only: list[str] | None = None) -> dict[str, Any]:
    """Every registered measurement (or the ``only`` ones), in registration order."""
    opts = Options(repeats=30, warmup=3) if quick else Options(repeats=300, warmup=20)
    return {key: fn(opts) for key, fn in MEASUREMENTS.items() if not only or key in only}


def _targets(doc: dict[str, Any]) -> list[tuple[str, float, str, bool]]:
    """(target, measured, unit, passed) of every SPEC §12 target whose figure is in ``doc``."""
    rows = []
    if "avoid_ms" in doc:
        worst = max(doc["avoid_ms"].values())
        rows.append(("avoid ≤ 1 ms (worse strategy)", worst, "ms", worst <= 1.0))
        if "read_ms" in doc:
            ratio = worst / doc["read_ms"]
            rows.append(("avoid ≤ 2 × read", ratio, "×", ratio <= 2.0))
    if "heatmap_ms" in doc:
        rows.append(("heatmap ≤ 3 ms", doc["heatmap_ms"], "ms", doc["heatmap_ms"] <= 3.0))
    if "plan_2km_s" in doc:
        rows.append(("2 km, 1 000 obstacles, eaoa ≤ 1.5 s", doc["plan_2km_s"], "s",
                     doc["plan_2km_s"] <= 1.5))
    if "plan_2km_energy" in doc:
        r = doc["plan_2km_energy"]["ratio"]
        rows.append(("2 km, eaoa-energy ≤ 3 × eaoa", r, "×", r <= 3.0))
    if "plan_2km_dsm" in doc:
        r = doc["plan_2km_dsm"]["ratio"]
        rows.append(("2 km DSM patches ≤ 2 × the same count analytic", r, "×", r <= 2.0))
    if "fly_10k_ms" in doc:
        worst = max(doc["fly_10k_ms"].values())
        rows.append(("eaoa fly, 10 000 waypoints ≤ 25 ms", worst, "ms", worst <= 25.0))
    if "fly_10k_cpu_ms" in doc:
        worst = max(doc["fly_10k_cpu_ms"].values())
        rows.append(("eaoa fly, 10 000 waypoints ≤ 25 ms (CPU)", worst, "ms", worst <= 25.0))
    if "paper_all_s" in doc:
        rows.append(("both paper scenarios, all but egcpp ≤ 0.2 s", doc["paper_all_s"], "s",
                     doc["paper_all_s"] <= 0.2))
    if "pictures_1km_s" in doc:
        rows.append(("pictures of 1 km², 200 obstacles ≤ 5 s", doc["pictures_1km_s"], "s",
                     doc["pictures_1km_s"] <= 5.0))
    return rows


def _table(doc: dict[str, Any]) -> str:
    lines = ["figure            value"]
    for key, value in doc.items():
        if key == "scaling":
            lines.append("scaling           cells  obstacles  seconds")
            lines += [f"                  {c:>5}  {o:>9}  {t:7.3f}" for c, o, t in value]
        elif key == "scaling_energy":
            lines.append("scaling_energy    cells  obstacles  seconds  × eaoa")
            lines += [f"                  {c:>5}  {o:>9}  {t:7.3f}  {r:6.2f}" for c, o, t, r in value]
        elif value is None:
            lines.append(f"{key:<17} (not measured: its data is missing)")
        elif isinstance(value, dict):
            inner = ", ".join(f"{k} {v:.4g}" for k, v in value.items())
            lines.append(f"{key:<17} {inner}")
        else:
            lines.append(f"{key:<17} {value:.4g}")
    lines.append("")
    lines.append(f"{'target':<46} {'measured':>10}  result")
    for name, value, unit, ok in _targets(doc):
        lines.append(f"{name:<46} {value:>8.3f} {unit:<2} {'PASS' if ok else 'FAIL'}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repetitions")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument(
        "--only", action="append", choices=list(MEASUREMENTS), help="measure only this key"
    )
    parser.add_argument(
        "--compare", metavar="REF",
        help="also run the bench of git ref REF, alternating with this tree's, and print ratios")
    parser.add_argument("--rounds", type=int, default=1,
                        help="with --compare: alternating runs of each side (medians)")
    args = parser.parse_args(argv)
    if args.compare:
        from compare import compare, table

        passed = [*(["--quick"] if args.quick else []),
                  *(a for key in args.only or [] for a in ("--only", key))]
        doc = compare(args.compare, passed, rounds=args.rounds)
        sys.stdout.write(json.dumps(doc) + "\n" if args.json else table(doc) + "\n")
        return 0
    doc = run(quick=args.quick, only=args.only)
    if args.json:
        sys.stdout.write(json.dumps(doc) + "\n")
        return 0
    print(_table(doc))
    return 0


if __name__ == "__main__":
    sys.exit(main())
