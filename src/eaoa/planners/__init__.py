"""Phase 2 and the baselines: the methods of `eaoa plan --method` (SPEC §6).

`PlanContext` (what one job shares) goes in, a `PlanResult` (the path and one `RunOutcome` per
blocked run) comes out; `PLANNERS` is the registry of methods.
"""

from eaoa.planners.base import Planner
from eaoa.planners.context import PlanContext
from eaoa.planners.registry import ALL_METHODS, EXTRA_METHODS, PLANNERS, get_planner, run_method
from eaoa.planners.types import BypassShape, ObstacleRef, PlanResult, RunOutcome, Target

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
    "get_planner",
    "run_method",
]
