"""The tests' view of SPEC §8: `eaoa.check.check_plan` (independent of the planner's machinery)
as an assertion. Determinism (SPEC §8.4) and the reported-length check need planning twice /
writing files; `csv_bytes` and `csv_length` help.
"""

from __future__ import annotations

import io

import numpy as np

from eaoa.check import check_plan
from eaoa.export.pathio import read_path_csv, write_path_csv
from eaoa.path import Path
from eaoa.scenario.types import Scenario

__all__ = ["assert_plan_ok", "check_plan", "csv_bytes", "csv_length"]


def assert_plan_ok(scenario: Scenario, path, *, tol: float = 1e-6, label: str = "") -> None:
    """Fail with every violation listed when ``path`` breaks SPEC §8.1–8.3."""
    problems = check_plan(scenario, path, tol=tol)
    if problems:
        head = f"{label}: " if label else ""
        raise AssertionError(head + f"{len(problems)} violation(s):\n  " + "\n  ".join(problems[:20]))


def csv_bytes(path: Path) -> bytes:
    """The bytes `eaoa.export.pathio.write_path_csv` writes for ``path``."""
    buf = io.StringIO()
    write_path_csv(path, buf)
    return buf.getvalue().encode()


def csv_length(text: str | bytes) -> float:
    """Length of the path read back from CSV text [m], recomputed here from the vertices."""
    if isinstance(text, bytes):
        text = text.decode()
    pts = read_path_csv(io.StringIO(text)).points
    return float(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum())
