"""The frontal view (phase 2): frame F, grid Γ and heatmaps (SPEC §4; paper §3.3, Eq. 1–5)."""

from eaoa.frontal.frame import GROWTH_HEIGHT_FRACTION, frame_width, grow_frame, make_frame
from eaoa.frontal.heatmap import heatmap_from_scene, heatmap_to_image, render_silhouettes
from eaoa.frontal.image import (
    area_resample,
    heatmap_from_array,
    heatmap_from_file,
    load_frame_image,
    overlap_weights,
)
from eaoa.frontal.types import Frame, Heatmap

__all__ = [
    "GROWTH_HEIGHT_FRACTION",
    "Frame",
    "Heatmap",
    "area_resample",
    "frame_width",
    "grow_frame",
    "heatmap_from_array",
    "heatmap_from_file",
    "heatmap_from_scene",
    "heatmap_to_image",
    "load_frame_image",
    "make_frame",
    "overlap_weights",
    "render_silhouettes",
]
