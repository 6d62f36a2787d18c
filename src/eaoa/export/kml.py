"""KML 2.2 export (SPEC §10), written with fastkml and valid against the OGC KML 2.2 schema.

A Document holding:

- the mission: a Placemark with a LineString, one ``lon,lat,alt`` per path vertex in order,
  ``altitudeMode`` **absolute** with alt = altitude above mean sea level (home.alt + z). Absolute
  rather than relativeToGround because the planner's heights are above the take-off ground (a
  flat ground at the home's altitude), not above the terrain under each vertex; ``extrude`` draws
  the curtain down to the ground. Over real ground (``terrain:``, SPEC §16) the altitudes
  include the DTM's ground (home.alt + ground(x, y) − ground(home) + z, legs cut where the ground
  bends);
- home: a Placemark with a Point at the home's AMSL altitude (absolute);
- the area of interest and the no-fly zones: Placemarks with Polygons (clampToGround).

The mission's metrics go into the mission Placemark's ExtendedData. Coordinates are written with
9 decimals (fastkml's fixed precision).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pygeoif.geometry as geo
from fastkml import KML, Document, Folder, Placemark
from fastkml.data import Data, ExtendedData
from fastkml.enums import AltitudeMode
from fastkml.geometry import LineString, Point, Polygon

from eaoa.export.common import LATLON_DECIMALS, GeoMission, fixed

__all__ = ["kml_document", "render_kml"]

_XML_HEADER = '<?xml version="1.0" encoding="UTF-8"?>\n'


def _polygon(rings: list[np.ndarray]) -> geo.Polygon:
    closed = [[(float(x), float(y)) for x, y in r] + [(float(r[0][0]), float(r[0][1]))]
              for r in rings]  # fmt: skip
    return geo.Polygon(closed[0], closed[1:])


def _zone(name: str, rings: list[np.ndarray]) -> Placemark:
    return Placemark(
        name=name,
        kml_geometry=Polygon(altitude_mode=AltitudeMode.clamp_to_ground, geometry=_polygon(rings)),
    )


def _value_text(value: Any) -> str:
    if isinstance(value, float | np.floating):
        return fixed(float(value), 6) if np.isfinite(value) else ""
    return str(value)


def kml_document(mission: GeoMission, *, method: str = "eaoa", metrics: dict | None = None) -> KML:
    """The fastkml `KML` object (see the module docstring)."""
    line = LineString(
        extrude=True,
        altitude_mode=AltitudeMode.absolute,
        geometry=geo.LineString(
            [
                (float(lon), float(lat), float(alt))
                for lon, lat, alt in zip(mission.lon, mission.lat, mission.alt_amsl, strict=True)
            ]
        ),
    )
    data = [
        Data(name="method", value=method),
        Data(name="scenario", value=mission.scenario_name),
        Data(name="waypoints", value=str(len(mission))),
        Data(name="home_alt_amsl_m", value=fixed(mission.home_alt, 3)),
    ]
    data += [Data(name=str(k), value=_value_text(v)) for k, v in sorted((metrics or {}).items())]
    description = (
        f"{method} mission of scenario '{mission.scenario_name}': {len(mission)} waypoints; "
        f"altitudes above mean sea level = home {mission.home_alt:.3f} m AMSL + height above "
        "the take-off ground"
    )
    path_mark = Placemark(
        name=f"mission ({method})",
        description=description,
        extended_data=ExtendedData(elements=data),
        kml_geometry=line,
    )
    home_mark = Placemark(
        name="home",
        kml_geometry=Point(
            altitude_mode=AltitudeMode.absolute,
            geometry=geo.Point(mission.home_lon, mission.home_lat, mission.home_alt),
        ),
    )
    zones = Folder(
        name="zones",
        features=[
            _zone("area of interest", mission.area),
            *[_zone(f"no-fly zone {i + 1}", r) for i, r in enumerate(mission.no_fly_zones)],
        ],
    )
    doc = Document(
        name=f"{mission.scenario_name} — {method}", features=[path_mark, home_mark, zones]
    )
    return KML(features=[doc])


def render_kml(mission: GeoMission, *, method: str = "eaoa", metrics: dict | None = None,
               **_: Any) -> str:  # fmt: skip
    """The KML file text."""
    text = kml_document(mission, method=method, metrics=metrics).to_string(
        prettyprint=True, precision=LATLON_DECIMALS
    )
    return _XML_HEADER + text.rstrip("\n") + "\n"
