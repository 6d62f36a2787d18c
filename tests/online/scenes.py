"""Tiny scenes for the online tests: one sweep line 4 m wide, flown at 5 m; the camera small
and slow, so a whole flight costs well under a second."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml

from eaoa.online.run import simulate
from eaoa.online.types import CameraSpec
from eaoa.online.world import build_world
from eaoa.scenario import load_scenario

#: 96 x 72 pixels, 87°, 20 m, 10 Hz: the pooled 24 x 18 points still see a 0.3 m pole at 10 m.
CAMERA = CameraSpec(96, 72, 87.0, 20.0, 10.0)


def scenario_file(tmp: Path, obstacles=(), length: float = 40.0, name: str = "line",
                  origin: bool = False) -> Path:
    doc = {"name": name, "area": {"polygon": [[0, 0], [length, 0], [length, 4], [0, 4]]},
           "uav": {"altitude": 5.0, "speed": 4.0, "clearance": 0.5, "max_altitude": 20.0},
           "grid": {"cell_width": 4, "cell_length": 4}, "frame": {"h_min": 1.0, "h_max": 12.0},
           "obstacles": list(obstacles)}
    if origin:
        doc["origin"] = {"lat": 43.7, "lon": 10.4, "alt": 12.0}
    p = tmp / f"{name}.yaml"
    p.write_text(yaml.safe_dump(doc))
    return p


def obstacle_file(tmp: Path, obstacles, name: str) -> Path:
    p = tmp / f"{name}.yaml"
    p.write_text(yaml.safe_dump({"obstacles": list(obstacles)}))
    return p


def fly(tmp: Path, *, known=(), unknown=(), moving=(), noise: float = 0.0, seed: int = 0,
        baselines: bool = False, camera: CameraSpec = CAMERA, length: float = 40.0):
    sc = load_scenario(scenario_file(tmp, known, length))
    u = obstacle_file(tmp, unknown, "unknown") if unknown else None
    m = obstacle_file(tmp, moving, "moving") if moving else None
    world = build_world(sc, unknown=u, moving=m, seed=seed)
    cam = CameraSpec(camera.width, camera.height, camera.hfov_deg, camera.range_m,
                     camera.rate_hz, noise)
    return simulate(sc, world, camera=cam, seed=seed, baselines=baselines)


def independent_clearance(run) -> np.ndarray:
    """Each flown sample's least distance to the true world, every solid's own ``distance``
    (a moving one moved to where it is at the sample's time)."""
    s = run.online.samples
    d = np.full(len(s), np.inf)
    for solid in run.world.static:
        d = np.minimum(d, solid.distance(s[:, 1:]))
    for m in run.world.moving:
        p = s[:, 1:].copy()
        p[:, :2] -= m.offset(s[:, 0])
        d = np.minimum(d, m.solid.distance(p))
    return d
