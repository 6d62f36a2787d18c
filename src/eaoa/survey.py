"""The camera model of a survey (SPEC §17 "A camera model for surveys"), in one place.

A frame camera looking straight down (gimbal −90°) from the height H [m] above the ground sees a
rectangle. With the sensor w × h [mm] (w the long side), the focal length f [mm] and the image
w_px × h_px [px], the long side lying across the track:

    W = H · w / f   (across the track),      L = H · h / f   (along the track)       [m]
    GSD = H · w / (f · w_px)  (the larger of the two axes' when the pixels are not square)

For a side overlap S and a front overlap F (fractions in [0, 1)) the sweep lines are
s = (1 − S) · W apart and a photo is taken every d = (1 − F) · L metres along the track; the
grid's cells become s × d (`eaoa.topview.cell.scenario_cell_size`). The camera is triggered by
distance from the start of the first survey leg (`SegmentKind.SWEEP`) to the end of the last one
only — never over take-off, transit or return (`survey_span`, `photo_positions`) — and the
coverage of a method is that of the images at those positions (`image_footprints`,
`eaoa.metrics.coverage_report`), each W × L scaled by z / H and turned with the heading flown.

Without ``survey:`` in the scenario none of this applies: the paper's footprint model (SPEC §2)
stays as it is. This module imports nothing of the planners, the CLI or the exports.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np
import shapely

from eaoa.path import SegmentKind

__all__ = [
    "CAMERAS",
    "DEFAULT_GIMBAL_PITCH_DEG",
    "CameraModel",
    "SurveyGeometry",
    "camera_of",
    "image_footprints",
    "image_ground",
    "photo_positions",
    "scenario_survey",
    "survey_geometry",
    "survey_span",
]

DEFAULT_GIMBAL_PITCH_DEG = -90.0  #: nadir, the mapping default unless a pitch is set [deg]


@dataclass(frozen=True)
class CameraModel:
    """A frame camera: sensor size, focal length and image size, with where they come from.

    Attributes
    ----------
    name : the key in `CAMERAS` (or ``"custom"``)
    label : what it is, in words
    sensor_mm : (w, h), the sensor's long and short side [mm]
    focal_mm : f, the lens's real (not 35 mm-equivalent) focal length [mm]
    image_px : (w_px, h_px), the image's long and short side [px]
    source : where the numbers come from
    """

    name: str
    label: str
    sensor_mm: tuple[float, float]
    focal_mm: float
    image_px: tuple[int, int]
    source: str = ""


#: Common survey payloads (SPEC §17). Sources: the makers' published specifications; the real
#: focal length of the 24 mm-equivalent 4/3 cameras is the one their images' EXIF records.
CAMERAS: Mapping[str, CameraModel] = MappingProxyType({c.name: c for c in (
    CameraModel(
        "zenmuse-p1-35", "DJI Zenmuse P1 with the DL 35 mm F2.8 LS ASPH lens",
        (35.9, 24.0), 35.0, (8192, 5460),
        "DJI Zenmuse P1 specs (dji.com/zenmuse-p1/specs): full-frame sensor 35.9 x 24 mm, "
        "photo size 3:2 8192 x 5460, lens DJI DL 35 mm"),
    CameraModel(
        "mavic-3e", "DJI Mavic 3 Enterprise (M3E) wide camera, 4/3 CMOS 20 MP",
        (17.3, 13.0), 12.29, (5280, 3956),
        "DJI Mavic 3 Enterprise specs (enterprise.dji.com/mavic-3-enterprise/specs): 4/3 CMOS "
        "(17.3 x 13.0 mm), max image size 5280 x 3956, 24 mm equivalent; EXIF FocalLength "
        "12.29 mm"),
    CameraModel(
        "matrice-3m", "DJI Mavic 3 Multispectral (M3M, WPML enum 'm3m') RGB camera, 4/3 CMOS 20 MP",
        (17.3, 13.0), 12.29, (5280, 3956),
        "DJI Mavic 3M specs (ag.dji.com/mavic-3-m/specs): RGB camera 4/3 CMOS (17.3 x 13.0 mm), "
        "max image size 5280 x 3956, 24 mm equivalent; EXIF FocalLength 12.29 mm"),
    CameraModel(
        "phantom-4-pro", "DJI Phantom 4 Pro, 1-inch CMOS 20 MP",
        (13.2, 8.8), 8.8, (5472, 3648),
        "DJI Phantom 4 Pro specs (dji.com/phantom-4-pro/info): 1\" CMOS 20 MP (13.2 x 8.8 mm), "
        "lens 8.8 mm / 24 mm equivalent, image size 3:2 5472 x 3648"),
    CameraModel(
        "generic-1inch", "a generic 1-inch 20 MP camera with a 24 mm-equivalent lens",
        (13.2, 8.8), 8.8, (5472, 3648),
        "the 1-inch type sensor's nominal 13.2 x 8.8 mm, 20 MP at 3:2 (5472 x 3648); "
        "f = 24 mm x d / 43.27 mm for the sensor diagonal d = 15.86 mm (24 mm equivalent)"),
)})
#: other names accepted for a table entry
CAMERA_ALIASES: Mapping[str, str] = MappingProxyType({"mavic-3m": "matrice-3m", "m3e": "mavic-3e",
                                                      "m3m": "matrice-3m", "p1": "zenmuse-p1-35"})


def camera_of(camera) -> CameraModel | None:
    """The `CameraModel` of a scenario's ``camera`` (`eaoa.scenario.types.Camera`): its table
    entry (``model``), its own sensor, focal length and image size, or None (the paper's
    footprint camera only)."""
    name = getattr(camera, "model", None)
    if name is not None:
        return CAMERAS[CAMERA_ALIASES.get(name, name)]
    if getattr(camera, "sensor_mm", None) is None:
        return None
    return CameraModel("custom", "the scenario's camera", tuple(camera.sensor_mm),
                       float(camera.focal_mm), tuple(camera.image_px), "the scenario file")


def image_ground(height_m: float, sensor_mm, focal_mm: float) -> tuple[float, float]:
    """(W across, L along) [m] of one nadir image at ``height_m``: H·w/f and H·h/f, the sensor's
    long side w across the track."""
    w, h = sorted((float(sensor_mm[0]), float(sensor_mm[1])), reverse=True)
    return float(height_m) * w / float(focal_mm), float(height_m) * h / float(focal_mm)


@dataclass(frozen=True)
class SurveyGeometry:
    """A survey's numbers at the nominal height (`survey_geometry`).

    Attributes
    ----------
    camera : CameraModel
    height_m : H [m]
    side_overlap, front_overlap : S, F
    gsd_cm : ground sample distance [cm/px]
    image_ground_m : (W, L), one image's ground size across and along the track [m]
    line_spacing_m : (1 − S)·W [m]
    trigger_m : (1 − F)·L, a photo every this many metres [m]
    """

    camera: CameraModel
    height_m: float
    side_overlap: float
    front_overlap: float
    gsd_cm: float
    image_ground_m: tuple[float, float]
    line_spacing_m: float
    trigger_m: float

    def as_json(self, photos: int | None = None) -> dict:
        """The ``survey`` object of `eaoa plan --json` (SPEC §17)."""
        w, ln = self.image_ground_m
        return {"gsd_cm": self.gsd_cm, "image_ground_m": [w, ln],
                "line_spacing_m": self.line_spacing_m, "trigger_m": self.trigger_m,
                "photos": photos}


def survey_geometry(camera: CameraModel, side_overlap: float, front_overlap: float,
                    height_m: float) -> SurveyGeometry:
    """The ground sizes, GSD, line spacing and trigger distance (module docstring)."""
    W, L = image_ground(height_m, camera.sensor_mm, camera.focal_mm)
    w, h = sorted(camera.sensor_mm, reverse=True)
    pw, ph = sorted(camera.image_px, reverse=True)
    gsd = max(height_m * w / (camera.focal_mm * pw), height_m * h / (camera.focal_mm * ph))
    S, F = float(side_overlap), float(front_overlap)
    return SurveyGeometry(camera, float(height_m), S, F, 100.0 * gsd, (W, L),
                          (1.0 - S) * W, (1.0 - F) * L)


def scenario_survey(scenario) -> SurveyGeometry | None:
    """The survey of a scenario with ``survey:`` (its camera at ``uav.altitude``), else None."""
    survey = getattr(scenario, "survey", None)
    if survey is None:
        return None
    camera = camera_of(scenario.camera)
    if camera is None:  # the loader refuses it; a hand-made Scenario gets the same words
        raise ValueError("survey: needs a camera with a sensor: camera: {model: NAME} or "
                         "camera: {sensor_mm, focal_mm, image_px}")
    return survey_geometry(camera, survey.side_overlap, survey.front_overlap,
                           scenario.uav.altitude)


def survey_span(kinds) -> tuple[int, int] | None:
    """(i, j): the camera is on from vertex i (start of the first survey leg) to vertex j (end
    of the last), or None when the path has no survey leg."""
    sweep = np.flatnonzero(np.asarray(kinds) == int(SegmentKind.SWEEP))
    if len(sweep) == 0:
        return None
    return int(sweep[0]), int(sweep[-1]) + 1


def photo_positions(points, kinds, trigger_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Where the photos are taken: (xyz (K, 3) [m], unit heading (K, 2)).

    The first at the start of the first survey leg, then one every ``trigger_m`` of horizontal
    distance flown, up to the end of the last survey leg (distance triggering, as
    DO_SET_CAM_TRIGG_DIST counts it). The heading is that of the leg flown there (a vertical leg
    keeps the one before).
    """
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    span = survey_span(kinds)
    if span is None or not (math.isfinite(trigger_m) and trigger_m > 0):
        return np.zeros((0, 3)), np.zeros((0, 2))
    p = pts[span[0]:span[1] + 1]
    d = np.diff(p[:, :2], axis=0)
    h = np.hypot(d[:, 0], d[:, 1])
    s = np.concatenate([[0.0], np.cumsum(h)])
    k = np.arange(math.floor(s[-1] / trigger_m + 1e-9) + 1)
    at = np.minimum(k * float(trigger_m), s[-1])
    seg = np.clip(np.searchsorted(s, at, side="right") - 1, 0, len(h) - 1)
    t = np.where(h[seg] > 1e-12, (at - s[seg]) / np.where(h[seg] > 1e-12, h[seg], 1.0), 0.0)
    xyz = p[seg] + t[:, None] * (p[seg + 1] - p[seg])
    ok = h > 1e-9
    idx = np.maximum.accumulate(np.where(ok, np.arange(len(h)), -1))
    first = int(np.argmax(ok)) if ok.any() else 0
    idx[idx < 0] = first
    dirs = d[idx] / np.where(h[idx] > 1e-9, h[idx], 1.0)[:, None]
    if not ok.any():
        dirs = np.tile([1.0, 0.0], (len(h), 1))
    return xyz, dirs[seg]


def image_footprints(xyz, dirs, image_ground_m, height_m: float) -> np.ndarray:
    """The ground rectangle of each photo (shapely polygons): W × L scaled by z / H, the long
    side W across the heading, centred below the camera."""
    xyz = np.asarray(xyz, dtype=float).reshape(-1, 3)
    if len(xyz) == 0:
        return np.zeros(0, dtype=object)
    dirs = np.asarray(dirs, dtype=float).reshape(-1, 2)
    nrm = np.column_stack([-dirs[:, 1], dirs[:, 0]])
    scale = np.clip(xyz[:, 2], 0.0, None) / float(height_m)
    W, L = image_ground_m
    corners = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], dtype=float) * 0.5  # (along, across)
    along = corners[:, 0][None, :, None] * (L * scale)[:, None, None] * dirs[:, None, :]
    across = corners[:, 1][None, :, None] * (W * scale)[:, None, None] * nrm[:, None, :]
    ring = xyz[:, None, :2] + along + across  # (K, 4, 2)
    return shapely.polygons(ring)
