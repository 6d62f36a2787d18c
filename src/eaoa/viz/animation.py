"""A GIF of a flown track over the top view (SPEC §19 ``eaoa sim --out``: the animation).

The background — area, DSM/terrain, no-fly zones, obstacle footprints, the planned path — is
drawn once with the `eaoa.viz.topview` functions and kept as a bitmap; each frame restores it and
draws only what moves (the UAV, its trail, the replans so far, moving obstacles, the clock), then
the frames are written by Pillow (already a dependency: no imageio, no ffmpeg) with one palette
taken from the last frame (it holds every colour drawn), so the colours do not flicker, and
after the first frame only the pixels that changed (the others transparent), so the file stays
small. The number of frames is bounded (`MAX_FRAMES`) whatever the flight's
length: frames are spread evenly over the flight time.

Local frame: x east, y north [m]; times [s] from lift-off.
"""

from __future__ import annotations

import io
import os
from collections.abc import Sequence
from pathlib import Path as FsPath

import numpy as np

from eaoa.atomic import atomic_write
from eaoa.terrain.draw import draw_ground_contours, draw_surface
from eaoa.viz.canvas import mpl
from eaoa.viz.shapes import footprint_of, plot_polygon
from eaoa.viz.topview import (
    draw_area,
    draw_home,
    draw_no_fly_zones,
    draw_north_arrow,
    draw_obstacles,
)

__all__ = ["MAX_FRAMES", "frame_times", "render_animation"]

MAX_FRAMES = 200  #: at most this many frames in a GIF
UAV_COLOR, TRAIL_COLOR, REPLAN_COLOR = "#d62728", "#1f5fbf", "#e7298a"
UNKNOWN_STYLE = {"facecolor": "#ff7f0e", "edgecolor": "#7f3f00", "hatch": "xx", "alpha": 0.75}
MOVING_COLOR = "#7b3294"


def frame_times(t_s, n_frames: int) -> np.ndarray:
    """``n_frames`` times spread evenly from the first to the last of ``t_s`` (both included;
    one frame for a track of one instant). [s]"""
    t = np.asarray(t_s, dtype=float).reshape(-1)
    if len(t) == 0:
        raise ValueError("the track has no sample")
    n = int(n_frames)
    if n < 1:
        raise ValueError(f"n_frames must be >= 1, got {n_frames!r}")
    if t[-1] <= t[0]:
        return t[:1].copy()
    return np.linspace(t[0], t[-1], n)


def _check(t_s, xyz) -> tuple[np.ndarray, np.ndarray]:
    t = np.asarray(t_s, dtype=float).reshape(-1)
    p = np.asarray(xyz, dtype=float)
    if p.ndim != 2 or p.shape[0] != len(t) or p.shape[1] < 2 or len(t) == 0:
        raise ValueError(f"xyz must be (N, 2 or 3) with N = len(t_s) >= 1, got {p.shape} for "
                         f"{len(t)} times")
    if not (np.isfinite(t).all() and np.isfinite(p[:, :2]).all()):
        raise ValueError("t_s and xyz must be finite")
    if (np.diff(t) < 0).any():
        raise ValueError("t_s must be non-decreasing")
    return t, p[:, :2]


def render_animation(
    scenario,
    t_s,
    xyz,
    out: str | os.PathLike[str],
    *,
    replan_t_s: Sequence[float] | np.ndarray = (),
    planned_xy: np.ndarray | None = None,
    unknown: Sequence = (),
    moving: Sequence[np.ndarray] = (),
    max_frames: int = MAX_FRAMES,
    fps: float = 10.0,
    size_px: tuple[int, int] = (800, 600),
    dpi: int = 100,
    title: str | None = None,
) -> FsPath:
    """Write a GIF of the flight ``(t_s, xyz)`` over the top view of ``scenario``.

    Parameters
    ----------
    scenario : eaoa.scenario.types.Scenario
        Area, no-fly zones, obstacles (the planner's map) and home, drawn as
        `eaoa.viz.topview.plot_top_view` draws them.
    t_s : array, shape (N,)
        Times of the flown samples, non-decreasing. [s]
    xyz : array, shape (N, 3) or (N, 2)
        The flown positions (``flown.csv``). [m]
    out : path
        The GIF to write (parent folders are created).
    replan_t_s : array, shape (R,)
        Times of the replans; each is marked (×) where the UAV was then, from its frame on. [s]
    planned_xy : array, shape (P, 2+), optional
        The offline plan, drawn thin and dashed under the flight. [m]
    unknown : sequence of obstacle solids
        Obstacles the plan did not know (pop-ups), hatched orange.
    moving : sequence of arrays, shape (M_i, 3)
        Each moving obstacle's centre over time as rows ``t, x, y`` [s, m, m]; a blue disc at
        its position (held at the ends) in every frame.
    max_frames : int
        At most this many frames (`MAX_FRAMES`), spread evenly over the flight; fewer when the
        track has fewer samples.
    fps : float
        Frames per second of the GIF. [Hz]
    size_px : (int, int)
        Width and height of the GIF. [pixel]
    dpi : int
        Resolution the figure is drawn at (sets the text size relative to ``size_px``).
    title : str, optional; default "<scenario name> — flown".

    Returns
    -------
    pathlib.Path of the written GIF.
    """

    t, xy = _check(t_s, xyz)
    if not (float(fps) > 0 and np.isfinite(float(fps))):
        raise ValueError(f"fps must be > 0, got {fps!r}")
    w_px, h_px = (int(v) for v in size_px)
    if w_px < 64 or h_px < 64:
        raise ValueError(f"size_px must be at least 64 x 64, got {size_px!r}")
    ft = frame_times(t, min(int(max_frames), len(t)))
    # the UAV at every frame time and the number of samples flown by then (its trail)
    fx, fy = np.interp(ft, t, xy[:, 0]), np.interp(ft, t, xy[:, 1])
    flown_n = np.searchsorted(t, ft, side="right")
    rt = np.sort(np.asarray(replan_t_s, dtype=float).reshape(-1))
    rxy = np.column_stack([np.interp(rt, t, xy[:, 0]), np.interp(rt, t, xy[:, 1])])
    replans_n = np.searchsorted(rt, ft, side="right")
    moving_xy = [_moving_at(np.asarray(m, dtype=float), ft) for m in moving]

    fig, ax = _background(scenario, xy, planned_xy, unknown, rxy, moving_xy,
                          (w_px / dpi, h_px / dpi), dpi, title)
    canvas = fig.canvas
    (trail,) = ax.plot([], [], color=TRAIL_COLOR, lw=2.0, zorder=6, animated=True,
                       solid_capstyle="round", solid_joinstyle="round")
    # markers as Line2D: a scatter recomputes its extents on every draw
    (uav,) = ax.plot([fx[0]], [fy[0]], ls="none", marker="o", ms=9, color=UAV_COLOR,
                     mec="white", mew=1.5, zorder=11, animated=True)
    (marks,) = ax.plot([], [], ls="none", marker="X", ms=9, color=REPLAN_COLOR, mec="black",
                       mew=0.8, zorder=10, animated=True)
    (movers,) = ax.plot([], [], ls="none", marker="o", ms=8, color=MOVING_COLOR, mec="black",
                        zorder=9, animated=True)
    canvas.draw()
    # the trail only grows: it is drawn piece by piece into the kept bitmap, so that a frame
    # costs the same at the end of a long flight as at its start
    layer = canvas.copy_from_bbox(fig.bbox)
    clock = _Clock(ax, h_px)
    frames = []
    done, last = 0, (fx[0], fy[0])
    for k in range(len(ft)):
        n = int(flown_n[k])
        canvas.restore_region(layer)
        trail.set_data(np.concatenate([[last[0]], xy[done:n, 0], [fx[k]]]),
                       np.concatenate([[last[1]], xy[done:n, 1], [fy[k]]]))
        ax.draw_artist(trail)
        layer = canvas.copy_from_bbox(fig.bbox)
        done, last = n, (fx[k], fy[k])
        r = int(replans_n[k])
        marks.set_data(rxy[:r, 0], rxy[:r, 1])
        if moving_xy:
            movers.set_data([m[k, 0] for m in moving_xy], [m[k, 1] for m in moving_xy])
            ax.draw_artist(movers)
        ax.draw_artist(marks)
        uav.set_data([fx[k]], [fy[k]])
        ax.draw_artist(uav)
        frames.append(clock.stamp(canvas.buffer_rgba(), f"t = {ft[k] - t[0]:.1f} s"))
    target = FsPath(out)
    target.parent.mkdir(parents=True, exist_ok=True)
    blob = io.BytesIO()
    gif = _gif_frames(frames)
    gif[0].save(blob, format="GIF", save_all=True, append_images=gif[1:],
                duration=max(round(1000.0 / float(fps)), 20), loop=0, optimize=False,
                disposal=1, transparency=CLEAR)
    atomic_write(target, blob.getvalue())  # a reader never sees half a GIF
    return target


CLEAR = 255  #: the palette index of "as in the frame before" (the palette has 255 colours)


def _gif_frames(frames: list) -> list:
    """The frames on one palette (from the last frame: it holds every colour drawn), each after
    the first with the pixels unchanged since the frame before made transparent (index
    `CLEAR`, kept as they are with disposal 1), so the file holds little more than what moves."""
    from PIL import Image

    palette = frames[-1].quantize(colors=255, method=Image.Quantize.MEDIANCUT)
    idx = [np.asarray(f.quantize(palette=palette, dither=Image.Dither.NONE)) for f in frames]
    colours = palette.getpalette()
    out = []
    for k, cur in enumerate(idx):
        px = cur if k == 0 else np.where(cur == idx[k - 1], np.uint8(CLEAR), cur)
        im = Image.fromarray(px.astype(np.uint8), mode="P")
        im.putpalette(colours)
        im.info["transparency"] = CLEAR
        out.append(im)
    return out


class _Clock:
    """The flight time written in the axes' lower right corner of each frame (by Pillow: a
    matplotlib text costs more than the rest of the frame)."""

    def __init__(self, ax, h_px: int) -> None:
        from PIL import ImageFont

        _x0, y0, x1, _y1 = ax.bbox.extents  # display pixels, origin at the bottom left
        self.corner = (x1 - 4, h_px - y0 - 4)  # Pillow: origin at the top left
        self.font = ImageFont.load_default()

    def stamp(self, rgba, text: str):
        from PIL import Image, ImageDraw

        im = Image.frombuffer("RGBA", (rgba.shape[1], rgba.shape[0]), bytes(rgba), "raw",
                              "RGBA", 0, 1).convert("RGB")
        draw = ImageDraw.Draw(im)
        box = draw.textbbox(self.corner, text, font=self.font, anchor="rb")
        draw.rectangle((box[0] - 3, box[1] - 2, box[2] + 3, box[3] + 2), fill="white")
        draw.text(self.corner, text, font=self.font, fill="black", anchor="rb")
        return im


def _moving_at(track: np.ndarray, ft: np.ndarray) -> np.ndarray:
    """A moving obstacle's centre (F, 2) at the frame times, held at its track's ends."""
    if track.ndim != 2 or track.shape[1] != 3 or len(track) == 0:
        raise ValueError(f"a moving obstacle's track must be rows t, x, y; got {track.shape}")
    order = np.argsort(track[:, 0], kind="stable")
    tr = track[order]
    return np.column_stack([np.interp(ft, tr[:, 0], tr[:, 1]), np.interp(ft, tr[:, 0], tr[:, 2])])


def _background(scenario, xy, planned_xy, unknown, rxy, moving_xy, figsize, dpi, title):
    """The still part of every frame, on a figure of exactly ``figsize`` × ``dpi`` pixels."""
    mpl()
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    fig = Figure(figsize=figsize, dpi=dpi, layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    draw_area(scenario.area, ax)
    draw_surface(scenario.obstacles, ax)
    draw_ground_contours(scenario.ground, scenario.area.bounds, ax)
    handles: list = [Line2D([], [], color=TRAIL_COLOR, lw=2.0, label="flown")]
    draw_no_fly_zones(scenario.no_fly_zones, ax)
    draw_obstacles(scenario.obstacles, ax)
    fps = [fp for fp in (footprint_of(ob) for ob in unknown) if fp is not None]
    if fps:
        plot_polygon(fps, ax, lw=1.2, zorder=3.5, **UNKNOWN_STYLE)
        handles.append(Patch(label="unknown obstacle", **UNKNOWN_STYLE))
    if planned_xy is not None and len(planned_xy):
        p = np.asarray(planned_xy, dtype=float)
        (plan,) = ax.plot(p[:, 0], p[:, 1], color="#555555", lw=0.9, ls=(0, (4, 2)), zorder=4,
                          label="planned")
        handles.append(plan)
    if getattr(scenario, "home", None) is not None:
        draw_home(scenario.home_xy, ax)
    if len(rxy):
        handles.append(Line2D([], [], ls="none", marker="X", color=REPLAN_COLOR, label="replan"))
    if moving_xy:
        handles.append(Line2D([], [], ls="none", marker="o", color=MOVING_COLOR,
                              label="moving obstacle"))
    # the view holds the area, the flight and whatever moves, whatever is drawn on it later
    pts = [xy, *moving_xy]
    lo = np.minimum(np.min([p.min(axis=0) for p in pts], axis=0), scenario.area.bounds[:2])
    hi = np.maximum(np.max([p.max(axis=0) for p in pts], axis=0), scenario.area.bounds[2:])
    pad = 0.04 * max(float(np.max(hi - lo)), 1.0)
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("x east [m]")
    ax.set_ylabel("y north [m]")
    ax.set_title(title if title is not None else f"{scenario.name} — flown", fontsize=10)
    draw_north_arrow(ax)
    ax.legend(handles=handles, loc="best", fontsize=7, framealpha=0.85)
    return fig, ax
