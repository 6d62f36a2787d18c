"""Phase 1 for a scenario: grid + boustrophedon, with the scenario's cell size and sweep angle."""

from __future__ import annotations

import math

import shapely

from eaoa.energy import EnergyModel, get_model
from eaoa.errors import ScenarioError
from eaoa.geometry import union
from eaoa.survey import scenario_survey
from eaoa.topview.fence import fence_half_width, keep_in
from eaoa.topview.grid import build_grid, cell_size, free_region, sweep_angle_longest_side
from eaoa.topview.sweep import (
    NFZ_MARGIN,
    NoFlyRouter,
    flight_cost,
    merge_moved_visits,
    plan_boustrophedon,
    sweep_candidates,
)
from eaoa.topview.types import CoveragePlan

__all__ = [
    "AUTO_ANGLES",
    "plan_coverage",
    "scenario_cell_size",
    "scenario_fence_half_width",
    "scenario_keep_in",
    "turn_off_region",
]

#: Angles tried by ``sweep_angle="auto"`` (after the longest-side angle). [deg]
AUTO_ANGLES: tuple[float, ...] = tuple(float(a) for a in range(180))


def scenario_cell_size(scenario) -> tuple[float, float]:
    """(width, length) of the grid cell [m]: the scenario's ``grid`` block, else the survey's
    cell (``survey:``, `eaoa.survey`), else the paper's camera footprint (SPEC §2)."""
    g = scenario.grid
    if g.cell_width is not None and g.cell_length is not None:
        return float(g.cell_width), float(g.cell_length)
    if (g.cell_width is None) != (g.cell_length is None):
        missing = "grid.cell_length" if g.cell_length is None else "grid.cell_width"
        raise ScenarioError(f"{missing}: must be given together with the other cell size")
    survey = scenario_survey(scenario)
    if survey is not None:  # SPEC §17: (1 − S)·W × (1 − F)·L of the survey camera's images
        return survey.line_spacing_m, survey.trigger_m
    cam = scenario.camera
    return cell_size(scenario.uav.altitude, cam.footprint_fov, cam.aspect)


def scenario_fence_half_width(scenario) -> float:
    """Half a cell of the scenario's grid, ½·√(W² + L²) [m]: how far beyond the area its
    coverage path may fly (SPEC §14, `eaoa.topview.fence`)."""
    return fence_half_width(*scenario_cell_size(scenario))


def scenario_keep_in(scenario):
    """The fence the planners keep the scenario's coverage path in (`eaoa.topview.fence.keep_in`)."""
    return keep_in(scenario.area, scenario_fence_half_width(scenario))


def turn_off_region(scenario, margin: float = NFZ_MARGIN):
    """Where phase 1's routes round the no-fly zones must not turn: the clearance footprints
    (inflated by ``uav.clearance`` + ``margin``) of the obstacles standing at the flight level
    within reach of a zone's corners, or None. A transition that turned at a zone's corner
    inside such an obstacle would leave phase 2 no way on (the batch found boxes overlapping a
    zone, the corner 0.07 m off the zone and inside the box)."""
    zones = [z for z in scenario.no_fly_zones if z is not None and not z.is_empty]
    if not zones or not scenario.obstacles:
        return None
    H, c = float(scenario.uav.altitude), float(scenario.uav.clearance)
    near = shapely.buffer(union(zones), 2.0 * margin + c)
    nx0, ny0, nx1, ny1 = near.bounds
    feet = []
    for ob in scenario.obstacles:
        x0, y0, z0, x1, y1, z1 = ob.bounds()
        if z1 <= H - c or z0 >= H + c:  # passed above or below at the flight level
            continue
        if x1 < nx0 or x0 > nx1 or y1 < ny0 or y0 > ny1:
            continue
        fp = ob.footprint(inflate=c + margin)
        if fp.intersects(near):
            feet.append(fp)
    return union(feet) if feet else None


def _resolve(angle) -> float | str:
    if angle is None or angle == "longest":
        return "longest"
    if angle == "auto":
        return "auto"
    if isinstance(angle, str):
        try:
            angle = float(angle)
        except ValueError:
            raise ScenarioError(
                f"grid.sweep_angle: must be a number [deg], 'auto' or null, got {angle!r}"
            ) from None
    a = float(angle)
    if not math.isfinite(a):
        raise ScenarioError(f"grid.sweep_angle: must be a finite angle [deg], got {angle!r}")
    return a


def plan_coverage(scenario, *, sweep_angle=None, model: EnergyModel | None = None) -> CoveragePlan:
    """Phase 1: the top-view grid and the least-energy boustrophedon path (SPEC §2).

    Parameters
    ----------
    scenario : `eaoa.scenario.types.Scenario`
    sweep_angle : overrides ``scenario.grid.sweep_angle`` when not None —
        a number = the track direction, counter-clockwise from east [deg];
        ``"longest"`` = parallel to the longer side of the area's minimum rotated rectangle
        (also what a scenario's null means: the paper's choice);
        ``"auto"`` (beyond the paper) = the longest-side angle and every whole degree 0…179 are
        tried and the plan of least energy kept (ties: the longest side, then the smaller
        angle). Each angle costs one grid and four candidate paths.
    model : the energy model that ranks the candidates (a `PlanContext`'s); default the
        scenario's ``energy`` block

    Notes
    -----
    The energy model, speed and rotation rate are the scenario's (``energy``, ``uav``); a fixed
    start corner ``grid.start`` overrides the least-energy choice of the start. With a home
    (``scenario.home``: ``origin`` or a ``.waypoints`` home row) the energy compared is that of
    the whole flight, take-off, transit and return legs included (SPEC §14,
    `eaoa.topview.sweep.flight_cost`).
    """
    width, length = scenario_cell_size(scenario)
    angle = _resolve(sweep_angle if sweep_angle is not None else scenario.grid.sweep_angle)
    if model is None:
        model = get_model(scenario.energy.model, scenario.energy.params)
    uav = scenario.uav
    nfz = tuple(scenario.no_fly_zones)
    home = scenario.home_xy if scenario.home is not None else None
    # shared: its routes do not depend on the grid; the fence keeps the path's transitions
    # within the area plus half a cell (SPEC §14), the transit legs to and from home may leave
    router = NoFlyRouter(nfz, keep_in=scenario_keep_in(scenario),
                         turn_off=turn_off_region(scenario))

    def one(a: float) -> CoveragePlan:
        grid = build_grid(scenario.area, nfz, width, length, a, scenario.grid.min_coverage,
                          scenario.grid.anchor)
        return plan_boustrophedon(
            grid, uav.altitude, no_fly_zones=nfz, energy_model=model, speed=uav.speed,
            rotation_rate=uav.rotation_rate, start=scenario.grid.start, home=home,
            router=router,
        )

    def refined(plan: CoveragePlan) -> CoveragePlan:
        if not nfz:
            return plan
        return merge_moved_visits(plan, router, free_region(scenario.area, nfz), model,
                                  uav.speed, uav.rotation_rate)

    longest = sweep_angle_longest_side(scenario.area)
    if angle == "longest":
        return refined(one(longest))
    if angle != "auto":
        return refined(one(float(angle)))
    best, best_e, kept = None, math.inf, False
    for a in (longest, *AUTO_ANGLES):
        grid = build_grid(scenario.area, nfz, width, length, a, scenario.grid.min_coverage,
                          scenario.grid.anchor)
        if not grid.kept.any():
            continue
        kept = True
        if scenario.grid.start is not None:
            plans = [one(a)]
        else:
            plans = sweep_candidates(grid, uav.altitude, no_fly_zones=nfz, router=router)
        for p in plans:
            e = flight_cost(p.path, home, uav.altitude, router.unfenced, model, uav.speed,
                            uav.rotation_rate)
            if e < best_e - 1e-9 * max(1.0, abs(best_e) if math.isfinite(best_e) else 1.0):
                best, best_e = p, e
    if best is None and kept:  # every candidate's whole flight is infinite: home is shut in
        hx, hy = home
        raise ScenarioError(f"origin: home ({hx:.1f}, {hy:.1f}) has no way to the coverage path "
                            "round the no-fly zones (is it inside one?)")
    if best is None:
        raise ScenarioError("grid: no cell is kept at any sweep angle")
    return refined(best)
