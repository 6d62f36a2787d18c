"""The paper's evaluation metrics (§4.1, Eq. 9–12) and the coverage rate (SPEC §7).

- `turn_angles` — Eq. 9–10, the turn at every interior vertex [deg] (`eaoa.kinematics`);
- `completion_time` — Eq. 11, τ = T/v + ΣΦ/ω [s] (`eaoa.kinematics`);
- energy — Eq. 12 and the other models of `eaoa.energy`;
- `coverage_report` / `coverage_rate` — the fraction of (area − no-fly zones) seen by the camera
  footprint along the path, and the ratio of kept grid cells that are covered;
- `evaluate` — all of them for a planned path, as one frozen `Metrics`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import shapely

from eaoa.energy import EnergyModel
from eaoa.geometry import union
from eaoa.kinematics import completion_time, merge_points, turn_angles
from eaoa.path import Path
from eaoa.survey import image_footprints, photo_positions, scenario_survey
from eaoa.topview.footprint import footprint_region
from eaoa.topview.grid import cell_polygons
from eaoa.topview.plan import plan_coverage

__all__ = [
    "CELL_COVERED_FRACTION",
    "METRIC_COLUMNS",
    "CoverageReport",
    "MetricColumn",
    "Metrics",
    "completion_time",
    "coverage_rate",
    "coverage_report",
    "evaluate",
    "footprint_region",
    "merge_points",
    "shown_metrics",
    "survey_region",
    "turn_angles",
]

#: A kept cell counts as covered when at least this fraction of its free area is seen.
CELL_COVERED_FRACTION = 0.99


# ----------------------------------------------------------------------------------------------
# coverage


def survey_region(path: Path, survey):
    """The ground seen by a survey's photos along ``path`` (`eaoa.survey`, SPEC §17): the union
    of the W × L images taken every ``trigger_m`` from the first survey leg to the last."""
    xyz, dirs = photo_positions(path.points, path.kinds, survey.trigger_m)
    if len(xyz) == 0:
        return shapely.Polygon()
    return union(image_footprints(xyz, dirs, survey.image_ground_m, survey.height_m))


@dataclass(frozen=True)
class CoverageReport:
    """Coverage of the free area by the camera footprint along a path.

    Attributes
    ----------
    rate : area of (area − no-fly zones) seen / that area, in [0, 1]
    cells_covered_ratio : kept cells with ≥ `CELL_COVERED_FRACTION` of their free area seen /
        kept cells, in [0, 1]
    uncovered_cells : (K, 2) int, (row, col) of the kept cells not covered
    """

    rate: float
    cells_covered_ratio: float
    uncovered_cells: np.ndarray


def _free_region(scenario):
    free = scenario.area
    if scenario.no_fly_zones:
        free = shapely.difference(free, shapely.union_all(list(scenario.no_fly_zones)))
    return free


def coverage_report(path: Path, scenario, grid) -> CoverageReport:
    """Coverage rate and ratio of kept cells covered (SPEC §7).

    Parameters
    ----------
    path : the flown path (local frame) [m]
    scenario : `eaoa.scenario.types.Scenario` (area, no-fly zones, UAV altitude H; with
        ``survey:`` the camera's images are what is seen, `survey_region`)
    grid : `eaoa.topview.types.Grid` (footprint size = its cell; kept cells)

    Notes
    -----
    A kept cell is covered when the seen part of its free area (cell ∩ (area − no-fly zones))
    is at least `CELL_COVERED_FRACTION` (99 %) of that free area: a plain "centre seen" test
    would call a cell covered that the footprint only grazes.
    """
    free = _free_region(scenario)
    free_area = float(shapely.area(free))
    survey = scenario_survey(scenario)
    if survey is None:
        seen = footprint_region(path, grid.cell_width, grid.cell_length, scenario.uav.altitude)
    else:  # SPEC §17: the images the camera takes, W × L at each photo position
        seen = survey_region(path, survey)
    seen_free = shapely.intersection(seen, free)
    rate = float(shapely.area(seen_free)) / free_area if free_area > 0 else 0.0

    rows, cols = np.nonzero(grid.kept)
    if len(rows) == 0:
        return CoverageReport(min(rate, 1.0), 0.0, np.zeros((0, 2), dtype=int))
    cells = cell_polygons(grid, rows, cols)
    cell_free_area = grid.coverage[rows, cols] * grid.cell_width * grid.cell_length
    shapely.prepare(seen)
    seen_area = cell_free_area.copy()  # cells inside the seen region: all their free part
    part = ~shapely.contains_properly(seen, cells)
    if part.any():
        shapely.prepare(seen_free)
        seen_area[part] = shapely.area(shapely.intersection(cells[part], seen_free))
    covered = seen_area >= CELL_COVERED_FRACTION * cell_free_area - 1e-9
    ratio = float(covered.mean())
    unc = np.column_stack([rows[~covered], cols[~covered]]).astype(int)
    return CoverageReport(min(rate, 1.0), ratio, unc)


def coverage_rate(path: Path, scenario, grid) -> float:
    """Area of (area − no-fly zones) seen by the camera along `path` / that area (SPEC §7)."""
    return coverage_report(path, scenario, grid).rate


# ----------------------------------------------------------------------------------------------
# all metrics


@dataclass(frozen=True)
class Metrics:
    """The metrics of one path (paper §4.1, SPEC §7).

    Attributes
    ----------
    length_m : T, path length [m]
    turn_deg : ΣΦ, sum of the turn angles (Eq. 9–10) [deg]
    time_s : τ, completion time (Eq. 11) [s]
    energy_kj : E under the scenario's energy model [kJ]
    energy_by_kind : E per kind ("sweep", "transition", "detour", "turn") [kJ]
    waypoints : number of vertices (zero-length segments merged)
    coverage : coverage rate in [0, 1] (None when not computed)
    cells_covered_ratio : kept cells covered / kept cells (None when not computed)
    energy_model : name of the energy model
    min_altitude_m, max_altitude_m : altitude band of the path [m]
    """

    length_m: float
    turn_deg: float
    time_s: float
    energy_kj: float
    energy_by_kind: Mapping[str, float]
    waypoints: int
    coverage: float | None = None
    cells_covered_ratio: float | None = None
    energy_model: str = "linear"
    min_altitude_m: float = float("nan")
    max_altitude_m: float = float("nan")


@dataclass(frozen=True)
class MetricColumn:
    """One column of every comparison table (console, report, map page)."""

    key: str  #: the `Metrics` attribute or the summary key it shows
    title: str  #: the report's and map page's heading, with its unit
    short: str  #: the console's heading
    fmt: str  #: its format at full precision (console, report)
    brief: str  #: its format on the map page
    best: str | None  #: the rule of `eaoa.viz.best.best_cells` (None: no best)


#: The comparison tables' columns, in order: costs won at the highest coverage ("min"), the
#: coverage itself ("max", shown in %), the uncovered cells ("least"); the clearance has no best.
METRIC_COLUMNS: tuple[MetricColumn, ...] = (
    MetricColumn("length_m", "Length [m]", "T [m]", "{:.3f}", "{:.1f}", "min"),
    MetricColumn("turn_deg", "Turns [deg]", "ΣΦ [°]", "{:.1f}", "{:.0f}", "min"),
    MetricColumn("time_s", "Time [s]", "τ [s]", "{:.3f}", "{:.1f}", "min"),
    MetricColumn("energy_kj", "Energy [kJ]", "E [kJ]", "{:.3f}", "{:.2f}", "min"),
    MetricColumn("coverage", "Coverage [%]", "cover", "{:.2f}", "{:.1f}", "max"),
    MetricColumn("min_clearance_m", "Least clearance [m]", "clear [m]", "{:.3f}", "{:.2f}", None),
    MetricColumn("uncovered_cells", "Uncovered cells", "uncov", "{:.0f}", "{:.0f}", "least"),
)


def shown_metrics(summary: Mapping[str, object]) -> dict[str, float | None]:
    """The values of `METRIC_COLUMNS` in a method's summary as the tables show them: finite
    numbers or None, the coverage in % (a summary holds it as a ratio), a collection of cells
    by its count."""
    row: dict[str, float | None] = {}
    for col in METRIC_COLUMNS:
        got = summary.get(col.key)
        try:
            v = float(len(got) if isinstance(got, list | tuple | set) else got)  # type: ignore[arg-type]
        except (TypeError, ValueError):
            v = float("nan")
        row[col.key] = v if np.isfinite(v) else None
    if row["coverage"] is not None and row["coverage"] <= 1.0 + 1e-9:
        row["coverage"] *= 100.0
    return row


def evaluate(
    path: Path,
    scenario,
    coverage_plan=None,
    *,
    with_coverage: bool = True,
    model: EnergyModel | None = None,
) -> Metrics:
    """All metrics of `path` flown in `scenario` (SPEC §7).

    Parameters
    ----------
    path : the path to evaluate [m]
    scenario : gives the speed v, rotation rate ω, altitude H, energy model and the free area
    coverage_plan : phase 1's plan (its grid sizes the footprint and lists the kept cells); when
        None it is planned with `eaoa.topview.plan.plan_coverage` (an ``auto`` sweep angle is
        then resolved to the longest side: only the grid is needed here)
    with_coverage : False to skip the coverage computation (coverage fields None)
    model : the energy model (a `PlanContext`'s); default the scenario's ``energy`` block
    """
    merged = path.merged()
    if model is None:
        model = scenario.energy_model
    # over real ground (SPEC §16) the flight is the path along the ground: its climbs count
    air = scenario.air_figures(merged, model)
    cov = ratio = None
    if with_coverage and len(merged) > 0:
        if coverage_plan is None:
            angle = scenario.grid.sweep_angle
            coverage_plan = plan_coverage(
                scenario, sweep_angle="longest" if angle == "auto" else None, model=model
            )
        rep = coverage_report(merged, scenario, coverage_plan.grid)
        cov, ratio = rep.rate, rep.cells_covered_ratio
    z = merged.points[:, 2] if len(merged) else np.array([np.nan])
    return Metrics(
        length_m=air.length_m,
        turn_deg=air.turn_deg,
        time_s=air.time_s,
        energy_kj=air.energy.total_kj,
        energy_by_kind=dict(air.energy.by_kind),
        waypoints=len(merged),
        coverage=cov,
        cells_covered_ratio=ratio,
        energy_model=model.name,
        min_altitude_m=float(np.min(z)),
        max_altitude_m=float(np.max(z)),
    )
