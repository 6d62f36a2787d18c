"""Camera triggering by distance from a front/side overlap (SPEC §17).

The image on the ground is the survey camera's (`eaoa.survey`: W = H·w/f across the track,
L = H·h/f along) when the scenario names one (``camera: {model: NAME}`` or its sensor, focal
length and image size); otherwise the rectangle inscribed in the paper's circular footprint (SPEC
§2, the same rectangle as the grid cell): at height H [m] with the downward field of view ``fov``
(across the diagonal) and aspect ratio k = width / length,

    r = H · tan(fov / 2),   W = 2 r k / √(1 + k²)   (across track),   L = 2 r / √(1 + k²)   (along).

A photo every d metres along the track gives the front overlap o_f = 1 − d / L, so for a wanted
front overlap

    d = L · (1 − o_f)                                  (DO_SET_CAM_TRIGG_DIST param 1, Litchi
                                                        photo_distinterval, WPML multipleDistance)

and sweep lines s metres apart (the grid's cell width) give the side overlap o_s = 1 − s / W.
With ``survey: {side_overlap, front_overlap}`` the lines are already (1 − S)·W apart and d is
(1 − F)·L (`eaoa.survey`); ``--front-overlap`` then overrides F for the trigger only. A wanted
``--side-overlap`` is checked, not imposed: when the lines give less than asked, the export is
refused, naming the ``survey.side_overlap`` that would give it. The nominal height
``uav.altitude`` is used: over a detour the UAV is higher and the overlap larger.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from eaoa.errors import ExportError
from eaoa.scenario.types import Scenario
from eaoa.survey import CAMERAS, camera_of, image_ground, scenario_survey
from eaoa.topview.plan import scenario_cell_size

__all__ = ["PhotoPlan", "image_footprint", "photo_plan", "scenario_image_ground"]


def image_footprint(height_m: float, fov_deg: float, aspect: float) -> tuple[float, float]:
    """(across-track width W, along-track length L) of one image on the ground [m]."""
    r = float(height_m) * math.tan(math.radians(float(fov_deg)) / 2.0)
    d = math.sqrt(1.0 + float(aspect) ** 2)
    return 2.0 * r * float(aspect) / d, 2.0 * r / d


def scenario_image_ground(scenario: Scenario) -> tuple[float, float]:
    """(W, L) [m] of one image at ``uav.altitude``: the survey camera's when the scenario has one
    (`eaoa.survey.image_ground`), else the paper's footprint rectangle (`image_footprint`)."""
    cam = camera_of(scenario.camera)
    if cam is not None:
        return image_ground(scenario.uav.altitude, cam.sensor_mm, cam.focal_mm)
    return image_footprint(scenario.uav.altitude, scenario.camera.footprint_fov,
                           scenario.camera.aspect)


@dataclass(frozen=True)
class PhotoPlan:
    """Distance triggering of the camera.

    Attributes
    ----------
    trigger_distance_m : float
        d, a photo every d metres along the track. [m]
    front_overlap, side_overlap : float
        The overlaps this gives, fractions in [0, 1): o_f = 1 − d/L, o_s = 1 − s/W.
    footprint_m : tuple of float
        (W, L) of one image at the nominal height. [m]
    line_spacing_m : float
        s, the distance between sweep lines (the grid's cell width). [m]
    """

    trigger_distance_m: float
    front_overlap: float
    side_overlap: float
    footprint_m: tuple[float, float]
    line_spacing_m: float


def _fraction(name: str, value: float) -> float:
    v = float(value)
    if not (0.0 <= v < 1.0) or not math.isfinite(v):
        raise ExportError(f"{name} {value!r}: must be a fraction in [0, 1), e.g. 0.75")
    return v


def _short_of(scenario: Scenario, o_s: float, o_s_actual: float, spacing: float,
              w: float) -> str:
    """The refusal of a ``--side-overlap`` the lines do not give, naming what would."""
    head = (f"--side-overlap {o_s:g}: the sweep lines are {spacing:.2f} m apart, which gives "
            f"{max(o_s_actual, 0.0):.2f} with images {w:.2f} m wide; ")
    if scenario.survey is not None:
        return head + f"set survey.side_overlap to {o_s:g} (lines (1 - S)·W apart)"
    camera = "" if camera_of(scenario.camera) is not None else (
        " and a survey camera, camera: {model: NAME} (" + ", ".join(CAMERAS) + ")")
    return head + (f"add survey: {{side_overlap: {o_s:g}}}{camera} to the scenario: its lines "
                   f"are then (1 - S)·W apart ({w * (1 - o_s):.2f} m with these images)")


def photo_plan(
    scenario: Scenario, front_overlap: float | None, side_overlap: float | None = None
) -> PhotoPlan:
    """The trigger distance for ``front_overlap`` (None = the scenario's ``survey``) over
    ``scenario``'s grid (see the module doc).

    Raises `ExportError` for an overlap outside [0, 1) or a side overlap the grid's line spacing
    cannot give.
    """
    survey = scenario_survey(scenario)
    if front_overlap is None:
        if survey is None:
            raise ExportError("--front-overlap: needed for camera triggering without survey:")
        front_overlap = survey.front_overlap
    o_f = _fraction("--front-overlap", front_overlap)
    w, ln = scenario_image_ground(scenario)
    spacing, _ = scenario_cell_size(scenario)
    o_s_actual = 1.0 - float(spacing) / w
    if side_overlap is not None:
        o_s = _fraction("--side-overlap", side_overlap)
        if o_s_actual + 1e-9 < o_s:
            raise ExportError(_short_of(scenario, o_s, o_s_actual, float(spacing), w))
    d = ln * (1.0 - o_f)
    if d <= 0:
        raise ExportError("--front-overlap leaves no distance between photos")
    return PhotoPlan(
        trigger_distance_m=d,
        front_overlap=o_f,
        side_overlap=max(o_s_actual, 0.0),
        footprint_m=(w, ln),
        line_spacing_m=float(spacing),
    )
