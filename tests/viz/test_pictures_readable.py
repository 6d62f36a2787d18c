"""The pictures show what a pilot looks for (issue 24, item 9): the home on the top view, a
path over buildings in front of them in 3-D, a raster surface as cell tops coloured by height,
decision titles that do not run into each other, and no warning from matplotlib while planning.
"""

from __future__ import annotations

import itertools
import sys
import warnings
from pathlib import Path as FsPath

import numpy as np
from shapely.geometry import Polygon

from eaoa.path import Path, SegmentKind
from eaoa.planners.base import PlanResult
from eaoa.scenario.types import Origin, Scenario
from eaoa.scene.solids import Box

sys.path.insert(0, str(FsPath(__file__).resolve().parents[1]))  # tests/test_plotting.py


def _field(home_xy=(-30.0, -20.0)) -> Scenario:
    """A 60 m × 40 m field, home south-west outside it, two 10 m buildings."""
    return Scenario(
        name="two-buildings",
        area=Polygon([(0, 0), (60, 0), (60, 40), (0, 40)]),
        obstacles=(
            Box(footprint_xy=((10, 10), (25, 10), (25, 30), (10, 30)), base=0, top=10, name="a"),
            Box(footprint_xy=((35, 10), (50, 10), (50, 30), (35, 30)), base=0, top=10, name="b"),
        ),
        home=Origin(lat=43.7, lon=10.4, alt=5.0),
        home_xy=home_xy,
    )


def _over_the_roofs(z: float = 20.0) -> PlanResult:
    xs = np.array([5.0, 55.0, 55.0, 5.0])
    ys = np.array([20.0, 20.0, 25.0, 25.0])
    pts = np.column_stack([xs, ys, np.full(4, z)])
    kinds = np.array([SegmentKind.SWEEP, SegmentKind.TRANSITION, SegmentKind.SWEEP], dtype=np.int8)
    return PlanResult("eaoa", Path(pts, kinds))


def test_top_view_marks_home_inside_the_axes():
    from eaoa.viz.topview import plot_top_view

    sc = _field()
    fig = plot_top_view(sc, None, {"eaoa": _over_the_roofs()})
    fig.canvas.draw()
    ax = fig.axes[0]
    homes = [c for c in ax.collections if c.get_label() == "home (take-off)"]
    assert len(homes) == 1
    np.testing.assert_allclose(homes[0].get_offsets(), [sc.home_xy])
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    hx, hy = sc.home_xy
    assert x0 < hx < x1 and y0 < hy < y1
    # the whole marker is inside the axes, not clipped at their edge
    marker = homes[0].get_window_extent(fig.canvas.get_renderer())
    box = ax.get_window_extent()
    assert box.x0 <= marker.x0 and marker.x1 <= box.x1
    assert box.y0 <= marker.y0 and marker.y1 <= box.y1
    assert "home (take-off)" in [t.get_text() for t in ax.get_legend().get_texts()]


def test_top_view_without_home_marks_none():
    from eaoa.viz.topview import plot_top_view

    sc = Scenario(name="local", area=Polygon([(0, 0), (60, 0), (60, 40), (0, 40)]))
    ax = plot_top_view(sc, None, {"eaoa": _over_the_roofs()}).axes[0]
    assert not [c for c in ax.collections if c.get_label() == "home (take-off)"]


def test_3d_path_over_buildings_is_drawn_over_them():
    from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection

    from eaoa.viz.view3d import plot_3d

    fig = plot_3d(_field(), _over_the_roofs(20.0))
    fig.canvas.draw()
    ax = fig.axes[0]
    # mplot3d's own order (by each collection's mean depth) put the whole path behind the
    # buildings: the order is fixed, the path over the obstacles' faces
    assert ax.computed_zorder is False
    (path,) = [c for c in ax.collections if isinstance(c, Line3DCollection)]
    solids = [c for c in ax.collections if isinstance(c, Poly3DCollection)]
    assert solids and all(path.get_zorder() > s.get_zorder() for s in solids)


def test_3d_raster_drawn_as_cell_tops_coloured_by_height():
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    from eaoa.scene.raster import HeightGrid, RasterPrisms
    from eaoa.viz.view3d import plot_3d

    top = np.zeros((20, 30))
    top[4:10, 5:12] = 10.0  # a flat roof
    top[12:16, 18:26] = np.linspace(3.0, 15.0, 8)[None, :]  # a roof rising to the east
    grid = HeightGrid(top=top, base=np.zeros_like(top), x0=0.0, y0=0.0, res=2.0)
    prisms = RasterPrisms(grid, kind="dsm", name="dsm")
    sc = Scenario(name="dsm", area=Polygon([(0, 0), (60, 0), (60, 40), (0, 40)]),
                  obstacles=tuple(prisms.blocks))
    fig = plot_3d(sc, _over_the_roofs(20.0))
    fig.canvas.draw()
    ax = fig.axes[0]
    (faces,) = [c for c in ax.collections if isinstance(c, Poly3DCollection)]
    cells = int((top > 0).sum())
    assert len(faces.get_paths()) == cells  # one top per obstacle cell, no walls, no mass
    colours = np.unique(np.round(faces.get_facecolor()[:, :3], 3), axis=0)
    assert len(colours) == len(np.unique(top[top > 0]))  # a colour per height
    bars = [a for a in fig.axes if a is not ax]
    assert len(bars) == 1 and "cell top" in bars[0].get_ylabel()


def test_raster_tops_coarsened_past_the_cap():
    from eaoa.scene.raster import HeightGrid, RasterPrisms
    from eaoa.viz.view3d import raster_tops

    top = np.full((40, 40), 6.0)
    top[0, 0] = 9.0
    prisms = RasterPrisms(HeightGrid(top=top, base=np.zeros_like(top), x0=0.0, y0=0.0, res=1.0),
                          kind="lidar")
    quads, heights, k = raster_tops(prisms, max_cells=100)
    assert k == 4 and len(quads) == 100
    assert heights.max() == 9.0  # the highest top of each block
    np.testing.assert_allclose(quads[:, :, :2].reshape(-1, 2).max(axis=0), [40.0, 40.0])


def _overlap(a, b) -> bool:
    return a.x0 < b.x1 and b.x0 < a.x1 and a.y0 < b.y1 and b.y0 < a.y1


def _long_titled_overview(heading=None):
    from eaoa.viz.decisions import plot_decisions
    from test_plotting import make_decision

    ds = [make_decision(k) for k in ("tree", "board", "tree", "board", "tree", "none")]
    titles = [f"eaoa-optimal #{i + 1} — lidar 'autzen-stadium.laz classes 1 cells #{100 + i}'"
              f"\nclimb 2.2 m, right 0.4 m" for i in range(len(ds))]
    extra = {} if heading is None else {"heading": heading}
    return plot_decisions(ds, ncols=3, titles=titles, **extra)


def test_decision_overview_titles_do_not_overlap():
    fig = _long_titled_overview()
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    panels = [a for a in fig.axes if a.images]
    titles = [a.title.get_window_extent(r) for a in panels]
    for a, b in itertools.combinations(titles, 2):
        assert not _overlap(a, b)
    for t, ax in itertools.product(titles, panels):  # nor with a panel (the row above)
        assert not _overlap(t, ax.get_window_extent(r))
    assert all(a.title.get_text().endswith(("…", "m")) for a in panels)
    assert any("…" in a.title.get_text() for a in panels)  # the long names were shortened


def test_decision_overview_heading_clear_of_the_titles():
    fig = _long_titled_overview(heading="the first 6 of 40 decisions")
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    head = fig._suptitle.get_window_extent(r)
    assert head.y1 <= fig.bbox.y1
    for a in fig.axes:
        if a.images:
            assert not _overlap(head, a.title.get_window_extent(r))


class _GarbagePadding:
    """numpy as mplot3d's art3d sees it, but ``empty`` (the padding of faces with fewer
    vertices than the most in a collection) full of the huge values it may hold."""

    def __getattr__(self, name):
        return getattr(np, name)

    @staticmethod
    def empty(shape, *args, **kwargs):
        out = np.full(shape, 1.5e308)
        out[::2] *= -1.0  # every other face: the limits span ±1.5e308
        return out


def test_3d_of_many_mixed_solids_without_warnings(monkeypatch):
    """Past MANY_OBSTACLES the faces were gathered in one collection, which mplot3d pads with
    uninitialised memory (`np.empty`) where a face has fewer vertices than the most, then
    autoscaled over: "overflow encountered in scalar subtract" when `plan --out` drew the
    LiDAR fields. The limits are the scene's own."""
    from mpl_toolkits.mplot3d import art3d

    from eaoa.scene.solids import Cylinder
    from eaoa.viz.view3d import MANY_OBSTACLES, plot_3d

    monkeypatch.setattr(art3d, "np", _GarbagePadding())

    n = MANY_OBSTACLES + 5
    solids = [Box(footprint_xy=((x, 2), (x + 2, 2), (x + 3, 4), (x + 1, 6), (x - 1, 4)),
                  base=0, top=8, name=f"b{x}")  # pentagons: walls of 4 vertices, tops of 5
              for x in range(0, 3 * n, 6)]
    solids += [Cylinder(x=x + 3, y=30.0, radius=0.5, base=0, top=6, name=f"c{x}")
               for x in range(0, 3 * n, 6)]
    sc = Scenario(name="many", area=Polygon([(0, 0), (3 * n, 0), (3 * n, 40), (0, 40)]),
                  obstacles=tuple(solids))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fig = plot_3d(sc, _over_the_roofs())
        fig.canvas.draw()
    ax = fig.axes[0]
    assert ax.get_xlim()[1] < 4 * n and ax.get_zlim()[1] < 25.0


def test_plan_command_without_warnings(tmp_path):
    """`eaoa plan --out` on the built-in LiDAR field, every warning an error."""
    from typer.testing import CliRunner

    from eaoa.cli.main import app

    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        warnings.simplefilter("error", UserWarning)
        out = CliRunner().invoke(app, ["plan", "autzen-stadium", "--method", "eaoa", "--out",
                                       str(tmp_path), "-q"])
    assert out.exit_code == 0, out.output
    assert (tmp_path / "view_3d.png").exists()
