"""Figures on the Agg canvas, outside pyplot (no GUI, no global state), and deterministic PNGs.

Matplotlib is imported inside the functions, so importing `eaoa.viz` never pulls it in.
"""

from __future__ import annotations

import sys
from pathlib import Path as FsPath

__all__ = ["mpl", "new_figure", "root_figure", "save_figure"]

#: Resolution of the saved pictures [dots per inch].
DPI = 130


def mpl():
    """Import matplotlib lazily (and the 3-D toolkit, which registers the "3d" projection)."""
    import matplotlib
    import mpl_toolkits.mplot3d  # noqa: F401

    return matplotlib


def new_figure(figsize: tuple[float, float], layout: str | None = "constrained"):
    """A fresh Figure on the Agg canvas, outside pyplot (headless, no global state).

    ``figsize`` [inch]; ``layout=None`` for figures that place their axes themselves (fast:
    no layout engine runs when the figure is saved).
    """
    mpl()
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, layout=layout)
    FigureCanvasAgg(fig)
    return fig


def root_figure(ax):
    """The top-level Figure holding ``ax`` (not a SubFigure)."""
    try:
        return ax.get_figure(root=True)
    except TypeError:  # matplotlib < 3.10
        fig = ax.figure
        while hasattr(fig, "figure") and fig.figure is not fig and fig.figure is not None:
            fig = fig.figure
        return fig


def save_figure(fig, path, *, dpi: int = DPI, tight: bool = True) -> FsPath:
    """Write ``fig`` as a deterministic PNG and close it.

    The PNG carries no "Software" text chunk (``metadata={"Software": None}``), so its bytes
    depend only on the picture, not on the matplotlib version string.

    Parameters
    ----------
    fig : matplotlib Figure
    path : str or os.PathLike; parent folders are created.
    dpi : resolution [dots per inch].
    tight : tighten the bounding box so that legends placed outside the axes are kept (this
        draws the figure twice); False for figures laid out by hand.

    Returns
    -------
    pathlib.Path of the written file.
    """
    out = FsPath(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(
        out,
        format="png",
        dpi=dpi,
        metadata={"Software": None},
        facecolor="white",
        bbox_inches="tight" if tight else None,
        pad_inches=0.12,
    )
    plt = sys.modules.get("matplotlib.pyplot")
    if plt is not None:  # only pyplot-managed figures need closing; ours are garbage collected
        plt.close(fig)
    return out
