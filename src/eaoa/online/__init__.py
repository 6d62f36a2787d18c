"""Phase 2 flown online: the closed-loop flight with a camera (SPEC §19).

- `eaoa.online.world` — the true world: the map's obstacles displaced by the map error, pop-up
  (unknown) and moving obstacles;
- `eaoa.online.camera` — a pinhole depth camera rendered by a vectorised ray cast against the
  exact solids;
- `eaoa.online.loop` — the onboard loop from depth frames only: the frontal heatmap Γ, the block
  test within the stopping distance, the method's decision, the detour spliced into the mission,
  moving obstacles tracked and avoided by their predicted position, hover when nothing is safe;
- `eaoa.online.run` — one `eaoa sim` run: the method, the baselines and the offline plan;
- `eaoa.online.mavlink` — a flown track streamed as a live MAVLink 2 vehicle;
- `eaoa.online.types` — the small values passed between the stages.
"""
