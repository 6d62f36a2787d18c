"""The pictures a person looks at: top view, 3-D view, frontal heatmaps, comparisons, sweeps.

Matplotlib is imported lazily, inside the functions, so ``import eaoa`` never pulls it in. New
figures are plain `matplotlib.figure.Figure` objects on the Agg canvas (no pyplot, no GUI, no
global state); every function also takes ``ax=`` to draw into an existing axes, returns the
Figure it drew on and never calls ``plt.show()``. `save_figure` writes a deterministic PNG.

Conventions: local frame x east, y north, z up [m]; frontal frames are drawn as seen facing
forward, lateral from the frame's left edge [m] and altitude [m] (paper Figures 4–7).
"""

from __future__ import annotations

import logging
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path as FsPath
from typing import Any

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Point, Polygon, box

from eaoa.errors import UserInputError
from eaoa.path import SegmentKind

__all__ = [
    "METHOD_STYLES",
    "OBSTACLE_STYLES",
    "decision_summary",
    "plot_3d",
    "plot_comparison",
    "plot_decision",
    "plot_decisions",
    "plot_sweep",
    "plot_top_view",
    "save_figure",
]

log = logging.getLogger(__name__)

#: Colour and line style of each planner method (SPEC §6); unknown methods cycle `_EXTRA_STYLES`.
METHOD_STYLES: dict[str, dict[str, Any]] = {
    "eaoa": {"color": "#d62728", "linestyle": "-"},
    "eaoa-optimal": {"color": "#7b3294", "linestyle": (0, (6, 2))},
    "basic": {"color": "#1f5fbf", "linestyle": (0, (8, 2, 2, 2))},
    "discard": {"color": "#e08214", "linestyle": (0, (2, 1.5))},
    "egcpp": {"color": "#0f9b8e", "linestyle": (0, (4, 1.5, 1, 1.5, 1, 1.5))},
    "flyover": {"color": "#8c510a", "linestyle": (0, (10, 3))},
}
_EXTRA_STYLES = [
    {"color": c, "linestyle": ls}
    for c, ls in zip(
        ["#e7298a", "#66a61e", "#386cb0", "#bf5b17", "#666666"],
        ["-", (0, (6, 2)), (0, (2, 1.5)), (0, (8, 2, 2, 2)), (0, (4, 1.5, 1, 1.5))],
        strict=True,
    )
]

#: Top-view / 3-D colour and legend label of each obstacle type (SPEC §3).
OBSTACLE_STYLES: dict[str, dict[str, str]] = {
    "box": {"color": "#8d8d8d", "edge": "#3d3d3d", "label": "building (box)"},
    "tree": {"color": "#4d9a2a", "edge": "#23501a", "label": "tree"},
    "palm": {"color": "#b5cf3b", "edge": "#5f7016", "label": "palm"},
    "cylinder": {"color": "#5b4636", "edge": "#2b1f16", "label": "pole (cylinder)"},
    "plate": {"color": "#f2b701", "edge": "#d19a00", "label": "signboard (plate)"},
    "mesh": {"color": "#a08cbf", "edge": "#4f3f6b", "label": "mesh"},
}

#: Colour of each segment kind in the 3-D view.
KIND_STYLES: dict[int, dict[str, Any]] = {
    int(SegmentKind.SWEEP): {"color": "#1f5fbf", "label": "sweep", "lw": 1.6},
    int(SegmentKind.TRANSITION): {"color": "#8a8a8a", "label": "transition", "lw": 1.4},
    int(SegmentKind.DETOUR): {"color": "#d62728", "label": "detour", "lw": 3.0},
}

_AREA_FILL = "#f6f1e4"
_KEPT_FILL = "#cfe0f0"
_NFZ_COLOR = "#c0142b"
_DECISION_COLORS = {
    "M": "#ff1f1f",
    "B_m": "#e3001b",
    "S_n": "#6a1fd1",
    "S_position": "#ff8c00",
}


# --------------------------------------------------------------------------- infrastructure


def _mpl():
    """Import matplotlib lazily (and the 3-D toolkit, which registers the "3d" projection)."""
    import matplotlib
    import mpl_toolkits.mplot3d  # noqa: F401

    return matplotlib


def _new_figure(figsize: tuple[float, float], layout: str | None = "constrained"):
    """A fresh Figure on the Agg canvas, outside pyplot (headless, no global state)."""
    _mpl()
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, layout=layout)
    FigureCanvasAgg(fig)
    return fig


def _root_figure(ax):
    """The top-level Figure holding ``ax`` (not a SubFigure)."""
    try:
        return ax.get_figure(root=True)
    except TypeError:  # matplotlib < 3.10
        fig = ax.figure
        while hasattr(fig, "figure") and fig.figure is not fig and fig.figure is not None:
            fig = fig.figure
        return fig


def _method_style(method: str, index: int) -> dict[str, Any]:
    if method in METHOD_STYLES:
        return METHOD_STYLES[method]
    return _EXTRA_STYLES[index % len(_EXTRA_STYLES)]


def _as_results(results) -> dict[str, Any]:
    """``{method: PlanResult}`` from a dict, a list of PlanResult, or a single PlanResult."""
    if results is None:
        return {}
    if isinstance(results, Mapping):
        return dict(results)
    if hasattr(results, "path") and hasattr(results, "method"):
        return {results.method: results}
    out: dict[str, Any] = {}
    for r in results:
        out[str(r.method)] = r
    return out


def _polygons(geom) -> list[Polygon]:
    """The polygon parts of a shapely geometry (empty list for None / empty / non-areal)."""
    if geom is None or geom.is_empty:
        return []
    if isinstance(geom, Polygon):
        return [geom]
    if isinstance(geom, MultiPolygon):
        return list(geom.geoms)
    if hasattr(geom, "geoms"):
        return [p for g in geom.geoms for p in _polygons(g)]
    return []


def _polygon_patch(poly: Polygon, **kwargs):
    """A PathPatch of a shapely polygon, holes included."""
    from matplotlib.patches import PathPatch
    from matplotlib.path import Path as MplPath

    rings = [np.asarray(poly.exterior.coords)[:, :2]]
    rings += [np.asarray(r.coords)[:, :2] for r in poly.interiors]
    verts = np.concatenate(rings)
    codes = np.concatenate(
        [
            np.r_[MplPath.MOVETO, np.full(len(r) - 2, MplPath.LINETO), MplPath.CLOSEPOLY]
            for r in rings
        ]
    )
    return PathPatch(MplPath(verts, codes), **kwargs)


def _plate_corners(ob) -> np.ndarray:
    """The four corners (4, 2) of a plate's board in the top view [m]."""
    a = np.radians(ob.yaw)
    ax_w = np.array([np.cos(a), np.sin(a)]) * (ob.width / 2)
    ax_t = np.array([-np.sin(a), np.cos(a)]) * (ob.thickness / 2)
    c = np.array([ob.x, ob.y])
    return np.array([c - ax_w - ax_t, c + ax_w - ax_t, c + ax_w + ax_t, c - ax_w + ax_t])


def _footprint(ob) -> Polygon | None:
    """Top-view footprint of an obstacle [m]: ``ob.footprint()`` when it exists, else simple shapes.

    Fallbacks: box → its polygon; cylinder → circle; tree/palm → the wider of crown and trunk
    circle; plate → the rotated board rectangle ∪ its posts; mesh → its bounds rectangle (if
    ``bounds()`` works). None when nothing sensible can be drawn.
    """
    method = getattr(ob, "footprint", None)
    if callable(method):
        try:
            geom = method()
        except (NotImplementedError, AttributeError, TypeError, ValueError, ImportError, OSError):
            geom = None
        if geom is not None and not geom.is_empty:
            return geom
    kind = getattr(ob, "kind", "")
    if kind == "box":
        return Polygon(ob.footprint_xy).buffer(0)
    if kind == "cylinder":
        return Point(ob.x, ob.y).buffer(ob.radius, quad_segs=16)
    if kind in ("tree", "palm"):
        return Point(ob.x, ob.y).buffer(max(ob.crown_radius, ob.trunk_radius), quad_segs=16)
    if kind == "plate":
        board = Polygon(_plate_corners(ob))
        if ob.posts:
            a = np.radians(ob.yaw)
            posts = [
                Point(ob.x + o * np.cos(a), ob.y + o * np.sin(a)).buffer(
                    ob.post_radius, quad_segs=8
                )
                for o in ob.posts
            ]
            board = shapely.union_all([board, *posts])
        return board
    bounds = getattr(ob, "bounds", None)
    if callable(bounds):
        try:
            b = bounds()
            return box(b[0], b[1], b[3], b[4])
        except (NotImplementedError, AttributeError, TypeError, ValueError, ImportError, OSError):
            return None
    return None


def save_figure(fig, path, *, dpi: int = 130) -> FsPath:
    """Write ``fig`` as a deterministic PNG and close it.

    The PNG carries no "Software" text chunk (``metadata={"Software": None}``), so its bytes
    depend only on the picture, not on the matplotlib version string. The bounding box is
    tightened so legends placed outside the axes are kept.

    Parameters
    ----------
    fig : matplotlib Figure
    path : str or os.PathLike; parent folders are created.
    dpi : resolution [dots per inch].

    Returns
    -------
    pathlib.Path of the written file.
    """
    out = FsPath(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(
        out,
        format="png",
        dpi=dpi,
        metadata={"Software": None},
        facecolor="white",
        bbox_inches="tight",
        pad_inches=0.12,
    )
    plt = sys.modules.get("matplotlib.pyplot")
    if plt is not None:  # only pyplot-managed figures need closing; ours are garbage collected
        plt.close(fig)
    return out


# --------------------------------------------------------------------------- top view


def _grid_quads(grid) -> np.ndarray:
    """Corners (n_rows·n_cols, 4, 2) of every grid cell, row-major [m]."""
    r = np.arange(grid.n_rows + 1, dtype=float)
    c = np.arange(grid.n_cols + 1, dtype=float)
    nodes = (
        np.asarray(grid.origin, dtype=float)
        + (c[None, :, None] * grid.cell_width) * grid.w
        + (r[:, None, None] * grid.cell_length) * grid.u
    )  # (n_rows + 1, n_cols + 1, 2)
    quads = np.stack(
        [nodes[:-1, :-1], nodes[1:, :-1], nodes[1:, 1:], nodes[:-1, 1:]], axis=2
    )  # (n_rows, n_cols, 4, 2)
    return quads.reshape(-1, 4, 2)


def _segments(points: np.ndarray) -> np.ndarray:
    return np.stack([points[:-1], points[1:]], axis=1)


def _north_arrow(ax) -> None:
    ax.annotate(
        "N",
        xy=(1.06, 0.0),
        xytext=(1.06, 0.15),
        xycoords="axes fraction",
        textcoords="axes fraction",
        ha="center",
        va="bottom",
        fontsize=10,
        fontweight="bold",
        arrowprops={"arrowstyle": "<|-", "color": "black", "lw": 1.5},
        bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.8},
        zorder=10,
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
    ax : matplotlib Axes, optional
    title : str, optional; default "<scenario name> — top view".

    Returns
    -------
    matplotlib Figure.
    """
    _mpl()
    from matplotlib import patheffects
    from matplotlib.collections import LineCollection, PolyCollection
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    if grid is not None and hasattr(grid, "grid") and not hasattr(grid, "kept"):
        grid = grid.grid  # a CoveragePlan
    res = _as_results(results)
    if ax is None:
        fig = _new_figure((9.0, 7.0))
        ax = fig.add_subplot()
    else:
        fig = _root_figure(ax)

    handles: list[Any] = []
    for poly in _polygons(scenario.area):
        ax.add_patch(_polygon_patch(poly, facecolor=_AREA_FILL, edgecolor="none", zorder=0.5))
        ax.add_patch(
            _polygon_patch(poly, facecolor="none", edgecolor="#6b5b3e", lw=1.6, zorder=1.5)
        )
    handles.append(Patch(facecolor=_AREA_FILL, edgecolor="#6b5b3e", label="area of interest"))

    if grid is not None and grid.n_rows and grid.n_cols:
        quads = _grid_quads(grid)
        kept = np.asarray(grid.kept, dtype=bool).reshape(-1)
        colors = np.where(
            kept[:, None], np.array([[0.81, 0.88, 0.94, 0.7]]), np.array([[1, 1, 1, 0.0]])
        )
        ax.add_collection(
            PolyCollection(quads, facecolors=colors, edgecolors="#9aa7b4", linewidths=0.6, zorder=1)
        )
        handles.append(Patch(facecolor=_KEPT_FILL, edgecolor="#9aa7b4", label="kept cell"))
        handles.append(Patch(facecolor="white", edgecolor="#9aa7b4", label="cell not kept"))

    nfz = [p for z in scenario.no_fly_zones for p in _polygons(z)]
    for poly in nfz:
        ax.add_patch(
            _polygon_patch(
                poly,
                facecolor=(0.85, 0.1, 0.15, 0.12),
                edgecolor=_NFZ_COLOR,
                hatch="///",
                lw=1.4,
                zorder=2,
            )
        )
    if nfz:
        handles.append(
            Patch(
                facecolor=(0.85, 0.1, 0.15, 0.12),
                edgecolor=_NFZ_COLOR,
                hatch="///",
                label="no-fly zone",
            )
        )

    kinds_seen: list[str] = []
    for ob in scenario.obstacles:
        fp = _footprint(ob)
        kind = getattr(ob, "kind", "mesh")
        st = OBSTACLE_STYLES.get(kind, OBSTACLE_STYLES["mesh"])
        if fp is None:
            log.warning("obstacle %r has no footprint to draw", getattr(ob, "name", kind))
            continue
        for poly in _polygons(fp):
            ax.add_patch(
                _polygon_patch(
                    poly, facecolor=st["color"], edgecolor=st["edge"], lw=1.2, alpha=0.9, zorder=3
                )
            )
        if kind not in kinds_seen:
            kinds_seen.append(kind)
    for kind in kinds_seen:
        st = OBSTACLE_STYLES.get(kind, OBSTACLE_STYLES["mesh"])
        handles.append(Patch(facecolor=st["color"], edgecolor=st["edge"], label=st["label"]))

    with_uncovered = [m for m, r in res.items() if r.uncovered_cells]
    starts: list[tuple[float, float]] = []
    cw = grid.cell_width if grid is not None else 1.0
    any_detour = False
    for i, (method, result) in enumerate(res.items()):
        st = _method_style(method, i)
        pts = np.asarray(result.path.points, dtype=float)
        if len(pts) == 0:
            continue
        lw = max(2.6 - 0.45 * i, 1.2)
        (line,) = ax.plot(
            pts[:, 0],
            pts[:, 1],
            color=st["color"],
            linestyle=st["linestyle"],
            lw=lw,
            label=method,
            zorder=4 + 0.01 * i,
            solid_capstyle="round",
        )
        handles.append(line)
        kinds = np.asarray(result.path.kinds)
        det = kinds == int(SegmentKind.DETOUR)
        if det.any():
            any_detour = True
            seg = _segments(pts[:, :2])[det]
            ax.add_collection(
                LineCollection(
                    seg,
                    colors=st["color"],
                    linewidths=lw + 1.8,
                    zorder=5 + 0.01 * (len(res) - i),  # the first method's detours on top
                    capstyle="round",
                )
            )
        s = (round(float(pts[0, 0]), 3), round(float(pts[0, 1]), 3))
        if s not in starts:
            starts.append(s)
        if result.uncovered_cells and grid is not None:
            rc = np.asarray(result.uncovered_cells, dtype=float).reshape(-1, 2)
            xy = grid.centres(rc[:, 0], rc[:, 1]).reshape(-1, 2)
            j, n = with_uncovered.index(method), len(with_uncovered)
            xy = xy + (j - (n - 1) / 2) * 0.12 * cw * grid.w  # side by side when methods agree
            sc = ax.scatter(
                xy[:, 0],
                xy[:, 1],
                marker="x",
                s=70,
                linewidths=2.2,
                color=st["color"],
                zorder=7,
                label=f"uncovered ({method})",
                path_effects=[patheffects.withStroke(linewidth=4.5, foreground="white")],
            )
            handles.append(sc)
    if any_detour:
        handles.append(Line2D([], [], color="black", lw=4.5, label="detour segment"))
    if starts:
        s = np.asarray(starts)
        sc = ax.scatter(
            s[:, 0],
            s[:, 1],
            marker="^",
            s=110,
            color="black",
            edgecolors="white",
            linewidths=1.2,
            zorder=8,
            label="start",
        )
        handles.append(sc)

    ax.set_aspect("equal", adjustable="box")
    ax.autoscale_view()
    ax.margins(0.04)
    ax.set_xlabel("x east [m]")
    ax.set_ylabel("y north [m]")
    ax.set_title(title if title is not None else f"{scenario.name} — top view")
    ax.grid(False)
    _north_arrow(ax)
    ax.legend(
        handles=handles,
        loc="upper left",
        bbox_to_anchor=(1.02, 1.0),
        borderaxespad=0.0,
        fontsize=9,
        frameon=False,
    )
    return fig


# --------------------------------------------------------------------------- 3-D view


def _cylinder_surface(x, y, r, z0, z1, n=24):
    t = np.linspace(0, 2 * np.pi, n)
    zz = np.array([z0, z1])
    X = x + r * np.cos(t)[None, :] * np.ones((2, 1))
    Y = y + r * np.sin(t)[None, :] * np.ones((2, 1))
    Z = zz[:, None] * np.ones((1, n))
    return X, Y, Z


def _prism_faces(xy: np.ndarray, z0: float, z1: float) -> list[np.ndarray]:
    """Side walls and top of a vertical prism over the ring ``xy`` (K, 2)."""
    xy = np.asarray(xy, dtype=float)
    if np.allclose(xy[0], xy[-1]):
        xy = xy[:-1]
    nxt = np.roll(xy, -1, axis=0)
    walls = np.stack(
        [
            np.c_[xy, np.full(len(xy), z0)],
            np.c_[nxt, np.full(len(xy), z0)],
            np.c_[nxt, np.full(len(xy), z1)],
            np.c_[xy, np.full(len(xy), z1)],
        ],
        axis=1,
    )
    return [*list(walls), np.c_[xy, np.full(len(xy), z1)]]


def _draw_solid(ax, ob) -> bool:
    """Draw one obstacle solid in a 3-D axes; False when it cannot be drawn."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    kind = getattr(ob, "kind", "mesh")
    st = OBSTACLE_STYLES.get(kind, OBSTACLE_STYLES["mesh"])
    surf = {
        "color": st["color"],
        "alpha": 0.75,
        "linewidth": 0,
        "shade": True,
        "antialiased": False,
    }

    def cylinder(x, y, r, z0, z1):
        ax.plot_surface(*_cylinder_surface(x, y, r, z0, z1), **surf)

    if kind == "box":
        poly = Polygon(ob.footprint_xy).buffer(0)
        for p in _polygons(poly):
            faces = _prism_faces(np.asarray(p.exterior.coords), ob.base, ob.top)
            ax.add_collection3d(
                Poly3DCollection(
                    faces, facecolors=st["color"], edgecolors=st["edge"], linewidths=0.6, alpha=0.8
                )
            )
        return True
    if kind == "cylinder":
        cylinder(ob.x, ob.y, ob.radius, ob.base, ob.top)
        return True
    if kind in ("tree", "palm"):
        trunk = OBSTACLE_STYLES["cylinder"]["color"]
        ax.plot_surface(
            *_cylinder_surface(ob.x, ob.y, ob.trunk_radius, 0.0, ob.crown_base),
            color=trunk,
            alpha=0.9,
            linewidth=0,
            shade=True,
            antialiased=False,
        )
        u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 24), np.linspace(0, np.pi, 13))
        c = (ob.crown_base + ob.top) / 2
        a = (ob.top - ob.crown_base) / 2
        ax.plot_surface(
            ob.x + ob.crown_radius * np.cos(u) * np.sin(v),
            ob.y + ob.crown_radius * np.sin(u) * np.sin(v),
            c + a * np.cos(v),
            **surf,
        )
        return True
    if kind == "plate":
        ax.add_collection3d(
            Poly3DCollection(
                [
                    *_prism_faces(_plate_corners(ob), ob.bottom, ob.top),
                    np.c_[_plate_corners(ob), np.full(4, ob.bottom)],
                ],
                facecolors=st["color"],
                edgecolors=st["edge"],
                linewidths=0.6,
                alpha=0.9,
            )
        )
        a = np.radians(ob.yaw)
        for o in ob.posts:
            cylinder(
                ob.x + o * np.cos(a),
                ob.y + o * np.sin(a),
                max(ob.post_radius, 0.05),
                0.0,
                ob.bottom,
            )
        return True
    bounds = getattr(ob, "bounds", None)
    if callable(bounds):
        try:
            b = bounds()
        except (NotImplementedError, AttributeError, TypeError, ValueError, ImportError, OSError):
            return False
        ring = np.array([[b[0], b[1]], [b[3], b[1]], [b[3], b[4]], [b[0], b[4]]])
        ax.add_collection3d(
            Poly3DCollection(
                _prism_faces(ring, b[2], b[5]),
                facecolors=st["color"],
                edgecolors=st["edge"],
                linewidths=0.6,
                alpha=0.5,
            )
        )
        return True
    return False


def _obstacle_extent(ob) -> np.ndarray | None:
    """(xmin, ymin, zmin, xmax, ymax, zmax) of an obstacle for the axes limits [m]."""
    fp = _footprint(ob)
    if fp is None:
        return None
    top = float(getattr(ob, "top", 0.0))
    x0, y0, x1, y1 = fp.bounds
    return np.array([x0, y0, 0.0, x1, y1, top])


def plot_3d(
    scenario,
    result,
    ax=None,
    *,
    title: str | None = None,
    elev: float = 28.0,
    azim: float = -62.0,
    min_height_ratio: float = 0.25,
):
    """3-D view of one planned path (coloured by segment kind) among the obstacle solids.

    Boxes are drawn as prisms, cylinders and trunks as cylinders, crowns as ellipsoids, plates
    as thin boxes on their posts (SPEC §3). The box aspect follows the data extents [m]; when
    the scene is flat (height < ``min_height_ratio`` × the larger horizontal extent) the height
    is exaggerated to that ratio and the factor is written on the z label.

    Parameters
    ----------
    scenario : Scenario
    result : PlanResult or eaoa.path.Path
    ax : a 3-D matplotlib Axes (``projection="3d"``), optional
    title : str, optional; default "<scenario> — <method> in 3-D".

    Returns
    -------
    matplotlib Figure.
    """
    _mpl()
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    from mpl_toolkits.mplot3d.art3d import Line3DCollection

    path = result.path if hasattr(result, "path") else result
    method = getattr(result, "method", "path")
    if ax is None:
        fig = _new_figure((9.0, 7.0))
        ax = fig.add_subplot(projection="3d")
    else:
        fig = _root_figure(ax)
        if not hasattr(ax, "get_zlim"):
            raise UserInputError("plot_3d: ax must be a 3-D axes (projection='3d')")

    handles: list[Any] = []
    for poly in _polygons(scenario.area):
        ring = np.asarray(poly.exterior.coords)
        ax.plot(ring[:, 0], ring[:, 1], np.zeros(len(ring)), color="#6b5b3e", lw=1.4)
    handles.append(Line2D([], [], color="#6b5b3e", lw=1.4, label="area (ground)"))
    nfz = [p for z in scenario.no_fly_zones for p in _polygons(z)]
    for poly in nfz:
        ring = np.asarray(poly.exterior.coords)
        ax.plot(
            ring[:, 0], ring[:, 1], np.zeros(len(ring)), color=_NFZ_COLOR, lw=1.4, linestyle="--"
        )
    if nfz:
        handles.append(
            Line2D([], [], color=_NFZ_COLOR, lw=1.4, linestyle="--", label="no-fly zone")
        )

    ext = [np.asarray(scenario.area.bounds)[[0, 1, 0, 2, 3, 2]] * np.array([1, 1, 0, 1, 1, 0])]
    kinds_seen: list[str] = []
    for ob in scenario.obstacles:
        if not _draw_solid(ax, ob):
            log.warning("obstacle %r cannot be drawn in 3-D", getattr(ob, "name", ""))
            continue
        e = _obstacle_extent(ob)
        if e is not None:
            ext.append(e)
        if ob.kind not in kinds_seen:
            kinds_seen.append(ob.kind)
    for kind in kinds_seen:
        st = OBSTACLE_STYLES.get(kind, OBSTACLE_STYLES["mesh"])
        handles.append(Patch(facecolor=st["color"], edgecolor=st["edge"], label=st["label"]))

    pts = np.asarray(path.points, dtype=float)
    if len(pts) >= 2:
        kinds = np.asarray(path.kinds, dtype=int)
        seg = _segments(pts)
        colors = [KIND_STYLES.get(int(k), KIND_STYLES[0])["color"] for k in kinds]
        widths = [KIND_STYLES.get(int(k), KIND_STYLES[0])["lw"] for k in kinds]
        ax.add_collection3d(Line3DCollection(seg, colors=colors, linewidths=widths))
        for k in sorted(set(kinds.tolist())):
            ks = KIND_STYLES.get(int(k), KIND_STYLES[0])
            handles.append(
                Line2D([], [], color=ks["color"], lw=ks["lw"], label=f"path: {ks['label']}")
            )
        ax.scatter(
            [pts[0, 0]], [pts[0, 1]], [pts[0, 2]], marker="^", s=70, color="black", depthshade=False
        )
        handles.append(
            Line2D([], [], marker="^", color="black", linestyle="", markersize=8, label="start")
        )
    if len(pts):
        ext.append(np.r_[pts.min(axis=0), pts.max(axis=0)])

    e = np.asarray(ext)
    lo = np.minimum(e[:, :3].min(axis=0), [np.inf, np.inf, 0.0])
    hi = e[:, 3:].max(axis=0)
    span = np.maximum(hi - lo, 1e-6)
    pad = 0.03 * span[:2]
    ax.set_xlim(lo[0] - pad[0], hi[0] + pad[0])
    ax.set_ylim(lo[1] - pad[1], hi[1] + pad[1])
    zhi = hi[2] * 1.05 if hi[2] > 0 else 1.0
    ax.set_zlim(0.0, zhi)
    horiz = max(span[0], span[1])
    exag = max(1.0, min_height_ratio * horiz / zhi)
    ax.set_box_aspect((span[0] + 2 * pad[0], span[1] + 2 * pad[1], zhi * exag), zoom=1.12)
    ax.set_xlabel("x east [m]")
    ax.set_ylabel("y north [m]")
    ax.set_zlabel("z up [m]" if exag <= 1.0 + 1e-9 else f"z up [m] (×{exag:.1f})")
    ax.view_init(elev=elev, azim=azim)
    ax.set_title(title if title is not None else f"{scenario.name} — {method} in 3-D")
    ax.legend(
        handles=handles,
        loc="upper center",
        bbox_to_anchor=(0.5, 0.06),
        ncol=4,
        fontsize=9,
        frameon=False,
    )
    return fig


# --------------------------------------------------------------------------- decisions


def decision_summary(decision, *, tol: float = 0.05) -> str:
    """A short text for a decision: "not blocked", "climb 2.1 m", "left 1.3 m, descend 0.4 m"…

    Lateral offsets are as seen facing forward (positive lateral = right); components smaller
    than ``tol`` [m] are left out.
    """
    if not decision.blocked:
        return "not blocked"
    off = decision.offset
    if not decision.found or off is None:
        return "no free position"
    dl, dv = float(off[0]), float(off[1])
    parts = []
    if abs(dl) >= tol:
        parts.append((abs(dl), f"{'right' if dl > 0 else 'left'} {abs(dl):.1f} m"))
    if abs(dv) >= tol:
        parts.append((abs(dv), f"{'climb' if dv > 0 else 'descend'} {abs(dv):.1f} m"))
    if not parts:
        return f"stay (offset < {tol:g} m)"
    parts.sort(key=lambda p: -p[0])
    return ", ".join(p[1] for p in parts)


def _cell_rect(frame, row: float, col: float, nrows: float = 1.0, ncols: float = 1.0):
    """(left, bottom, width, height) [m] of a block of Γ cells starting at (row, col)."""
    left = col * frame.cell_w
    top = frame.h_max - row * frame.cell_h
    return left, top - nrows * frame.cell_h, ncols * frame.cell_w, nrows * frame.cell_h


def _decision_legend_handles():
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    c = _DECISION_COLORS
    return [
        Patch(facecolor="none", edgecolor=c["M"], lw=2.6, label="M (drone cell)"),
        Patch(
            facecolor=(0.89, 0.0, 0.1, 0.25), edgecolor=c["B_m"], lw=1.2, label="$B_m$ (boundary)"
        ),
        Patch(
            facecolor=(0.42, 0.12, 0.82, 0.18),
            edgecolor=c["S_n"],
            lw=1.4,
            label="$S_n$ (solutions)",
        ),
        Patch(
            facecolor="none",
            edgecolor=c["S_position"],
            lw=2.0,
            linestyle="--",
            label="$S_{position}$",
        ),
        Line2D(
            [],
            [],
            marker="o",
            color=c["M"],
            markeredgecolor="white",
            linestyle="",
            markersize=6,
            label="drone",
        ),
        Line2D(
            [],
            [],
            marker="*",
            color=c["S_position"],
            markeredgecolor="black",
            linestyle="",
            markersize=11,
            label="new position",
        ),
    ]


def _decision_image(decision, sub: bool) -> np.ndarray:
    frame, hm = decision.frame, decision.heatmap
    if hm is None:
        return np.zeros((frame.rows, frame.cols))
    if sub and getattr(hm, "sub", None) is not None and np.size(hm.sub):
        return np.asarray(hm.sub, dtype=float)
    return np.asarray(hm.values, dtype=float)


def _s_position_rect(decision) -> tuple[float, float, float, float] | None:
    """(left, bottom, width, height) [m] of the chosen 2×2 sub-cell block, None if none."""
    if not decision.blocked or decision.position is None:
        return None
    frame = decision.frame
    if decision.solution_sub is not None:
        sr, sc = decision.solution_sub
        return _cell_rect(frame, sr / 2.0, sc / 2.0)  # 2×2 sub-cells = one cell
    px, py = decision.position
    return px - frame.cell_w / 2, py - frame.cell_h / 2, frame.cell_w, frame.cell_h


def _draw_decision(ax, decision, img: np.ndarray, cmap: str, marker_scale: float = 1.0):
    """Heatmap and the marks of one decision on ``ax``; returns the image artist."""
    from matplotlib.patches import Rectangle

    frame = decision.frame
    extent = (0.0, frame.width, frame.h_min, frame.h_max)
    im = ax.imshow(
        img,
        cmap=cmap,
        vmin=0.0,
        vmax=1.0,
        extent=extent,
        origin="upper",
        interpolation="nearest",
        aspect="equal",
        zorder=0,
    )
    c = _DECISION_COLORS
    for r, col in decision.b_m:
        ax.add_patch(
            Rectangle(
                _cell_rect(frame, r, col)[:2],
                frame.cell_w,
                frame.cell_h,
                facecolor=(0.89, 0.0, 0.1, 0.25),
                edgecolor=c["B_m"],
                lw=1.2 * marker_scale,
                zorder=3,
            )
        )
    for r, col in decision.s_n:
        ax.add_patch(
            Rectangle(
                _cell_rect(frame, r, col)[:2],
                frame.cell_w,
                frame.cell_h,
                facecolor=(0.42, 0.12, 0.82, 0.18),
                edgecolor=c["S_n"],
                lw=1.4 * marker_scale,
                zorder=3,
            )
        )
    mr, mc = decision.drone_cell
    ax.add_patch(
        Rectangle(
            _cell_rect(frame, mr, mc)[:2],
            frame.cell_w,
            frame.cell_h,
            facecolor="none",
            edgecolor=c["M"],
            lw=2.6 * marker_scale,
            zorder=5,
        )
    )
    ax.plot(
        [decision.drone[0]],
        [decision.drone[1]],
        marker="o",
        color=c["M"],
        markeredgecolor="white",
        markersize=6 * marker_scale,
        linestyle="",
        zorder=6,
    )
    rect = _s_position_rect(decision)
    if rect is not None:
        ax.add_patch(
            Rectangle(
                rect[:2],
                rect[2],
                rect[3],
                facecolor="none",
                edgecolor=c["S_position"],
                lw=2.0 * marker_scale,
                linestyle="--",
                zorder=6,
            )
        )
        ax.plot(
            [decision.position[0]],
            [decision.position[1]],
            marker="*",
            color=c["S_position"],
            markeredgecolor="black",
            markersize=13 * marker_scale,
            linestyle="",
            zorder=7,
        )
    ax.set_xlim(0.0, frame.width)
    ax.set_ylim(frame.h_min, frame.h_max)
    return im


def _zoom_window(decision, pad_cells: float = 2.0, min_cells: float = 8.0):
    """(x0, x1, y0, y1) [m] around M, B_m, S_n and S_position, at least ``min_cells`` cells wide."""
    f = decision.frame
    boxes = [_cell_rect(f, *decision.drone_cell)]
    boxes += [_cell_rect(f, r, c) for r, c in (*decision.b_m, *decision.s_n)]
    rect = _s_position_rect(decision)
    if rect is not None:
        boxes.append(rect)
    b = np.asarray(boxes, dtype=float)
    x0, y0 = b[:, 0].min(), b[:, 1].min()
    x1, y1 = (b[:, 0] + b[:, 2]).max(), (b[:, 1] + b[:, 3]).max()
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    hw = max((x1 - x0) / 2 + pad_cells * f.cell_w, min_cells * f.cell_w / 2)
    hh = max((y1 - y0) / 2 + pad_cells * f.cell_h, min_cells * f.cell_h / 2)
    hw = hh = max(hw, hh)  # a square window (equal aspect in metres)
    # Slide the window inside the frame (a window past the frame's edge shows nothing there and
    # its inset box overlaps the panel's title); clip it only if it is larger than the frame.
    x0, x1 = _slide_inside(cx - hw, cx + hw, 0.0, f.width)
    y0, y1 = _slide_inside(cy - hh, cy + hh, f.h_min, f.h_max)
    return x0, x1, y0, y1


def _slide_inside(a: float, b: float, lo: float, hi: float) -> tuple[float, float]:
    """The interval [a, b] moved (not resized) to lie within [lo, hi]; clipped if longer."""
    if b - a >= hi - lo:
        return lo, hi
    shift = max(lo - a, 0.0) - max(b - hi, 0.0)
    return a + shift, b + shift


def plot_decision(
    decision,
    ax=None,
    sub: bool = True,
    *,
    cmap: str = "Greys",
    title: str | None = None,
    colorbar: bool = True,
    legend: bool = True,
    zoom: bool = True,
):
    """The frontal heatmap of one avoidance decision with M, B_m, S_n and S_position marked.

    As the paper's Figures 4–7: the occupancy of Γ (or of its 2×2 sub-cells with ``sub=True``)
    over the frame F, lateral from F's left edge and altitude [m]; M = the drone's cell (thick
    red outline and a dot at the drone), B_m (Eq. 7, red boxes), S_n (Eq. 8, purple boxes),
    S_position (dashed orange box over the chosen 2×2 block of zero sub-cells, a star at its
    centre, where the drone moves to; drawn only when the cell is blocked). The title says the
    move (`decision_summary`). A new figure (``ax=None``) gets, with ``zoom=True`` and a blocked
    cell, a second panel magnifying G = B_m ∪ S_n around M with the sub-cell grid (Figures 6–7).

    Parameters
    ----------
    decision : eaoa.avoidance.types.Decision
    ax : matplotlib Axes, optional (then a single panel is drawn)
    sub : bool
        Draw the sub-cell heatmap (2·rows × 2·cols) instead of the cell values.
    cmap : matplotlib colour map name; 0 = free, 1 = fully occupied ("Greys": free is white).
    title : str, optional; default the decision summary and cells.
    colorbar, legend : bool
        Draw the "occupancy" colour bar / the legend of the marks.
    zoom : bool
        Add the magnified panel (new figures only).

    Returns
    -------
    matplotlib Figure (its first axes is the full frame).
    """
    _mpl()
    frame = decision.frame
    img = _decision_image(decision, sub)
    zoom = zoom and ax is None and decision.blocked
    if ax is None:
        fig = _new_figure((12.4, 6.0) if zoom else (7.6, 6.4))
        if zoom:
            ax, axz = fig.subplots(1, 2, width_ratios=[1.0, 0.9])
        else:
            ax = fig.add_subplot()
    else:
        fig = _root_figure(ax)

    im = _draw_decision(ax, decision, img, cmap)
    ax.set_xlabel("lateral from the frame's left edge [m]")
    ax.set_ylabel("altitude [m]")
    mr, mc = decision.drone_cell
    if title is None:
        sol = (
            "—"
            if decision.solution_cell is None
            else f"({decision.solution_cell[0]}, {decision.solution_cell[1]})"
        )
        title = (
            f"{decision_summary(decision)}\nM ({mr}, {mc}) → S {sol}, Γ {frame.rows}×{frame.cols}"
        )
    ax.set_title(title, fontsize=11)

    if zoom:
        _draw_decision(axz, decision, img, cmap, marker_scale=1.5)
        x0, x1, y0, y1 = _zoom_window(decision)
        axz.set_xlim(x0, x1)
        axz.set_ylim(y0, y1)
        n_r, n_c = img.shape
        step_x, step_y = frame.width / n_c, frame.height / n_r
        xs = np.arange(np.ceil(x0 / step_x), np.floor(x1 / step_x) + 1) * step_x
        ys = (
            frame.h_max
            - np.arange(
                np.ceil((frame.h_max - y1) / step_y), np.floor((frame.h_max - y0) / step_y) + 1
            )
            * step_y
        )
        fine = n_c > frame.cols
        axz.vlines(xs, y0, y1, colors="#7f9fbf", lw=0.4 if fine else 0.7, zorder=1)
        axz.hlines(ys, x0, x1, colors="#7f9fbf", lw=0.4 if fine else 0.7, zorder=1)
        axz.set_xlabel("lateral [m]")
        axz.set_title(
            f"zoom on G = $B_m$ ∪ $S_n$ ({'2×2 sub-cells' if fine else 'cells'})", fontsize=11
        )
        ax.indicate_inset_zoom(axz, edgecolor="#1f5fbf", alpha=0.9, lw=1.2)
    if colorbar:
        cb = fig.colorbar(im, ax=[ax, axz] if zoom else ax, shrink=0.85, pad=0.02)
        cb.set_label("occupancy")
    if legend:
        if zoom:
            fig.legend(
                handles=_decision_legend_handles(),
                loc="outside lower center",
                ncol=6,
                fontsize=9,
                frameon=False,
            )
        else:
            ax.legend(
                handles=_decision_legend_handles(),
                loc="upper center",
                bbox_to_anchor=(0.5, -0.12),
                ncol=3,
                fontsize=8.5,
                frameon=False,
            )
    return fig


def plot_decisions(
    decisions: Sequence,
    *,
    ncols: int = 3,
    sub: bool = True,
    titles: Sequence[str] | None = None,
    cmap: str = "Greys",
):
    """Small multiples of `plot_decision`, one panel per decision, one colour bar and legend.

    Parameters
    ----------
    decisions : sequence of Decision (at least one)
    ncols : panels per row
    titles : optional panel titles (default: the decision summaries)

    Returns
    -------
    matplotlib Figure.
    """
    decisions = list(decisions)
    if not decisions:
        raise UserInputError("plot_decisions: decisions is empty, nothing to draw")
    if ncols < 1:
        raise UserInputError(f"plot_decisions: ncols = {ncols} must be >= 1")
    ncols = min(ncols, len(decisions))
    nrows = -(-len(decisions) // ncols)
    fig = _new_figure((3.6 * ncols + 0.8, 3.5 * nrows + 0.9))
    axes = fig.subplots(nrows, ncols, squeeze=False)
    for i, ax in enumerate(axes.flat):
        if i >= len(decisions):
            ax.set_visible(False)
            continue
        d = decisions[i]
        t = titles[i] if titles is not None else f"#{i + 1}: {decision_summary(d)}"
        plot_decision(d, ax=ax, sub=sub, cmap=cmap, title=t, colorbar=False, legend=False)
        ax.title.set_fontsize(10)
        if i % ncols:
            ax.set_ylabel("")
        if i < len(decisions) - ncols:
            ax.set_xlabel("")
        else:
            ax.set_xlabel("lateral [m]")
    mappable = axes.flat[0].images[0]
    cb = fig.colorbar(mappable, ax=axes, shrink=0.8, pad=0.015)
    cb.set_label("occupancy")
    fig.legend(
        handles=_decision_legend_handles(),
        loc="outside lower center",
        ncol=6,
        fontsize=8.5,
        frameon=False,
    )
    return fig


# --------------------------------------------------------------------------- comparisons


def plot_comparison(
    metrics_by_method: Mapping[str, Mapping[str, Any]], ax=None, *, title: str | None = None
):
    """Bars of energy [kJ] and completion time [s] per method, values written on the bars.

    Parameters
    ----------
    metrics_by_method : {method: {"energy_kj": E, "time_s": τ, ...}}
        The metrics of SPEC §7 (Eq. 11 for τ, Eq. 12 for E); a missing value is left out.
    ax : a pair of matplotlib Axes (energy, time), optional
    title : str, optional figure title.

    Returns
    -------
    matplotlib Figure.
    """
    _mpl()
    methods = list(metrics_by_method)
    if not methods:
        raise UserInputError("plot_comparison: metrics_by_method is empty, nothing to draw")
    if ax is None:
        fig = _new_figure((max(7.0, 1.5 * len(methods) + 4.0), 4.0))
        axes = fig.subplots(1, 2)
    else:
        axes = list(ax)
        if len(axes) != 2:
            raise UserInputError(
                f"plot_comparison: ax must hold 2 axes (energy, time), got {len(axes)}"
            )
        fig = _root_figure(axes[0])
    colors = [_method_style(m, i)["color"] for i, m in enumerate(methods)]
    x = np.arange(len(methods))
    for a, key, label, fmt in (
        (axes[0], "energy_kj", "energy [kJ]", "{:.2f}"),
        (axes[1], "time_s", "completion time [s]", "{:.1f}"),
    ):
        vals = np.array([_as_float(metrics_by_method[m].get(key)) for m in methods])
        ok = np.isfinite(vals)
        bars = a.bar(
            x[ok],
            vals[ok],
            color=[c for c, k in zip(colors, ok, strict=True) if k],
            edgecolor="black",
            linewidth=0.6,
            width=0.65,
        )
        a.bar_label(bars, labels=[fmt.format(v) for v in vals[ok]], padding=2, fontsize=9)
        a.set_xticks(x, methods, rotation=20 if len(methods) > 4 else 0)
        a.set_ylabel(label)
        a.set_title(label.split(" [")[0].capitalize())
        top = np.nanmax(vals) if ok.any() else 1.0
        a.set_ylim(0, top * 1.15 if top > 0 else 1.0)
        a.spines[["top", "right"]].set_visible(False)
        a.yaxis.grid(True, color="#dddddd", lw=0.6)
        a.set_axisbelow(True)
    if title:
        fig.suptitle(title)
    return fig


def _as_float(v) -> float:
    try:
        return float(v)
    except (TypeError, ValueError):
        return float("nan")


def plot_sweep(
    speeds, rates, gains_a, gains_b, ax=None, *, baseline: str = "basic", title: str | None = None
):
    """Gain in completion time over speed and rotation rate (the paper's Figures 19 and 23).

    Gain = (τ_baseline − τ_eaoa) / τ_baseline × 100 with τ from Eq. 11.

    Parameters
    ----------
    speeds : (K,) increasing UAV speeds v [m/s] (the paper: 4 … 14).
    rates : (K,) increasing rotation rates ω [deg/s] (the paper: 10 … 60).
    gains_a : (K,) gain [%] at (speeds[i], rates[i]) — panel (a), both increasing; or a dict
        {label: (K,)} for several series (e.g. one per scenario).
    gains_b : (K,) gain [%] at (speeds[i], rates[K − 1 − i]) — panel (b), speed increasing while
        the rate decreases; or a dict like ``gains_a``.
    ax : a pair of matplotlib Axes, optional
    baseline : name of the method compared with (for the axis label).
    title : str, optional figure title.

    Returns
    -------
    matplotlib Figure.
    """
    _mpl()
    v = np.asarray(speeds, dtype=float).reshape(-1)
    w = np.asarray(rates, dtype=float).reshape(-1)
    if v.size != w.size or v.size == 0:
        raise UserInputError(
            f"plot_sweep: speeds ({v.size}) and rates ({w.size}) must have the same non-zero length"
        )
    if ax is None:
        fig = _new_figure((11.0, 4.3))
        axes = fig.subplots(1, 2, sharey=True)
    else:
        axes = list(ax)
        if len(axes) != 2:
            raise UserInputError(f"plot_sweep: ax must hold 2 axes, got {len(axes)}")
        fig = _root_figure(axes[0])
    panels = (
        (axes[0], gains_a, w, "(a) speed and rotation rate increasing"),
        (axes[1], gains_b, w[::-1], "(b) speed increasing, rotation rate decreasing"),
    )
    markers = ["o", "s", "D", "^", "v"]
    for a, gains, wr, label in panels:
        series = dict(gains) if isinstance(gains, Mapping) else {"EAOA": gains}
        for i, (name, g) in enumerate(series.items()):
            g = np.asarray(g, dtype=float).reshape(-1)
            if g.size != v.size:
                raise UserInputError(
                    f"plot_sweep: series {name!r} has {g.size} gains for {v.size} speeds"
                )
            color = _EXTRA_STYLES[i % len(_EXTRA_STYLES)]["color"] if len(series) > 1 else "#d62728"
            a.plot(v, g, marker=markers[i % len(markers)], color=color, lw=1.8, label=name)
            mean = float(np.mean(g))
            a.axhline(mean, color=color, lw=1.0, linestyle="--", alpha=0.8)
            a.annotate(
                f"mean {mean:.2f} %",
                xy=(1.0, mean),
                xycoords=("axes fraction", "data"),
                xytext=(-4, 4),
                textcoords="offset points",
                ha="right",
                va="bottom",
                fontsize=8.5,
                color=color,
            )
        a.set_xticks(v, [f"{s:g}" for s in v])
        a.set_xlabel("speed v [m/s]")
        top = a.secondary_xaxis("top")
        top.set_xticks(v, [f"{r:g}" for r in wr])
        top.set_xlabel("rotation rate ω [deg/s]")
        a.set_title(label, fontsize=10.5)
        a.grid(True, color="#dddddd", lw=0.6)
        a.set_axisbelow(True)
        if len(series) > 1:
            a.legend(fontsize=9, frameon=False)
    axes[0].set_ylabel(f"gain in completion time vs {baseline} [%]")
    if title:
        fig.suptitle(title)
    return fig
