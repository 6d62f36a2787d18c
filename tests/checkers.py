"""The tests' view of SPEC §8: `eaoa.check.check_plan` (independent of the planner's machinery)
as an assertion. Determinism (SPEC §8.4) and the reported-length check need planning twice /
writing files; `csv_bytes` and `csv_length` help.
"""

from __future__ import annotations

import io

import numpy as np

from eaoa.check import check_flight, check_plan
from eaoa.export.pathio import read_path_csv, write_path_csv
from eaoa.path import Path
from eaoa.scenario.types import Scenario

__all__ = [
    "assert_flight_legs_ok",
    "assert_flight_ok",
    "assert_plan_ok",
    "check_flight",
    "check_plan",
    "csv_bytes",
    "csv_length",
    "flight_leg_problems",
]


def assert_plan_ok(scenario: Scenario, path, *, tol: float = 1e-6, label: str = "") -> None:
    """Fail with every violation listed when ``path`` breaks SPEC §8.1–8.3 or the fence of
    §14 (the area plus half a cell)."""
    problems = check_plan(scenario, path, tol=tol)
    if problems:
        head = f"{label}: " if label else ""
        raise AssertionError(head + f"{len(problems)} violation(s):\n  " + "\n  ".join(problems[:20]))


def assert_flight_ok(scenario: Scenario, path, home=None, *, tol: float = 1e-6,
                     label: str = "") -> None:
    """Fail with every violation listed when a whole flight breaks SPEC §8.1–8.3 or §14."""
    problems = check_flight(scenario, path, home, tol=tol)
    if problems:
        head = f"{label}: " if label else ""
        raise AssertionError(head + f"{len(problems)} violation(s):\n  " + "\n  ".join(problems[:20]))


def flight_leg_problems(scenario: Scenario, flight, checked: dict | None = None) -> list[str]:
    """SPEC §8 / §14 violations of a whole flight's legs round its coverage part (home →
    take-off → transit, return → landing → home) and of its shape (vertical take-off and
    landing at home, kinds in order). The coverage part is left to `check_plan` on the method's
    own path (so a test that already checks it pays for the legs only); ``checked`` caches the
    result of legs met before (the methods of one scenario share most of them)."""
    pts, i0, i1 = flight.path.points, flight.coverage_start, flight.coverage_end
    problems: list[str] = []
    checked = {} if checked is None else checked
    kinds_all = flight.path.kinds
    for part in (Path(pts[: i0 + 1], kinds_all[:i0]), Path(pts[i1:], kinds_all[i1:])):
        key = part.points.round(9).tobytes() + part.kinds.tobytes()
        if key not in checked:
            checked[key] = check_plan(scenario, part, ground_ends=True)
        problems += checked[key]
    # the shape, on the legs joined by one stand-in segment for the coverage part
    short = np.vstack([pts[: i0 + 1], pts[i1:]])
    kinds = np.concatenate([flight.path.kinds[:i0], [0], flight.path.kinds[i1:]])
    stand_in = {f"segment {i0} ", f"of segment {i0} "}
    problems += [p for p in check_flight(scenario, Path(short, kinds), flight.home[:2])
                 if not any(p.startswith(s) or s in p for s in stand_in)]
    return problems


def assert_flight_legs_ok(scenario: Scenario, flight, *, label: str = "",
                          checked: dict | None = None) -> None:
    """Fail with every violation listed when `flight_leg_problems` finds any."""
    problems = flight_leg_problems(scenario, flight, checked)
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
