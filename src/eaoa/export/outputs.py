"""What `eaoa plan --out DIR` and `eaoa plot` write: CSV per method, the pictures, ``index.html``."""

from __future__ import annotations

from pathlib import Path as FsPath

from eaoa.export.pathio import write_path_csv
from eaoa.pipeline import Comparison

__all__ = ["write_outputs", "write_pictures"]


def write_pictures(out_dir, comparison: Comparison, *, what=None) -> list[FsPath]:
    """Draw the pictures of ``comparison`` into ``out_dir`` and the ``index.html`` report.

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
    from eaoa.viz.report import write_report

    out = FsPath(out_dir)
    results = {k: o.result for k, o in comparison.outcomes.items()}
    metrics = {k: o.summary() for k, o in comparison.outcomes.items()}
    images = render_figures(
        out, comparison.scenario, comparison.coverage, results, metrics, what=what, overview=True
    )
    index = write_report(out, comparison.scenario, comparison.coverage, results, metrics, images)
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
