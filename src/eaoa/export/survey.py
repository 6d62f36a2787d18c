"""Camera triggering by distance from a front/side overlap (SPEC §17).

The image footprint on the ground is the rectangle inscribed in the camera's circular footprint
(SPEC §2, the same rectangle as the grid cell): at height H [m] with the downward field of view
``fov`` (across the diagonal) and aspect ratio k = width / length,

    r = H · tan(fov / 2),   W = 2 r k / √(1 + k²)   (across track),   L = 2 r / √(1 + k²)   (along).

A photo every d metres along the track gives the front overlap o_f = 1 − d / L, so for a wanted
front overlap

    d = L · (1 − o_f)                                  (DO_SET_CAM_TRIGG_DIST param 1, Litchi
                                                        photo_distinterval, WPML multipleDistance)

and sweep lines s metres apart (the grid's cell width) give the side overlap o_s = 1 − s / W. The
line spacing is the planner's (phase 1 covers cell by cell), so a wanted side overlap is checked,
not imposed: when the grid's spacing gives less than asked, the export is refused with the cell
width that would give it, s = W · (1 − o_s). The nominal height ``uav.altitude`` is used: over a
detour the UAV is higher and the overlap larger.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from eaoa.errors import ExportError
from eaoa.scenario.types import Scenario

__all__ = ["PhotoPlan", "image_footprint", "photo_plan"]


def image_footprint(height_m: float, fov_deg: float, aspect: float) -> tuple[float, float]:
    """(across-track width W, along-track length L) of one image on the ground [m]."""
    r = float(height_m) * math.tan(math.radians(float(fov_deg)) / 2.0)
    d = math.sqrt(1.0 + float(aspect) ** 2)
    return 2.0 * r * float(aspect) / d, 2.0 * r / d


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


def photo_plan(
    scenario: Scenario, front_overlap: float, side_overlap: float | None = None
) -> PhotoPlan:
    """The trigger distance for ``front_overlap`` over ``scenario``'s grid (see the module doc).

    Raises `ExportError` for an overlap outside [0, 1) or a side overlap the grid's line spacing
    cannot give.
    """
    from eaoa.topview.plan import scenario_cell_size

    o_f = _fraction("--front-overlap", front_overlap)
    cam = scenario.camera
    w, ln = image_footprint(scenario.uav.altitude, cam.footprint_fov, cam.aspect)
    spacing, _ = scenario_cell_size(scenario)
    o_s_actual = 1.0 - float(spacing) / w
    if side_overlap is not None:
        o_s = _fraction("--side-overlap", side_overlap)
        if o_s_actual + 1e-9 < o_s:
            raise ExportError(
                f"--side-overlap {o_s:g}: the grid's sweep lines are {spacing:.2f} m apart, which "
                f"gives {max(o_s_actual, 0.0):.2f} with images {w:.2f} m wide; set grid.cell_width "
                f"to at most {w * (1 - o_s):.2f} m"
            )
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
