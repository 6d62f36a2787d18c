"""Synthetic scenarios of the SPEC §12 benchmarks.

`square_scenario(side_m, n_obstacles, seed)` is a ``side_m`` × ``side_m`` area in local metres
(centred on an origin, so exports would work), 20 m × 20 m cells swept north, and
``n_obstacles`` obstacles of the five analytic kinds (tree, palm, signboard, building, pole). Each
obstacle sits in its own grid cell (cells drawn without replacement), most of them (70 %) within
2 m of the cell's sweep line so that the UAV meets them, the others anywhere within 6 m of it
laterally. Everything is drawn from ``numpy.random.default_rng(seed)``, so a (side, count, seed)
triple always gives the same scenario. The document goes through `parse_scenario`, the loader's
own validation, like a YAML file would.
"""

from __future__ import annotations

from typing import Any

import numpy as np

CELL = 20.0  #: cell width = cell length [m]
KINDS = ("tree", "palm", "plate", "box", "cylinder")
ON_LINE = 0.7  #: fraction of obstacles placed within 2 m of their sweep line


def _obstacle(kind: str, x: float, y: float, rng: np.random.Generator) -> dict[str, Any]:
    """One obstacle document of ``kind`` centred near (x, y), fitting in a 20 m cell [m]."""
    u = rng.uniform
    if kind == "tree":
        top = u(8.0, 14.0)
        return {"type": "tree", "x": x, "y": y, "top": top, "trunk_radius": u(0.2, 0.4),
                "crown_radius": u(1.5, 3.5), "crown_base": u(3.5, top - 2.0)}
    if kind == "palm":
        top = u(10.0, 16.0)
        return {"type": "palm", "x": x, "y": y, "top": top, "trunk_radius": u(0.2, 0.35),
                "crown_radius": u(2.0, 4.0), "crown_base": top - u(1.5, 3.0)}
    if kind == "plate":
        width = u(3.0, 8.0)
        bottom = u(6.0, 9.0)
        half = width / 2.0 - 0.3
        return {"type": "plate", "x": x, "y": y, "width": width, "thickness": 0.2,
                "yaw": u(-20.0, 20.0), "bottom": bottom, "top": bottom + u(2.0, 5.0),
                "posts": [-half, half], "post_radius": 0.08}
    if kind == "box":
        hw, hl = u(2.0, 5.0), u(2.0, 5.0)
        return {"type": "box", "footprint": [[x - hw, y - hl], [x + hw, y - hl],
                                             [x + hw, y + hl], [x - hw, y + hl]],
                "base": 0.0, "top": u(5.0, 25.0)}
    return {"type": "cylinder", "x": x, "y": y, "radius": u(0.1, 0.4), "base": 0.0,
            "top": u(6.0, 15.0)}


def square_document(side_m: float, n_obstacles: int, seed: int = 0) -> dict[str, Any]:
    """The scenario document (the YAML mapping) of `square_scenario`."""
    n = round(side_m / CELL)
    if n * CELL != side_m:
        raise ValueError(f"side_m must be a multiple of {CELL} m, got {side_m}")
    if not 0 <= n_obstacles <= n * n:
        raise ValueError(f"n_obstacles must be in [0, {n * n}], got {n_obstacles}")
    rng = np.random.default_rng(seed)
    half = side_m / 2.0
    cells = rng.choice(n * n, size=n_obstacles, replace=False)
    # sweep lines run north (sweep_angle 90) through the cell centres x = -half + (k + 1/2)·CELL
    cx = -half + (cells % n + 0.5) * CELL
    cy = -half + (cells // n + 0.5) * CELL
    on_line = rng.random(n_obstacles) < ON_LINE
    dx = np.where(on_line, rng.uniform(-2.0, 2.0, n_obstacles), rng.uniform(-6.0, 6.0, n_obstacles))
    dy = rng.uniform(-4.0, 4.0, n_obstacles)
    kinds = rng.choice(len(KINDS), size=n_obstacles)
    obstacles = []
    for i in range(n_obstacles):
        o = _obstacle(KINDS[kinds[i]], float(cx[i] + dx[i]), float(cy[i] + dy[i]), rng)
        o["name"] = f"{o['type']}-{i}"
        obstacles.append(o)
    return {
        "name": f"square-{side_m / 1000:g}km-{n_obstacles}",
        "description": f"synthetic {side_m:g} m square, {n_obstacles} obstacles, seed {seed}",
        "area": {"polygon": [[-half, -half], [half, -half], [half, half], [-half, half]]},
        "origin": {"lat": 43.7160, "lon": 10.4613, "alt": 7.2},
        "uav": {"altitude": 10.5, "speed": 8, "rotation_rate": 30, "width": 0.69,
                "height": 0.375, "clearance": 0.5, "max_altitude": 30},
        "grid": {"cell_width": CELL, "cell_length": CELL, "sweep_angle": 90, "min_coverage": 0.1},
        "frame": {"h_min": 0, "h_max": 15, "width": CELL, "max_growth": 3},
        "obstacles": obstacles,
    }


def square_scenario(side_m: float, n_obstacles: int, seed: int = 0):
    """A validated `eaoa.scenario.types.Scenario` (see the module docstring)."""
    from eaoa.scenario.load import parse_scenario

    doc = square_document(side_m, n_obstacles, seed)
    return parse_scenario(doc, f"<bench {doc['name']}>.yaml")


#: Real surface patches (SPEC §16 benchmark): 10 m × 10 m windows of the AHN suburb DSM shipped
#: with the built-in ``ahn-suburb``, whose tallest cell stands 6–16 m above the derived ground.
PATCH_M = 10
PATCH_RES = 1.0  #: cell size of the benchmark's raster [m] (the 0.5 m DSM, max over 2 × 2)


def _ahn_patches() -> list[np.ndarray]:
    """Height-above-ground patches (PATCH_M × PATCH_M cells of PATCH_RES) of the AHN sample."""
    from eaoa.scenario.load import load_scenario

    sc = load_scenario("ahn-suburb")
    g = sc.obstacles[0].owner.grid
    h = np.where(g.obstacle_mask(), g.top - g.base, 0.0)
    h = h[: h.shape[0] // 2 * 2, : h.shape[1] // 2 * 2]
    h = h.reshape(h.shape[0] // 2, 2, h.shape[1] // 2, 2).max(axis=(1, 3))  # 1 m cells
    out = []
    for i in range(0, h.shape[0] - PATCH_M, PATCH_M):
        for j in range(0, h.shape[1] - PATCH_M, PATCH_M):
            p = h[i : i + PATCH_M, j : j + PATCH_M]
            if 6.0 <= p.max() <= 16.0:
                out.append(p)
    return out


def dsm_square_scenario(side_m: float, n_obstacles: int, seed: int = 0):
    """`square_scenario`'s square with its ``n_obstacles`` solids replaced by as many real
    surface patches (`_ahn_patches`, drawn with the same seed) centred at the same points, as one
    raster of PATCH_RES cells turned into prisms (`eaoa.scene.raster`). Returns
    (scenario, number of raster blocks, number of obstacle cells)."""
    import dataclasses

    from eaoa.scene.raster import HeightGrid, RasterPrisms

    doc = square_document(side_m, n_obstacles, seed)
    centres = []
    for o in doc["obstacles"]:
        if "footprint" in o:
            xy = np.asarray(o["footprint"], dtype=float).mean(axis=0)
        else:
            xy = np.array([o["x"], o["y"]], dtype=float)
        centres.append(xy)
    patches = _ahn_patches()
    rng = np.random.default_rng(seed + 1)
    pick = rng.integers(0, len(patches), size=n_obstacles)
    half = side_m / 2.0
    margin = 20.0
    n = round((side_m + 2 * margin) / PATCH_RES)
    top = np.zeros((n, n))
    for (x, y), k in zip(centres, pick, strict=True):
        j0 = int(np.floor((x - PATCH_M / 2 + half + margin) / PATCH_RES))
        i0 = int(np.floor((y - PATCH_M / 2 + half + margin) / PATCH_RES))
        win = top[i0 : i0 + PATCH_M, j0 : j0 + PATCH_M]
        np.maximum(win, patches[k][: win.shape[0], : win.shape[1]], out=win)
    top[top <= 2.0] = np.nan  # the DSM source's default min_height
    grid = HeightGrid(top, 0.0, -half - margin, -half - margin, PATCH_RES)
    prisms = RasterPrisms(grid, "dsm", "bench dsm", block_cells=8)
    base = square_scenario(side_m, 0, seed)
    sc = dataclasses.replace(base, obstacles=tuple(prisms.blocks),
                             name=f"dsm-square-{side_m / 1000:g}km-{n_obstacles}")
    return sc, len(prisms), len(prisms.lo)
