"""The EGM96 geoid, offline: N = the geoid's height above the WGS84 ellipsoid [m].

The grid is NGA's EGM96 15′ geoid-height grid (public domain, a work of the U.S. Government),
as Debian's ``proj-data`` package ships it for PROJ (``/usr/share/proj/egm96_15.gtx``, the same
grid PROJ's CDN names ``us_nga_egm96_15.tif``): 721 × 1440 nodes, 0.25° apart from −90° and
−180°, stored here in centimetres (int16, rounding ≤ 0.5 cm) as ``eaoa/data/egm96_15.npz``
(1.7 MB). Between the nodes N is bilinear in latitude and longitude, as PROJ interpolates
its geoid grids; longitudes wrap round.

Used by the exports that write ellipsoid heights (DJI WPML ``EGM96`` mode: ``ellipsoidHeight =
AMSL + N``). Nothing is downloaded; no PROJ grid is needed.
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources

import numpy as np

__all__ = ["GRID_FILE", "undulation_m"]

#: The packaged grid (a member of the ``eaoa.data`` resources).
GRID_FILE = "egm96_15.npz"


@lru_cache(maxsize=1)
def _grid() -> tuple[np.ndarray, float, float, float]:
    with resources.files("eaoa.data").joinpath(GRID_FILE).open("rb") as f, np.load(f) as z:
        n = z["n_cm"].astype(np.float64) / 100.0
        return n, float(z["lat0"]), float(z["lon0"]), float(z["step"])


def undulation_m(lon, lat) -> np.ndarray:
    """EGM96 geoid undulation N [m] at each (lon, lat) [deg] (arrays or scalars, broadcast):
    bilinear between the 15′ grid's nodes; latitudes clipped to [−90, 90]."""
    n, lat0, lon0, step = _grid()
    lon = np.asarray(lon, dtype=float)
    lat = np.clip(np.asarray(lat, dtype=float), -90.0, 90.0)
    rows, cols = n.shape
    y = (lat - lat0) / step
    x = np.mod(lon - lon0, 360.0) / step
    i = np.clip(np.floor(y).astype(np.int64), 0, rows - 2)
    j = np.floor(x).astype(np.int64) % cols
    fy, fx = y - i, x - np.floor(x)
    j1 = (j + 1) % cols
    return ((n[i, j] * (1 - fx) + n[i, j1] * fx) * (1 - fy)
            + (n[i + 1, j] * (1 - fx) + n[i + 1, j1] * fx) * fy)
