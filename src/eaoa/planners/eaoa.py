"""Methods `eaoa` / `eaoa-optimal`: the frontal-view bypass (paper §3.3–3.4); `EaoaPolicy` with the
``energy`` objective (the window of least detour energy) is the policy `eaoa-energy` had before it
chose among every way past a run (`eaoa.planners.eaoa_energy`).

Before each blocked run the UAV at A builds the frame F on the plane P one cell ahead
(Eq. 1–2, or the scenario's ``frame.width``), renders the heatmap of the obstacles between A and
A″ (inflated by the clearance; no-fly zones drawn as full-height walls) and decides where to
move (Algorithms 1–4, `eaoa.avoidance.decide`). The decision becomes the first target; the
paper's 2-D basic detour follows as the fallback (SPEC §5: grow the frame, then the 2-D detour,
then leave the cell uncovered).
"""

from __future__ import annotations

from dataclasses import dataclass

from eaoa.avoidance.decide import decide
from eaoa.avoidance.objective import energy_objective, model_detour_cost
from eaoa.frontal.frame import frame_width, make_frame
from eaoa.frontal.heatmap import heatmap_from_scene
from eaoa.planners.basic import basic_targets
from eaoa.planners.types import BlockTest, Target
from eaoa.planners.walk import Proposal, RunContext, corridor
from eaoa.scene.solids import Box

__all__ = ["EaoaPolicy", "frame_for"]

#: Height of the wall that stands for a no-fly zone in the frontal view [m].
NFZ_WALL_TOP = 1.0e4


def frame_for(ctx: RunContext):
    """The frame F of a run: width b (Eq. 1–2 with h = the cell length, or ``frame.width``)."""
    sc = ctx.scenario
    b = sc.frame.width or frame_width(ctx.run.cell_length, sc.camera.front_fov)
    return make_frame(b, sc.frame.h_min, sc.frame.h_max, sc.uav.width, sc.uav.height)


def _nfz_walls(ctx: RunContext) -> list[Box]:
    walls = []
    for z in ctx.scenario.no_fly_zones:
        ring = tuple((float(x), float(y)) for x, y in z.exterior.coords[:-1])
        walls.append(Box(footprint_xy=ring, base=0.0, top=NFZ_WALL_TOP, name="no-fly zone"))
    return walls


@dataclass(frozen=True)
class EaoaPolicy:
    """The frontal-view decision; ``strategy`` "paper" or "optimal", ``objective`` "nearest" or
    "energy" (the detour A → S → A″ priced by the scenario's energy model)."""

    name: str = "eaoa"
    strategy: str = "paper"
    objective: str = "nearest"
    mode: BlockTest = BlockTest.FRONTAL

    def propose(self, ctx: RunContext) -> Proposal:
        sc, run = ctx.scenario, ctx.run
        c = sc.uav.clearance
        frame = frame_for(ctx)
        walls = _nfz_walls(ctx)
        growth = max(sc.frame.max_growth, 0)

        def render(fr):
            reach = 0.5 * fr.width
            idx = corridor(ctx.scene, run, reach, c)
            obstacles = [ctx.scene.obstacles[i] for i in idx] + walls
            return heatmap_from_scene(fr, obstacles, run.a, run.u, (0.0, run.t_end), c)

        objective = None
        if self.objective == "energy":
            objective = energy_objective(model_detour_cost(
                ctx.plan.energy, run.cell_length, sc.uav.speed, sc.uav.rotation_rate))
        decision = decide(
            render(frame),
            0.5 * frame.width,
            sc.uav.altitude,
            strategy=self.strategy,
            objective=objective,
            render=render,
            max_growth=growth,
            max_altitude=sc.uav.max_altitude,
        )
        targets: list[Target] = []
        if decision.blocked and decision.found and decision.offset is not None:
            ds, dz = decision.offset
            targets.append(Target(self.name, float(ds), float(sc.uav.altitude + dz)))
        return Proposal(tuple(targets), decision, fallback=lambda: basic_targets(ctx))
