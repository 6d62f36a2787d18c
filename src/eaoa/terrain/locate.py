"""Where a data file lies relative to the field: one line for a file that is somewhere else.

A raster or a cloud stamped with the wrong CRS either has coordinates that are no coordinates of
that CRS (RD metres read as degrees: the transformation gives inf) or lands far from the area
(600 km away, in another zone). Both are said in one line naming the key, the file, the CRS and
how far and in which direction the file lies (`where_it_lies`), before any geometry is built from
the file's extent — so no GEOS error and no numpy warning on infinite coordinates.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import shapely
from shapely.geometry import Polygon

from eaoa.errors import ScenarioError

__all__ = ["NEAR_M", "crs_label", "describe_offset", "refuse_if_elsewhere"]

#: Beyond this distance from the area [m] a file is taken to be stamped with the wrong CRS;
#: nearer, it is only the wrong tile.
NEAR_M = 2000.0

_COMPASS = ("east", "north-east", "north", "north-west", "west", "south-west", "south",
            "south-east")


def crs_label(crs: Any) -> str:
    """``EPSG:28992`` when the CRS has an EPSG code, else its name."""
    try:
        code = crs.to_epsg()
    except Exception:  # pragma: no cover - pyproj raises only on broken CRS objects
        code = None
    return f"EPSG:{code}" if code else str(getattr(crs, "name", crs))


def _metres(d: float) -> str:
    return f"{d / 1000:.0f} km" if d >= 10_000 else (
        f"{d / 1000:.1f} km" if d >= 1000 else f"{d:.0f} m")


def describe_offset(area: Any, extent: Any) -> str:
    """``"600 km north-east of the area"``: the distance from ``area`` to ``extent`` (shapely
    geometries in local metres) and the compass direction from the area's centre to the extent's
    (8 points)."""
    d = float(area.distance(extent))
    a, e = area.centroid, extent.centroid
    ang = math.degrees(math.atan2(e.y - a.y, e.x - a.x)) % 360.0
    return f"{_metres(d)} {_COMPASS[int(((ang + 22.5) % 360) // 45)]} of the area"


def refuse_if_elsewhere(
    x: np.ndarray, y: np.ndarray, area: Polygon, *, key: str, path: Path, crs: Any,
    given: bool, src_x: np.ndarray, src_y: np.ndarray,
) -> None:
    """Raise `ScenarioError` (one line) when the file's points or extent, (``x``, ``y``) in the
    local frame transformed from (``src_x``, ``src_y``) in ``crs``, are not finite (no
    coordinates of that CRS) or lie more than `NEAR_M` from ``area``. ``given``: the CRS came
    from the ``crs:`` key (else from the file)."""
    label = f"{crs_label(crs)} (the crs: key)" if given else f"its CRS {crs_label(crs)}"
    ok = np.isfinite(x) & np.isfinite(y)
    if not ok.any():
        raise ScenarioError(
            f"{key}: {path.name}: its coordinates (x {np.nanmin(src_x):.6g}..{np.nanmax(src_x):.6g},"
            f" y {np.nanmin(src_y):.6g}..{np.nanmax(src_y):.6g}) are not coordinates of {label}: "
            "wrong CRS?"
        )
    x, y = x[ok], y[ok]
    extent = shapely.box(float(x.min()), float(y.min()), float(x.max()), float(y.max()))
    if float(area.distance(extent)) <= NEAR_M:  # the right place, maybe the wrong tile:
        return  # the caller's coverage check says how much of the area it covers
    raise ScenarioError(
        f"{key}: {path.name} lies {describe_offset(area, extent)} in {label}: wrong CRS?"
    )
