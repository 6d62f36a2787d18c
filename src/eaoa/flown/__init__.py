"""A plan flown (SPEC §13, §14): the mission a planned path of a scenario is flown as
(`eaoa.flown.mission`) and the adapters from a plan to the flight model (`eaoa.flown.predict`).

The layer above the planners and below the pipeline and the exporters: `eaoa.flight` (vehicle,
power, trajectory, missions, logs) sits below the energy models and knows nothing of scenarios.
"""
