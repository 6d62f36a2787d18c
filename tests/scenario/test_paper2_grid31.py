"""`paper-2-grid31`: the paper's Scenario 2 on ref. [31]'s own grid, read from its real mission."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import shapely

from eaoa.geo import LocalProjection
from eaoa.pipeline import compare
from eaoa.scenario.load import load_scenario
from eaoa.topview.grid import cell_polygons
from eaoa.topview.plan import plan_coverage

MISSION = Path(__file__).resolve().parents[1] / "data/egcpp/2017-10-18_normal29.mission.txt"


def _mission_xy(sc) -> np.ndarray:
    """The mission's NAV_WAYPOINTs (command 16) in the scenario's local frame [m]."""
    rows = [r.split("\t") for r in MISSION.read_text().splitlines()[1:]]
    lat = np.array([float(r[8].replace(",", ".")) for r in rows if r[3] == "16"])
    lon = np.array([float(r[9].replace(",", ".")) for r in rows if r[3] == "16"])
    o = sc.projection_origin
    x, y = LocalProjection(o.lat, o.lon).to_local(lon, lat)
    return np.column_stack([x, y])


def _cells_flown(grid, pts: np.ndarray) -> set[tuple[int, int]]:
    """The cells whose centre the mission's polyline passes through (within its rounding)."""
    rows, cols = np.indices(grid.kept.shape).reshape(2, -1)
    centres = grid.centres(rows, cols).reshape(-1, 2)
    near = shapely.distance(shapely.LineString(pts), shapely.points(centres)) < 1.0
    return set(zip(rows[near].tolist(), cols[near].tolist(), strict=True))


def _cell_polygon(grid, cell):
    return cell_polygons(grid, np.array([cell[0]]), np.array([cell[1]])).ravel()[0]


def test_the_missions_waypoints_are_cell_centres():
    sc = load_scenario("paper-2-grid31")
    g = plan_coverage(sc).grid
    rel = _mission_xy(sc) - np.asarray(g.origin)
    fu = (rel @ np.asarray(g.u)) / g.cell_length - 0.5
    fw = (rel @ np.asarray(g.w)) / g.cell_width - 0.5
    # within the 5-decimal rounding of the mission's degrees (±0.6 m) of a centre
    assert np.abs(fu - np.round(fu)).max() * g.cell_length < 0.7
    assert np.abs(fw - np.round(fw)).max() * g.cell_width < 0.7


def test_kept_cells_are_those_the_real_mission_flies_and_the_obstacle_cell():
    sc = load_scenario("paper-2-grid31")
    cov = plan_coverage(sc)
    kept = {tuple(map(int, c)) for c in np.argwhere(cov.grid.kept)}
    flown = _cells_flown(cov.grid, _mission_xy(sc))
    assert flown <= kept
    left_out = kept - flown
    line = shapely.LineString(_mission_xy(sc))
    trees = shapely.union_all([o.footprint() for o in sc.obstacles])
    cells = {c: _cell_polygon(cov.grid, c) for c in left_out}
    # [31] removed the trees' cell; any other left out is crossed by the mission off its centre
    assert sum(poly.intersects(trees) for poly in cells.values()) == 1
    assert all(poly.intersects(trees) or poly.intersects(line) for poly in cells.values())


def test_egcpp_and_eaoa_come_near_table_2():
    """Table 2: [31] 1075.5555 m / 2025°, EAOA 1033.702 m / 1260° (the paper's own grid)."""
    cmp = compare(load_scenario("paper-2-grid31"), ["egcpp", "eaoa"], with_coverage=False)
    eg, ea = cmp.outcomes["egcpp"].metrics, cmp.outcomes["eaoa"].metrics
    assert eg.length_m == pytest.approx(1075.5555, rel=0.03)
    assert ea.length_m == pytest.approx(1033.702, rel=0.04)
    assert ea.turn_deg == pytest.approx(1260.0, abs=1e-6)  # 7 U-turns, as Table 2
    assert ea.energy_kj < eg.energy_kj and ea.time_s < eg.time_s
