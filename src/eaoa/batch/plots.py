"""Pictures of a batch: the distributions of EAOA's paired gains over each other method."""

from __future__ import annotations

import os

import numpy as np
import pyarrow as pa

from eaoa.batch.summary import is_sim_table, paired_gains

__all__ = ["plot_gains"]


def plot_gains(table: pa.Table, path: str | os.PathLike, ref: str = "eaoa") -> bool:
    """Histograms of the energy, time and coverage gains of ``ref`` over each other method,
    one row per method, written to ``path`` (PNG). False when there is nothing to draw."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    if is_sim_table(table):
        return False  # a sim batch: its figures are per noise level (summary.json)
    methods = [m for m in dict.fromkeys(table["method"].to_pylist()) if m != ref]
    planned = [not e for m, e in zip(table["method"].to_pylist(), table["error"].to_pylist(),
                                     strict=True) if m == ref]
    if not methods or not any(planned):
        return False
    fig = Figure(figsize=(11, 2.6 * len(methods)), dpi=100)
    FigureCanvasAgg(fig)
    axes = fig.subplots(len(methods), 3, squeeze=False)
    labels = {"energy_gain_pct": "energy gain [%]", "time_gain_pct": "time gain [%]",
              "coverage_gain_pp": "coverage gain [pp]"}
    for row, m in zip(axes, methods, strict=True):
        _, _, _, gains = paired_gains(table, ref, m)
        for ax, (key, g) in zip(row, gains.items(), strict=True):
            if len(g):
                ax.hist(g, bins=40, color="#3a7dc9")
                ax.axvline(float(np.mean(g)), color="#c0392b", lw=1.2,
                           label=f"mean {np.mean(g):.2f}")
                ax.axvline(0.0, color="0.3", lw=0.8, ls=":")
                ax.legend(loc="upper right", fontsize=8)
            ax.set_xlabel(labels[key])
            ax.set_title(f"{ref} vs {m} ({len(g)} scenes)", fontsize=9)
    fig.tight_layout()
    tmp = f"{os.fspath(path)}.tmp.png"
    fig.savefig(tmp, format="png")
    os.replace(tmp, path)
    return True
