"""Colours and line styles shared by the pictures (methods, obstacle kinds, segment kinds)."""

from __future__ import annotations

from typing import Any

from eaoa.path import SegmentKind

__all__ = ["KIND_STYLES", "METHOD_STYLES", "OBSTACLE_STYLES", "method_style", "obstacle_style"]

#: Colour and line style of each planner method (SPEC §6); unknown methods cycle `EXTRA_STYLES`.
METHOD_STYLES: dict[str, dict[str, Any]] = {
    "eaoa": {"color": "#d62728", "linestyle": "-"},
    "eaoa-optimal": {"color": "#7b3294", "linestyle": (0, (6, 2))},
    "basic": {"color": "#1f5fbf", "linestyle": (0, (8, 2, 2, 2))},
    "discard": {"color": "#e08214", "linestyle": (0, (2, 1.5))},
    "egcpp": {"color": "#0f9b8e", "linestyle": (0, (4, 1.5, 1, 1.5, 1, 1.5))},
    "flyover": {"color": "#8c510a", "linestyle": (0, (10, 3))},
}
EXTRA_STYLES: list[dict[str, Any]] = [
    {"color": c, "linestyle": ls}
    for c, ls in zip(
        ["#e7298a", "#66a61e", "#386cb0", "#bf5b17", "#666666"],
        ["-", (0, (6, 2)), (0, (2, 1.5)), (0, (8, 2, 2, 2)), (0, (4, 1.5, 1, 1.5))],
        strict=True,
    )
]

#: Top-view / 3-D colour and legend label of each obstacle kind (SPEC §3); any other kind is
#: drawn as "mesh".
OBSTACLE_STYLES: dict[str, dict[str, str]] = {
    "box": {"color": "#8d8d8d", "edge": "#3d3d3d", "label": "building (box)"},
    "tree": {"color": "#4d9a2a", "edge": "#23501a", "label": "tree"},
    "palm": {"color": "#b5cf3b", "edge": "#5f7016", "label": "palm"},
    "cylinder": {"color": "#5b4636", "edge": "#2b1f16", "label": "pole (cylinder)"},
    "plate": {"color": "#f2b701", "edge": "#d19a00", "label": "signboard (plate)"},
    "mesh": {"color": "#a08cbf", "edge": "#4f3f6b", "label": "mesh"},
    "dsm": {"color": "none", "edge": "#6b4a26", "label": "DSM cells (outline)"},
    "lidar": {"color": "none", "edge": "#6b4a26", "label": "LiDAR cells (outline)"},
}

#: Colour, legend label and line width of each segment kind in the 3-D view.
KIND_STYLES: dict[int, dict[str, Any]] = {
    int(SegmentKind.SWEEP): {"color": "#1f5fbf", "label": "sweep", "lw": 1.6},
    int(SegmentKind.TRANSITION): {"color": "#8a8a8a", "label": "transition", "lw": 1.4},
    int(SegmentKind.DETOUR): {"color": "#d62728", "label": "detour", "lw": 3.0},
}

AREA_FILL = "#f6f1e4"
AREA_EDGE = "#6b5b3e"
KEPT_FILL = "#cfe0f0"
CELL_EDGE = "#9aa7b4"
NFZ_COLOR = "#c0142b"
NFZ_FILL = (0.85, 0.1, 0.15, 0.12)
TRUNK_COLOR = OBSTACLE_STYLES["cylinder"]["color"]


def method_style(method: str, index: int) -> dict[str, Any]:
    """The style of ``method``, the ``index``-th method drawn (for methods without a style)."""
    if method in METHOD_STYLES:
        return METHOD_STYLES[method]
    return EXTRA_STYLES[index % len(EXTRA_STYLES)]


def obstacle_style(kind: str) -> dict[str, str]:
    """Colour, edge colour and label of an obstacle kind."""
    return OBSTACLE_STYLES.get(kind, OBSTACLE_STYLES["mesh"])
