"""Phase 2 and the baselines: the methods of `eaoa plan --method` (SPEC §6).

`PlanContext` (what one job shares) goes in, a `PlanResult` (the path and one `RunOutcome` per
blocked run) comes out; `PLANNERS` is the registry of methods. `eaoa-energy` (SPEC §18) prices
every way past each run (`eaoa.planners.pricing`) and chooses the sequence by dynamic
programming (`eaoa.planners.choose`); its runs carry the ways priced (`WayPast`).
"""

from eaoa.planners.base import Planner
from eaoa.planners.context import PlanContext
from eaoa.planners.registry import ALL_METHODS, EXTRA_METHODS, PLANNERS, get_planner, run_method
from eaoa.planners.types import BypassShape, ObstacleRef, PlanResult, RunOutcome, Target, WayPast

__all__ = [
    "ALL_METHODS",
    "EXTRA_METHODS",
    "PLANNERS",
    "BypassShape",
    "ObstacleRef",
    "PlanContext",
    "PlanResult",
    "Planner",
    "RunOutcome",
    "Target",
    "WayPast",
    "get_planner",
    "run_method",
]
