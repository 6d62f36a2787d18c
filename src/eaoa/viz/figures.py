"""Which pictures a plan gets and their file names (``eaoa plot --what``, ``plan --out``).

`render_figures` draws them with the small functions of `eaoa.viz` and returns the ``images``
dict that `eaoa.viz.report.write_report` embeds. Large fields stay fast and readable: at most
`MAX_DECISION_FIGURES` heatmap pictures per method and `MAX_OVERVIEW_PANELS` overview panels
(the page says so and lists every decision); past `LARGE_FIELD_CELLS` cells or
`MANY_OBSTACLES` obstacles fewer still and a lower resolution.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path as FsPath
from typing import Any

from eaoa.errors import UserInputError
from eaoa.viz.canvas import DPI, save_figure
from eaoa.viz.charts import plot_comparison
from eaoa.viz.decisions import decision_summary, plot_decision, plot_decisions
from eaoa.viz.report import decision_image_key, decision_obstacle
from eaoa.viz.topview import plot_top_view
from eaoa.viz.view3d import MANY_OBSTACLES, plot_3d

__all__ = [
    "FIGURE_GROUPS",
    "MAX_DECISION_FIGURES",
    "MAX_OVERVIEW_PANELS",
    "figure_groups",
    "render_figures",
]

#: The picture groups of `render_figures` (``eaoa plot --what``): name -> what is drawn.
FIGURE_GROUPS: dict[str, str] = {
    "top": "top_view.png",
    "3d": "view_3d.png",
    "decisions": "decision-<method>-<i>.png, and decisions.png with the overview",
    "comparison": "comparison.png",
}


#: Panels of the decisions overview at most (the index page shows every decision anyway).
MAX_OVERVIEW_PANELS = 12
#: Heatmap pictures ``decision-<method>-<i>.png`` per method at most (the first ones).
MAX_DECISION_FIGURES = 12
#: Past this many grid cells (or `MANY_OBSTACLES` obstacles) a field is large: its pictures use
#: `DPI_LARGE`, at most `LARGE_DECISION_FIGURES` heatmap pictures per method and
#: `LARGE_OVERVIEW_PANELS` overview panels.
LARGE_FIELD_CELLS = 1500
DPI_LARGE = 100
LARGE_DECISION_FIGURES = 6
LARGE_OVERVIEW_PANELS = 8


def figure_groups(what) -> tuple[str, ...]:
    """The groups named by ``what`` (a comma-separated string or names; None or "all" = every
    group), in the order of `FIGURE_GROUPS`; `UserInputError` on an unknown name."""
    if what is None:
        return tuple(FIGURE_GROUPS)
    names = (
        what.split(",") if isinstance(what, str) else [n for w in what for n in str(w).split(",")]
    )
    names = [n.strip().lower() for n in names if n.strip()]
    if not names:
        raise UserInputError(
            f"--what {what!r} names no picture: choose from {', '.join(FIGURE_GROUPS)} or all"
        )
    if "all" in names:
        return tuple(FIGURE_GROUPS)
    bad = [n for n in names if n not in FIGURE_GROUPS]
    if bad:
        raise UserInputError(
            f"--what: unknown picture {bad[0]!r}: choose from {', '.join(FIGURE_GROUPS)} or all"
        )
    return tuple(g for g in FIGURE_GROUPS if g in names)


def _safe(name: str) -> str:
    return "".join(c if c.isalnum() or c in "-_" else "_" for c in name)


def render_figures(
    out_dir,
    scenario,
    coverage,
    results: Mapping[str, Any],
    metrics: Mapping[str, Mapping[str, Any]] | None = None,
    *,
    view_3d_method: str | None = None,
    what=None,
    overview: bool = False,
) -> dict[str, str]:
    """Draw every picture of a plan into ``out_dir`` and return the ``images`` dict of
    `write_report`.

    Files: ``top_view.png``, ``view_3d.png`` (method ``view_3d_method``, default ``eaoa`` when
    present, else the first), ``comparison.png`` (when metrics are given), and
    ``decision-<method>-<i>.png`` for the first `MAX_DECISION_FIGURES` decisions of each method
    (1-based i in the name); with ``overview`` also ``decisions.png``, every method's decisions
    side by side (at most `MAX_OVERVIEW_PANELS` panels).

    Parameters
    ----------
    what : str or iterable of str, optional
        The groups of `FIGURE_GROUPS` to draw (``"top,3d"``...); None or ``"all"`` = all.
    overview : bool
        Also draw the decisions overview (with the ``decisions`` group).
    """
    groups = figure_groups(what)
    out = FsPath(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    results = dict(results or {})
    grid = getattr(coverage, "grid", coverage)
    cells = 0 if grid is None else grid.n_rows * grid.n_cols
    large = cells > LARGE_FIELD_CELLS or len(scenario.obstacles) > MANY_OBSTACLES
    dpi = DPI_LARGE if large else DPI
    n_figures = min(MAX_DECISION_FIGURES, LARGE_DECISION_FIGURES if large else MAX_DECISION_FIGURES)
    n_panels = min(MAX_OVERVIEW_PANELS, LARGE_OVERVIEW_PANELS if large else MAX_OVERVIEW_PANELS)
    images: dict[str, str] = {}

    def save(key: str, fig, name: str, tight: bool = True) -> None:
        images[key] = str(save_figure(fig, out / name, dpi=dpi, tight=tight))

    if "top" in groups:
        save("top_view", plot_top_view(scenario, coverage, results), "top_view.png")
    if results and "3d" in groups:
        m3 = view_3d_method if view_3d_method in results else (
            "eaoa" if "eaoa" in results else next(iter(results)))
        save("view_3d", plot_3d(scenario, results[m3]), "view_3d.png")
    if metrics and "comparison" in groups:
        save("comparison", plot_comparison(metrics), "comparison.png")
    if "decisions" not in groups:
        return images
    every = [(m, i, d) for m, r in results.items() for i, d in enumerate(r.decisions)]
    if overview and every:
        shown = every[:n_panels]
        several = len({m for m, _, _ in every}) > 1
        titles = []
        for m, i, d in shown:
            obstacle = decision_obstacle(i, d, results[m], scenario, grid)
            head = (f"{m} " if several else "") + f"#{i + 1}" + (f" — {obstacle}" if obstacle else "")
            titles.append(f"{head}\n{decision_summary(d)}")
        heading = (f"the first {len(shown)} of {len(every)} decisions"
                   if len(shown) < len(every) else None)
        fig = plot_decisions([d for _, _, d in shown], ncols=min(4, len(shown)), titles=titles,
                             heading=heading)
        save("decisions", fig, "decisions.png", tight=False)
    for m, i, d in every:
        if i < n_figures:
            save(decision_image_key(m, i), plot_decision(d), f"decision-{_safe(m)}-{i + 1}.png",
                 tight=False)
    return images
