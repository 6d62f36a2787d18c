"""Test helpers for the avoidance tests: heatmaps from sub-cell arrays and brute-force oracles.

The oracles are plain Python loops over every cell and every 2×2 window, written from SPEC §5
without the library's vectorised code, so a disagreement points at one of the two.
"""

from __future__ import annotations

import math

import numpy as np

from eaoa.frontal.types import Frame, Heatmap

TOL = 1e-9

# Figure 7a (6 × 6 sub-cells of Figure 6's 3 × 3 G); the printed "0988", "0969", "24", "08039"
# read as 0.988, 0.969, 0.24, 0.8039.
FIG7 = np.array(
    [
        [0.1137, 0.5176, 0.898, 0.988, 1, 1],
        [0, 0.03529, 0.4314, 0.988, 1, 1],
        [0, 0, 0.00392, 0.5922, 0.969, 0.9832],
        [0, 0, 0, 0.1088, 0.24, 0.8824],
        [0, 0, 0, 0, 0.1337, 0.8039],
        [0, 0, 0, 0, 0, 0.7897],
    ]
)


def grid_frame(rows: int, cols: int, w: float, lh: float, h_min: float = 0.0) -> Frame:
    """A frame whose cells are exactly w × lh (no stretching)."""
    return Frame(
        width=cols * w,
        h_min=h_min,
        h_max=h_min + rows * lh,
        rows=rows,
        cols=cols,
        uav_w=w,
        uav_h=lh,
    )


def heatmap_from_sub(frame: Frame, sub) -> Heatmap:
    """Heatmap whose cell values are the means of their 2×2 sub-cells (as an area average is)."""
    sub = np.asarray(sub, dtype=float)
    values = sub.reshape(frame.rows, 2, frame.cols, 2).mean(axis=(1, 3))
    return Heatmap(frame=frame, values=values, sub=sub)


def cell_dist(frame: Frame, a, b) -> float:
    return math.sqrt(((a[0] - b[0]) * frame.cell_h) ** 2 + ((a[1] - b[1]) * frame.cell_w) ** 2)


def window_dist(frame: Frame, m, sr: int, sc: int) -> float:
    """Distance from M's centre to the centre of the window with top-left sub-cell (sr, sc)."""
    my, mx = (m[0] + 0.5) * frame.cell_h, (m[1] + 0.5) * frame.cell_w
    wy, wx = (sr + 1) * frame.cell_h / 2, (sc + 1) * frame.cell_w / 2
    return math.sqrt((my - wy) ** 2 + (mx - wx) ** 2)


def pick_nearest(frame: Frame, m, windows):
    """The SPEC §5 nearest window with the documented tie rule (|Δrow|, row, col)."""
    if not windows:
        return None
    ds = [window_dist(frame, m, sr, sc) for sr, sc in windows]
    best = min(ds)
    tied = [w for w, d in zip(windows, ds, strict=True) if d <= best + TOL]
    return min(tied, key=lambda w: (abs(w[0] - 2 * m[0]), w[0], w[1]))


def all_windows(heatmap: Heatmap, allowed_cells=None):
    """Every 2×2 window of zero sub-cells (inside ``allowed_cells`` when given), by loops."""
    f, sub = heatmap.frame, heatmap.sub
    out = []
    for sr in range(2 * f.rows - 1):
        for sc in range(2 * f.cols - 1):
            ok = True
            for i in (0, 1):
                for j in (0, 1):
                    r, c = sr + i, sc + j
                    if sub[r][c] != 0:
                        ok = False
                    if allowed_cells is not None and (r // 2, c // 2) not in allowed_cells:
                        ok = False
            if ok:
                out.append((sr, sc))
    return out


def paper_oracle(heatmap: Heatmap, m):
    """(S′, S_n, B_m, chosen window) of the paper strategy, by brute force; None when no zero cell."""
    f, v = heatmap.frame, heatmap.values
    zeros = [(r, c) for r in range(f.rows) for c in range(f.cols) if v[r][c] == 0]
    if not zeros:
        return None
    ds = [cell_dist(f, z, m) for z in zeros]
    best = min(ds)
    s_n = sorted(
        (z for z, d in zip(zeros, ds, strict=True) if d <= best + TOL),
        key=lambda z: (abs(z[0] - m[0]), z[0], z[1]),
    )
    sp = s_n[0]
    b_m = []
    for r in range(sp[0] - 1, sp[0] + 2):
        for c in range(sp[1] - 1, sp[1] + 2):
            if 0 <= r < f.rows and 0 <= c < f.cols and (r, c) != sp and v[r][c] > 0:
                b_m.append((r, c))
    g = set(s_n) | set(b_m)
    return sp, tuple(s_n), tuple(b_m), pick_nearest(f, m, all_windows(heatmap, g))


def optimal_oracle(heatmap: Heatmap, m):
    """The optimal strategy's chosen window by brute force (None when no free window)."""
    return pick_nearest(heatmap.frame, m, all_windows(heatmap))


def _strategies():
    from hypothesis import strategies as st

    @st.composite
    def scenes(draw, max_side: int = 7):
        """(heatmap, lateral, altitude): random sub-cell occupancy on a random small frame.

        Cell sizes come from a short list so that equal and commensurate sizes (distance ties)
        are frequent.
        """
        rows = draw(st.integers(1, max_side))
        cols = draw(st.integers(1, max_side))
        w = draw(st.sampled_from([0.5, 0.69, 1.0]))
        lh = draw(st.sampled_from([0.375, 0.5, 1.0]))
        zeros = draw(st.integers(1, 8))
        alphabet = [0.0] * zeros + [0.25, 1.0]
        flat = draw(
            st.lists(st.sampled_from(alphabet), min_size=4 * rows * cols, max_size=4 * rows * cols)
        )
        frame = grid_frame(rows, cols, w, lh)
        hm = heatmap_from_sub(frame, np.array(flat).reshape(2 * rows, 2 * cols))
        r = draw(st.integers(0, rows - 1))
        c = draw(st.integers(0, cols - 1))
        u = draw(st.floats(0.05, 0.95))
        t = draw(st.floats(0.05, 0.95))
        lateral = (c + u) * frame.cell_w
        altitude = frame.h_max - (r + t) * frame.cell_h
        return hm, lateral, altitude

    return scenes


scenes = _strategies()
