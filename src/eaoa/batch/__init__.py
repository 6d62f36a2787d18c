"""Batch evaluation on Dask (SPEC §15): many scenes × every method, checked and summarised.

``eaoa batch CONFIG --out DIR`` is `run`: the tasks of the config (`eaoa.batch.tasks`) on a
Dask cluster (`eaoa.batch.engine`), then ``DIR/results.parquet``, ``DIR/summary.json`` (paired
gains with bootstrap intervals, `eaoa.batch.summary`) and ``DIR/summary.png``
(`eaoa.batch.plots`). ``eaoa generate`` writes the generated scenes as scenario files
(`eaoa.batch.generate`).
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from eaoa.batch.config import BatchConfig, load_config
from eaoa.batch.engine import BatchRun, atomic_write, read_results, results_digest, run_batch
from eaoa.batch.plots import plot_gains
from eaoa.batch.summary import summarize
from eaoa.batch.tasks import file_stem, scenes, standalone
from eaoa.errors import StorageError, UserInputError

__all__ = ["BatchConfig", "BatchReport", "load_config", "run", "summary_of", "write_scenes"]

SUMMARY = "summary.json"
PICTURE = "summary.png"


@dataclass(frozen=True, eq=False)
class BatchReport:
    """A finished batch: its run (None when only summarised) and its summary."""

    out_dir: Path
    summary: dict[str, Any]
    run: BatchRun | None
    files: tuple[Path, ...]


def _write_summary(out_dir: Path, table, cfg: BatchConfig | None) -> tuple[dict, tuple[Path, ...]]:
    boot = cfg.bootstrap if cfg is not None else None
    summary = summarize(table, resamples=boot.resamples if boot else 2000,
                        seed=boot.seed if boot else 0)
    summary["config"] = cfg.name if cfg is not None else None
    summary["results_digest"] = results_digest(table)
    path = out_dir / SUMMARY
    text = json.dumps(summary, indent=2, sort_keys=False) + "\n"
    kept = f"the results are whole in {out_dir / 'results.parquet'}; free space and run again"
    atomic_write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"), kept=kept)
    files = [out_dir / "results.parquet", path]
    try:
        drawn = plot_gains(table, out_dir / PICTURE)  # itself through a file renamed when whole
    except OSError as err:
        for tmp in out_dir.glob(PICTURE + ".tmp*"):
            tmp.unlink(missing_ok=True)
        raise StorageError(f"{out_dir / PICTURE}: cannot write it ({err.strerror or err}); "
                           + kept) from None
    if drawn:
        files.append(out_dir / PICTURE)
    return summary, tuple(files)


def run(config: str | os.PathLike | BatchConfig, out_dir: str | os.PathLike, *,
        workers: int | None = None, scheduler: str | None = None, fresh: bool = False,
        progress: Callable[[int, int], None] | None = None) -> BatchReport:
    """Run a batch (resuming what ``out_dir`` holds) and write its summary and picture."""
    cfg = config if isinstance(config, BatchConfig) else load_config(config)
    result = run_batch(cfg, out_dir, workers=workers, scheduler=scheduler, fresh=fresh,
                       progress=progress)
    summary, files = _write_summary(result.out_dir, result.table, cfg)
    return BatchReport(result.out_dir, summary, result, (*files, *result.failures))


def summary_of(out_dir: str | os.PathLike) -> BatchReport:
    """The summary of a finished batch, computed again from its ``results.parquet``."""
    table = read_results(out_dir)
    summary, files = _write_summary(Path(out_dir), table, None)
    return BatchReport(Path(out_dir), summary, None, files)


def write_scenes(config: str | os.PathLike | BatchConfig, out_dir: str | os.PathLike) -> list[Path]:
    """Write every scene of a config (generated or given, parameter grid applied) as a file."""
    cfg = config if isinstance(config, BatchConfig) else load_config(config)
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise UserInputError(f"--out: {out} exists and is not a folder")
    todo = scenes(cfg)
    docs = [sc.document() for sc in todo]  # every one built before anything is written
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for sc, doc in zip(todo, docs, strict=True):
        path = out / f"{file_stem(sc.name)}.yaml"
        tmp = path.with_suffix(".yaml.tmp")
        text = yaml.safe_dump(standalone(doc, sc.doc_path), sort_keys=False, allow_unicode=True)
        tmp.write_text(text, encoding="utf-8")
        os.replace(tmp, path)
        written.append(path)
    return written
