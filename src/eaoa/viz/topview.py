"""The top view of a mission: area, grid, no-fly zones, obstacles, paths (SPEC §2, §6).

`plot_top_view` is composed from the small ``draw_*`` functions; each takes what it draws and
``ax`` and returns the artists it added, so that any of them can be reused on another axes.
Local frame: x east, y north [m].
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from eaoa.path import SegmentKind
from eaoa.terrain.draw import draw_ground_contours, draw_surface
from eaoa.viz.canvas import mpl, new_figure, root_figure
from eaoa.viz.shapes import footprint_of, plot_polygon, polygons
from eaoa.viz.styles import (
    AREA_EDGE,
    AREA_FILL,
    CELL_EDGE,
    KEPT_FILL,
    NFZ_COLOR,
    NFZ_FILL,
    method_style,
    obstacle_style,
)

__all__ = [
    "draw_area",
    "draw_grid",
    "draw_home",
    "draw_no_fly_zones",
    "draw_north_arrow",
    "draw_obstacles",
    "draw_path",
    "draw_starts",
    "draw_uncovered",
    "plot_top_view",
]


def as_results(results) -> dict[str, Any]:
    """``{method: PlanResult}`` from a dict, a list of PlanResult, or a single PlanResult."""
    if results is None:
        return {}
    if isinstance(results, Mapping):
        return dict(results)
    if hasattr(results, "path") and hasattr(results, "method"):
        return {results.method: results}
    return {str(r.method): r for r in results}


def segments(points: np.ndarray) -> np.ndarray:
    """(N − 1, 2, D) segments of a polyline (N, D)."""
    return np.stack([points[:-1], points[1:]], axis=1)


def grid_quads(grid) -> np.ndarray:
    """Corners (n_rows·n_cols, 4, 2) of every grid cell, row-major [m]."""
    r = np.arange(grid.n_rows + 1, dtype=float)
    c = np.arange(grid.n_cols + 1, dtype=float)
    nodes = (
        np.asarray(grid.origin, dtype=float)
        + (c[None, :, None] * grid.cell_width) * grid.w
        + (r[:, None, None] * grid.cell_length) * grid.u
    )  # (n_rows + 1, n_cols + 1, 2)
    quads = np.stack([nodes[:-1, :-1], nodes[1:, :-1], nodes[1:, 1:], nodes[:-1, 1:]], axis=2)
    return quads.reshape(-1, 4, 2)


def draw_area(area, ax) -> list:
    """The area of interest: a light fill under everything and its outline above the grid."""
    return [
        plot_polygon(area, ax, facecolor=AREA_FILL, edgecolor="none", zorder=0.5),
        plot_polygon(area, ax, facecolor="none", edgecolor=AREA_EDGE, lw=1.6, zorder=1.5),
    ]


def draw_grid(grid, ax, *, max_edges: int = 20_000):
    """Phase 1's cells: kept cells shaded, the others blank, in one PolyCollection.

    Beyond ``max_edges`` cells the outlines are left out (they would only grey the picture).
    """
    from matplotlib.collections import PolyCollection

    quads = grid_quads(grid)
    kept = np.asarray(grid.kept, dtype=bool).reshape(-1)
    colors = np.where(kept[:, None], [[0.81, 0.88, 0.94, 0.7]], [[1.0, 1.0, 1.0, 0.0]])
    cells = PolyCollection(
        quads, facecolors=colors, edgecolors=CELL_EDGE,
        linewidths=0.6 if len(quads) <= max_edges else 0.0, zorder=1,
    )
    ax.add_collection(cells)
    return cells


def draw_no_fly_zones(zones: Sequence, ax):
    """Every no-fly zone, hatched red, as one patch (None when there is none)."""
    parts = [p for z in zones for p in polygons(z)]
    if not parts:
        return None
    return plot_polygon(parts, ax, facecolor=NFZ_FILL, edgecolor=NFZ_COLOR, hatch="///",
                        lw=1.4, zorder=2)


def draw_obstacles(obstacles: Sequence, ax) -> dict[str, Any]:
    """The footprint of every obstacle (each solid's own ``footprint()``), one patch per kind.

    Returns ``{kind: patch}`` in the order the kinds first appear; obstacles without a footprint
    are left out.
    """
    by_kind: dict[str, list] = {}
    for ob in obstacles:
        fp = footprint_of(ob)
        if fp is not None:
            by_kind.setdefault(ob.kind, []).append(fp)
    out = {}
    for kind, fps in by_kind.items():
        st = obstacle_style(kind)
        out[kind] = plot_polygon(fps, ax, facecolor=st["color"], edgecolor=st["edge"], lw=1.2,
                                 alpha=0.9, zorder=3)
    return out


def draw_path(result, ax, style: Mapping[str, Any], *, lw: float, zorder: float,
              detour_zorder: float, detour_extra: float | None = None):
    """One method's path as a line, its detour segments emphasised on top of it (``detour_extra``
    [pt] wider; default 0.7 × ``lw``).

    Returns ``(line, detours)``; ``detours`` is a LineCollection or None without detour.
    """
    from matplotlib.collections import LineCollection

    pts = np.asarray(result.path.points, dtype=float)
    (line,) = ax.plot(pts[:, 0], pts[:, 1], color=style["color"], linestyle=style["linestyle"],
                      lw=lw, label=result.method, zorder=zorder, solid_capstyle="round")
    det = np.asarray(result.path.kinds) == int(SegmentKind.DETOUR)
    if not det.any():
        return line, None
    detours = LineCollection(segments(pts[:, :2])[det], colors=style["color"],
                             linewidths=lw + (0.7 * lw if detour_extra is None else detour_extra), zorder=detour_zorder, capstyle="round")
    ax.add_collection(detours)
    return line, detours


def draw_uncovered(cells, grid, ax, color, *, label: str, shift: float = 0.0):
    """× on the centres of uncovered grid cells, moved ``shift`` cell widths across the track."""
    from matplotlib import patheffects

    rc = np.asarray(cells, dtype=float).reshape(-1, 2)
    xy = grid.centres(rc[:, 0], rc[:, 1]).reshape(-1, 2) + shift * grid.cell_width * grid.w
    return ax.scatter(
        xy[:, 0], xy[:, 1], marker="x", s=70, linewidths=2.2, color=color, zorder=7, label=label,
        path_effects=[patheffects.withStroke(linewidth=4.5, foreground="white")],
    )


def draw_starts(points, ax):
    """Black triangles on the start points (K, 2) [m]."""
    s = np.asarray(points, dtype=float).reshape(-1, 2)
    return ax.scatter(s[:, 0], s[:, 1], marker="^", s=110, color="black", edgecolors="white",
                      linewidths=1.2, zorder=8, label="start")


#: Fill and edge of the home marker (the map page draws home the same way).
HOME_FILL, HOME_EDGE = "#ffd400", "black"


def draw_home(xy, ax):
    """The home, the take-off and landing point (SPEC §14), at ``xy`` (x, y) [m]: a yellow
    disc with a black edge, above the paths (the transit legs start and end under it)."""
    x, y = (float(v) for v in np.asarray(xy, dtype=float).reshape(-1)[:2])
    return ax.scatter([x], [y], marker="o", s=120, color=HOME_FILL, edgecolors=HOME_EDGE,
                      linewidths=1.6, zorder=9, label="home (take-off)")


def draw_north_arrow(ax):
    """An arrow marked N to the right of the axes (y is north)."""
    return ax.annotate(
        "N", xy=(1.06, 0.0), xytext=(1.06, 0.15), xycoords="axes fraction",
        textcoords="axes fraction", ha="center", va="bottom", fontsize=10, fontweight="bold",
        arrowprops={"arrowstyle": "<|-", "color": "black", "lw": 1.5},
        bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.8}, zorder=10,
    )


def plot_top_view(scenario, grid=None, results=None, ax=None, *, title: str | None = None):
    """Top view of the mission: area, grid, kept cells, no-fly zones, obstacles and paths.

    Methods are drawn in the given order, the first widest at the bottom; detour segments are
    emphasised with the first method's on top (pass EAOA first to see its detours best).

    Parameters
    ----------
    scenario : eaoa.scenario.types.Scenario
        Area, no-fly zones and obstacles in the local frame [m].
    grid : eaoa.topview.types.Grid or CoveragePlan, optional
        Phase 1's grid (SPEC §2); kept cells are shaded, the others left blank. Needed to mark
        uncovered cells.
    results : dict[str, PlanResult] or list of PlanResult, optional
        One polyline per method in its own colour and line style (`METHOD_STYLES`); detour
        segments drawn thicker; uncovered cells marked with × in the method's colour.
        The scenario's home (SPEC §14), when it has one, is a yellow disc inside the axes.
    ax : matplotlib Axes, optional
    title : str, optional; default "<scenario name> — top view".

    Returns
    -------
    matplotlib Figure.
    """
    mpl()
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    if grid is not None and hasattr(grid, "grid") and not hasattr(grid, "kept"):
        grid = grid.grid  # a CoveragePlan
    res = as_results(results)
    if ax is None:
        fig = new_figure((9.0, 7.0))
        ax = fig.add_subplot()
    else:
        fig = root_figure(ax)

    draw_area(scenario.area, ax)
    handles: list[Any] = [Patch(facecolor=AREA_FILL, edgecolor=AREA_EDGE, label="area of interest")]
    if grid is not None and grid.n_rows and grid.n_cols:
        draw_grid(grid, ax)
        handles += [Patch(facecolor=KEPT_FILL, edgecolor=CELL_EDGE, label="kept cell"),
                    Patch(facecolor="white", edgecolor=CELL_EDGE, label="cell not kept")]
    # raster sources and a terrain: DTM (SPEC §16): the real surface and the real ground
    if draw_surface(scenario.obstacles, ax):
        handles.append(Patch(facecolor="#c8843a", label="surface height (hillshade)"))
    if draw_ground_contours(scenario.ground, scenario.area.bounds, ax):
        handles.append(Line2D([], [], color="#7a6a4f", lw=0.8, label="ground contours [m]"))
    if draw_no_fly_zones(scenario.no_fly_zones, ax) is not None:
        handles.append(Patch(facecolor=NFZ_FILL, edgecolor=NFZ_COLOR, hatch="///",
                             label="no-fly zone"))
    for kind in draw_obstacles(scenario.obstacles, ax):
        st = obstacle_style(kind)
        handles.append(Patch(facecolor=st["color"], edgecolor=st["edge"], label=st["label"]))

    # On a large field thick lines would hide the cells and obstacles: thin them with the grid.
    scale = 1.0 if grid is None or grid.n_cols <= 30 else max(0.3, 30.0 / grid.n_cols)
    with_uncovered = [m for m, r in res.items() if r.uncovered_cells]
    starts: list[tuple[float, float]] = []
    any_detour = False
    for i, (method, result) in enumerate(res.items()):
        if len(result.path.points) == 0:
            continue
        st = method_style(method, i)
        line, detours = draw_path(result, ax, st, lw=max(2.6 - 0.45 * i, 1.2) * scale,
                                  zorder=4 + 0.01 * i,
                                  detour_zorder=5 + 0.01 * (len(res) - i))
        handles.append(line)
        any_detour |= detours is not None
        p0 = result.path.points[0]
        s = (round(float(p0[0]), 3), round(float(p0[1]), 3))
        if s not in starts:
            starts.append(s)
        if result.uncovered_cells and grid is not None:
            j, n = with_uncovered.index(method), len(with_uncovered)
            handles.append(draw_uncovered(  # side by side when methods agree
                result.uncovered_cells, grid, ax, st["color"], label=f"uncovered ({method})",
                shift=(j - (n - 1) / 2) * 0.12,
            ))
    if any_detour:
        handles.append(Line2D([], [], color="black", lw=4.5, label="detour segment"))
    if starts:
        handles.append(draw_starts(starts, ax))
    if getattr(scenario, "home", None) is not None:
        handles.append(draw_home(scenario.home_xy, ax))

    ax.set_aspect("equal", adjustable="box")
    ax.autoscale_view()
    ax.margins(0.04)
    ax.set_xlabel("x east [m]")
    ax.set_ylabel("y north [m]")
    ax.set_title(title if title is not None else f"{scenario.name} — top view")
    ax.grid(False)
    draw_north_arrow(ax)
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0,
              fontsize=9, frameon=False)
    return fig
