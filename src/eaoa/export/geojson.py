"""GeoJSON export (RFC 7946; SPEC §10).

A FeatureCollection with one Feature: a 3-D LineString, one position per path vertex in order,
``[lon, lat, alt]`` with lon/lat WGS84 [deg] (9 decimals, fixed notation) and alt the altitude
relative to home (height above the take-off ground) [m]; the properties say so
(``altitude_reference``, ``home``) and carry the mission's metrics (SPEC §7: ``length_m``,
``turn_deg``, ``time_s``, ``energy_kj``, ``coverage``, and any other key of ``metrics``; null when
not given — except ``length_m``, which falls back to the path's own length). No ``crs`` member
(RFC 7946 §4).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from eaoa.export.common import ALT_DECIMALS, LATLON_DECIMALS, GeoMission, JsonNumber, dumps_json

__all__ = ["METRIC_KEYS", "geojson_document", "render_geojson"]

METRIC_KEYS = ("length_m", "turn_deg", "time_s", "energy_kj", "coverage")


def _plain(value: Any) -> Any:
    """A metrics value as a JSON value (NaN/inf -> null, arrays -> lists)."""
    if value is None or isinstance(value, bool | str | np.bool_):
        return bool(value) if isinstance(value, np.bool_) else value
    if isinstance(value, int | np.integer):
        return int(value)
    if isinstance(value, float | np.floating):
        return float(value) if math.isfinite(float(value)) else None
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    return str(value)


def geojson_document(
    mission: GeoMission, *, method: str = "eaoa", metrics: dict | None = None
) -> dict[str, Any]:
    """The GeoJSON content as a dict (see the module docstring)."""
    coords = [
        [
            JsonNumber.of(lon, LATLON_DECIMALS),
            JsonNumber.of(lat, LATLON_DECIMALS),
            JsonNumber.of(alt, ALT_DECIMALS),
        ]
        for lon, lat, alt in zip(mission.lon, mission.lat, mission.alt_rel, strict=True)
    ]
    given = {str(k): _plain(v) for k, v in (metrics or {}).items()}
    props: dict[str, Any] = {key: None for key in METRIC_KEYS}
    props["length_m"] = float(mission.leg_lengths_m.sum())
    props.update(given)
    props.update(
        {
            "method": method,
            "scenario": mission.scenario_name,
            "waypoints": len(mission),
            "altitude_reference": (
                "relative to home (height above the take-off ground), "
                f"home AMSL = {mission.home_alt:.3f} m"
            ),
            "home": [
                JsonNumber.of(mission.home_lon, LATLON_DECIMALS),
                JsonNumber.of(mission.home_lat, LATLON_DECIMALS),
                JsonNumber.of(mission.home_alt, ALT_DECIMALS),
            ],
        }
    )
    feature = {
        "type": "Feature",
        "geometry": {"type": "LineString", "coordinates": coords},
        "properties": props,
    }
    return {"type": "FeatureCollection", "features": [feature]}


def render_geojson(mission: GeoMission, *, method: str = "eaoa", metrics: dict | None = None,
                   **_: Any) -> str:  # fmt: skip
    """The GeoJSON file text."""
    return dumps_json(geojson_document(mission, method=method, metrics=metrics))
