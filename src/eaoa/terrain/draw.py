"""The real surface under a top view: a hillshade of the raster obstacles' heights (SPEC §16).

`draw_surface` finds the raster sources among a scenario's obstacles (the owners of its
`eaoa.scene.raster.RasterBlock`s) and draws each one's obstacle heights [m] as height colours
lit by a hillshade (matplotlib's ``LightSource``: sun at azimuth 315°, altitude 45°; colours from
0 m to the 98th percentile of the heights), the ground between them left clear, under the
obstacles' outlines and the paths. `draw_ground_contours` draws the real ground of a
``terrain:`` DTM as contour lines (heights above the ground at home).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from eaoa.scene.raster import RasterBlock

__all__ = ["draw_ground_contours", "draw_surface", "raster_owners"]


def raster_owners(obstacles: Sequence[Any]) -> list[Any]:
    """The distinct `RasterPrisms` behind the raster blocks of ``obstacles``, in order."""
    seen: dict[int, Any] = {}
    for ob in obstacles:
        if isinstance(ob, RasterBlock):
            seen.setdefault(id(ob.owner), ob.owner)
    return list(seen.values())


def draw_surface(obstacles: Sequence[Any], ax, *, zorder: float = 2.5, cmap: str = "YlOrBr"):
    """Height colours with a hillshade of every raster source among ``obstacles`` on ``ax``.

    Returns the images drawn ([] when there is no raster obstacle), the last one carrying the
    legend label "surface height".
    """
    from matplotlib import colormaps
    from matplotlib.colors import LightSource, Normalize

    images = []
    for owner in raster_owners(obstacles):
        g = owner.grid
        h = np.where(g.obstacle_mask(), g.top - g.base, np.nan)
        if not np.isfinite(h).any():
            continue
        z = np.nan_to_num(h, nan=0.0)
        top = float(np.nanpercentile(h, 98))  # a few tall crowns must not pale the rest
        ls = LightSource(azdeg=315, altdeg=45)
        rgb = ls.shade(z, cmap=colormaps[cmap], norm=Normalize(0.0, top), vert_exag=1.0,
                       dx=g.res, dy=g.res, blend_mode="soft")
        rgba = np.dstack([rgb[..., :3], np.where(np.isfinite(h), 0.95, 0.0)])
        x0, y0, x1, y1 = g.extent
        images.append(ax.imshow(rgba, origin="lower", extent=(x0, x1, y0, y1), zorder=zorder,
                                interpolation="nearest"))
    if images:
        images[-1].set_label("surface height")
    return images


def draw_ground_contours(terrain: Any, bounds: Sequence[float], ax, *, zorder: float = 2.6):
    """Contour lines of the ground ``terrain`` (a scenario's ``ground``: `eaoa.terrain.ground.
    Ground`, or the flat one) over ``bounds`` (xmin, ymin, xmax, ymax) [m], heights above the
    ground at home, labelled; an interval of 1, 2 or 5 × 10^k m giving about ten lines. Returns
    the contour set, or None (flat ground, or None)."""
    if terrain is None or terrain.flat:
        return None
    x0, y0, x1, y1 = bounds
    n = int(min(400, max(50, max(x1 - x0, y1 - y0) / terrain.grid.res)))
    X, Y = np.meshgrid(np.linspace(x0, x1, n), np.linspace(y0, y1, n))
    Z = terrain.height(X, Y)
    relief = float(Z.max() - Z.min())
    if relief < 0.05:
        return None
    raw = relief / 10.0
    k = 10.0 ** np.floor(np.log10(raw))
    step = next(m * k for m in (1.0, 2.0, 5.0, 10.0) if m * k >= raw)
    levels = np.arange(np.floor(Z.min() / step) * step, Z.max() + step, step)
    cs = ax.contour(X, Y, Z, levels=levels, colors="#7a6a4f", linewidths=0.6, alpha=0.8,
                    zorder=zorder)
    ax.clabel(cs, fmt=lambda v: f"{v:+g} m", fontsize=7)
    return cs
