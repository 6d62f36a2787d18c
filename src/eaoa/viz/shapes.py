"""Geometries on a matplotlib axes, as in shapely's plotting module: each function takes a
geometry (or many) and ``ax=None``, imports matplotlib inside and returns the artist it added.

Many polygons of one style go into one compound path (one artist), which is what keeps a field
with hundreds of obstacles fast to draw.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np
from shapely.geometry import MultiPolygon, Polygon

from eaoa.scene.common import Obstacle
from eaoa.scene.mesh import MeshSupportError
from eaoa.viz.canvas import new_figure

__all__ = ["footprint_of", "height_range", "plot_line", "plot_points", "plot_polygon", "polygon_path", "polygons"]


def polygons(geom) -> list[Polygon]:
    """The polygon parts of a shapely geometry (empty list for None / empty / non-areal)."""
    if geom is None or geom.is_empty:
        return []
    if isinstance(geom, Polygon):
        return [geom]
    if isinstance(geom, MultiPolygon):
        return list(geom.geoms)
    if hasattr(geom, "geoms"):
        return [p for g in geom.geoms for p in polygons(g)]
    return []


def footprint_of(ob: Obstacle) -> Polygon | MultiPolygon | None:
    """Top view of an obstacle solid [m]; None when it is empty or cannot be read here (a mesh
    without the optional trimesh): it is then left out of the picture."""
    try:
        geom = ob.footprint()
    except MeshSupportError:
        return None
    return None if geom is None or geom.is_empty else geom


def height_range(ob: Obstacle) -> tuple[float, float] | None:
    """(base, top) of an obstacle solid [m]; None when it cannot be read here (as above)."""
    try:
        b = ob.bounds()
    except MeshSupportError:
        return None
    return float(b[2]), float(b[5])


def _ax(ax):
    if ax is None:
        ax = new_figure((6.0, 6.0)).add_subplot()
    return ax


def polygon_path(geoms: Iterable):
    """One matplotlib Path of every polygon (holes included) in ``geoms`` (shapely geometries)."""
    from matplotlib.path import Path as MplPath

    rings = [
        np.asarray(r.coords)[:, :2]
        for g in geoms
        for p in polygons(g)
        for r in (p.exterior, *p.interiors)
    ]
    if not rings:
        return MplPath(np.zeros((0, 2)))
    codes = [
        np.r_[MplPath.MOVETO, np.full(len(r) - 2, MplPath.LINETO), MplPath.CLOSEPOLY]
        for r in rings
    ]
    return MplPath(np.concatenate(rings), np.concatenate(codes).astype(MplPath.code_type))


def plot_polygon(geom, ax=None, **kwargs):
    """Add a (multi)polygon — or a list of them, as one compound path — to ``ax`` as a PathPatch.

    ``kwargs`` go to `matplotlib.patches.PathPatch` (facecolor, edgecolor, hatch, zorder…).
    Returns the patch.
    """
    from matplotlib.patches import PathPatch

    ax = _ax(ax)
    geoms = geom if isinstance(geom, list | tuple) else [geom]
    patch = PathPatch(polygon_path(geoms), **kwargs)
    ax.add_patch(patch)
    return patch


def plot_line(xy, ax=None, **kwargs):
    """Add a polyline ``xy`` (N, 2+) [m] to ``ax``; returns the Line2D."""
    ax = _ax(ax)
    xy = np.asarray(xy, dtype=float)
    (line,) = ax.plot(xy[:, 0], xy[:, 1], **kwargs)
    return line


def plot_points(xy, ax=None, **kwargs):
    """Add points ``xy`` (N, 2+) [m] to ``ax`` as a scatter; returns the PathCollection."""
    ax = _ax(ax)
    xy = np.asarray(xy, dtype=float).reshape(-1, np.shape(xy)[-1] if np.ndim(xy) > 1 else 2)
    return ax.scatter(xy[:, 0], xy[:, 1], **kwargs)
