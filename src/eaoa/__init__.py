"""eaoa — energy-aware grid-based 3-D obstacle avoidance in coverage path planning for UAVs.

Phase 1 (`eaoa.topview`) plans the boustrophedon coverage path from the top view; phase 2
(`eaoa.frontal`, `eaoa.avoidance`, `eaoa.planners`) walks it and bypasses 3-D obstacles from the
frontal view (Future Internet 12(2):29, 2020).

The main entry points are importable from here (loaded on first use, so ``import eaoa`` stays
light)::

    import eaoa
    sc = eaoa.load_scenario("paper-1")
    result = eaoa.compare(sc, ["eaoa", "basic"])
    eaoa.export_mission(result.outcomes["eaoa"].result.path, sc, "plan", "paper-1.plan")
"""

from importlib import import_module
from typing import Any

from eaoa.errors import EaoaError, InfeasibleError, ScenarioError, UserInputError
from eaoa.path import Path, SegmentKind

__version__ = "0.1.0"

#: name -> module of the lazily imported entry points
_LAZY = {
    "load_scenario": "eaoa.scenario.load",
    "compare": "eaoa.pipeline",
    "plan_coverage": "eaoa.topview.plan",
    "decide": "eaoa.avoidance.decide",
    "evaluate": "eaoa.metrics",
    "export_mission": "eaoa.export",
    "reproduce": "eaoa.paper.reproduce",
}

__all__ = [
    "EaoaError",
    "InfeasibleError",
    "Path",
    "ScenarioError",
    "SegmentKind",
    "UserInputError",
    "__version__",
    *_LAZY,
]


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        return getattr(import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'eaoa' has no attribute {name!r}")
