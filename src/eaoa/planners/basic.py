"""Method `basic`: the paper's 2-D basic approach (§3.1, Figure 1 Ob2).

Top view only, constant altitude: before a blocked run the UAV steps aside onto the plane P,
beside the footprints of the obstacles in its way inflated by clearance + W/2, on the nearer
side, holds that offset across the run and returns to the track at A″. Obstacles met by the
sideways line join the set and the offset is computed again.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely

from eaoa.geometry import union_all
from eaoa.planners.detour import MARGIN
from eaoa.planners.types import BlockTest, Target
from eaoa.planners.walk import Proposal, RunContext

__all__ = ["BasicPolicy", "basic_targets"]

_MAX_ROUNDS = 8


def _lateral_range(ctx: RunContext, idx: set[int], grow: float) -> tuple[float, float]:
    """(s_min, s_max) of the inflated footprints of ``idx`` clipped to the run's span [m]."""
    run = ctx.run
    feet = union_all([ctx.scene.obstacles[i].footprint(inflate=grow) for i in idx])
    # the span [0, t_end] as a wide strip, so only what stands beside the run counts
    wide = 1.0e4
    strip = shapely.polygons(np.array([run.point(0, -wide), run.point(run.t_end, -wide),
                                       run.point(run.t_end, wide), run.point(0, wide)]))
    part = shapely.intersection(feet, strip)
    xy = shapely.get_coordinates(part)
    if len(xy) == 0:
        return 0.0, 0.0
    s = (xy - run.a) @ run.r
    return float(s.min()), float(s.max())


def _met(scene, run, offsets, H: float, grow: float, known: set[int]) -> set[int]:
    """The obstacles not in ``known`` that the sideways lines at ``offsets`` (along the run's
    span, at altitude H) meet: within ``grow`` of the line in 3-D and with the footprint
    inflated by ``grow`` crossing it in the top view. The top-view test (cheap, on cached
    footprints) goes first; the 3-D distance is searched for the few left, in one query."""
    pairs = []
    for k, s in enumerate(offsets):
        side = shapely.linestrings(np.array([run.point(0, s), run.point(run.t_end, s)]))
        for i in scene.tree.query(side, predicate="dwithin", distance=grow):
            i = int(i)
            if i not in known and scene.obstacles[i].footprint(inflate=grow).intersects(side):
                pairs.append((k, i))
    if not pairs:
        return set()
    seg, obs = np.array(pairs).T
    ends = [[(*run.point(t, s), H) for s in offsets] for t in (0.0, run.t_end)]
    hit = scene.pairs_within(ends[0], ends[1], seg, obs, grow)
    return {int(i) for i in obs[hit]}


def basic_targets(ctx: RunContext) -> list[Target]:
    """The two sides of the obstacles in the way, nearer first (ties: left first); once per
    run and job (`basic`, `basic-edge` and `eaoa-energy` all need them)."""
    key = ("basic_targets", ctx.run.key, ctx.in_way, ctx.altitude)
    return list(ctx.plan.memo(key, (), lambda: tuple(_sides_of(ctx))))


def _sides_of(ctx: RunContext) -> list[Target]:
    sc, run, scene = ctx.scenario, ctx.run, ctx.scene
    c = sc.uav.clearance
    grow = c + 0.5 * sc.uav.width + MARGIN
    H = ctx.altitude
    line = shapely.LineString([run.a, run.a2])
    feet_c = {i: scene.obstacles[i].footprint(inflate=c) for i in ctx.in_way}
    idx = {i for i, f in feet_c.items() if f.intersects(line)}
    if not idx:
        return []
    lo = hi = 0.0
    for _ in range(_MAX_ROUNDS):
        lo, hi = _lateral_range(ctx, idx, grow)
        near = _met(scene, run, (lo, hi), H, grow, idx)
        if not near:
            break
        idx |= near
    left, right = Target("basic-left", lo, H), Target("basic-right", hi, H)
    return [left, right] if abs(lo) <= abs(hi) else [right, left]


@dataclass(frozen=True)
class BasicPolicy:
    name: str = "basic"
    mode: BlockTest = BlockTest.TOP_VIEW

    def propose(self, ctx: RunContext) -> Proposal:
        return Proposal(tuple(basic_targets(ctx)))

