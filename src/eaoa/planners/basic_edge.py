"""Method `basic-edge`: the basic approach as the paper's Figure 1 and Table 1 draw it.

Top view only, constant altitude, like `basic`; but the UAV steps aside to the EDGE OF THE CELL
(lateral offset ± cell width / 2, on the side `basic` finds nearer) rather than just beside the
obstacle's inflated footprint. On the paper's Scenario 1 (16.667 m × 11.5 m cells) each such
detour turns by atan(8.333 / 11.5) = 35.9° four times: 4 × 143.7° over the 900° of phase 1 are
the 1 476° of Table 1's basic row. Where the edge is not clear of the obstacle (a footprint wider
than the cell) the walk falls back to `basic`'s own sides.
"""

from __future__ import annotations

from dataclasses import dataclass

from eaoa.planners.basic import basic_targets
from eaoa.planners.types import BlockTest, Target
from eaoa.planners.walk import Proposal, RunContext
from eaoa.topview.cell import scenario_cell_size

__all__ = ["BasicEdgePolicy", "edge_targets"]


def edge_targets(ctx: RunContext, sides: list[Target]) -> list[Target]:
    """The cell's edge (± cell width / 2, at the run's altitude) on each of `basic`'s
    ``sides``, in their order: ``edge-left`` / ``edge-right``."""
    half = 0.5 * scenario_cell_size(ctx.scenario)[0]
    return [Target(f"edge-{t.label.rsplit('-', 1)[-1]}", half if t.s > 0 else -half,
                   ctx.altitude) for t in sides]


@dataclass(frozen=True)
class BasicEdgePolicy:
    name: str = "basic-edge"
    mode: BlockTest = BlockTest.TOP_VIEW

    def propose(self, ctx: RunContext) -> Proposal:
        sides = basic_targets(ctx)
        return Proposal((*edge_targets(ctx, sides), *sides))
