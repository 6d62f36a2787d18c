"""The bare ground (DTM): given as a raster, or derived (SPEC §16).

Derivations, in the order the loaders try them:

- **Ground points** (a classified point cloud): the lowest return of ASPRS class 2 (ground) in each
  cell (`ground_from_points`); cells without a ground point take the value of the nearest cell that
  has one.
- **Morphological opening** of a surface (a DSM, or the lowest return per cell of a cloud without a
  ground class): grey erosion then dilation with a flat square window of ``window_m`` metres
  (default 40 m, `GROUND_WINDOW_M`), `ground_from_surface`. Anything narrower than the window in
  some direction (houses, rows of houses, trees, poles) is removed; the ground keeps its shape at
  scales above the window. Limitation: a flat roof wider than the window in both directions is
  taken for ground (give ``ground_window`` larger, or a DTM file).

Both leave no NaN: the loaders fill no-data cells from the nearest cell with data
(`fill_nearest`) and say how many they filled.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import ndimage

__all__ = ["GROUND_WINDOW_M", "fill_nearest", "ground_from_points", "ground_from_surface"]

GROUND_WINDOW_M = 40.0  #: default side of the opening window [m]


def fill_nearest(values: np.ndarray, valid: np.ndarray | None = None) -> np.ndarray:
    """``values`` with every invalid cell (default: NaN) set to the nearest valid cell's value
    (Euclidean distance transform); all-invalid input is returned unchanged."""
    v = np.asarray(values, dtype=float)
    ok = np.isfinite(v) if valid is None else np.asarray(valid, dtype=bool)
    if ok.all() or not ok.any():
        return v.copy()
    idx = ndimage.distance_transform_edt(~ok, return_distances=False, return_indices=True)
    return v[tuple(idx)]


def ground_from_surface(surface: np.ndarray, res: float, window_m: float = GROUND_WINDOW_M) -> np.ndarray:
    """Ground by a grey opening of ``surface`` (ny, nx, no NaN) with a square window of
    ``window_m`` metres on cells of ``res`` metres (see the module docstring)."""
    n = max(1, math.ceil(window_m / res) | 1)  # odd, so the window is centred
    return ndimage.grey_opening(np.asarray(surface, dtype=float), size=(n, n), mode="nearest")


def ground_from_points(
    i: np.ndarray, j: np.ndarray, z: np.ndarray, shape: tuple[int, int]
) -> np.ndarray:
    """Lowest z per cell (ny, nx) of the ground points at cells (i, j); NaN where none."""
    out = np.full(shape, np.inf)
    np.minimum.at(out, (i, j), z)
    out[~np.isfinite(out)] = np.nan
    return out
