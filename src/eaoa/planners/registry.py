"""The methods of `eaoa plan --method` behind one interface (SPEC §6).

Every method returns a `PlanResult` whose path went through `finalise`: checked against the
obstacle solids, the no-fly zones and the altitude band (SPEC §8), with any offending level
segment re-routed round the inflated footprints.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

from eaoa.errors import UserInputError
from eaoa.planners.base import Planner, PlanResult
from eaoa.planners.basic import BasicPolicy
from eaoa.planners.detour import PathChecker
from eaoa.planners.eaoa import EaoaPolicy
from eaoa.planners.flyover import FlyoverPolicy
from eaoa.planners.runs import cell_obstacle_mask
from eaoa.planners.walk import TargetPolicy, mend, scene_of, walk
from eaoa.scenario.types import Scenario
from eaoa.topview.types import CoveragePlan

__all__ = ["ALL_METHODS", "EXTRA_METHODS", "PLANNERS", "get_planner", "run_method"]


@dataclass(frozen=True)
class WalkPlanner:
    """A bypassing method: phase 2's walk with the given target policy."""

    policy: TargetPolicy

    @property
    def name(self) -> str:
        return self.policy.name

    def plan(self, scenario: Scenario, coverage: CoveragePlan, **_) -> PlanResult:
        return walk(scenario, coverage, self.policy)


@dataclass(frozen=True)
class DiscardPlanner:
    name: str = "discard"

    def plan(self, scenario: Scenario, coverage: CoveragePlan, **_) -> PlanResult:
        from eaoa.planners.discard import plan_discard

        energy = scenario.energy.params
        blocked = cell_obstacle_mask(coverage.grid, scene_of(scenario), scenario.uav.clearance)
        return plan_discard(
            coverage, blocked, scenario.uav.altitude, no_fly=list(scenario.no_fly_zones) or None,
            lam=float(energy.get("lambda", 0.1164)), gamma=float(energy.get("gamma", 0.0173)),
        )


@dataclass(frozen=True)
class EgcppPlanner:
    name: str = "egcpp"

    def plan(
        self,
        scenario: Scenario,
        coverage: CoveragePlan,
        *,
        progress: Callable[[int, int], None] | None = None,
        node_budget: int | None = None,
        **_,
    ) -> PlanResult:
        from eaoa.planners.egcpp import plan_egcpp

        grid = coverage.grid
        energy = scenario.energy.params
        blocked = cell_obstacle_mask(grid, scene_of(scenario), scenario.uav.clearance)
        start = tuple(int(v) for v in coverage.cells[0]) if len(coverage.cells) else None
        budget = node_budget if node_budget is not None else scenario.extra.get("egcpp_node_budget")
        return plan_egcpp(
            grid, grid.kept & ~blocked, scenario.uav.altitude,
            node_budget=None if budget is None else int(budget),
            lam=float(energy.get("lambda", 0.1164)), gamma=float(energy.get("gamma", 0.0173)),
            no_fly=list(scenario.no_fly_zones) or None, blocked=blocked,
            phase1_start=start, progress=progress,
        )


#: The methods of SPEC §6, in the order `--method all` runs and prints them.
PLANNERS: dict[str, Planner] = {
    "eaoa": WalkPlanner(EaoaPolicy("eaoa", "paper")),
    "eaoa-optimal": WalkPlanner(EaoaPolicy("eaoa-optimal", "optimal")),
    "basic": WalkPlanner(BasicPolicy()),
    "discard": DiscardPlanner(),
    "egcpp": EgcppPlanner(),
    "flyover": WalkPlanner(FlyoverPolicy()),
}
#: Beyond SPEC §6: EAOA choosing, among the free windows, the one of least detour energy.
EXTRA_METHODS: dict[str, Planner] = {
    "eaoa-energy": WalkPlanner(EaoaPolicy("eaoa-energy", "optimal", "energy")),
}
ALL_METHODS = tuple(PLANNERS)


def get_planner(name: str) -> Planner:
    """The planner of a method name; `UserInputError` listing the choices otherwise."""
    found = PLANNERS.get(name) or EXTRA_METHODS.get(name)
    if found is None:
        choices = ", ".join([*PLANNERS, *EXTRA_METHODS])
        raise UserInputError(f"unknown method {name!r}: choose one of {choices} or 'all'")
    return found


def run_method(scenario: Scenario, coverage: CoveragePlan, name: str, **kwargs) -> PlanResult:
    """Plan with one method and check the result against SPEC §8 (mending level segments)."""
    result = get_planner(name).plan(scenario, coverage, **kwargs)
    uav = scenario.uav
    checker = PathChecker(
        scene_of(scenario), scenario.no_fly_zones, uav.clearance, scenario.frame.h_min,
        uav.max_altitude,
    )
    path, mended = mend(result.path, checker, checker.scene, uav.clearance)
    if mended:
        result = replace(
            result, path=path,
            warnings=(*result.warnings, f"{mended} segment(s) re-routed round obstacles in 2-D"),
        )
    return result
