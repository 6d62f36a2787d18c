"""The noise study of docs/sim.md (SPEC §19): collisions of the `eaoa` family on the online test
scenes per depth-noise level. `python bench/sim_noise.py [--camera WxH] [--noise S ...]`.

The scenes are those of tests/online (one 40 m sweep line flown at 5 m and 4 m/s): a pop-up
building on the line, a pop-up pole right behind a known box (on the plan's way back round it),
a pole head-on at 1.5 m/s, a pole crossing from the side at 1 m/s, a thin pole (0.15 m), a tree
whose crown spans the line, and two pop-ups in a row. Seed 0; 15 Hz, 87°, 20 m.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "src"), str(ROOT)]

from tests.online import scenes  # noqa: E402

from eaoa.online.run import simulate  # noqa: E402
from eaoa.online.types import CameraSpec  # noqa: E402
from eaoa.online.world import build_world  # noqa: E402
from eaoa.scenario import load_scenario  # noqa: E402

BOX = {"type": "box", "x": 20, "y": 2.0, "length": 2, "width": 3, "yaw": 0, "base": 0, "top": 8}
SCENES = {
    "popup": {"unknown": [BOX]},
    "behind-known": {"known": [{"type": "box", "x": 16, "y": 2.0, "length": 2, "width": 2, "yaw": 0,
                                "base": 0, "top": 7}],
                     "unknown": [{"type": "cylinder", "x": 20, "y": 1.0, "radius": 0.5, "base": 0, "top": 9}]},
    "head-on": {"moving": [{"type": "cylinder", "x": 38, "y": 2.0, "radius": 0.4, "base": 0, "top": 8,
                            "velocity": [-1.5, 0.0]}]},
    "side": {"moving": [{"type": "cylinder", "x": 20, "y": -9.0, "radius": 0.4, "base": 0, "top": 8,
                         "velocity": [0.0, 1.0]}]},
    "pole": {"unknown": [{"type": "cylinder", "x": 22, "y": 2.4, "radius": 0.15, "base": 0, "top": 9}]},
    "tree": {"unknown": [{"type": "tree", "x": 24, "y": 1.5, "top": 9, "trunk_radius": 0.3,
                          "crown_radius": 2.0, "crown_base": 3}]},
    "two": {"unknown": [BOX, {"type": "cylinder", "x": 29, "y": 0.5, "radius": 0.5, "base": 0, "top": 9}]},
}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--camera", default="320x240")
    ap.add_argument("--noise", type=float, nargs="*", default=[0.0, 0.002, 0.005])
    ap.add_argument("--method", nargs="*", default=["eaoa", "eaoa-optimal", "eaoa-energy"])
    a = ap.parse_args(argv)
    w, h = (int(x) for x in a.camera.split("x"))
    rows = []
    for noise in a.noise:
        for method in a.method:
            for name, kw in SCENES.items():
                with tempfile.TemporaryDirectory() as d:
                    d = Path(d)
                    sc = load_scenario(scenes.scenario_file(d, kw.get("known", ())))
                    u = scenes.obstacle_file(d, kw["unknown"], "u") if "unknown" in kw else None
                    m = scenes.obstacle_file(d, kw["moving"], "m") if "moving" in kw else None
                    run = simulate(sc, build_world(sc, unknown=u, moving=m), method=method,
                                   camera=CameraSpec(w, h, 87.0, 20.0, 15.0, noise), baselines=False)
                f, off = run.online.figures, run.offline.figures
                rows.append({"noise": noise, "method": method, "scene": name,
                             "collisions": f.collisions, "min_clearance_m": f.min_clearance_m,
                             "replans": f.replans, "completed": run.online.completed,
                             "coverage_gap": None if f.coverage is None else off.coverage - f.coverage,
                             "extra_energy_pct": 100.0 * (f.energy_kj / off.energy_kj - 1.0)})
                print(json.dumps(rows[-1]), flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
