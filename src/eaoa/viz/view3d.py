"""The 3-D view: a planned path, coloured by segment kind, among the obstacle solids (SPEC §3).

Each solid is drawn from its own convex parts (``parts()``: prisms, cylinders, spheroids); a
solid without parts (a mesh, a raster) is drawn as the prism of its ``footprint()`` over its
height. Round parts get fewer facets when the scene holds many obstacles (they are small in
the picture then). A raster source (DSM, LiDAR) is drawn as the tops of its obstacle cells,
coloured by height (`draw_raster_tops`), not as prisms whose walls would hide each other. The
faces of all obstacles are one collection sorted by depth; the path is drawn over them. Over real ground (``terrain:``, SPEC §16) the picture leaves the
ground-following frame: every face, the path (as flown along the ground, `eaoa.terrain.ground.
flown`) and the area's outline are raised by the ground below them, and the ground itself is
drawn as a shaded surface.
"""

from __future__ import annotations

import logging
from typing import Any

import numpy as np

from eaoa.errors import UserInputError
from eaoa.scene.common import ConvexUnion, Obstacle, conforms
from eaoa.scene.raster import RasterBlock
from eaoa.terrain.draw import raster_owners
from eaoa.terrain.ground import densify
from eaoa.viz.canvas import mpl, new_figure, root_figure
from eaoa.viz.shapes import footprint_of, height_range, polygons
from eaoa.viz.styles import AREA_EDGE, KIND_STYLES, NFZ_COLOR, TRUNK_COLOR, obstacle_style
from eaoa.viz.topview import segments

__all__ = ["draw_cylinder", "draw_prism", "draw_solid", "draw_spheroid", "plot_3d"]

log = logging.getLogger(__name__)

#: Facets around a round part: (few obstacles, many obstacles) and the count between them.
FACETS = (24, 8)
MANY_OBSTACLES = 40


#: Direction the light comes from (unit vector, from above the south-west).
_LIGHT = np.array([-0.45, -0.45, 0.77])


def _shaded(faces: np.ndarray, color: str, alpha: float) -> np.ndarray:
    """RGBA (M, 4) of quads (M, 4, 3) lit from `_LIGHT` (brightness 0.55 … 1)."""
    from matplotlib.colors import to_rgba

    n = np.cross(faces[:, 2] - faces[:, 0], faces[:, 3] - faces[:, 1])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
    k = 0.55 + 0.45 * np.abs(n @ _LIGHT)
    rgba = np.tile(to_rgba(color, alpha), (len(faces), 1))
    rgba[:, :3] *= k[:, None]
    return rgba


#: Draw order of the 3-D view (``computed_zorder`` off: mplot3d's depth sort of whole
#: collections by their mean depth put a path over the field behind the buildings it flies
#: over). The faces of all obstacles are one collection, depth-sorted face by face; the path
#: and its start are drawn over them.
Z_GROUND, Z_OUTLINE, Z_OBSTACLES, Z_PATH, Z_START = 0.5, 0.8, 1.0, 3.0, 4.0


class FaceBatch:
    """Faces gathered from many solids, added by `flush` as one Poly3DCollection (its faces
    sorted by depth among themselves, whatever solid they belong to)."""

    def __init__(self) -> None:
        self.faces: dict[tuple, list] = {}

    def add(self, faces, color: str | None, edge: str | None, alpha: float, shade: bool,
            colors=None) -> None:
        """Faces (M, K, 3) in ``color`` (lit when ``shade``), or in the RGBA ``colors`` (M, 4)."""
        faces = [np.asarray(f, dtype=float) for f in faces]
        if colors is None:
            colors = (_shaded(np.asarray(faces), color, alpha) if shade
                      else np.tile(_rgba(color, alpha), (len(faces), 1)))
        self.faces.setdefault((edge,), []).extend(zip(faces, np.asarray(colors), strict=True))

    def flush(self, ax, edges: bool = True) -> list:
        """One Poly3DCollection of every face gathered (edges per face; none without
        ``edges``: their strokes, even transparent, double the drawing time of a scene of
        hundreds of solids), or none."""
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection

        faces, colors, edge_rgba = [], [], []
        for (edge,), items in self.faces.items():
            e = _rgba(edge, 1.0) if edge else np.zeros(4)
            faces += [f for f, _ in items]
            colors += [c for _, c in items]
            edge_rgba += [e] * len(items)
        self.faces.clear()
        if not faces:
            return []
        coll = Poly3DCollection(faces, facecolors=colors, edgecolors=edge_rgba,
                                linewidths=0.4 if edges else 0.0, zorder=Z_OBSTACLES)
        ax.add_collection3d(coll, autolim=False)  # see _faces3d
        return [coll]


def _rgba(color: str, alpha: float) -> np.ndarray:
    from matplotlib.colors import to_rgba

    return np.asarray(to_rgba(color, alpha))


def _faces3d(ax, faces, color: str | None, edge: str | None, alpha: float, shade: bool,
             colors=None, zorder: float = Z_OBSTACLES):
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    if isinstance(ax, FaceBatch):
        ax.add(faces, color, edge, alpha, shade, colors=colors)
        return ax
    if colors is None:
        colors = _shaded(np.asarray(faces), color, alpha) if shade else _rgba(color, alpha)
    coll = Poly3DCollection(
        faces, facecolors=colors, edgecolors=edge if edge else "none",
        linewidths=0.6 if edge else 0.0, zorder=zorder,
    )
    # no autoscaling (plot_3d sets the limits): faces of unequal vertex counts are padded in
    # the collection, and mplot3d's autoscale over the padding overflowed ("overflow
    # encountered in scalar subtract", printed by `plan --out` on the LiDAR scenarios)
    ax.add_collection3d(coll, autolim=False)
    return coll


def draw_prism(xy, z0: float, z1: float, ax, *, color: str, edge: str | None = None,
               alpha: float = 0.8):
    """A vertical prism over the ring ``xy`` (K, 2) from ``z0`` to ``z1`` [m]: walls and top."""
    xy = np.asarray(xy, dtype=float)
    if np.allclose(xy[0], xy[-1]):
        xy = xy[:-1]
    nxt = np.roll(xy, -1, axis=0)
    lo, hi = np.full(len(xy), z0), np.full(len(xy), z1)
    walls = np.stack([np.c_[xy, lo], np.c_[nxt, lo], np.c_[nxt, hi], np.c_[xy, hi]], axis=1)
    return _faces3d(ax, [*walls, np.c_[xy, hi]], color, edge, alpha, shade=False)


def _quads(X, Y, Z) -> np.ndarray:
    """The quads (M, 4, 3) of a parametric surface sampled on a (n, m) grid."""
    P = np.stack([X, Y, Z], axis=-1)
    q = np.stack([P[:-1, :-1], P[:-1, 1:], P[1:, 1:], P[1:, :-1]], axis=2)
    return q.reshape(-1, 4, 3)


def draw_cylinder(cx, cy, r, z0, z1, ax, *, color: str, facets: int = FACETS[0],
                  alpha: float = 0.8):
    """A vertical cylinder (centre, radius, z0 → z1) [m], shaded."""
    t = np.linspace(0.0, 2.0 * np.pi, facets + 1)
    X = cx + r * np.cos(t)[None, :].repeat(2, axis=0)
    Y = cy + r * np.sin(t)[None, :].repeat(2, axis=0)
    Z = np.array([[z0], [z1]]).repeat(len(t), axis=1)
    return _faces3d(ax, _quads(X, Y, Z), color, None, alpha, shade=True)


def draw_spheroid(cx, cy, cz, a, c, ax, *, color: str, facets: int = FACETS[0],
                  alpha: float = 0.75):
    """A spheroid (centre, horizontal semi-axis ``a``, vertical ``c``) [m], shaded."""
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, facets + 1), np.linspace(0, np.pi, facets // 2 + 1))
    X, Y = cx + a * np.cos(u) * np.sin(v), cy + a * np.sin(u) * np.sin(v)
    return _faces3d(ax, _quads(X, Y, cz + c * np.cos(v)), color, None, alpha, shade=True)


def draw_solid(ob: Obstacle, ax, *, facets: int = FACETS[0]) -> list:
    """Draw one obstacle solid from its parts (a `ConvexUnion`), else as its footprint raised
    from its base to its top; returns the collections (empty: not drawable).

    Cylinders standing under a spheroid (a tree's trunk) take the trunk colour.
    """
    st = obstacle_style(ob.kind)
    if conforms(ob, ConvexUnion):
        prisms, cylinders, spheroids = ob.parts()
        out = [draw_prism(xy, z0, z1, ax, color=st["color"], edge=st["edge"], alpha=0.85)
               for xy, z0, z1 in prisms]
        trunk = TRUNK_COLOR if spheroids else st["color"]
        out += [draw_cylinder(*c, ax, color=trunk, facets=facets, alpha=0.9) for c in cylinders]
        out += [draw_spheroid(*s, ax, color=st["color"], facets=facets) for s in spheroids]
        return out
    fp, zs = footprint_of(ob), height_range(ob)
    if fp is None or zs is None:
        return []
    return [draw_prism(np.asarray(p.exterior.coords), zs[0], zs[1], ax, color=st["color"],
                       edge=st["edge"], alpha=0.5) for p in polygons(fp)]


#: At most this many raster cells are drawn as tops; a larger surface is drawn on a coarser
#: grid (blocks of k × k cells, each at the highest top within it).
MAX_RASTER_TOPS = 12_000

#: Colour map of the raster tops' heights (the top view's hillshade uses the same).
RASTER_CMAP = "YlOrBr"


def raster_tops(owner, max_cells: int = MAX_RASTER_TOPS):
    """The tops of a raster source's obstacle cells (`eaoa.scene.raster.RasterPrisms`):
    (quads (M, 4, 3) [m], top heights (M,) [m], k) — one quad per cell at its top, or per block
    of k × k cells at its highest top when there are more than ``max_cells``."""
    g = owner.grid
    i, j = np.asarray(owner.cell_i), np.asarray(owner.cell_j)
    top = np.asarray(owner.hi, dtype=float)[:, 2]
    k = max(1, int(np.ceil(np.sqrt(len(i) / max_cells)))) if len(i) else 1
    if k > 1:
        ncol = int(j.max()) // k + 1
        key = (i // k) * ncol + j // k
        uniq, inv = np.unique(key, return_inverse=True)
        high = np.full(len(uniq), -np.inf)
        np.maximum.at(high, inv, top)
        i, j, top = (uniq // ncol) * k, (uniq % ncol) * k, high
    x0 = g.x0 + j * g.res
    y0 = g.y0 + i * g.res
    x1, y1 = x0 + k * g.res, y0 + k * g.res
    quads = np.stack([np.c_[x0, y0, top], np.c_[x1, y0, top], np.c_[x1, y1, top],
                      np.c_[x0, y1, top]], axis=1)
    return quads, top, k


def draw_raster_tops(owners, ax) -> tuple[list, Any]:
    """Each raster source's cells as their tops, coloured by height (`RASTER_CMAP`, 0 m to the
    highest top), on ``ax`` or a `FaceBatch`: a readable surface where the prisms' walls would
    be one brown mass. (legend handles, a ScalarMappable for a colour bar or None)"""
    from matplotlib import colormaps
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import ListedColormap, Normalize
    from matplotlib.patches import Patch

    drawn = [(o, *raster_tops(o)) for o in owners]
    drawn = [d for d in drawn if len(d[2])]
    if not drawn:
        return [], None
    high = max(float(t.max()) for _, _, t, _ in drawn)
    norm = Normalize(0.0, max(high, 1e-6))
    # without the map's palest quarter: low roofs stay visible on the light grey panes
    cmap = ListedColormap(colormaps[RASTER_CMAP](np.linspace(0.25, 1.0, 256)))
    handles = []
    for owner, quads, top, k in drawn:
        rgba = cmap(norm(top))
        rgba[:, 3] = 0.9
        _faces3d(ax, quads, None, None, 0.9, shade=False, colors=rgba)
        label = f"{owner.kind} cell tops" + (f" ({k}×{k} cells each)" if k > 1 else "")
        handles.append(Patch(facecolor=cmap(0.6), label=label))
    return handles, ScalarMappable(norm=norm, cmap=cmap)


def _extent(ob: Obstacle) -> np.ndarray | None:
    """(xmin, ymin, 0, xmax, ymax, top) of an obstacle for the axes limits [m]."""
    fp, zs = footprint_of(ob), height_range(ob)
    if fp is None or zs is None:
        return None
    x0, y0, x1, y1 = fp.bounds
    return np.array([x0, y0, 0.0, x1, y1, zs[1]])


def _draw_ground(scenario, ax) -> list:
    from matplotlib.lines import Line2D

    for poly in polygons(scenario.area):
        ring = np.asarray(poly.exterior.coords)
        ax.plot(ring[:, 0], ring[:, 1], np.zeros(len(ring)), color=AREA_EDGE, lw=1.4,
                zorder=Z_OUTLINE)
    handles = [Line2D([], [], color=AREA_EDGE, lw=1.4, label="area (ground)")]
    nfz = [p for z in scenario.no_fly_zones for p in polygons(z)]
    for poly in nfz:
        ring = np.asarray(poly.exterior.coords)
        ax.plot(ring[:, 0], ring[:, 1], np.zeros(len(ring)), color=NFZ_COLOR, lw=1.4,
                linestyle="--", zorder=Z_OUTLINE)
    if nfz:
        handles.append(Line2D([], [], color=NFZ_COLOR, lw=1.4, linestyle="--", label="no-fly zone"))
    return handles


def _lift_faces(batch: FaceBatch, height) -> None:
    """Raise every face vertex of ``batch`` by ``height(x, y)`` [m] (the ground below it)."""
    for items in batch.faces.values():
        for k, (f, c) in enumerate(items):
            g = f.copy()
            g[:, 2] += height(g[:, 0], g[:, 1])
            items[k] = (g, c)


def _draw_terrain(scenario, ax) -> tuple[list, float]:
    """The ground over the area's bounding box as a shaded surface and the area's outline on it;
    (legend handles, lowest ground [m])."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    t = scenario.ground
    x0, y0, x1, y1 = scenario.area.bounds
    X, Y = np.meshgrid(np.linspace(x0, x1, 41), np.linspace(y0, y1, 41))
    Z = t.height(X, Y)
    faces = _quads(X, Y, Z)
    _faces3d(ax, faces, "#c9b99a", None, 0.45, shade=True, zorder=Z_GROUND)
    for poly in polygons(scenario.area):
        ring = densify(np.c_[np.asarray(poly.exterior.coords)[:, :2], np.zeros(
            len(poly.exterior.coords))], t.grid.res)
        ax.plot(ring[:, 0], ring[:, 1], t.height(ring[:, 0], ring[:, 1]), color=AREA_EDGE, lw=1.4,
                zorder=Z_OUTLINE)
    handles = [Line2D([], [], color=AREA_EDGE, lw=1.4, label="area (on the ground)"),
               Patch(facecolor="#c9b99a", label=f"ground ({t.source})")]
    return handles, float(Z.min())


def draw_path_3d(path, ax) -> list:
    """The path's segments coloured by kind (`KIND_STYLES`) and its start; the legend handles."""
    from matplotlib.lines import Line2D
    from mpl_toolkits.mplot3d.art3d import Line3DCollection

    pts = np.asarray(path.points, dtype=float)
    if len(pts) < 2:
        return []
    kinds = np.asarray(path.kinds, dtype=int)
    styles = [KIND_STYLES.get(int(k), KIND_STYLES[0]) for k in kinds]
    ax.add_collection3d(Line3DCollection(segments(pts), colors=[s["color"] for s in styles],
                                         linewidths=[s["lw"] for s in styles], zorder=Z_PATH),
                       autolim=False)
    handles = []
    for k in sorted(set(kinds.tolist())):
        ks = KIND_STYLES.get(int(k), KIND_STYLES[0])
        handles.append(Line2D([], [], color=ks["color"], lw=ks["lw"], label=f"path: {ks['label']}"))
    ax.scatter([pts[0, 0]], [pts[0, 1]], [pts[0, 2]], marker="^", s=70, color="black",
               depthshade=False, zorder=Z_START)
    handles.append(Line2D([], [], marker="^", color="black", linestyle="", markersize=8,
                          label="start"))
    return handles


def plot_3d(scenario, result, ax=None, *, title: str | None = None, elev: float = 28.0,
            azim: float = -62.0, min_height_ratio: float = 0.25):
    """3-D view of one planned path (coloured by segment kind) among the obstacle solids.

    The box aspect follows the data extents [m]; when the scene is flat (height <
    ``min_height_ratio`` × the larger horizontal extent) the height is exaggerated to that ratio
    and the factor is written on the z label.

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
    mpl()
    from matplotlib.patches import Patch

    path = result.path if hasattr(result, "path") else result
    method = getattr(result, "method", "path")
    if ax is None:
        fig = new_figure((9.0, 7.0))
        ax = fig.add_subplot(projection="3d")
    else:
        fig = root_figure(ax)
        if not hasattr(ax, "get_zlim"):
            raise UserInputError("plot_3d: ax must be a 3-D axes (projection='3d')")

    ground = scenario.ground
    z_floor = 0.0
    if ground.flat:
        handles: list[Any] = _draw_ground(scenario, ax)
    else:
        handles, z_floor = _draw_terrain(scenario, ax)
        path = ground.flown(path)
    ax.computed_zorder = False  # the draw order is Z_GROUND ... Z_START (see there)
    ext = [np.asarray(scenario.area.bounds)[[0, 1, 0, 2, 3, 2]] * np.array([1, 1, 0, 1, 1, 0])]
    many = len(scenario.obstacles) > MANY_OBSTACLES
    facets = FACETS[1] if many else FACETS[0]
    # one collection of every obstacle face, sorted by depth; over real ground the faces are lifted
    target = FaceBatch()
    kinds_seen: list[str] = []
    owners = raster_owners(scenario.obstacles)
    raster_handles, heights = draw_raster_tops(owners, target)
    for ob in scenario.obstacles:
        if isinstance(ob, RasterBlock):  # drawn as the tops of its source's cells
            e = _extent(ob)
            if e is not None:
                ext.append(e)
            continue
        if not draw_solid(ob, target, facets=facets):
            log.warning("obstacle %r cannot be drawn in 3-D", ob.name)
            continue
        e = _extent(ob)
        if e is not None:
            ext.append(e)
        if ob.kind not in kinds_seen:
            kinds_seen.append(ob.kind)
    if not ground.flat:
        _lift_faces(target, ground.height)
        rise = float(ground.height(*np.asarray(scenario.area.bounds).reshape(2, 2).T).max())
        ext = [e + np.array([0, 0, 0, 0, 0, max(rise, 0.0)]) for e in ext]
    target.flush(ax, edges=not many)
    for kind in kinds_seen:
        st = obstacle_style(kind)
        handles.append(Patch(facecolor=st["color"], edgecolor=st["edge"], label=st["label"]))
    handles += raster_handles
    handles += draw_path_3d(path, ax)
    pts = np.asarray(path.points, dtype=float)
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
    ax.set_zlim(z_floor, zhi)  # z_floor < 0 only over real ground lower than home
    exag = max(1.0, min_height_ratio * max(span[0], span[1]) / (zhi - z_floor))
    ax.set_box_aspect((span[0] + 2 * pad[0], span[1] + 2 * pad[1], (zhi - z_floor) * exag),
                      zoom=1.12)
    ax.set_xlabel("x east [m]")
    ax.set_ylabel("y north [m]")
    ax.set_zlabel("z up [m]" if exag <= 1.0 + 1e-9 else f"z up [m] (×{exag:.1f})")
    ax.view_init(elev=elev, azim=azim)
    ax.set_title(title if title is not None else f"{scenario.name} — {method} in 3-D")
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 0.06), ncol=4,
              fontsize=9, frameon=False)
    if heights is not None:
        cb = fig.colorbar(heights, ax=ax, shrink=0.5, pad=0.08)
        cb.set_label("cell top [m]" + (" above the ground below" if not ground.flat else ""))
    return fig
