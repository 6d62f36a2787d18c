"""Phase 2 flown online: the closed-loop flight with a camera (SPEC §19).

- `eaoa.online.world` — the true world: the map's obstacles displaced by the map error, pop-up
  (unknown) and moving obstacles;
- `eaoa.online.camera` — a pinhole depth camera rendered by a vectorised ray cast against the
  exact solids;
- `eaoa.online.perception` — a depth frame's points (min-pooled, back-projected) and surfaces;
- `eaoa.online.onboard` — what runs on the vehicle from those points: the block test, moving
  obstacles tracked and avoided by their predicted position, the frontal heatmap Γ and the
  method's decision;
- `eaoa.online.loop` — the closed loop: the flight from the current speed, when to decide (the
  stopping distance), the detour spliced into the mission, hover when nothing is safe;
- `eaoa.online.run` — one `eaoa sim` run: the method, the baselines and the offline plan;
- `eaoa.online.mavlink` — a flown track streamed as a live MAVLink 2 vehicle;
- `eaoa.online.types` — the small values passed between the stages.
"""
