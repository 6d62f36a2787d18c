"""eaoa — energy-aware grid-based 3-D obstacle avoidance in coverage path planning for UAVs.

Phase 1 (`eaoa.topview`) plans the boustrophedon coverage path from the top view; phase 2
(`eaoa.frontal`, `eaoa.avoidance`, `eaoa.planners`) walks it and bypasses 3-D obstacles from the
frontal view (Future Internet 12(2):29, 2020).
"""

from eaoa.errors import EaoaError, ScenarioError, UserInputError
from eaoa.path import Path, SegmentKind

__version__ = "0.1.0"

__all__ = ["EaoaError", "Path", "ScenarioError", "SegmentKind", "UserInputError", "__version__"]
