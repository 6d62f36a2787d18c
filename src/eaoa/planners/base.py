"""The interface every planner method implements (SPEC §6)."""

from __future__ import annotations

from typing import Protocol

from eaoa.planners.context import PlanContext
from eaoa.planners.types import PlanResult
from eaoa.topview.types import CoveragePlan

__all__ = ["PlanResult", "Planner"]


class Planner(Protocol):
    """A method of `eaoa plan --method`: turns phase 1's coverage plan into a mission.

    ``plan`` takes everything from the context (`PlanContext`: scenario, scene, energy model,
    checker, method options, progress) and returns a `PlanResult`; the registry then checks
    the path against SPEC §8 (`eaoa.planners.registry.run_method`).
    """

    name: str

    def plan(self, ctx: PlanContext, coverage: CoveragePlan) -> PlanResult: ...
