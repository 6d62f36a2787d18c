"""The interface every planner method implements (SPEC §6)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol

from eaoa.avoidance.types import Decision
from eaoa.path import Path
from eaoa.scenario.types import Scenario
from eaoa.topview.types import CoveragePlan

__all__ = ["PlanResult", "Planner"]


@dataclass(frozen=True, eq=False)
class PlanResult:
    """A planned mission: the path and what the method has to say about it."""

    method: str
    path: Path
    uncovered_cells: tuple[tuple[int, int], ...] = ()  #: grid cells left uncovered (row, col)
    decisions: tuple[Decision, ...] = ()  #: one per blocked run (phase-2 methods)
    warnings: tuple[str, ...] = ()
    info: dict[str, Any] = field(default_factory=dict)  #: e.g. {"proven_optimal": True}


class Planner(Protocol):
    """A method of `eaoa plan --method`: turns phase 1's coverage plan into a mission."""

    name: str

    def plan(self, scenario: Scenario, coverage: CoveragePlan) -> PlanResult: ...
