"""Phase 2, the avoidance decision on a frontal heatmap (SPEC §5; paper §3.4, Alg. 1–4).

Strategies search (`paper`: Algorithms 1–4; `optimal`: every free window), objectives pick
(`nearest`, or `energy_objective(cost)`), and `decide` ties them together.
"""

from eaoa.avoidance.decide import STRATEGIES, check_heatmap, decide, solution_cell_of
from eaoa.avoidance.objective import (
    OBJECTIVES,
    TIE_TOL,
    Candidates,
    energy_objective,
    linear_detour_cost,
    nearest,
)
from eaoa.avoidance.optimal import free_windows, optimal_candidates
from eaoa.avoidance.paper import (
    boundary_cells,
    nearest_zero_cells,
    paper_candidates,
    ring_search,
    vector_search,
)
from eaoa.avoidance.types import Decision

__all__ = [
    "OBJECTIVES",
    "STRATEGIES",
    "TIE_TOL",
    "Candidates",
    "Decision",
    "boundary_cells",
    "check_heatmap",
    "decide",
    "energy_objective",
    "free_windows",
    "linear_detour_cost",
    "nearest",
    "nearest_zero_cells",
    "optimal_candidates",
    "paper_candidates",
    "ring_search",
    "solution_cell_of",
    "vector_search",
]
