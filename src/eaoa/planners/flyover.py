"""Method `flyover`: climb above the run's tallest obstacle + clearance, then descend (SPEC §6).

When that is above ``uav.max_altitude`` the run falls back to the 2-D detour of `basic` (S on P
beside the inflated footprints), then to the walk's level route and to leaving it uncovered
(SPEC §5): it never fails where another method's way exists."""

from __future__ import annotations

from dataclasses import dataclass

import shapely

from eaoa.planners.basic import basic_targets
from eaoa.planners.detour import MARGIN
from eaoa.planners.types import BlockTest, Target
from eaoa.planners.walk import Proposal, RunContext

__all__ = ["FlyoverPolicy"]


@dataclass(frozen=True)
class FlyoverPolicy:
    name: str = "flyover"
    mode: BlockTest = BlockTest.FRONTAL

    def propose(self, ctx: RunContext) -> Proposal:
        sc = ctx.scenario
        run, c = ctx.run, sc.uav.clearance
        track = shapely.LineString([run.a, run.a2])
        over = [i for i in ctx.in_way if ctx.scene.obstacles[i].footprint(inflate=c).intersects(track)]
        if not over:
            return Proposal(())
        top = max(float(ctx.scene.obstacles[i].bounds()[5]) for i in over)
        z = max(top + sc.uav.clearance + MARGIN, ctx.altitude)
        if z > sc.uav.max_altitude:
            # SPEC §5: then the 2-D detour of §6 `basic` (S on P beside the footprints)
            return Proposal((), notes=(f"the obstacles reach {top:.1f} m: too tall to fly over",),
                            fallback=lambda: basic_targets(ctx))
        return Proposal((Target("flyover", 0.0, z),))
