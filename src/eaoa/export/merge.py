"""Waypoints on a straight run merged (SPEC §17): `eaoa.flight.merge`, where the mission that is
both priced and written (`eaoa.flown.mission`) takes it from."""

from eaoa.flight.merge import MERGE_TOLERANCE_M, merge_straight_runs, straight_run_mask

__all__ = ["MERGE_TOLERANCE_M", "merge_straight_runs", "straight_run_mask"]
