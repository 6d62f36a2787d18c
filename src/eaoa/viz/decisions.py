"""The frontal view of avoidance decisions: heatmap of Γ with M, B_m, S_n and S_position
(paper Figures 4–7, Algorithms 1–4).

Frames are drawn as seen facing forward: lateral from the frame's left edge [m], altitude [m].
The figures made here are laid out by hand (no layout engine), so they save quickly and can be
written with ``save_figure(..., tight=False)``.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from eaoa.errors import UserInputError
from eaoa.viz.canvas import mpl, new_figure, root_figure

__all__ = ["decision_summary", "draw_decision", "plot_decision", "plot_decisions"]

DECISION_COLORS = {
    "M": "#ff1f1f",
    "B_m": "#e3001b",
    "S_n": "#6a1fd1",
    "S_position": "#ff8c00",
}
_B_M_FILL = (0.89, 0.0, 0.1, 0.25)
_S_N_FILL = (0.42, 0.12, 0.82, 0.18)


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




def cell_rect(frame, row: float, col: float, nrows: float = 1.0, ncols: float = 1.0):
    """(left, bottom, width, height) [m] of a block of Γ cells starting at (row, col)."""
    left = col * frame.cell_w
    top = frame.h_max - row * frame.cell_h
    return left, top - nrows * frame.cell_h, ncols * frame.cell_w, nrows * frame.cell_h




def decision_legend_handles() -> list:
    """Legend entries of the marks drawn by `draw_decision`."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    c = DECISION_COLORS
    return [
        Patch(facecolor="none", edgecolor=c["M"], lw=2.6, label="M (drone cell)"),
        Patch(facecolor=_B_M_FILL, edgecolor=c["B_m"], lw=1.2, label="$B_m$ (boundary)"),
        Patch(facecolor=_S_N_FILL, edgecolor=c["S_n"], lw=1.4, label="$S_n$ (solutions)"),
        Patch(facecolor="none", edgecolor=c["S_position"], lw=2.0, linestyle="--",
              label="$S_{position}$"),
        Line2D([], [], marker="o", color=c["M"], markeredgecolor="white", linestyle="",
               markersize=6, label="drone"),
        Line2D([], [], marker="*", color=c["S_position"], markeredgecolor="black", linestyle="",
               markersize=11, label="new position"),
    ]


def decision_image(decision, sub: bool) -> np.ndarray:
    """The occupancy drawn: Γ's sub-cells with ``sub`` (when there are), else its cells."""
    frame, hm = decision.frame, decision.heatmap
    if hm is None:
        return np.zeros((frame.rows, frame.cols))
    if sub and getattr(hm, "sub", None) is not None and np.size(hm.sub):
        return np.asarray(hm.sub, dtype=float)
    return np.asarray(hm.values, dtype=float)


def s_position_rect(decision) -> tuple[float, float, float, float] | None:
    """(left, bottom, width, height) [m] of the chosen 2×2 sub-cell block, None if none."""
    if not decision.blocked or decision.position is None:
        return None
    frame = decision.frame
    if decision.solution_sub is not None:
        sr, sc = decision.solution_sub
        return cell_rect(frame, sr / 2.0, sc / 2.0)  # 2×2 sub-cells = one cell
    px, py = decision.position
    return px - frame.cell_w / 2, py - frame.cell_h / 2, frame.cell_w, frame.cell_h


def _cells(ax, frame, cells, *, facecolor, edgecolor, lw, zorder=3, linestyle="-") -> list:
    from matplotlib.patches import Rectangle

    out = []
    for r, c in cells:
        left, bottom, w, h = cell_rect(frame, r, c)
        out.append(ax.add_patch(Rectangle((left, bottom), w, h, facecolor=facecolor,
                                          edgecolor=edgecolor, lw=lw, linestyle=linestyle,
                                          zorder=zorder)))
    return out


def draw_decision(decision, ax, *, sub: bool = True, cmap: str = "Greys",
                  marker_scale: float = 1.0):
    """Heatmap and the marks of one decision on ``ax``; returns the image artist.

    B_m (Eq. 7) red boxes, S_n (Eq. 8) purple boxes, M a thick red outline and a dot at the
    drone, S_position a dashed orange box with a star (only when the cell is blocked).
    """
    from matplotlib.patches import Rectangle

    frame = decision.frame
    im = ax.imshow(decision_image(decision, sub), cmap=cmap, vmin=0.0, vmax=1.0,
                   extent=(0.0, frame.width, frame.h_min, frame.h_max), origin="upper",
                   interpolation="nearest", aspect="equal", zorder=0)
    c, s = DECISION_COLORS, marker_scale
    _cells(ax, frame, decision.b_m, facecolor=_B_M_FILL, edgecolor=c["B_m"], lw=1.2 * s)
    _cells(ax, frame, decision.s_n, facecolor=_S_N_FILL, edgecolor=c["S_n"], lw=1.4 * s)
    _cells(ax, frame, [decision.drone_cell], facecolor="none", edgecolor=c["M"], lw=2.6 * s,
           zorder=5)
    ax.plot([decision.drone[0]], [decision.drone[1]], marker="o", color=c["M"],
            markeredgecolor="white", markersize=6 * s, linestyle="", zorder=6)
    rect = s_position_rect(decision)
    if rect is not None:
        ax.add_patch(Rectangle(rect[:2], rect[2], rect[3], facecolor="none",
                               edgecolor=c["S_position"], lw=2.0 * s, linestyle="--", zorder=6))
        ax.plot([decision.position[0]], [decision.position[1]], marker="*",
                color=c["S_position"], markeredgecolor="black", markersize=13 * s,
                linestyle="", zorder=7)
    ax.set_xlim(0.0, frame.width)
    ax.set_ylim(frame.h_min, frame.h_max)
    return im


def _zoom_window(decision, pad_cells: float = 2.0, min_cells: float = 8.0):
    """(x0, x1, y0, y1) [m] around M, B_m, S_n and S_position, at least ``min_cells`` cells wide."""
    f = decision.frame
    boxes = [cell_rect(f, *decision.drone_cell)]
    boxes += [cell_rect(f, r, c) for r, c in (*decision.b_m, *decision.s_n)]
    rect = s_position_rect(decision)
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



def _draw_zoom(decision, axz, *, sub: bool, cmap: str) -> None:
    """The magnified panel: G = B_m ∪ S_n around M with the (sub-)cell grid (Figures 6–7)."""
    frame = decision.frame
    draw_decision(decision, axz, sub=sub, cmap=cmap, marker_scale=1.5)
    x0, x1, y0, y1 = _zoom_window(decision)
    axz.set_xlim(x0, x1)
    axz.set_ylim(y0, y1)
    n_r, n_c = decision_image(decision, sub).shape
    step_x, step_y = frame.width / n_c, frame.height / n_r
    xs = np.arange(np.ceil(x0 / step_x), np.floor(x1 / step_x) + 1) * step_x
    ys = frame.h_max - np.arange(
        np.ceil((frame.h_max - y1) / step_y), np.floor((frame.h_max - y0) / step_y) + 1
    ) * step_y
    fine = n_c > frame.cols
    axz.vlines(xs, y0, y1, colors="#7f9fbf", lw=0.4 if fine else 0.7, zorder=1)
    axz.hlines(ys, x0, x1, colors="#7f9fbf", lw=0.4 if fine else 0.7, zorder=1)
    axz.set_xlabel("lateral [m]")
    axz.set_title(f"zoom on G = $B_m$ ∪ $S_n$ ({'2×2 sub-cells' if fine else 'cells'})",
                  fontsize=11)


def default_title(decision) -> str:
    """The decision summary, then M → S and Γ's size."""
    mr, mc = decision.drone_cell
    sol = "—" if decision.solution_cell is None else (
        f"({decision.solution_cell[0]}, {decision.solution_cell[1]})")
    f = decision.frame
    return f"{decision_summary(decision)}\nM ({mr}, {mc}) → S {sol}, Γ {f.rows}×{f.cols}"


def plot_decision(decision, ax=None, sub: bool = True, *, cmap: str = "Greys",
                  title: str | None = None, colorbar: bool = True, legend: bool = True,
                  zoom: bool = True):
    """The frontal heatmap of one avoidance decision with M, B_m, S_n and S_position marked.

    As the paper's Figures 4–7: the occupancy of Γ (or of its 2×2 sub-cells with ``sub=True``)
    over the frame F (`draw_decision`). The title says the move (`decision_summary`). A new
    figure (``ax=None``) gets, with ``zoom=True`` and a blocked cell, a second panel magnifying
    G = B_m ∪ S_n around M with the sub-cell grid (Figures 6–7).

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
    mpl()
    zoom = zoom and ax is None and decision.blocked
    axz = cax = None
    if ax is None:  # laid out by hand: [left, bottom, width, height] in figure fractions
        if zoom:
            fig = new_figure((12.4, 6.2), layout=None)
            ax = fig.add_axes((0.06, 0.2, 0.41, 0.64))
            axz = fig.add_axes((0.52, 0.2, 0.36, 0.64))
            cax = fig.add_axes((0.91, 0.26, 0.012, 0.52)) if colorbar else None
        else:
            fig = new_figure((7.6, 6.6), layout=None)
            ax = fig.add_axes((0.1, 0.22, 0.7, 0.64))
            cax = fig.add_axes((0.84, 0.3, 0.025, 0.48)) if colorbar else None
    else:
        fig = root_figure(ax)

    im = draw_decision(decision, ax, sub=sub, cmap=cmap)
    ax.set_xlabel("lateral from the frame's left edge [m]")
    ax.set_ylabel("altitude [m]")
    ax.set_title(default_title(decision) if title is None else title, fontsize=11)
    if zoom:
        _draw_zoom(decision, axz, sub=sub, cmap=cmap)
        ax.indicate_inset_zoom(axz, edgecolor="#1f5fbf", alpha=0.9, lw=1.2)
    if colorbar:
        cb = fig.colorbar(im, cax=cax) if cax is not None else fig.colorbar(
            im, ax=ax, shrink=0.85, pad=0.02)
        cb.set_label("occupancy")
    if legend:
        if cax is not None or zoom:  # our own figure: below the panels
            fig.legend(handles=decision_legend_handles(), loc="lower center",
                       bbox_to_anchor=(0.5, 0.005), ncol=6 if zoom else 3, fontsize=9,
                       frameon=False)
        else:
            ax.legend(handles=decision_legend_handles(), loc="upper center",
                      bbox_to_anchor=(0.5, -0.12), ncol=3, fontsize=8.5, frameon=False)
    return fig


#: Font sizes of the overview's panel titles and of its heading [pt].
PANEL_TITLE_PT, HEADING_PT = 10.0, 12.0


def _fit_line(text, line: str, width: float, renderer) -> str:
    """``line`` shortened with "…" until ``text`` (a Text artist) shows it within ``width`` [px]."""
    text.set_text(line)
    if text.get_window_extent(renderer).width <= width:
        return line
    lo, hi = 0, len(line)  # the longest prefix that fits, by bisection
    while lo < hi:
        mid = (lo + hi + 1) // 2
        text.set_text(line[:mid].rstrip() + "…")
        if text.get_window_extent(renderer).width <= width:
            lo = mid
        else:
            hi = mid - 1
    return line[:lo].rstrip() + "…"


def fit_titles(fig, axes, width_ratio: float) -> None:
    """Shorten each line of the axes' titles (with "…") to ``width_ratio`` × its axes' width,
    so that titles side by side never overlap (the obstacle names of LiDAR blocks are long)."""
    renderer = fig.canvas.get_renderer()
    for ax in axes:
        t = ax.title
        full = t.get_text()
        width = width_ratio * ax.get_window_extent(renderer).width
        t.set_text("\n".join(_fit_line(t, line, width, renderer) for line in full.split("\n")))


def plot_decisions(decisions: Sequence, *, ncols: int = 3, sub: bool = True,
                   titles: Sequence[str] | None = None, cmap: str = "Greys",
                   heading: str | None = None):
    """Small multiples of `plot_decision`, one panel per decision, one colour bar and legend.

    The space above each row of panels is that of its titles' lines; a line too long for its
    panel is shortened with "…" (`fit_titles`), so no two titles overlap, nor do they meet the
    ``heading``.

    Parameters
    ----------
    decisions : sequence of Decision (at least one)
    ncols : panels per row
    titles : optional panel titles (default: the decision summaries)
    heading : optional text above all the panels

    Returns
    -------
    matplotlib Figure (laid out by hand).
    """
    decisions = list(decisions)
    if not decisions:
        raise UserInputError("plot_decisions: decisions is empty, nothing to draw")
    if ncols < 1:
        raise UserInputError(f"plot_decisions: ncols = {ncols} must be >= 1")
    ncols = min(ncols, len(decisions))
    nrows = -(-len(decisions) // ncols)
    texts = [titles[i] if titles is not None else f"#{i + 1}: {decision_summary(d)}"
             for i, d in enumerate(decisions)]
    lines = max(t.count("\n") + 1 for t in texts)
    title_in = (lines * 1.25 * PANEL_TITLE_PT + 8.0) / 72.0  # the titles' lines and pad [inch]
    head_in = (1.6 * HEADING_PT) / 72.0 if heading else 0.0
    panel = 3.6  # panel height with its tick labels [inch]
    top_in = 0.2 + head_in + title_in
    gap_in = 0.55 + title_in  # x tick labels, then the next row's titles
    width = 3.6 * ncols + 1.4
    height = top_in + nrows * panel + (nrows - 1) * gap_in + 0.95
    fig = new_figure((width, height), layout=None)
    right = 1.0 - 1.1 / width
    axes = fig.subplots(nrows, ncols, squeeze=False, gridspec_kw={
        "left": 0.55 / width, "right": right, "bottom": 0.95 / height, "top": 1.0 - top_in / height,
        "wspace": 0.25, "hspace": gap_in / panel,
    })
    for i, ax in enumerate(axes.flat):
        if i >= len(decisions):
            ax.set_visible(False)
            continue
        plot_decision(decisions[i], ax=ax, sub=sub, cmap=cmap, title=texts[i], colorbar=False,
                      legend=False)
        ax.title.set_fontsize(PANEL_TITLE_PT)
        if i % ncols:
            ax.set_ylabel("")
        ax.set_xlabel("" if i < len(decisions) - ncols else "lateral [m]")
    fit_titles(fig, [ax for ax in axes.flat if ax.get_visible()], 1.2)
    if heading:
        fig.suptitle(heading, y=1.0 - 0.12 / height, va="top", fontsize=HEADING_PT)
    cax = fig.add_axes((right + 0.25 / width, 0.3, 0.15 / width, 0.4))
    cb = fig.colorbar(axes.flat[0].images[0], cax=cax)
    cb.set_label("occupancy")
    fig.legend(handles=decision_legend_handles(), loc="lower center",
               bbox_to_anchor=(0.5, 0.0), ncol=6, fontsize=8.5, frameon=False)
    return fig
