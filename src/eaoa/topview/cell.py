"""The scenario's grid cell and its fence's half width (SPEC §2, §14), read from the scenario
alone: what phase 1 grids with (`eaoa.topview.plan`) and what the independent checker
(`eaoa.check`) holds the coverage path to, without either reaching into the other.
"""

from __future__ import annotations

from eaoa.errors import ScenarioError
from eaoa.survey import scenario_survey
from eaoa.topview.fence import fence_half_width
from eaoa.topview.grid import cell_size

__all__ = ["scenario_cell_size", "scenario_fence_half_width"]


def scenario_cell_size(scenario) -> tuple[float, float]:
    """(width, length) of the grid cell [m]: the scenario's ``grid`` block, else the survey's
    cell (``survey:``, `eaoa.survey`), else the paper's camera footprint (SPEC §2)."""
    g = scenario.grid
    if g.cell_width is not None and g.cell_length is not None:
        return float(g.cell_width), float(g.cell_length)
    if (g.cell_width is None) != (g.cell_length is None):
        missing = "grid.cell_length" if g.cell_length is None else "grid.cell_width"
        raise ScenarioError(f"{missing}: must be given together with the other cell size")
    survey = scenario_survey(scenario)
    if survey is not None:  # SPEC §17: (1 − S)·W × (1 − F)·L of the survey camera's images
        return survey.line_spacing_m, survey.trigger_m
    cam = scenario.camera
    return cell_size(scenario.uav.altitude, cam.footprint_fov, cam.aspect)


def scenario_fence_half_width(scenario) -> float:
    """Half a cell of the scenario's grid, ½·√(W² + L²) [m]: how far beyond the area its
    coverage path may fly (SPEC §14, `eaoa.topview.fence`)."""
    return fence_half_width(*scenario_cell_size(scenario))
