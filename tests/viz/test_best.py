"""What is bold in the comparison tables (`eaoa.viz.best`): a cost is won at the highest
coverage, never by a method that is cheaper because it sees less of the field."""

from __future__ import annotations

from eaoa.viz.best import COVERAGE_TOLERANCE_PP, best_cells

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

