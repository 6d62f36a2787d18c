"""The flight as a real multirotor flies it: vehicle profiles, missions, a jerk-limited
trajectory, a physical power model, real logs and calibration (SPEC §13)."""
