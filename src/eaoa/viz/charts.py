"""Charts of figures: energy and time per method, gain over speed and rotation rate
(the paper's Figures 19 and 23)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from eaoa.errors import UserInputError
from eaoa.viz.canvas import mpl, new_figure, root_figure
from eaoa.viz.styles import EXTRA_STYLES, method_style

__all__ = ["plot_comparison", "plot_sweep"]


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
    mpl()
    methods = list(metrics_by_method)
    if not methods:
        raise UserInputError("plot_comparison: metrics_by_method is empty, nothing to draw")
    if ax is None:
        fig = new_figure((max(7.0, 1.5 * len(methods) + 4.0), 4.0))
        axes = fig.subplots(1, 2)
    else:
        axes = list(ax)
        if len(axes) != 2:
            raise UserInputError(
                f"plot_comparison: ax must hold 2 axes (energy, time), got {len(axes)}"
            )
        fig = root_figure(axes[0])
    colors = [method_style(m, i)["color"] for i, m in enumerate(methods)]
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
    mpl()
    v = np.asarray(speeds, dtype=float).reshape(-1)
    w = np.asarray(rates, dtype=float).reshape(-1)
    if v.size != w.size or v.size == 0:
        raise UserInputError(
            f"plot_sweep: speeds ({v.size}) and rates ({w.size}) must have the same non-zero length"
        )
    if ax is None:
        fig = new_figure((11.0, 4.3))
        axes = fig.subplots(1, 2, sharey=True)
    else:
        axes = list(ax)
        if len(axes) != 2:
            raise UserInputError(f"plot_sweep: ax must hold 2 axes, got {len(axes)}")
        fig = root_figure(axes[0])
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
            color = EXTRA_STYLES[i % len(EXTRA_STYLES)]["color"] if len(series) > 1 else "#d62728"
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
