"""Paths and shapes shared by the scenario tests."""

from __future__ import annotations

from eaoa.scenario.builtin import BUILTIN_DIR

DATA_DIR = BUILTIN_DIR / "data"
AREA_WPL = DATA_DIR / "real_flight_area.waypoints"
OBST_WPL = DATA_DIR / "real_flight_obstacles.waypoints"
SQUARE = [[0, 0], [100, 0], [100, 115], [0, 115]]
