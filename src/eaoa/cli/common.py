"""Helpers shared by the commands: JSON output, stderr messages, the scenario argument."""

from __future__ import annotations

import json
import math
import sys
from typing import Any

from rich.console import Console

__all__ = ["console", "err_console", "print_json", "to_jsonable"]

# markup off: units in brackets ("T [m]") are text, not rich style tags
console = Console(markup=False)
if not console.is_terminal:  # piped or captured: wide enough for the comparison table
    console = Console(markup=False, width=max(console.width, 110))
err_console = Console(stderr=True, markup=False)


def to_jsonable(obj: Any) -> Any:
    """Plain JSON values: numpy scalars/arrays to Python, NaN/inf to None (JSON has neither)."""
    t = type(obj)  # the plain values first: a 10 000-leg document is mostly floats
    if t is float:
        return obj if math.isfinite(obj) else None
    if t is str or t is int or t is bool or obj is None:
        return obj
    if isinstance(obj, dict):
        return {str(k): to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [to_jsonable(v) for v in obj]
    import numpy as np

    if isinstance(obj, np.ndarray):
        return to_jsonable(obj.tolist())
    if isinstance(obj, np.bool_):
        return bool(obj)
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, float | np.floating):
        f = float(obj)
        return f if math.isfinite(f) else None
    return obj


def print_json(doc: Any) -> None:
    """Print one JSON document on stdout (no colour, no wrapping)."""
    sys.stdout.write(json.dumps(to_jsonable(doc), indent=2, allow_nan=False) + "\n")
    sys.stdout.flush()


def quiet_logging() -> None:
    """Library warnings go to the result's `warnings`; keep them off the terminal."""
    import logging

    logging.getLogger("eaoa").setLevel(logging.ERROR)


class progress_bar:
    """A rich progress bar for long work; yields ``tick(task, done, total)``."""

    def __init__(self, enabled: bool = True) -> None:
        self.enabled = enabled and err_console.is_terminal
        self._progress = None
        self._tasks: dict[str, int] = {}

    def __enter__(self):
        if self.enabled:
            from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

            self._progress = Progress(
                TextColumn("{task.description}"), BarColumn(), TextColumn("{task.percentage:>3.0f}%"),
                TimeElapsedColumn(), console=err_console, transient=True,
            )
            self._progress.__enter__()
        return self.tick

    def tick(self, task: str, done: int, total: int) -> None:
        if self._progress is None:
            return
        if task not in self._tasks:
            self._tasks[task] = self._progress.add_task(task, total=total)
        self._progress.update(self._tasks[task], completed=done, total=total)

    def __exit__(self, *exc) -> None:
        if self._progress is not None:
            self._progress.__exit__(*exc)


def batch_package(command: str = "batch"):
    """`eaoa.batch`, or one clear line naming the 'batch' extra when one of its packages (dask,
    distributed, pyarrow) is not installed — checked before anything is written."""
    from eaoa.extras import require_extra

    require_extra("batch", f"eaoa {command}")
    from eaoa import batch

    return batch
