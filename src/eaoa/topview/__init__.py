"""Phase 1 — the top-view grid and the boustrophedon coverage path (SPEC §2, paper §3.2)."""

from eaoa.topview.grid import build_grid, cell_size, sweep_angle_longest_side
from eaoa.topview.plan import plan_coverage
from eaoa.topview.sweep import plan_boustrophedon, sweep_candidates
from eaoa.topview.types import CoveragePlan, Grid

__all__ = [
    "CoveragePlan",
    "Grid",
    "build_grid",
    "cell_size",
    "plan_boustrophedon",
    "plan_coverage",
    "sweep_angle_longest_side",
    "sweep_candidates",
]
