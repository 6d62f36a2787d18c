"""Tests of eaoa.viz on synthetic inputs (headless, Agg canvas, no pyplot)."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
import shapely
from PIL import Image
from shapely.geometry import Polygon

from eaoa.avoidance.types import Decision
from eaoa.errors import UserInputError
from eaoa.frontal.types import Frame, Heatmap
from eaoa.path import Path, SegmentKind
from eaoa.planners.base import PlanResult
from eaoa.scenario.types import Scenario
from eaoa.scene.solids import Box, Cylinder, Palm, Plate, Tree
from eaoa.topview.types import CoveragePlan, Grid

# --------------------------------------------------------------------------- synthetic inputs


def make_scenario() -> Scenario:
    """Paper-1-like: 100 m × 115 m, a corner no-fly zone, one obstacle of each type."""
    area = Polygon([(0, 0), (100, 0), (100, 115), (0, 115)]).difference(
        Polygon([(0, 110), (12, 115), (0, 115)])
    )
    nfz = (Polygon([(100.0, 92.0), (100.0, 115.0), (77.0, 115.0)]),)
    obstacles = (
        Palm(
            x=91.67, y=40.25, top=15, trunk_radius=0.3, crown_radius=3, crown_base=12, name="palm"
        ),
        Plate(
            x=75.0,
            y=63.25,
            width=6,
            thickness=0.2,
            yaw=0,
            bottom=9,
            top=13,
            posts=(-2.5, 2.5),
            name="sign",
        ),
        Tree(
            x=25.0,
            y=86.25,
            top=11.6,
            trunk_radius=0.25,
            crown_radius=2.5,
            crown_base=7,
            name="tree",
        ),
        Box(
            footprint_xy=((0.0, 22.0), (12.0, 22.0), (12.0, 35.0), (0.0, 35.0)),
            base=0,
            top=20,
            name="building",
        ),
        Cylinder(x=50.0, y=100.0, radius=0.4, base=0, top=9, name="pole"),
    )
    return Scenario(name="synthetic-demo", area=area, no_fly_zones=nfz, obstacles=obstacles)


def make_grid(scenario: Scenario | None = None) -> Grid:
    """6 columns × 10 rows of 16.667 m × 11.5 m, track north (u = +y, w = −x), coverage by shapely."""
    scenario = scenario or make_scenario()
    free = scenario.area.difference(shapely.union_all(scenario.no_fly_zones))
    g = Grid(
        origin=np.array([100.0, 0.0]),
        angle_deg=90.0,
        cell_width=100.0 / 6,
        cell_length=11.5,
        coverage=np.zeros((10, 6)),
        kept=np.zeros((10, 6), bool),
    )
    cov = np.array(
        [
            [
                Polygon(g.cell_corners(r, c)).intersection(free).area
                / (g.cell_width * g.cell_length)
                for c in range(6)
            ]
            for r in range(10)
        ]
    )
    return Grid(
        origin=g.origin,
        angle_deg=90.0,
        cell_width=g.cell_width,
        cell_length=11.5,
        coverage=cov,
        kept=cov >= 0.1,
    )


def boustrophedon(grid: Grid, z: float = 10.5) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cell centres column after column, alternating; returns (points (K, 3), kinds, cells)."""
    pts, kinds, cells = [], [], []
    for c in range(grid.n_cols):
        rows = range(grid.n_rows) if c % 2 == 0 else range(grid.n_rows - 1, -1, -1)
        first = True
        for r in rows:
            if not grid.kept[r, c]:
                continue
            xy = grid.centres([r], [c])[0]
            if pts:
                kinds.append(SegmentKind.TRANSITION if first else SegmentKind.SWEEP)
            pts.append([xy[0], xy[1], z])
            cells.append((r, c))
            first = False
    return np.array(pts), np.array(kinds, dtype=np.int8), np.array(cells)


#: blocked cell -> the detour point's offset (east, north, up) [m] for eaoa and for basic
DETOURS = {
    (3, 0): ((-1.3, 0.0, -0.6), (-4.3, 0.0, 0.0)),  # palm: below the crown, 1.3 m aside
    (5, 1): ((0.0, 0.0, 3.4), (-4.2, 0.0, 0.0)),  # signboard: climb over it
    (7, 4): ((0.6, 0.0, 0.0), (3.6, 0.0, 0.0)),  # tree: a little aside
    (2, 5): ((6.2, 0.0, 0.0), (6.2, 0.0, 0.0)),  # building: sideways
}


def make_results(grid: Grid) -> dict[str, PlanResult]:
    """eaoa and basic with detours at the obstacles' cells, discard with those cells uncovered."""
    pts, kinds, cells = boustrophedon(grid)
    index = {tuple(map(int, rc)): i for i, rc in enumerate(cells)}
    out = {}
    for j, method in enumerate(("eaoa", "basic")):
        p, k = pts.copy(), kinds.copy()
        for cell, offsets in DETOURS.items():
            i = index[cell]
            p[i] += offsets[j]
            k[i - 1 : i + 1] = SegmentKind.DETOUR
        out[method] = PlanResult(method, Path(p, k))
    drop = sorted(index[c] for c in DETOURS)
    keep = np.setdiff1d(np.arange(len(pts)), drop)
    out["discard"] = PlanResult(
        "discard", Path.from_points(pts[keep]), uncovered_cells=tuple(DETOURS)
    )
    return out


def make_coverage(grid: Grid) -> CoveragePlan:
    pts, kinds, cells = boustrophedon(grid)
    return CoveragePlan(
        grid=grid,
        path=Path(pts, kinds),
        cells=cells,
        cell_vertex=np.arange(len(cells)),
        line=cells[:, 1],
        start_corner="se",
    )


def _occupancy(frame: Frame, n_rows: int, n_cols: int, occupied, samples: int = 4) -> np.ndarray:
    """Fraction of each of n_rows × n_cols cells over the frame where ``occupied(lat, z)`` holds."""
    ch, cw = frame.height / n_rows, frame.width / n_cols
    off = (np.arange(samples) + 0.5) / samples
    lat = ((np.arange(n_cols)[:, None] + off[None, :]) * cw).reshape(-1)
    z = (frame.h_max - (np.arange(n_rows)[:, None] + off[None, :]) * ch).reshape(-1)
    L, Z = np.meshgrid(lat, z)
    occ = occupied(L, Z).astype(float)
    return occ.reshape(n_rows, samples, n_cols, samples).mean(axis=(1, 3))


def make_decision(kind: str = "tree") -> Decision:
    """A 40 × 24 frame (paper-1: 16.66 m × 15 m, UAV 0.69 m × 0.375 m) with a crown or a board in
    front of the drone at (8.33 m, 10.5 m); S′, S_n, B_m and S_position found by brute force."""
    frame = Frame(width=16.66, h_min=0.0, h_max=15.0, rows=40, cols=24, uav_w=0.69, uav_h=0.375)
    if kind == "tree":

        def occupied(lat, z):
            crown = ((lat - 9.2) / 3.6) ** 2 + ((z - 11.8) / 2.4) ** 2 <= 1.0
            return crown | ((np.abs(lat - 9.2) <= 0.45) & (z <= 9.6))
    elif kind == "board":

        def occupied(lat, z):
            return (np.abs(lat - 8.0) <= 3.5) & (z >= 8.5) & (z <= 13.5)
    else:

        def occupied(lat, z):
            return np.zeros_like(lat, dtype=bool)

    values = _occupancy(frame, frame.rows, frame.cols, occupied)
    sub = _occupancy(frame, 2 * frame.rows, 2 * frame.cols, occupied)
    hm = Heatmap(frame=frame, values=values, sub=sub)
    drone = (8.33, 10.5)
    m = frame.cell_of(*drone)
    if values[m] == 0:
        return Decision(
            blocked=False,
            found=True,
            frame=frame,
            drone=drone,
            drone_cell=m,
            position=drone,
            solution_cell=m,
            heatmap=hm,
        )
    rr, cc = np.indices(values.shape)
    d = np.hypot((rr - m[0]) * frame.cell_h, (cc - m[1]) * frame.cell_w)
    d_free = np.where(values == 0, d, np.inf)
    s_n = tuple(map(tuple, np.argwhere(np.isclose(d_free, d_free.min()))))
    s_prime = s_n[0]
    b_m = tuple(
        (r, c)
        for r in range(s_prime[0] - 1, s_prime[0] + 2)
        for c in range(s_prime[1] - 1, s_prime[1] + 2)
        if 0 <= r < frame.rows and 0 <= c < frame.cols and values[r, c] > 0
    )
    g = set(s_n) | set(b_m)
    best = None
    for sr in range(2 * frame.rows - 1):
        for sc in range(2 * frame.cols - 1):
            block = [(sr + i, sc + j) for i in (0, 1) for j in (0, 1)]
            if any(sub[b] > 0 or (b[0] // 2, b[1] // 2) not in g for b in block):
                continue
            centre = frame.centre_of(sr / 2, sc / 2)  # centre of sub rows sr, sr + 1
            dist = np.hypot(centre[0] - drone[0], centre[1] - drone[1])
            if best is None or dist < best[0]:
                best = (dist, (sr, sc), centre)
    _, ssub, pos = best
    return Decision(
        blocked=True,
        found=True,
        frame=frame,
        drone=drone,
        drone_cell=m,
        solution_cell=frame.cell_of(*pos),
        solution_sub=ssub,
        position=pos,
        heatmap=hm,
        s_prime=s_prime,
        s_n=s_n,
        b_m=b_m,
    )


def make_metrics() -> dict[str, dict]:
    return {
        "basic": {
            "length_m": 507.003,
            "turn_deg": 1476,
            "time_s": 112.575,
            "energy_kj": 84.551,
            "coverage": 0.97,
            "min_clearance_m": 0.61,
            "uncovered_cells": 0,
        },
        "eaoa": {
            "length_m": 486.514,
            "turn_deg": 1107,
            "time_s": 97.714,
            "energy_kj": 75.782,
            "coverage": 0.995,
            "min_clearance_m": 0.52,
            "uncovered_cells": 0,
        },
        "discard": {
            "length_m": 470.2,
            "turn_deg": 1890,
            "time_s": 121.8,
            "energy_kj": 87.43,
            "coverage": 0.87,
            "min_clearance_m": 4.1,
            "uncovered_cells": 2,
        },
    }


SWEEP_SPEEDS = np.array([4.0, 6.0, 8.0, 10.0, 12.0, 14.0])
SWEEP_RATES = np.array([10.0, 20.0, 30.0, 40.0, 50.0, 60.0])


def sweep_gains() -> tuple[np.ndarray, np.ndarray]:
    """Eq. 11 gains from Table 1's lengths and turns at the paired (v, ω)."""

    def gain(v, w):
        tb = 507.003 / v + 1476 / w
        te = 486.514 / v + 1107 / w
        return (tb - te) / tb * 100

    return gain(SWEEP_SPEEDS, SWEEP_RATES), gain(SWEEP_SPEEDS, SWEEP_RATES[::-1])


# --------------------------------------------------------------------------- helpers


def _rects(ax):
    from matplotlib.patches import Rectangle

    return [p for p in ax.patches if isinstance(p, Rectangle)]


def _png_ok(path) -> tuple[int, int]:
    with Image.open(path) as im:
        im.verify()
    with Image.open(path) as im:
        assert im.format == "PNG"
        return im.size


@pytest.fixture(scope="module")
def grid():
    return make_grid()


@pytest.fixture(scope="module")
def scenario():
    return make_scenario()


@pytest.fixture(scope="module")
def results(grid):
    return make_results(grid)


# --------------------------------------------------------------------------- tests


def test_import_does_not_pull_matplotlib():
    code = "import sys, eaoa.viz, eaoa.viz.figures; print('matplotlib' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_no_pyplot_after_plotting(scenario, grid, results, tmp_path):
    code = (
        "import sys; sys.path.insert(0, {!r})\n"
        "import test_plotting as t\n"
        "from eaoa import viz as plotting\n"
        "g = t.make_grid(); fig = plotting.plot_top_view(t.make_scenario(), g, t.make_results(g))\n"
        "plotting.plot_decision(t.make_decision())\n"
        "print('matplotlib.pyplot' in sys.modules)\n"
    ).format(str(__import__("pathlib").Path(__file__).parent))
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_top_view_one_line_per_method(scenario, grid, results, tmp_path):
    from eaoa import viz as plotting

    fig = plotting.plot_top_view(scenario, grid, results)
    ax = fig.axes[0]
    assert [ln.get_label() for ln in ax.lines] == list(results)
    # each method's line passes through its path's waypoints, in order
    for ln, r in zip(ax.lines, results.values(), strict=True):
        np.testing.assert_allclose(np.c_[ln.get_xdata(), ln.get_ydata()], r.path.points[:, :2])
    # distinct colours and line styles per method
    assert len({ln.get_color() for ln in ax.lines}) == len(results)
    assert [ln.get_linestyle() for ln in ax.lines] == ["-", "--", "--"]  # eaoa solid, others dashed
    assert ax.get_xlabel() == "x east [m]" and ax.get_ylabel() == "y north [m]"
    assert ax.get_aspect() == 1.0
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    for expected in (
        "no-fly zone",
        "kept cell",
        "palm",
        "tree",
        "building (box)",
        "signboard (plate)",
        "pole (cylinder)",
        "start",
        "uncovered (discard)",
        "detour segment",
    ):
        assert expected in labels
    size = _png_ok(plotting.save_figure(fig, tmp_path / "top.png"))
    assert size[0] > 400 and size[1] > 300


def test_top_view_cells_and_uncovered_markers(scenario, grid, results):
    from matplotlib.collections import LineCollection, PathCollection, PolyCollection
    from matplotlib.colors import to_rgb

    from eaoa import viz as plotting

    ax = plotting.plot_top_view(scenario, grid, results).axes[0]
    (cells,) = [
        c
        for c in ax.collections
        if isinstance(c, PolyCollection) and not isinstance(c, PathCollection)
    ]
    assert len(cells.get_paths()) == grid.n_rows * grid.n_cols
    alpha = cells.get_facecolors()[:, 3]
    assert int((alpha > 0).sum()) == int(grid.kept.sum())  # kept cells shaded, others blank
    # the × markers sit on the uncovered cells' centres (shifted across the track only)
    (xs,) = [
        c
        for c in ax.collections
        if isinstance(c, PathCollection) and c.get_label() == "uncovered (discard)"
    ]
    rc = np.array(list(DETOURS))
    off = xs.get_offsets() - grid.centres(rc[:, 0], rc[:, 1])
    np.testing.assert_allclose(off @ grid.u, 0.0, atol=1e-9)
    assert np.all(np.abs(off @ grid.w) < 0.2 * grid.cell_width)
    # detour segments emphasised: one thick collection per method that has detours, in its colour
    dets = [c for c in ax.collections if isinstance(c, LineCollection)]
    with_detours = [m for m, r in results.items() if (r.path.kinds == SegmentKind.DETOUR).any()]
    assert len(dets) == len(with_detours) == 2
    for det, method, line in zip(dets, with_detours, ax.lines, strict=False):
        kinds = results[method].path.kinds
        assert len(det.get_segments()) == int((kinds == SegmentKind.DETOUR).sum())
        assert det.get_linewidths()[0] > line.get_linewidth()
        np.testing.assert_allclose(det.get_colors()[0][:3], to_rgb(line.get_color()))


def test_top_view_accepts_list_coverage_plan_and_axes(scenario, grid, results):
    from matplotlib.figure import Figure

    from eaoa import viz as plotting

    fig = Figure()
    ax = fig.add_subplot()
    out = plotting.plot_top_view(scenario, make_coverage(grid), list(results.values()), ax=ax)
    assert out is fig
    assert len(ax.lines) == len(results)
    # no grid, no results: still a picture of area and obstacles
    fig2 = plotting.plot_top_view(scenario)
    assert len(fig2.axes[0].lines) == 0 and len(fig2.axes[0].patches) >= 1 + 1 + len(
        scenario.obstacles
    )


def test_footprint_fallbacks_and_preference():
    from eaoa.viz import footprint_of as _footprint

    tree = Tree(x=1, y=2, top=10, trunk_radius=0.3, crown_radius=2.0, crown_base=6)
    assert _footprint(tree).area == pytest.approx(np.pi * 4, rel=0.01)
    plate = Plate(x=0, y=0, width=6, thickness=0.2, yaw=90, bottom=2, top=4)
    fp = _footprint(plate)
    assert fp.area == pytest.approx(1.2, rel=1e-9)
    x0, y0, x1, y1 = fp.bounds  # yaw 90°: the board's width runs north
    assert (x1 - x0, y1 - y0) == pytest.approx((0.2, 6.0))
    cyl = Cylinder(x=0, y=0, radius=1, base=0, top=3)
    assert _footprint(cyl).area == pytest.approx(np.pi, rel=0.01)
    bx = Box(footprint_xy=((0, 0), (2, 0), (2, 3), (0, 3)), base=0, top=5)
    assert _footprint(bx).area == pytest.approx(6.0)

    class WithFootprint:
        kind = "box"
        name = "x"

        def footprint(self, inflate=0.0):
            return Polygon([(0, 0), (1, 0), (1, 1)])

    assert _footprint(WithFootprint()).area == pytest.approx(0.5)


def test_plot_3d_solids_and_aspect(scenario, results, tmp_path):
    from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection

    from eaoa import viz as plotting

    fig = plotting.plot_3d(scenario, results["eaoa"])
    fig.canvas.draw()  # 3-D collections hold their projected 2-D segments after a draw
    ax = fig.axes[0]
    assert ax.name == "3d"
    (path,) = [c for c in ax.collections if isinstance(c, Line3DCollection)]
    kinds = results["eaoa"].path.kinds
    assert len(path.get_segments()) == len(kinds)
    colors = path.get_colors()
    det = kinds == SegmentKind.DETOUR
    assert len({tuple(c) for c in colors[det]}) == 1
    assert {tuple(c) for c in colors[det]}.isdisjoint({tuple(c) for c in colors[~det]})
    # every solid's faces in one collection, sorted by depth face by face: palm (trunk +
    # crown), plate (board + 2 posts), tree (trunk + crown), box (walls), pole
    from eaoa.viz.view3d import FaceBatch, draw_solid

    batch = FaceBatch()
    for ob in scenario.obstacles:
        assert draw_solid(ob, batch)
    (polys,) = [c for c in ax.collections if isinstance(c, Poly3DCollection)]
    assert len(polys.get_paths()) == sum(len(v) for v in batch.faces.values())
    # box aspect from the data: x and y spans of the area (100 m × 115 m, padded 3 %)
    bx, by, _bz = ax.get_box_aspect()
    assert by / bx == pytest.approx(115 / 100, rel=0.01)
    assert ax.get_zlim()[1] >= 20.0  # the 20 m building is inside the box
    _png_ok(plotting.save_figure(fig, tmp_path / "3d.png"))


def test_plot_3d_rejects_2d_axes(scenario, results):
    from matplotlib.figure import Figure

    from eaoa import viz as plotting

    with pytest.raises(UserInputError, match="3-D"):
        plotting.plot_3d(scenario, results["eaoa"], ax=Figure().add_subplot())


@pytest.mark.parametrize("kind", ["tree", "board"])
def test_decision_marks(kind, tmp_path):
    from eaoa import viz as plotting

    d = make_decision(kind)
    assert d.blocked and d.found and d.b_m and d.s_n
    fig = plotting.plot_decision(d)
    ax = fig.axes[0]
    rects = _rects(ax)
    assert len(rects) == len(d.b_m) + len(d.s_n) + 2  # + M + S_position
    (img,) = ax.images
    assert img.get_array().shape == (80, 48)  # the sub-cell heatmap
    assert tuple(img.get_extent()) == pytest.approx((0.0, 16.66, 0.0, 15.0))
    # M outlines the drone cell; the dashed box is the 2×2 sub block around the new position
    f = d.frame
    m = [r for r in rects if r.get_linewidth() == pytest.approx(2.6)]
    assert len(m) == 1
    assert m[0].get_x() == pytest.approx(d.drone_cell[1] * f.cell_w)
    assert m[0].get_y() == pytest.approx(f.h_max - (d.drone_cell[0] + 1) * f.cell_h)
    (dashed,) = [r for r in rects if r.get_linestyle() == "--"]
    cx = dashed.get_x() + dashed.get_width() / 2
    cy = dashed.get_y() + dashed.get_height() / 2
    assert (cx, cy) == pytest.approx(d.position)
    assert (dashed.get_width(), dashed.get_height()) == pytest.approx((f.cell_w, f.cell_h))
    # the heatmap under the dashed box is free
    sr, sc = d.solution_sub
    assert np.all(d.heatmap.sub[sr : sr + 2, sc : sc + 2] == 0)
    cbars = [a for a in fig.axes if a.get_ylabel() == "occupancy"]
    assert len(cbars) == 1  # one colour bar
    # the zoom panel: the same marks, limits around them, inside the frame's heatmap
    zoom = fig.axes[1]
    assert len(_rects(zoom)) == len(rects)
    (x0, x1), (y0, y1) = zoom.get_xlim(), zoom.get_ylim()
    assert x0 <= dashed.get_x() and dashed.get_x() + dashed.get_width() <= x1
    assert y0 <= m[0].get_y() and m[0].get_y() + m[0].get_height() <= y1
    assert (x1 - x0) < f.width / 2
    assert plotting.decision_summary(d) in ax.get_title()
    _png_ok(plotting.save_figure(fig, tmp_path / f"{kind}.png"))


def test_decision_cells_values_and_not_blocked():
    from eaoa import viz as plotting

    d = make_decision("none")
    assert not d.blocked
    fig = plotting.plot_decision(d, sub=False)
    assert len(fig.axes) == 2  # frame + colour bar: no zoom panel when not blocked
    ax = fig.axes[0]
    assert ax.images[0].get_array().shape == (40, 24)
    assert len(_rects(ax)) == 1  # M only: nothing to move to
    assert ax.get_title().startswith("not blocked")


def test_decision_summary_words():
    from eaoa.viz import decision_summary

    f = Frame(width=10, h_min=0, h_max=10, rows=10, cols=10, uav_w=1, uav_h=1)

    def dec(pos, **kw):
        return Decision(
            blocked=True,
            found=pos is not None,
            frame=f,
            drone=(5.0, 5.0),
            drone_cell=(4, 5),
            position=pos,
            **kw,
        )

    assert decision_summary(dec((5.0, 7.1))) == "climb 2.1 m"
    assert decision_summary(dec((3.7, 5.0))) == "left 1.3 m"
    assert decision_summary(dec((6.0, 4.6))) == "right 1.0 m, descend 0.4 m"
    assert decision_summary(dec((5.2, 2.0))) == "descend 3.0 m, right 0.2 m"
    assert decision_summary(dec(None)) == "no free position"
    assert decision_summary(dec((5.01, 5.0))).startswith("stay")


def test_plot_decisions_small_multiples(tmp_path):
    from eaoa import viz as plotting

    ds = [
        make_decision("tree"),
        make_decision("board"),
        make_decision("none"),
        make_decision("tree"),
    ]
    fig = plotting.plot_decisions(ds, ncols=3)
    panels = [a for a in fig.axes if a.images]
    assert len(panels) == 4
    colorbars = [a for a in fig.axes if a.get_ylabel() == "occupancy"]
    assert len(colorbars) == 1
    assert len(fig.legends) == 1
    for a, d in zip(panels, ds, strict=True):
        assert len(_rects(a)) == (len(d.b_m) + len(d.s_n) + 2 if d.blocked else 1)
    _png_ok(plotting.save_figure(fig, tmp_path / "decisions.png"))
    with pytest.raises(UserInputError, match="empty"):
        plotting.plot_decisions([])


def test_comparison_bars_annotated(tmp_path):
    from eaoa import viz as plotting

    metrics = make_metrics()
    fig = plotting.plot_comparison(metrics)
    ax_e, ax_t = fig.axes
    heights_e = [p.get_height() for p in ax_e.patches]
    heights_t = [p.get_height() for p in ax_t.patches]
    assert heights_e == pytest.approx([m["energy_kj"] for m in metrics.values()])
    assert heights_t == pytest.approx([m["time_s"] for m in metrics.values()])
    assert [t.get_text() for t in ax_e.texts] == ["84.55", "75.78", "87.43"]
    assert [t.get_text() for t in ax_t.texts] == ["112.6", "97.7", "121.8"]
    assert [t.get_text() for t in ax_e.get_xticklabels()] == list(metrics)
    assert ax_e.get_ylabel() == "energy [kJ]" and ax_t.get_ylabel() == "completion time [s]"
    _png_ok(plotting.save_figure(fig, tmp_path / "cmp.png"))
    # a missing value is left out, not drawn as zero
    fig2 = plotting.plot_comparison({"a": {"energy_kj": 1.0, "time_s": 2.0}, "b": {"time_s": 3.0}})
    assert len(fig2.axes[0].patches) == 1 and len(fig2.axes[1].patches) == 2


def test_sweep_lines_follow_input(tmp_path):
    from eaoa import viz as plotting

    ga, gb = sweep_gains()
    fig = plotting.plot_sweep(SWEEP_SPEEDS, SWEEP_RATES, ga, gb)
    ax_a, ax_b = [a for a in fig.axes if a.lines]
    np.testing.assert_allclose(ax_a.lines[0].get_xdata(), SWEEP_SPEEDS)
    np.testing.assert_allclose(ax_a.lines[0].get_ydata(), ga)
    np.testing.assert_allclose(ax_b.lines[0].get_ydata(), gb)
    assert ax_a.lines[0].get_marker() == "o"
    # the mean line sits at the average gain
    assert ax_a.lines[1].get_ydata()[0] == pytest.approx(ga.mean())
    # the top axis labels the rotation rate: increasing in (a), decreasing in (b)
    tops = [ax_a.child_axes[0], ax_b.child_axes[0]]  # the secondary x axes
    rates_a = [float(t.get_text()) for t in tops[0].get_xticklabels()]
    rates_b = [float(t.get_text()) for t in tops[1].get_xticklabels()]
    assert rates_a == list(SWEEP_RATES) and rates_b == list(SWEEP_RATES[::-1])
    _png_ok(plotting.save_figure(fig, tmp_path / "sweep.png"))
    fig2 = plotting.plot_sweep(
        SWEEP_SPEEDS, SWEEP_RATES, {"s1": ga, "s2": ga - 2}, {"s1": gb, "s2": gb - 2}
    )
    assert len(next(a for a in fig2.axes if a.lines).lines) == 4  # 2 series + 2 mean lines
    with pytest.raises(UserInputError, match="gains"):
        plotting.plot_sweep(SWEEP_SPEEDS, SWEEP_RATES, ga[:3], gb)


def test_save_figure_deterministic(scenario, grid, results, tmp_path):
    from eaoa import viz as plotting

    a = plotting.save_figure(plotting.plot_top_view(scenario, grid, results), tmp_path / "a.png")
    b = plotting.save_figure(
        plotting.plot_top_view(scenario, grid, results), tmp_path / "sub" / "b.png"
    )
    assert a.read_bytes() == b.read_bytes()
    assert b"matplotlib" not in a.read_bytes()  # no Software chunk naming the version
    c = plotting.save_figure(plotting.plot_decision(make_decision()), tmp_path / "c.png")
    d = plotting.save_figure(plotting.plot_decision(make_decision()), tmp_path / "d.png")
    assert c.read_bytes() == d.read_bytes()


def test_save_figure_closes_pyplot_figures(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from eaoa import viz as plotting

    fig, ax = plt.subplots()
    plotting.plot_decision(make_decision(), ax=ax, colorbar=False)
    assert plt.fignum_exists(fig.number)
    plotting.save_figure(fig, tmp_path / "p.png")
    assert not plt.fignum_exists(fig.number)
