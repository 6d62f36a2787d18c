"""The batch's ``sim:`` tasks (SPEC §19, the noise study): a scene flown closed-loop.

With a ``sim:`` block in the config, each (scene, method, noise level) is one task: the scene's
mission is planned on its map by the method (of the `eaoa` family: a frontal decision to fly
online), then flown by `eaoa.online.run.simulate` with a depth camera of that noise among
obstacles the map does not have, drawn here on the scene's phase-1 path:

- **pop-ups** (``unknown``, a count range per scene): upright cylinders standing on the path —
  at a point drawn uniformly along its middle 70 %, moved up to a quarter cell sideways —
  radius 0.3…1.0 m, from the ground to 1…6 m above the flight altitude;
- **movers** (``moving``, a count range): cylinders of radius 0.3…0.6 m crossing the path at
  right angles from 8…15 m to its side at 0.5…1.5 m/s, aimed at a point drawn like a pop-up's.

The drawing depends on the scene's seed only, so every noise level and every method meets the
same obstacles. A row gives the online flight's figures (``time_s``, ``energy_kj``,
``coverage``, ``min_clearance_m``) and the study's: ``noise``, ``collisions`` (samples inside
an obstacle's true solid), ``replans`` (detours and hovers), ``completed`` (back home),
``extra_energy_pct`` (against the offline plan that knew every static obstacle) and
``coverage_gap_pp`` (its coverage less the online flight's, percentage points).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from eaoa.online.run import parse_camera, simulate
from eaoa.online.world import build_world

__all__ = ["SIM_COLUMNS", "draw_obstacles", "sim_row"]

#: The columns a sim task fills beside the plan columns (None in a plan task's row).
SIM_COLUMNS: dict[str, str] = {
    "noise": "float64", "collisions": "int64", "replans": "int64", "completed": "bool_",
    "extra_energy_pct": "float64", "coverage_gap_pp": "float64", "popups": "int64",
    "movers": "int64",
}


def _along(path: np.ndarray, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Points at arclengths ``s`` of the 2-D polyline ``path`` and the unit direction there."""
    seg = np.diff(path, axis=0)
    length = np.hypot(seg[:, 0], seg[:, 1])
    keep = length > 1e-9
    seg, length, start = seg[keep], length[keep], path[:-1][keep]
    cum = np.concatenate([[0.0], np.cumsum(length)])
    k = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(length) - 1)
    u = seg[k] / length[k, None]
    return start[k] + u * (s - cum[k])[:, None], u


def draw_obstacles(path_xy: np.ndarray, altitude: float, cell_width: float, seed: int,
                   unknown: tuple[int, int], moving: tuple[int, int]
                   ) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    """The pop-ups and movers of one scene (module doc) as obstacle specs of the ``--unknown``
    and ``--moving`` files (SPEC §19)."""
    rng = np.random.default_rng(np.random.SeedSequence([int(seed), 19, 6]))
    path = np.asarray(path_xy, dtype=float)[:, :2]
    total = float(np.hypot(*np.diff(path, axis=0).T).sum()) if len(path) > 1 else 0.0
    n_pop = int(rng.integers(unknown[0], unknown[1] + 1))
    n_mov = int(rng.integers(moving[0], moving[1] + 1))
    if total <= 0.0:
        return [], []
    s = rng.uniform(0.15, 0.85, size=n_pop + n_mov) * total
    at, u = _along(path, s)
    side = np.column_stack([-u[:, 1], u[:, 0]])
    at = at + side * rng.uniform(-0.25, 0.25, size=(len(s), 1)) * cell_width
    pops = [{"type": "cylinder", "x": round(float(p[0]), 3), "y": round(float(p[1]), 3),
             "radius": round(float(rng.uniform(0.3, 1.0)), 3), "base": 0.0,
             "top": round(float(altitude + rng.uniform(1.0, 6.0)), 3)} for p in at[:n_pop]]
    movers = []
    for p, n in zip(at[n_pop:], side[n_pop:], strict=True):
        sign = 1.0 if rng.random() < 0.5 else -1.0
        start = p + sign * n * rng.uniform(8.0, 15.0)
        v = -sign * n * rng.uniform(0.5, 1.5)
        movers.append({"type": "cylinder", "x": round(float(start[0]), 3),
                       "y": round(float(start[1]), 3),
                       "radius": round(float(rng.uniform(0.3, 0.6)), 3), "base": 0.0,
                       "top": round(float(altitude + rng.uniform(1.0, 6.0)), 3),
                       "velocity": [round(float(v[0]), 3), round(float(v[1]), 3)]})
    return pops, movers


def sim_row(scenario, coverage, method: str, scene_seed: int, sim: dict[str, Any]) -> dict[str, Any]:
    """The row values of one sim task: ``scenario`` (parsed) with phase 1's ``coverage`` flown
    by ``method`` at ``sim["noise"]`` (the config's ``sim:`` block, with its noise level)."""
    grid = coverage.grid
    pops, movers = draw_obstacles(coverage.path.points, scenario.uav.altitude,
                                  float(grid.cell_width), scene_seed,
                                  tuple(sim["unknown"]), tuple(sim["moving"]))
    world = build_world(scenario, map_error=float(sim["map_error"]), seed=int(scene_seed),
                        unknown=pops, moving=movers)
    run = simulate(scenario, world, method=method,
                   camera=parse_camera(sim.get("camera"), float(sim["noise"])),
                   seed=int(scene_seed), baselines=False)
    f = run.online.figures
    off = run.offline.figures if run.offline is not None else None
    extra = (100.0 * (f.energy_kj / off.energy_kj - 1.0)
             if off is not None and off.energy_kj > 0 else None)
    gap = (100.0 * (off.coverage - f.coverage)
           if off is not None and off.coverage is not None and f.coverage is not None else None)
    return {"time_s": f.time_s, "energy_kj": f.energy_kj, "coverage": f.coverage,
            "min_clearance_m": f.min_clearance_m, "noise": float(sim["noise"]),
            "collisions": int(f.collisions), "replans": int(f.replans),
            "completed": bool(run.online.completed),
            "extra_energy_pct": None if extra is None or not math.isfinite(extra) else extra,
            "coverage_gap_pp": gap, "popups": len(pops), "movers": len(movers),
            "warnings": list(run.warnings)}
