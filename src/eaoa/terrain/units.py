"""The vertical unit of a height file (SPEC §16): metres unless the file or the user says feet.

A DTM or DSM in feet read as metres stretches the relief 3.28 times: the UAV flies 8–25 m above
a ground it believes 20 m below. The unit is, in this order,

1. the one declared by the user (``terrain: {units: ft}``, ``{source: dsm, units: ft}``);
2. the one the file says: the vertical axis of its CRS (a compound CRS, given by the file or by
   ``crs:``), else the unit of a GeoTIFF band (GDAL's unit type, which the GeoTIFF vertical-unit
   key sets), else, for a point cloud, the unit of its projected CRS (LAS heights share it);
3. metres.

`implausible_home` then compares the ground at home with ``origin.alt`` and names the unit that
explains a mismatch (`eaoa.scenario.load` refuses the scenario with that line).
"""

from __future__ import annotations

import math
from typing import Any

from eaoa.errors import ScenarioError

__all__ = ["FOOT_M", "US_FOOT_M", "VERTICAL_UNITS", "implausible_home", "raster_unit", "unit_factor"]

FOOT_M = 0.3048  #: the international foot [m]
US_FOOT_M = 1200.0 / 3937.0  #: the US survey foot [m]

#: The values of a ``units:`` key → metres per unit.
VERTICAL_UNITS: dict[str, float] = {"m": 1.0, "ft": FOOT_M, "us-ft": US_FOOT_M}

#: Unit names as GDAL and PROJ write them (lower case) → the key of `VERTICAL_UNITS`.
_NAMES = {
    "m": "m", "metre": "m", "meter": "m", "metres": "m", "meters": "m",
    "ft": "ft", "foot": "ft", "feet": "ft", "international foot": "ft", "intl foot": "ft",
    "us-ft": "us-ft", "ftus": "us-ft", "us survey foot": "us-ft", "us foot": "us-ft",
    "foot_us": "us-ft", "us_survey_foot": "us-ft", "survey foot": "us-ft",
}


def unit_factor(name: str) -> str | None:
    """The `VERTICAL_UNITS` key of a unit name (``"US survey foot"`` → ``"us-ft"``), or None."""
    return _NAMES.get(" ".join(str(name).strip().lower().split()))


def _crs_vertical(crs: Any) -> tuple[str, float] | None:
    """(unit name, metres per unit) of the vertical axis of ``crs`` (pyproj), if it has one."""
    for ax in crs.axis_info or []:  # a compound CRS lists its vertical axis after x, y
        if ax.direction.lower() == "up":
            return ax.unit_name, float(ax.unit_conversion_factor or 1.0)
    return None


def raster_unit(src: Any, crs: Any, declared: str | None, where: str) -> tuple[float, str]:
    """(metres per unit of band 1, how it was decided) of an open rasterio dataset ``src``
    whose CRS is ``crs`` (pyproj); ``declared``: a `VERTICAL_UNITS` key from the ``units:`` key.

    Raises `ScenarioError` (one line) when the file names a unit that is not a length eaoa knows.
    """
    if declared is not None:
        return VERTICAL_UNITS[declared], f"units: {declared}"
    axis = _crs_vertical(crs)
    if axis is not None:
        return axis[1], f"its vertical CRS says {unit_factor(axis[0]) or axis[0]}"
    band = (getattr(src, "units", None) or (None,))[0]
    if band:
        key = unit_factor(band)
        if key is None:
            raise ScenarioError(
                f"{where}: {src.name.rsplit('/', 1)[-1]}: its heights are in {band!r}, not a unit "
                f"of length eaoa knows: give units: ({', '.join(VERTICAL_UNITS)})"
            )
        return VERTICAL_UNITS[key], f"its band unit says {key}"
    return 1.0, "the file names no vertical unit: taken as metres"


#: Tolerance [m] within which a unit conversion "explains" the ground at home against origin.alt.
UNIT_MATCH_M = 15.0


def implausible_home(ground_m: float, alt_m: float, unit: str, mismatch_m: float) -> str | None:
    """The problem, in words, when the ground at home (``ground_m``, as read: ``unit`` says how)
    and ``origin.alt`` (``alt_m``) differ by more than ``mismatch_m`` in a way a foot/metre
    mix-up explains to within `UNIT_MATCH_M`; else None (a datum offset, or nothing wrong)."""
    if not (math.isfinite(ground_m) and abs(ground_m - alt_m) > mismatch_m):
        return None
    for name, f in (("ft", FOOT_M), ("us-ft", US_FOOT_M)):
        if abs(ground_m * f - alt_m) <= UNIT_MATCH_M:
            return (
                f"the ground at home reads {ground_m:.1f} m ({unit}) but origin.alt is "
                f"{alt_m:g} m, as if the heights were in feet ({ground_m:.1f} {name} = "
                f"{ground_m * f:.1f} m): give units: {name}"
            )
        if abs(ground_m - alt_m * f) <= UNIT_MATCH_M:
            return (
                f"the ground at home reads {ground_m:.1f} m ({unit}) but origin.alt is "
                f"{alt_m:g} m, as if origin.alt were in feet ({alt_m:g} {name} = "
                f"{alt_m * f:.1f} m): origin.alt is in metres above mean sea level"
            )
    return None
