"""Geographic ↔ local metres (SPEC §1).

WGS84 lon/lat are mapped to local metres with pyproj's azimuthal equidistant projection centred
on a given point (lon first, as ``always_xy=True``). The round trip is exact to well below 1 cm.
The projection is a PROJ pipeline (degrees → radians → aeqd on the WGS84 ellipsoid): the same
numbers as ``Transformer.from_crs("EPSG:4326", <aeqd CRS>, always_xy=True)``, built without a
CRS database look-up (well under 1 ms instead of about 100 ms).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from pyproj import Transformer

__all__ = ["LocalProjection"]


@dataclass(frozen=True)
class LocalProjection:
    """Azimuthal equidistant projection centred on (lat0, lon0): local x east, y north [m]."""

    lat0: float  #: [deg]
    lon0: float  #: [deg]
    _tr: Transformer = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        pipeline = (
            "+proj=pipeline +step +proj=unitconvert +xy_in=deg +xy_out=rad "
            f"+step +proj=aeqd +lat_0={self.lat0!r} +lon_0={self.lon0!r} +x_0=0 +y_0=0 "
            "+ellps=WGS84"
        )
        object.__setattr__(self, "_tr", Transformer.from_pipeline(pipeline))

    def to_local(self, lon, lat) -> tuple[np.ndarray, np.ndarray]:
        """lon/lat [deg] → x, y [m] (arrays of the input's shape)."""
        x, y = self._tr.transform(np.asarray(lon, dtype=float), np.asarray(lat, dtype=float))
        return np.asarray(x, dtype=float), np.asarray(y, dtype=float)

    def to_lonlat(self, x, y) -> tuple[np.ndarray, np.ndarray]:
        """x, y [m] → lon, lat [deg]."""
        lon, lat = self._tr.transform(
            np.asarray(x, dtype=float), np.asarray(y, dtype=float), direction="INVERSE"
        )
        return np.asarray(lon, dtype=float), np.asarray(lat, dtype=float)
