"""What is bold in the comparison tables (`eaoa.viz.best`): a cost is won at the highest
coverage, never by a method that is cheaper because it sees less of the field."""

from __future__ import annotations

import pytest

from eaoa.viz.best import COVERAGE_TOLERANCE_PP, best_cells, metric_cells

RULES = {"energy_kj": "min", "time_s": "min", "coverage": "max", "uncovered_cells": "least"}

# the issue's table: egcpp 108.88 kJ at 93.0 %, eaoa 109.10 kJ at 99.4 %
ISSUE = [
    {"energy_kj": 108.88, "time_s": 80.0, "coverage": 93.0, "uncovered_cells": 7},
    {"energy_kj": 109.10, "time_s": 82.0, "coverage": 99.4, "uncovered_cells": 0},
]


def test_the_cheaper_method_that_covers_less_is_not_best():
    egcpp, eaoa = best_cells(ISSUE, RULES)
    assert egcpp == set()
    assert eaoa == {"energy_kj", "time_s", "coverage", "uncovered_cells"}


def test_coverages_within_the_tolerance_count_as_the_highest():
    close = [dict(ISSUE[1]), {**ISSUE[0], "coverage": 99.4 - 0.5 * COVERAGE_TOLERANCE_PP}]
    eaoa, cheaper = best_cells(close, RULES)
    assert {"energy_kj", "time_s"} <= cheaper and "coverage" in eaoa
    assert not {"energy_kj", "time_s"} & eaoa
    beyond = [dict(ISSUE[1]), {**ISSUE[0], "coverage": 99.4 - 2 * COVERAGE_TOLERANCE_PP}]
    eaoa, cheaper = best_cells(beyond, RULES)
    assert {"energy_kj", "time_s"} <= eaoa and cheaper == set()


def test_without_coverage_every_row_competes_and_one_row_has_no_best():
    rows = [{"energy_kj": 2.0, "coverage": None}, {"energy_kj": 1.0, "coverage": None}]
    assert best_cells(rows, RULES) == [set(), {"energy_kj"}]
    assert best_cells(rows[:1], RULES) == [set()]



def test_every_table_column_is_a_key_of_a_methods_summary():
    """`METRIC_COLUMNS` is the one table of the console, report and map page: each of its keys
    is in `Outcome.summary()` (a renamed metric breaks this, not a blank column)."""
    from eaoa.metrics import METRIC_COLUMNS, shown_metrics
    from eaoa.pipeline import compare
    from eaoa.scenario import load_scenario
    from eaoa.scenario.builtin import builtin_path

    outcome = compare(load_scenario(builtin_path("demo")), ["basic"]).outcomes["basic"]
    summary = outcome.summary()
    assert {c.key for c in METRIC_COLUMNS} <= set(summary)
    shown = shown_metrics(summary)
    assert all(v is not None for v in shown.values())
    assert shown["coverage"] == pytest.approx(100.0 * summary["coverage"])
    # the tables read the typed values (`Outcome.metric_values`): one key per column, the
    # same figures as the JSON
    values = outcome.metric_values()
    assert list(values) == [c.key for c in METRIC_COLUMNS]
    assert shown_metrics(values) == shown


def test_metric_cells_bold_the_best_at_the_highest_coverage_and_dash_what_is_missing():
    from eaoa.metrics import METRIC_COLUMNS

    rows = [{c.key: 1.0 for c in METRIC_COLUMNS} | {"coverage": 93.0, "energy_kj": 108.88},
            {c.key: 1.0 for c in METRIC_COLUMNS} | {"coverage": 99.4, "energy_kj": 109.10,
                                                  "min_clearance_m": None}]
    head, cells = metric_cells(rows)
    assert head.count("<th>") == len(METRIC_COLUMNS)
    assert '<td class="best">109.100</td>' in cells[1] and "108.880" in cells[0]
    assert '<td class="best">108.880</td>' not in cells[0]
    assert '<td class="muted">—</td>' in cells[1]
    assert metric_cells(rows, brief=True)[1][1].count('<td class="best">109.10</td>') == 1
