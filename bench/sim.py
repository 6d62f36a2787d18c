"""Benchmarks of the online loop (SPEC §19): `python bench/sim.py [--quick] [--json]`.

- ``render_ms``: one exact 640 × 480 depth frame of a street scene (a building filling a third
  of the view, trees, poles, a signboard) by `eaoa.online.camera` — target ≤ 20 ms;
- ``perception_decision_ms``: what runs on the vehicle per 640 × 480 frame: pooling and
  back-projection, the surface grouping and tracking, the block test, and — the worst case —
  the method's decision on the frontal heatmap Γ (the `eaoa` strategy) — target ≤ 5 ms median;
- ``flight_frames_640x480``: the onboard time of every frame of a whole closed-loop flight
  (`eaoa.online.run.simulate` with the default 640 × 480 camera: the online tests' 40 m line at
  5 m, a pop-up pole on it) — the median per frame is SPEC §19's figure (target ≤ 5 ms; most
  frames see the way clear and decide nothing), the 99th percentile its deciding frames;
- ``scaling``: whole closed-loop flights (`simulate`, the eaoa flight alone) over the plan
  bench's synthetic squares of side 60–200 m at its obstacle density: flight time, frames, wall
  and CPU seconds, CPU ms per frame (``--quick``: the two smaller squares);
- ``raycast``: the analytic ray cast against the same boxes as triangles cast by trimesh with
  Embree (``embreex``) and by trimesh's own numpy intersector, with the largest depth
  difference to the analytic one (the exact reference).

Medians of repeated calls after a warm-up; wall (``time.perf_counter``) and CPU
(``time.process_time``) times, one thread (numpy's element-wise work is single-threaded).
On a shared machine the CPU time is the figure to read.
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from eaoa.online.camera import render_depth, sensor
from eaoa.online.onboard import LoopOptions, Onboard
from eaoa.online.perception import pooled_points
from eaoa.online.types import CameraSpec, DepthFrame, Pose
from eaoa.scene.solids import Box, Cylinder, Plate, Tree


def _street():
    return [
        Box(((8, -3), (14, -3), (14, 4), (8, 4)), 0, 14, name="building"),
        Tree(6, -5, 9, 0.25, 2.2, 3.5), Tree(11, 7, 10, 0.3, 2.8, 4.0), Tree(16, -8, 8, 0.25, 2.0, 3.0),
        Cylinder(4, 2.5, 0.15, 0, 9), Cylinder(5, -2.0, 0.15, 0, 9), Cylinder(17, 1, 0.2, 0, 10),
        Plate(5, 5, 3, 0.15, 20, 2.5, 4.5, (-1.2, 1.2)),
        Box(((18, -4), (24, -4), (24, 0), (21, 2), (18, 0)), 0, 7),
    ]


def _time(fn, repeats: int, warmup: int = 2) -> tuple[float, float]:
    for _ in range(warmup):
        fn()
    wall, cpu = [], []
    for _ in range(repeats):
        w, c = time.perf_counter(), time.process_time()
        fn()
        wall.append((time.perf_counter() - w) * 1e3)
        cpu.append((time.process_time() - c) * 1e3)
    return statistics.median(wall), statistics.median(cpu)


def render_ms(repeats: int) -> dict:
    cam = CameraSpec()
    placed = [(s, (0.0, 0.0)) for s in _street()]
    o, yaw = np.array([0.0, 0.5, 5.0]), math.radians(5.0)
    w, c = _time(lambda: render_depth(cam, o, yaw, placed), repeats)
    return {"wall_ms": w, "cpu_ms": c, "target_ms": 20.0}


class _Scenario:  # the few scenario fields the onboard loop reads
    class uav:
        clearance, width, height, max_altitude = 0.5, 0.69, 0.375, 30.0

    class frame:
        h_min, h_max, max_growth = 1.0, 15.0, 3


class _NoMap:
    class scene:
        @staticmethod
        def __len__():
            return 0

    @staticmethod
    def segments_ok(p0, p1):
        return np.ones(len(p0), dtype=bool)


def perception_decision_ms(repeats: int) -> dict:
    cam = CameraSpec(noise=0.002)
    placed = [(s, (0.0, 0.0)) for s in _street()]
    o, yaw = np.array([0.0, 0.5, 5.0]), math.radians(5.0)
    depth = sensor(render_depth(cam, o, yaw, placed), cam, np.random.default_rng(0))
    frame = DepthFrame(Pose(o, yaw, 0.0), depth, cam)
    scene = type("S", (), {"__len__": lambda self: 0})()
    checker = type("C", (), {"scene": scene, "segments_ok": staticmethod(_NoMap.segments_ok)})()
    board = Onboard(_Scenario, checker, None, cam, LoopOptions())
    path = np.array([o, [40.0, 0.5, 5.0]])
    t = [0.0]

    def onboard(decide: bool):
        t[0] += 1.0 / cam.rate_hz
        pts = pooled_points(frame)
        movers = board.track(pts, t[0])
        found = board.blocked(pts, path, movers, t[0], 4.0)
        if decide and found is not None:
            board.targets(pts, found[1], 5.0, movers, t[0], 4.0)

    w, c = _time(lambda: onboard(False), repeats)
    wd, cd = _time(lambda: onboard(True), repeats)
    return {"perception_wall_ms": w, "perception_cpu_ms": c, "with_decision_wall_ms": wd,
            "with_decision_cpu_ms": cd, "target_ms": 5.0}


def flight_frames_ms() -> dict:
    """Per-frame onboard time over one closed-loop flight (module doc): median and p99 [ms]."""
    import tempfile

    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    from tests.online.scenes import obstacle_file, scenario_file

    from eaoa.online.run import simulate
    from eaoa.online.world import build_world
    from eaoa.scenario import load_scenario

    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        sc = load_scenario(scenario_file(d))
        pop = obstacle_file(d, [{"type": "cylinder", "x": 20, "y": 2.0, "radius": 0.5, "base": 0,
                                 "top": 9}], "pop")
        run = simulate(sc, build_world(sc, unknown=pop), camera=CameraSpec(noise=0.002),
                       baselines=False)
    ms = run.online.figures.decision_ms
    return {"median_ms": ms["median"], "p99_ms": ms["p99"], "target_ms": 5.0}


#: (side [m], obstacles) of `scaling`: the plan bench's squares' density (250 per km²), small
#: enough to fly whole (a 200 m square is a 2.5 km flight, about 4 500 frames at 15 Hz)
SIM_SQUARES = ((60.0, 1), (100.0, 2), (140.0, 5), (200.0, 10))


def scaling(quick: bool) -> list[list[float]]:
    """`simulate` (the eaoa flight only, no baselines) on the synthetic squares of
    `bench/scenarios.py`, the default 640 × 480 camera with noise: rows [side m, obstacles,
    flight s, frames, wall s, CPU s, CPU ms per frame] (``--quick``: the two smaller)."""
    from eaoa.online.run import simulate
    from eaoa.online.world import build_world
    from scenarios import square_scenario

    cam = CameraSpec(noise=0.002)
    rows = []
    for side, n in SIM_SQUARES[:2] if quick else SIM_SQUARES:
        sc = square_scenario(side, n, 2020)
        world = build_world(sc)
        w, c = time.perf_counter(), time.process_time()
        run = simulate(sc, world, camera=cam, baselines=False)
        wall, cpu = time.perf_counter() - w, time.process_time() - c
        flight = float(run.online.figures.time_s)
        frames = round(flight * cam.rate_hz)
        rows.append([side, float(n), flight, float(frames), wall, cpu, 1e3 * cpu / max(frames, 1)])
    return rows


def raycast(repeats: int) -> dict:
    """The analytic cast against trimesh (Embree and numpy) on boxes: time and agreement."""
    cam = CameraSpec()
    boxes = [Box(((8 + 4 * k, -3 + 2 * (k % 2)), (10 + 4 * k, -3 + 2 * (k % 2)),
                  (10 + 4 * k, 1 + 2 * (k % 2)), (8 + 4 * k, 1 + 2 * (k % 2))), 0, 4 + k) for k in range(5)]
    o, yaw = np.array([0.0, 0.5, 5.0]), math.radians(3.0)
    ref = render_depth(cam, o, yaw, [(b, (0.0, 0.0)) for b in boxes])
    out = {"analytic": dict(zip(("wall_ms", "cpu_ms"), _time(
        lambda: render_depth(cam, o, yaw, [(b, (0.0, 0.0)) for b in boxes]), repeats), strict=True))}
    try:
        import trimesh
    except ImportError:
        return out
    meshes = [trimesh.creation.box(bounds=np.reshape(b.bounds(), (2, 3))) for b in boxes]
    mesh = trimesh.util.concatenate(meshes)
    from eaoa.online.camera import _rays_world

    dirs = _rays_world(cam, yaw)
    unit = dirs / np.linalg.norm(dirs, axis=1)[:, None]
    origins = np.broadcast_to(o, dirs.shape)

    def cast(intersector):
        loc, idx, _ = intersector.intersects_location(origins, unit, multiple_hits=False)
        d = np.full(len(dirs), np.inf)
        d[idx] = (loc - o) @ np.array([math.cos(yaw), math.sin(yaw), 0.0])
        d[d > cam.range_m] = np.inf
        return d.reshape(ref.shape)

    engines = {}
    try:
        from trimesh.ray.ray_pyembree import RayMeshIntersector as Embree

        engines["embree"] = Embree(mesh)
    except Exception:  # embreex not installed
        pass
    from trimesh.ray.ray_triangle import RayMeshIntersector as Numpy

    engines["trimesh-numpy"] = Numpy(mesh)
    for name, eng in engines.items():
        try:
            got = cast(eng)
        except ImportError as err:  # trimesh's numpy intersector needs rtree
            out[name] = {"skipped": str(err)}
            continue
        both = np.isfinite(got) & np.isfinite(ref)
        w, c = _time(lambda eng=eng: cast(eng), max(1, repeats // 4), warmup=1)
        out[name] = {"wall_ms": w, "cpu_ms": c,
                     "max_depth_diff_m": float(np.abs(got[both] - ref[both]).max()) if both.any() else None,
                     "hit_mismatch_px": int((np.isfinite(got) != np.isfinite(ref)).sum())}
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)
    n = 5 if a.quick else 25
    doc = {"render_640x480": render_ms(n), "perception_decision_640x480": perception_decision_ms(n),
           "flight_frames_640x480": flight_frames_ms(), "raycast": raycast(n),
           "scaling": scaling(a.quick)}
    if a.json:
        print(json.dumps(doc, indent=2))
    else:
        r, p = doc["render_640x480"], doc["perception_decision_640x480"]
        print(f"render 640x480            {r['cpu_ms']:7.2f} ms CPU ({r['wall_ms']:.2f} wall)   target <= 20 ms")
        print(f"perception                {p['perception_cpu_ms']:7.2f} ms CPU ({p['perception_wall_ms']:.2f} wall)")
        print(f"perception + decision     {p['with_decision_cpu_ms']:7.2f} ms CPU ({p['with_decision_wall_ms']:.2f} wall)"
              "   a deciding frame (the worst case)")
        f = doc["flight_frames_640x480"]
        print(f"per frame of a flight     {f['median_ms']:7.2f} ms median wall, p99 {f['p99_ms']:.2f}"
              "   target median <= 5 ms")
        for k, v in doc["raycast"].items():
            if "skipped" in v:
                print(f"raycast {k:17s} skipped: {v['skipped']}")
                continue
            extra = "" if "max_depth_diff_m" not in v else (
                f"  max |Δdepth| {v['max_depth_diff_m']:.2e} m, {v['hit_mismatch_px']} px hit/miss differ")
            print(f"raycast {k:17s} {v['cpu_ms']:7.2f} ms CPU ({v['wall_ms']:.2f} wall){extra}")
        print("scaling   side  obstacles  flight s  frames  wall s  CPU s  CPU ms/frame")
        for side, n, flight, frames, wall, cpu, per in doc["scaling"]:
            print(f"          {side:4.0f}  {n:9.0f}  {flight:8.1f}  {frames:6.0f}  {wall:6.1f}"
                  f"  {cpu:5.1f}  {per:12.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
