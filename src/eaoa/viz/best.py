"""Which value of a comparison table is the best (bold in the map page and the report).

A cheaper path that sees less of the field is not better: a cost column (length, turns, time,
energy — rule ``"min"``) is won only among the methods at the highest coverage, counting a
coverage within `COVERAGE_TOLERANCE_PP` of the highest as the highest. The coverage column
itself (``"max"``) and the uncovered cells (``"least"``) are won over every method.

    >>> rows = [{"energy_kj": 108.88, "coverage": 93.0}, {"energy_kj": 109.10, "coverage": 99.4}]
    >>> [sorted(c) for c in best_cells(rows, {"energy_kj": "min", "coverage": "max"})]
    [[], ['coverage', 'energy_kj']]
"""

from __future__ import annotations

import html
import math
from collections.abc import Mapping, Sequence

from eaoa.metrics import METRIC_COLUMNS

__all__ = ["BEST_RULE", "COVERAGE_TOLERANCE_PP", "best_cells", "metric_cells"]

#: Coverages within this of the highest count as the highest [percentage points]: below the
#: tables' own precision of 0.1 % (a cell's share of a field of 1000 cells), so that ties in
#: coverage are not broken by rounding noise.
COVERAGE_TOLERANCE_PP = 0.1


#: What bold means, for the tables' notes.
BEST_RULE = (f"length, turns, time and energy are compared among the methods at the highest "
             f"coverage (within {COVERAGE_TOLERANCE_PP:g} percentage point).")


def _num(v) -> float | None:
    try:
        f = float(v)
    except (TypeError, ValueError):
        return None
    return f if math.isfinite(f) else None


def best_cells(
    rows: Sequence[Mapping[str, object]],
    rules: Mapping[str, str | None],
    *,
    coverage_key: str = "coverage",
    tolerance: float = COVERAGE_TOLERANCE_PP,
) -> list[set[str]]:
    """Per row of ``rows`` (one mapping per method, coverage in %), the columns it is best in.

    ``rules`` maps a column to ``"min"`` (a cost: the least among the rows at the highest
    coverage, within ``tolerance`` percentage points), ``"least"`` (the least over all rows),
    ``"max"`` (the greatest over all rows) or None (no best). When no row has a coverage, every
    row competes. A table of a single row has no best; ties are all best.
    """
    if len(rows) < 2:
        return [set() for _ in rows]
    cov = [_num(r.get(coverage_key)) for r in rows]
    known = [c for c in cov if c is not None]
    top = max(known) if known else None
    at_top = [top is None or (c is not None and c >= top - tolerance) for c in cov]
    out: list[set[str]] = [set() for _ in rows]
    for key, rule in rules.items():
        if rule is None:
            continue
        vals = [_num(r.get(key)) for r in rows]
        pool = [k for k, v in enumerate(vals) if v is not None and (rule != "min" or at_top[k])]
        if not pool:
            continue
        pick = max if rule == "max" else min
        best = pick(vals[k] for k in pool)
        for k in pool:
            if vals[k] == best:
                out[k].add(key)
    return out


def metric_cells(rows: Sequence[Mapping[str, float | None]], *,
                 brief: bool = False) -> tuple[str, list[str]]:
    """The HTML of a comparison table over `eaoa.metrics.METRIC_COLUMNS`: its heading cells
    and, per row (`eaoa.metrics.shown_metrics` of a method), its value cells — the best of each
    column (`best_cells`) of class ``best``, a missing value a muted dash. ``brief``: the map
    page's shorter formats."""
    head = "".join(f"<th>{html.escape(c.title)}</th>" for c in METRIC_COLUMNS)
    best = best_cells(rows, {c.key: c.best for c in METRIC_COLUMNS})
    out = []
    for row, won in zip(rows, best, strict=True):
        cells = []
        for c in METRIC_COLUMNS:
            v = row.get(c.key)
            if v is None:
                cells.append('<td class="muted">—</td>')
                continue
            cls = ' class="best"' if c.key in won else ""
            cells.append(f"<td{cls}>{html.escape((c.brief if brief else c.fmt).format(v))}</td>")
        out.append("".join(cells))
    return head, out
