"""Phase 1 for a scenario: grid + boustrophedon, with the scenario's cell size and sweep angle."""

from __future__ import annotations

import math

import shapely

from eaoa.energy import EnergyModel
from eaoa.errors import ScenarioError
from eaoa.geometry import union
from eaoa.topview.cell import scenario_cell_size, scenario_fence_half_width
from eaoa.topview.costs import edge_costs, flight_cost
from eaoa.topview.fence import keep_in
from eaoa.topview.grid import build_grid, free_region, sweep_angle_longest_side
from eaoa.topview.ordered import boustrophedon_estimate
from eaoa.topview.router import NFZ_MARGIN, NoFlyRouter
from eaoa.topview.sweep import merge_moved_visits, plan_boustrophedon
from eaoa.topview.types import CoveragePlan

__all__ = [
    "AUTO_ANGLES",
    "AUTO_FINALISTS",
    "AUTO_REFINE",
    "AUTO_STEP",
    "plan_coverage",
    "scenario_cell_size",
    "scenario_fence_half_width",
    "scenario_keep_in",
    "turn_off_region",
]

#: The whole degrees ``sweep_angle="auto"`` may take (besides the longest-side angle). [deg]
AUTO_ANGLES: tuple[float, ...] = tuple(float(a) for a in range(180))

#: ``auto``'s coarse step: every AUTO_STEP-th angle of `AUTO_ANGLES` is estimated first. [deg]
AUTO_STEP = 3

#: ``auto`` estimates the whole degrees round this many best coarse angles.
AUTO_REFINE = 3

#: ``auto`` plans in full (every start, the optimised order, the whole flight priced by the
#: model) the longest-side angle and this many best-estimated angles.
AUTO_FINALISTS = 3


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
        ``"auto"`` (beyond the paper) = the angle of least whole-flight energy, by a bounded
        search: every `AUTO_STEP`-th whole degree (and the longest side) is estimated
        (`eaoa.topview.ordered.boustrophedon_estimate`: its grid's four boustrophedons, straight
        links priced by the model's edge costs), then the whole degrees round the
        `AUTO_REFINE` best; the longest side and the `AUTO_FINALISTS` best estimated are
        planned in full (every start corner, and the column pieces in their optimised order,
        `eaoa.topview.order`) and priced by the model itself; the least is kept (ties: the
        longest side, then the better estimate). Never worse than the longest side. A given
        angle (or the longest side) flies the paper's phase 1: the boustrophedon from the
        corner of least energy.
    model : the energy model that ranks the candidates (a `PlanContext`'s); default the
        scenario's ``energy`` block

    Notes
    -----
    The energy model, speed and rotation rate are the scenario's (``energy``, ``uav``); a fixed
    start corner ``grid.start`` overrides the least-energy choice of the start. With a home
    (``scenario.home``: ``origin`` or a ``.waypoints`` home row) the energy compared is that of
    the whole flight, take-off, transit and return legs included (SPEC §14,
    `eaoa.topview.costs.flight_cost`).
    """
    width, length = scenario_cell_size(scenario)
    angle = _resolve(sweep_angle if sweep_angle is not None else scenario.grid.sweep_angle)
    if model is None:
        model = scenario.energy_model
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
    costs = edge_costs(model, uav.speed, uav.rotation_rate)
    grids: dict[float, object] = {}

    def estimate(a: float) -> float:
        if a not in grids:
            grids[a] = build_grid(scenario.area, nfz, width, length, a,
                                  scenario.grid.min_coverage, scenario.grid.anchor)
        g = grids[a]
        return boustrophedon_estimate(g, home, costs) if g.kept.any() else math.inf

    # bounded (module doc): every AUTO_STEP degrees, then the whole degrees round the best
    est = {a: estimate(a) for a in (longest, *AUTO_ANGLES[::AUTO_STEP])}
    coarse = sorted((e, a) for a, e in est.items() if math.isfinite(e))[:AUTO_REFINE]
    for _, a0 in coarse:
        for da in range(1 - AUTO_STEP, AUTO_STEP):
            a = float((round(a0) + da) % 180)
            if a not in est:
                est[a] = estimate(a)
    ranked = [a for e, a in sorted((e, a) for a, e in est.items() if math.isfinite(e))]
    finalists = [longest, *[a for a in ranked if a != longest][:AUTO_FINALISTS]]
    kept = bool(ranked)
    best, best_e = None, math.inf
    for a in finalists:
        grid = grids[a]
        if not grid.kept.any():
            continue
        p = plan_boustrophedon(
            grid, uav.altitude, no_fly_zones=nfz, energy_model=model, speed=uav.speed,
            rotation_rate=uav.rotation_rate, start=scenario.grid.start, home=home,
            router=router, optimise_order=True,
        )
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
