"""Pictures of an online flight (`eaoa sim --out`, SPEC §19): the top view with the flown tracks
and the replans, and the depth frame of every replan."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from eaoa.viz.canvas import mpl, new_figure, save_figure

__all__ = ["plot_replan_frames", "plot_sim_top_view"]

_EVENT_STYLE = {"detour": ("o", "#d62728"), "hover": ("s", "#ff7f0e"), "abort": ("X", "black")}


def plot_sim_top_view(run, path: Path) -> Path:
    """The scenario's top view (`eaoa.viz.topview.plot_top_view`), the pop-ups (red outline),
    the moving obstacles' tracks, the method's flown track, the baselines' and the offline
    plan's (thin), and a marker at every replan."""
    from eaoa.viz.shapes import footprint_of, plot_polygon
    from eaoa.viz.topview import plot_top_view

    mpl()
    sc, world = run.scenario, run.world
    fig = plot_top_view(sc, title=f"{sc.name} — flown online by {run.method}")
    ax = fig.axes[0]
    for ob in world.static[len(world.static) - world.n_unknown:]:
        fp = footprint_of(ob)
        if fp is not None:
            plot_polygon(fp, ax, facecolor="#f4a6a6", edgecolor="#b00000", lw=1.5, zorder=4)
    t_end = float(run.online.samples[-1, 0])
    for m in world.moving:
        tt = np.linspace(0.0, t_end, 200)
        ref = np.asarray(footprint_of(m.solid).centroid.coords[0])
        xy = ref + m.offset(tt)
        ax.plot(xy[:, 0], xy[:, 1], color="#9467bd", lw=1.2, ls=":", zorder=5)
        fp = footprint_of(m.solid)
        if fp is not None:
            plot_polygon(fp, ax, facecolor="#d5c4e8", edgecolor="#9467bd", lw=1.0, zorder=4)
    if run.offline is not None:
        s = run.offline.samples
        ax.plot(s[:, 1], s[:, 2], color="0.45", lw=0.8, ls="--", zorder=5, label="offline (knew all)")
    for name, r in run.baselines.items():
        ax.plot(r.samples[:, 1], r.samples[:, 2], lw=0.9, zorder=5, label=name, alpha=0.8)
    s = run.online.samples
    ax.plot(s[:, 1], s[:, 2], color="#1f77b4", lw=1.8, zorder=6, label=f"{run.method} (flown)")
    for kind, (marker, color) in _EVENT_STYLE.items():
        ev = [e for e in run.online.events if e.kind == kind]
        if ev:
            xy = np.array([e.position[:2] for e in ev])
            ax.scatter(xy[:, 0], xy[:, 1], marker=marker, color=color, s=60, zorder=8,
                       edgecolors="white", label=f"replan: {kind}")
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8, frameon=False)
    return save_figure(fig, path)


def plot_replan_frames(run, folder: Path) -> list[Path]:
    """``replan-NN.png``: the depth image the vehicle decided on (near = dark), with the event."""
    mpl()
    out = []
    events = [e for e in run.online.events if e.kind in ("detour", "hover")]
    for k, frame in enumerate(run.online.frames):
        fig = new_figure((6.4, 5.2))
        ax = fig.add_subplot()
        d = np.where(np.isfinite(frame.depth), frame.depth, np.nan)
        im = ax.imshow(d, cmap="magma", vmin=0.0, vmax=frame.camera.range_m)
        fig.colorbar(im, ax=ax, label="depth [m] (blank: no return)", shrink=0.8)
        note = events[k].note if k < len(events) else ""
        ax.set_title(f"t = {frame.pose.t:.2f} s: {note}", fontsize=7)
        ax.set_axis_off()
        out.append(save_figure(fig, Path(folder) / f"replan-{k:02d}.png"))
    return out
