"""What `eaoa plan --out DIR` writes: one CSV per method, the pictures and ``index.html``."""

from __future__ import annotations

from pathlib import Path as FsPath

from eaoa.pathio import write_path_csv
from eaoa.pipeline import Comparison

__all__ = ["write_outputs"]


def write_outputs(out_dir, comparison: Comparison, *, pictures: bool = True) -> list[FsPath]:
    """Write ``DIR/<method>.csv`` (header ``x,y,z``) for every method, and with ``pictures`` the
    top view, 3-D view, decision heatmaps, comparison bars and the ``index.html`` report."""
    out = FsPath(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for name, outcome in comparison.outcomes.items():
        target = out / f"{name}.csv"
        write_path_csv(outcome.result.path, target)
        written.append(target)
    if pictures:
        from eaoa.report import render_figures, write_report

        results = {k: o.result for k, o in comparison.outcomes.items()}
        metrics = {k: o.summary() for k, o in comparison.outcomes.items()}
        images = render_figures(out, comparison.scenario, comparison.coverage, results, metrics)
        written.append(write_report(out, comparison.scenario, comparison.coverage, results, metrics, images))
    return written
