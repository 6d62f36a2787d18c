"""What `eaoa plan --out DIR` and `eaoa plot` write: CSV per method, the pictures, ``index.html``."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path as FsPath

from eaoa.export.pathio import read_path_csv, write_path_csv
from eaoa.pipeline import Comparison, compare, measure
from eaoa.planners.context import PlanContext
from eaoa.planners.types import PlanResult
from eaoa.topview.plan import plan_coverage

__all__ = ["path_name", "plot_plan", "with_path", "write_outputs", "write_pictures"]


def write_pictures(out_dir, comparison: Comparison, *, what=None) -> list[FsPath]:
    """Draw the pictures of ``comparison`` into ``out_dir`` and the ``index.html`` map page
    (`eaoa.webmap.write_map_page`, with the pictures embedded).

    Parameters
    ----------
    out_dir : folder (created if needed).
    comparison : eaoa.pipeline.Comparison
    what : str or iterable of str, optional
        Groups of `eaoa.viz.figures.FIGURE_GROUPS` (``top``, ``3d``, ``decisions``, ``comparison``);
        None = all. The decisions group includes the overview ``decisions.png``.

    Returns
    -------
    The PNG files, then ``index.html`` (last).
    """
    from eaoa.viz.figures import render_figures
    from eaoa.webmap import write_map_page

    out = FsPath(out_dir)
    results = {k: o.result for k, o in comparison.outcomes.items()}
    metrics = {k: o.summary() for k, o in comparison.outcomes.items()}
    images = render_figures(
        out, comparison.scenario, comparison.coverage, results, metrics, what=what, overview=True
    )
    index = write_map_page(comparison, out, images=images)
    return [FsPath(p) for p in images.values()] + [index]


def write_outputs(out_dir, comparison: Comparison, *, pictures: bool = True) -> list[FsPath]:
    """Write ``DIR/<method>.csv`` (header ``x,y,z``) for every method, ``DIR/<method>-flight.csv``
    (the whole flight home to home, header ``x,y,z,kind``, SPEC §14) when the scenario has a
    home, and with ``pictures`` the
    top view, 3-D view, decision heatmaps and overview, comparison bars and the ``index.html``
    report (`write_pictures`)."""
    out = FsPath(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for name, outcome in comparison.outcomes.items():
        target = out / f"{name}.csv"
        write_path_csv(outcome.result.path, target)
        written.append(target)
        if outcome.flight is not None:
            target = out / f"{name}-flight.csv"
            write_path_csv(outcome.flight.path, target, with_kind=True)
            written.append(target)
    if pictures:
        written += write_pictures(out, comparison)
    return written


def path_name(path_file, taken) -> str:
    """The name a path file goes by in the pictures: its stem, prefixed if a method has it."""
    stem = FsPath(path_file).stem or "path"
    return stem if stem not in taken else f"file:{stem}"


def with_path(comparison: Comparison, path, name: str) -> Comparison:
    """``comparison`` with one more outcome: a given path [m] measured like a method's (in the
    comparison's own context)."""
    ctx = comparison.context or PlanContext.build(comparison.scenario)
    outcome = measure(ctx, comparison.coverage, PlanResult(name, path))
    return replace(comparison, outcomes={**comparison.outcomes, name: outcome},
                   order=(*comparison.methods, name))


def plot_plan(out_dir, scenario, methods, *, path_file=None, what=None, progress=None):
    """`eaoa plot`: plan ``methods`` (phase 1 only when there is none), add the path CSV
    ``path_file`` as one more outcome when given, and draw the pictures and ``index.html``.

    Returns ``(comparison, written files)``; ``index.html`` is the last file.
    """
    given = read_path_csv(path_file) if path_file else None  # read before planning
    if methods:
        comparison = compare(scenario, methods, progress=progress)
    else:
        ctx = PlanContext.build(scenario)  # phase 1 alone: no method to plan
        comparison = Comparison(scenario, plan_coverage(scenario, model=ctx.energy), {},
                                context=ctx)
    if given is not None:
        comparison = with_path(comparison, given, path_name(path_file, comparison.outcomes))
    return comparison, write_pictures(out_dir, comparison, what=what)
