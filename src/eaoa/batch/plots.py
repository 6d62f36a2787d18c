"""Pictures of a batch: the distributions of EAOA's paired gains over each other method."""

from __future__ import annotations

import os

import numpy as np
import pyarrow as pa

from eaoa.batch.summary import _by_scene

__all__ = ["plot_gains"]


def plot_gains(table: pa.Table, path: str | os.PathLike, ref: str = "eaoa") -> bool:
    """Histograms of the energy, time and coverage gains of ``ref`` over each other method,
    one row per method, written to ``path`` (PNG). False when there is nothing to draw."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    methods = [m for m in dict.fromkeys(table["method"].to_pylist()) if m != ref]
    a = _by_scene(table, ref)
    if not methods or not a:
        return False
    fig = Figure(figsize=(11, 2.6 * len(methods)), dpi=100)
    FigureCanvasAgg(fig)
    axes = fig.subplots(len(methods), 3, squeeze=False)
    for row, m in zip(axes, methods, strict=True):
        b = _by_scene(table, m)
        scenes = [s for s in a if s in b]
        for ax, (key, label, sign) in zip(row, (("energy_kj", "energy gain [%]", 1),
                                                 ("time_s", "time gain [%]", 1),
                                                 ("coverage", "coverage gain [pp]", -1)),
                                          strict=True):
            x = np.array([a[s][key] for s in scenes], dtype=float)
            y = np.array([b[s][key] for s in scenes], dtype=float)
            if sign > 0:
                ok = y > 0
                g = 100.0 * (y - x)[ok] / y[ok]
            else:
                g = 100.0 * (x - y)
            if len(g):
                ax.hist(g, bins=40, color="#3a7dc9")
                ax.axvline(float(np.mean(g)), color="#c0392b", lw=1.2,
                           label=f"mean {np.mean(g):.2f}")
                ax.axvline(0.0, color="0.3", lw=0.8, ls=":")
                ax.legend(loc="upper right", fontsize=8)
            ax.set_xlabel(label)
            ax.set_title(f"{ref} vs {m} ({len(g)} scenes)", fontsize=9)
    fig.tight_layout()
    tmp = f"{os.fspath(path)}.tmp.png"
    fig.savefig(tmp, format="png")
    os.replace(tmp, path)
    return True
