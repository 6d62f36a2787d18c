"""CSV export (SPEC §10): header ``x,y,z,lon,lat,alt``, one row per path vertex, in order.

x, y, z are the local frame [m] (z = height above the take-off ground), lon/lat WGS84 [deg]
with 9 decimals, alt the altitude above mean sea level (home.alt + z) [m]. Fixed decimals, ``\\n``
line ends.
"""

from __future__ import annotations

from typing import Any

from eaoa.export.common import ALT_DECIMALS, LATLON_DECIMALS, XYZ_DECIMALS, GeoMission, fixed

__all__ = ["CSV_HEADER", "render_csv"]

CSV_HEADER = "x,y,z,lon,lat,alt"


def render_csv(mission: GeoMission, **_: Any) -> str:
    """The CSV file text."""
    rows = [CSV_HEADER]
    for (x, y, z), lon, lat, alt in zip(
        mission.xyz, mission.lon, mission.lat, mission.alt_amsl, strict=True
    ):
        rows.append(
            ",".join(
                [
                    fixed(x, XYZ_DECIMALS),
                    fixed(y, XYZ_DECIMALS),
                    fixed(z, XYZ_DECIMALS),
                    fixed(lon, LATLON_DECIMALS),
                    fixed(lat, LATLON_DECIMALS),
                    fixed(alt, ALT_DECIMALS),
                ]
            )
        )
    return "\n".join(rows) + "\n"
