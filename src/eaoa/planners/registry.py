"""The methods of `eaoa plan --method` behind one interface (SPEC §6).

A method is one file (a `TargetPolicy` for the bypassing walk, or a `Planner`) and one line in
`PLANNERS` (or `EXTRA_METHODS`, beyond SPEC §6). Every method returns a `PlanResult` whose path
went through `run_method`: checked against the obstacle solids, the no-fly zones and the
altitude band (SPEC §8), with any offending segment re-routed round the inflated footprints.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from eaoa.errors import UserInputError
from eaoa.methods import EXTRA_METHOD_NAMES, SPEC_METHOD_NAMES
from eaoa.path import SegmentKind
from eaoa.planners.base import Planner
from eaoa.planners.context import PlanContext
from eaoa.planners.discard import plan_discard
from eaoa.planners.eaoa_energy import EnergyChoicePlanner
from eaoa.planners.egcpp import plan_egcpp
from eaoa.planners.mend import mend
from eaoa.planners.policies import BYPASSING
from eaoa.planners.runs import cell_obstacle_mask
from eaoa.planners.types import PlanResult
from eaoa.planners.walk import TargetPolicy, walked
from eaoa.topview.costs import edge_costs
from eaoa.topview.types import CoveragePlan

__all__ = ["ALL_METHODS", "EXTRA_METHODS", "PLANNERS", "get_planner", "run_method"]


@dataclass(frozen=True)
class WalkPlanner:
    """A bypassing method: phase 2's walk with the given target policy."""

    policy: TargetPolicy

    @property
    def name(self) -> str:
        return self.policy.name

    def plan(self, ctx: PlanContext, coverage: CoveragePlan) -> PlanResult:
        return walked(ctx, coverage, self.policy)


def _grid_inputs(ctx: PlanContext, coverage: CoveragePlan):
    """What the grid methods share: the obstacle cells and what a metre flown and a degree
    turned cost [kJ/m], [kJ/deg] under the scenario's energy model at its speed and rotation
    rate (`eaoa.topview.costs.edge_costs`, SPEC §18), pricing their routes."""
    sc = ctx.scenario
    blocked = cell_obstacle_mask(coverage.grid, ctx.scene, sc.uav.clearance)
    costs = edge_costs(ctx.energy, sc.uav.speed, sc.uav.rotation_rate)
    return blocked, int((coverage.grid.kept & blocked).sum()), costs.per_m, costs.per_deg


@dataclass(frozen=True)
class DiscardPlanner:
    name: str = "discard"

    def plan(self, ctx: PlanContext, coverage: CoveragePlan) -> PlanResult:
        blocked, n_blocked, lam, gamma = _grid_inputs(ctx, coverage)
        sc = ctx.scenario
        result = plan_discard(coverage, blocked, sc.uav.altitude,
                              no_fly=list(sc.no_fly_zones) or None, lam=lam, gamma=gamma,
                              keep_in=ctx.checker.router.keep_in)
        return replace(result, blocked_cells=n_blocked)


@dataclass(frozen=True)
class EgcppPlanner:
    name: str = "egcpp"

    def plan(self, ctx: PlanContext, coverage: CoveragePlan) -> PlanResult:
        blocked, n_blocked, lam, gamma = _grid_inputs(ctx, coverage)
        sc, grid = ctx.scenario, coverage.grid
        start = tuple(int(v) for v in coverage.cells[0]) if len(coverage.cells) else None
        budget = ctx.option("egcpp_node_budget")
        result = plan_egcpp(
            grid, grid.kept & ~blocked, sc.uav.altitude,
            node_budget=None if budget is None else int(budget), lam=lam, gamma=gamma,
            no_fly=list(sc.no_fly_zones) or None, blocked=blocked,
            phase1_start=start, progress=ctx.report(self.name),
            keep_in=ctx.checker.router.keep_in,
        )
        if len(result.path) == 1 and len(coverage.cells) == 1 and not result.uncovered_cells:
            # a one-cell field: flown across its cell as phase 1 flies it (one waypoint would
            # have no heading for the camera)
            result = replace(result, path=coverage.path.merged())
        return replace(result, blocked_cells=n_blocked)


#: The methods of SPEC §6, in the order `--method all` runs and prints them.
PLANNERS: dict[str, Planner] = {
    "eaoa": WalkPlanner(BYPASSING["eaoa"]),
    "eaoa-optimal": WalkPlanner(BYPASSING["eaoa-optimal"]),
    "basic": WalkPlanner(BYPASSING["basic"]),
    "discard": DiscardPlanner(),
    "egcpp": EgcppPlanner(),
    "flyover": WalkPlanner(BYPASSING["flyover"]),
}
#: Beyond SPEC §6: EAOA choosing, among every way past each run, the sequence of least energy
#: under the scenario's model (SPEC §18); the basic approach stepping to the cell's edge as the
#: paper's Figure 1 and Table 1 draw it.
EXTRA_METHODS: dict[str, Planner] = {
    "eaoa-energy": EnergyChoicePlanner(),
    "basic-edge": WalkPlanner(BYPASSING["basic-edge"]),
}
ALL_METHODS = tuple(PLANNERS)
if ALL_METHODS != SPEC_METHOD_NAMES or not set(EXTRA_METHOD_NAMES) <= set(EXTRA_METHODS):
    raise ImportError("eaoa.planners.registry: its methods differ from eaoa.methods' names")


def get_planner(name: str) -> Planner:
    """The planner of a method name; `UserInputError` listing the choices otherwise."""
    found = PLANNERS.get(name) or EXTRA_METHODS.get(name)
    if found is None:
        choices = ", ".join([*PLANNERS, *EXTRA_METHODS])
        raise UserInputError(f"unknown method {name!r}: choose one of {choices} or 'all'")
    return found


def run_method(ctx: PlanContext, coverage: CoveragePlan, name: str) -> PlanResult:
    """Plan with one method and check the result against SPEC §8 (mending what breaks it)."""
    result = get_planner(name).plan(ctx, coverage)
    path, mended = mend(result.path, ctx.checker)
    if path is not result.path:  # re-routed segments, or only vertices that broke the rules dropped
        said = (f"{mended} segment(s) re-routed round obstacles in 2-D",) if mended else ()
        result = replace(result, path=path, warnings=(*result.warnings, *said))
    outside = int((result.path.kinds == SegmentKind.TRANSIT).sum())
    if outside:  # SPEC §14: only where no way exists inside the area plus half a cell
        result = replace(result, warnings=(
            *result.warnings,
            f"{outside} segment(s) leave the area plus half a cell (no way inside it round the "
            "no-fly zones and obstacles): flown as transit legs"))
    return result
