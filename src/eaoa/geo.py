"""Geographic ↔ local metres (SPEC §1).

WGS84 lon/lat are mapped to local metres with pyproj's azimuthal equidistant projection centred
on a given point (``always_xy=True``: lon first). The round trip is exact to well below 1 cm.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from pyproj import CRS, Transformer

__all__ = ["LocalProjection"]


@dataclass(frozen=True)
class LocalProjection:
    """Azimuthal equidistant projection centred on (lat0, lon0): local x east, y north [m]."""

    lat0: float  #: [deg]
    lon0: float  #: [deg]
    _fwd: Transformer = field(init=False, repr=False, compare=False)
    _inv: Transformer = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        crs = CRS.from_proj4(
            f"+proj=aeqd +lat_0={self.lat0!r} +lon_0={self.lon0!r} +x_0=0 +y_0=0 "
            "+ellps=WGS84 +units=m +no_defs"
        )
        object.__setattr__(self, "_fwd", Transformer.from_crs("EPSG:4326", crs, always_xy=True))
        object.__setattr__(self, "_inv", Transformer.from_crs(crs, "EPSG:4326", always_xy=True))

    def to_local(self, lon, lat) -> tuple[np.ndarray, np.ndarray]:
        """lon/lat [deg] → x, y [m] (arrays of the input's shape)."""
        x, y = self._fwd.transform(np.asarray(lon, dtype=float), np.asarray(lat, dtype=float))
        return np.asarray(x, dtype=float), np.asarray(y, dtype=float)

    def to_lonlat(self, x, y) -> tuple[np.ndarray, np.ndarray]:
        """x, y [m] → lon, lat [deg]."""
        lon, lat = self._inv.transform(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
        return np.asarray(lon, dtype=float), np.asarray(lat, dtype=float)
