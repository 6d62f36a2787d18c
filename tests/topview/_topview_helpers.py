"""Hypothesis strategies and invariant checkers shared by the phase-1 tests."""

from __future__ import annotations

import numpy as np
import shapely
from hypothesis import strategies as st
from shapely.geometry import Polygon, box

from eaoa.path import SegmentKind


@st.composite
def areas(draw):
    """A random area: convex (hull of points) or concave (star), 30–200 m across."""
    n = draw(st.integers(5, 12))
    size = draw(st.floats(30, 200))
    seed = draw(st.integers(0, 2**31 - 1))
    rng = np.random.default_rng(seed)
    if draw(st.booleans()):
        poly = shapely.convex_hull(shapely.multipoints(rng.uniform(0, size, (n, 2))))
    else:
        ang = np.sort(rng.uniform(0, 2 * np.pi, n))
        rad = rng.uniform(0.35, 1.0, n) * size / 2
        poly = Polygon(np.column_stack([size / 2 + rad * np.cos(ang), size / 2 + rad * np.sin(ang)]))
    poly = shapely.make_valid(poly)
    if poly.geom_type != "Polygon":
        poly = max(shapely.get_parts(poly), key=lambda g: g.area)
    return poly


@st.composite
def scenes(draw):
    """(area, no-fly zones, cell width, cell length, angle)."""
    area = draw(areas())
    x0, y0, x1, y1 = area.bounds
    nfz = ()
    if draw(st.booleans()):
        fx, fy = draw(st.floats(0.1, 0.7)), draw(st.floats(0.1, 0.7))
        fw, fh = draw(st.floats(0.05, 0.3)), draw(st.floats(0.05, 0.3))
        nfz = (box(x0 + fx * (x1 - x0), y0 + fy * (y1 - y0),
                   x0 + (fx + fw) * (x1 - x0), y0 + (fy + fh) * (y1 - y0)),)
    span = max(x1 - x0, y1 - y0)
    cw = draw(st.floats(span / 12, span / 4))
    cl = draw(st.floats(span / 12, span / 4))
    angle = draw(st.floats(0, 179.9))
    return area, nfz, cw, cl, angle


def enters(a, b, zones) -> bool:
    """Whether the segment a–b meets the interior of any zone (shapely relate)."""
    if not zones or np.allclose(a, b):
        return bool(zones) and any(z.contains_properly(shapely.Point(a)) for z in zones)
    line = shapely.LineString([a, b])
    return any(line.relate_pattern(z, "T********") for z in zones)


def check_plan(plan, altitude, zones) -> None:
    """Phase-1 invariants: never in a no-fly zone, every kept cell once, sweeps on their column."""
    g, path = plan.grid, plan.path
    pts = path.points
    assert np.allclose(pts[:, 2], altitude)
    for i in range(len(pts) - 1):
        assert not enters(pts[i, :2], pts[i + 1, :2], zones), f"segment {i} enters a no-fly zone"
    visited = [tuple(c) for c in plan.cells]
    assert len(visited) == len(set(visited)), "a cell is visited twice"
    assert set(visited) == {tuple(c) for c in np.argwhere(g.kept)}, "kept cells != visited cells"
    assert np.all(np.diff(plan.cell_vertex) > 0)
    # each visit point lies in its cell (its centre unless the centre is in a no-fly zone)
    o = np.asarray(g.origin)
    vp = pts[plan.cell_vertex, :2] - o
    cu, cw = vp @ g.u / g.cell_length, vp @ g.w / g.cell_width
    assert np.all(np.abs(cu - (plan.cells[:, 0] + 0.5)) <= 0.5 + 1e-9)
    assert np.all(np.abs(cw - (plan.cells[:, 1] + 0.5)) <= 0.5 + 1e-9)
    centres = g.centres(plan.cells[:, 0], plan.cells[:, 1])
    in_nfz = np.array([any(z.contains_properly(shapely.Point(c)) for z in zones) for c in centres],
                      dtype=bool)
    assert np.allclose(pts[plan.cell_vertex[~in_nfz], :2], centres[~in_nfz], atol=1e-9)
    # sweep segments join two cells adjacent on one column, and lie in that column
    seg_k = path.kinds
    for k in range(len(plan.cells) - 1):
        i, j = plan.cell_vertex[k], plan.cell_vertex[k + 1]
        if j == i + 1 and seg_k[i] == SegmentKind.SWEEP:
            assert plan.cells[k, 1] == plan.cells[k + 1, 1]
            assert abs(plan.cells[k, 0] - plan.cells[k + 1, 0]) == 1
            assert plan.line[k] == plan.line[k + 1]
        if j > i + 1:  # routed round a no-fly zone
            assert np.all(seg_k[i:j] == SegmentKind.TRANSITION)
    # columns: one sweep line each, in monotone order, alternating direction
    lines = plan.line
    assert np.all(np.diff(lines) >= 0)
    cols_per_line = [set(plan.cells[lines == n, 1]) for n in np.unique(lines)]
    assert all(len(c) == 1 for c in cols_per_line)
    col_seq = [next(iter(c)) for c in cols_per_line]
    assert col_seq == sorted(col_seq) or col_seq == sorted(col_seq, reverse=True)
    for n in np.unique(lines):
        r = plan.cells[lines == n, 0]
        expected = plan.first_direction * (1 if n % 2 == 0 else -1)
        assert np.all(np.sign(np.diff(r)) == expected)
