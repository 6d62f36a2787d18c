"""Phase 2 and the baselines: the methods of `eaoa plan --method` (SPEC §6)."""

from eaoa.planners.base import Planner, PlanResult
from eaoa.planners.registry import ALL_METHODS, EXTRA_METHODS, PLANNERS, get_planner, run_method

__all__ = ["ALL_METHODS", "EXTRA_METHODS", "PLANNERS", "PlanResult", "Planner", "get_planner", "run_method"]
