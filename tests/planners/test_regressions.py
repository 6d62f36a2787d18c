"""Regression scenes of issue #10, each found with the real-field-like generator of
`test_random_scenarios.random_scenario` (its seed reproduces it) and kept here with what was
wrong and what must hold now.
"""

from __future__ import annotations

import sys
from pathlib import Path as FsPath

sys.path.insert(0, str(FsPath(__file__).resolve().parents[1]))
sys.path.insert(0, str(FsPath(__file__).resolve().parent))
import pytest
from planner_scenes import plan_cli_json
from test_random_scenarios import _assert_all_ok, _plan_all, random_scenario

from checkers import assert_plan_ok
from eaoa.errors import InfeasibleError
from eaoa.planners.types import PlanResult
from eaoa.scene.solids import Box, Cylinder, Plate, Tree


def test_seed_188_zone_corner_inside_a_crown_is_climbed_over():
    """A no-fly zone's corner inside a tree's crown, under a 21 m ceiling, the tree 16.5 m: the
    phase-1 transition round the zone's corner is within clearance of the crown, and the visit
    point before it sits where its own column meets the crown's bulge. `eaoa`, `eaoa-optimal`
    and `flyover` failed with InfeasibleError ("cannot be re-routed") while a way exists:
    step aside, climb over the crown and go round the zone up there."""
    sc = random_scenario(188, auto=False)
    assert all(ob.bounds()[5] < sc.uav.max_altitude for ob in sc.obstacles)
    results = _plan_all(sc)
    for method in ("eaoa", "eaoa-optimal", "flyover", "discard"):
        res = results[method]
        assert isinstance(res, PlanResult), f"{method}: {res}"
        assert_plan_ok(sc, res.path, label=method)


def scenario_doc(sc) -> dict:
    """A scenario file's mapping (SPEC §9) for a generated local-metre scenario: what
    `eaoa plan` reads back as the same scenario (floats written exactly by YAML)."""
    def solid(ob) -> dict:
        common = {"name": ob.name}
        if isinstance(ob, Box):
            return {"type": "box", "footprint": [list(p) for p in ob.footprint_xy],
                    "base": ob.base, "top": ob.top, **common}
        if isinstance(ob, Cylinder):
            return {"type": "cylinder", "x": ob.x, "y": ob.y, "radius": ob.radius,
                    "base": ob.base, "top": ob.top, **common}
        if isinstance(ob, Plate):
            return {"type": "plate", "x": ob.x, "y": ob.y, "width": ob.width,
                    "thickness": ob.thickness, "yaw": ob.yaw, "bottom": ob.bottom, "top": ob.top,
                    "posts": list(ob.posts), "post_radius": ob.post_radius, **common}
        if isinstance(ob, Tree):  # a palm is a tree
            return {"type": ob.kind, "x": ob.x, "y": ob.y, "top": ob.top,
                    "trunk_radius": ob.trunk_radius, "crown_radius": ob.crown_radius,
                    "crown_base": ob.crown_base, **common}
        raise TypeError(type(ob))

    u, g, f = sc.uav, sc.grid, sc.frame
    return {
        "name": sc.name,
        "area": {"polygon": [list(p) for p in sc.area.exterior.coords[:-1]]},
        "no_fly_zones": [{"polygon": [list(p) for p in z.exterior.coords[:-1]]}
                         for z in sc.no_fly_zones],
        "uav": {"altitude": u.altitude, "clearance": u.clearance, "max_altitude": u.max_altitude},
        "grid": {"cell_width": g.cell_width, "cell_length": g.cell_length,
                 "sweep_angle": g.sweep_angle},
        "frame": {"h_min": f.h_min, "h_max": f.h_max},
        "obstacles": [solid(ob) for ob in sc.obstacles],
    }


def _plan_cli(tmp_path, capsys, sc, *methods) -> dict:
    return plan_cli_json(tmp_path, capsys, scenario_doc(sc), methods)


def test_seed_188_basic_reaches_the_vertex_beyond_one_inside_the_crowns_clearance(tmp_path, capsys):
    """`basic` on seed 188 raised InfeasibleError while a way exists: its run ends at a virtual
    A″ inside the no-fly zone, and the phase-1 vertex after it (a transition's corner round the
    zone) lies inside the tree's crown clearance, so no bypass could reach it — yet `mend`
    drops that vertex anyway. SPEC §5: never fail while a way exists. The bypass now heads for
    the first admissible vertex beyond it. Through the library and the CLI."""
    sc = random_scenario(188, auto=False)
    assert all(ob.bounds()[5] < sc.uav.max_altitude for ob in sc.obstacles)
    results = _plan_all(sc)
    assert isinstance(results["basic"], PlanResult), results["basic"]
    _assert_all_ok(sc, results)
    out = _plan_cli(tmp_path, capsys, sc, "basic", "eaoa")
    from eaoa.export.pathio import read_path_csv

    for method in ("basic", "eaoa"):
        assert out["methods"][method]["length_m"] > 0
        assert_plan_ok(sc, read_path_csv(tmp_path / "out" / f"{method}.csv"), tol=1e-5,
                       label=method)


def test_no_method_raises_on_seed_188_and_messages_never_claim_obstacles_above_the_ceiling():
    """The message of a walk's InfeasibleError used to say the obstacles "stand above
    uav.max_altitude" when none did; on seed 188 (every obstacle below the ceiling) no method
    raises now, and a shut-in run's message names only what truly stands above it."""
    sc = random_scenario(188, auto=False)
    for method, res in _plan_all(sc).items():
        if isinstance(res, InfeasibleError):
            msg = str(res)
            assert "stand above" not in msg and "stands above" not in msg, f"{method}: {msg}"
        assert isinstance(res, PlanResult), f"{method}: {res}"


def test_seed_243_flyover_falls_back_beside_a_building_taller_than_the_ceiling():
    """A run between a 38 m box (above the 22 m ceiling) and a long 18 m building: `flyover`
    cannot climb over the tallest and raised InfeasibleError while `eaoa` and `basic` pass
    through the gap between them. SPEC §5: it falls back to the 2-D detour of `basic`."""
    sc = random_scenario(243, auto=False)
    results = _plan_all(sc)
    for method, res in results.items():
        assert isinstance(res, PlanResult), f"{method}: {res}"
        assert_plan_ok(sc, res.path, label=method)
    notes = [n for o in results["flyover"].runs for n in o.notes]
    assert any("too tall to fly over" in n for n in notes)


def test_wall_across_the_field_counts_the_cells_it_leaves_unseen(tmp_path, capsys):
    """A 50 m wall across the field under a 30 m ceiling: every sweep line goes round the wall's
    end, far beside the cells next to it. Those cells used to be reported covered (82.6 %,
    ``uncovered_cells`` 0); now they are counted and warned about. Oracle: the camera footprint
    along the path (`eaoa.metrics.coverage_report`): every counted cell is unseen (< 99 % of
    its free area seen), and every cell less than half seen is counted."""
    import json

    import numpy as np
    import shapely
    import yaml

    from eaoa.cli.main import main
    from eaoa.metrics import coverage_report, footprint_region
    from eaoa.planners.context import PlanContext
    from eaoa.planners.registry import run_method
    from eaoa.scenario.load import load_scenario
    from eaoa.topview.grid import cell_polygons
    from eaoa.topview.plan import plan_coverage

    doc = {"name": "wall", "area": {"polygon": [[0, 0], [100, 0], [100, 60], [0, 60]]},
           "uav": {"altitude": 10, "max_altitude": 30},
           "grid": {"cell_width": 12, "cell_length": 10, "sweep_angle": 0},
           "obstacles": [{"type": "box", "name": "wall", "base": 0, "top": 50,
                          "footprint": [[48, -2], [52, -2], [52, 62], [48, 62]]}]}
    f = tmp_path / "wall.yaml"
    f.write_text(yaml.safe_dump(doc), encoding="utf-8")
    with pytest.raises(SystemExit) as ex:
        main(["plan", str(f), "-m", "eaoa", "-m", "basic", "-m", "flyover", "--json"])
    assert ex.value.code == 0
    out = json.loads(capsys.readouterr().out)
    sc = load_scenario(f)
    cov = plan_coverage(sc)
    ctx = PlanContext.build(sc)
    g = cov.grid
    for method, figures in out["methods"].items():
        assert figures["uncovered_cells"] > 0, method
        assert any("left uncovered" in w for w in figures["warnings"]), method
        res = run_method(ctx, cov, method)
        counted = {tuple(c) for c in res.uncovered_cells}
        unseen = {tuple(c) for c in coverage_report(res.path, sc, g).uncovered_cells}
        assert counted <= unseen, f"{method}: counted but seen: {counted - unseen}"
        rows, cols = np.nonzero(g.kept)
        cells = cell_polygons(g, rows, cols)
        seen = footprint_region(res.path, g.cell_width, g.cell_length, sc.uav.altitude)
        frac = shapely.area(shapely.intersection(cells, seen)) / shapely.area(cells)
        half_seen = {(int(r), int(c)) for r, c, v in zip(rows, cols, frac, strict=True) if v < 0.5}
        assert half_seen <= counted, f"{method}: less than half seen, not counted: {half_seen - counted}"
