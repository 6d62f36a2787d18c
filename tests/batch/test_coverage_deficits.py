"""Where EAOA sees less than `basic` or `flyover` (issue: the wide run's 25–26 pp deficits): three
scenes of the wide run (tests/data/batch/README.md), the cause `summary.json` gives each, and the
measurement behind it. Where the cause was a defect of the walk, the test shows it fixed."""

from __future__ import annotations

import json
import logging
from pathlib import Path

import numpy as np
import pytest

from eaoa.batch.summary import DEFICIT_PP, deficit_causes
from eaoa.metrics import coverage_report
from eaoa.path import Path as FlightPath
from eaoa.pipeline import compare
from eaoa.planners.walk import CHEAPER_2D_NOTE
from eaoa.scenario.load import load_scenario

DATA = Path(__file__).resolve().parents[1] / "data" / "batch"


def _row(outcome) -> dict:
    """A result row as the batch writes it (`eaoa.batch.tasks`): coverage and runs."""
    runs = [{"cells": [list(c) for c in r.cells], "shape": str(r.shape),
             "lateral_m": r.lateral_m, "altitude_m": r.altitude_m, "notes": list(r.notes)}
            for r in outcome.result.runs]
    return {"coverage": outcome.summary()["coverage"], "runs": json.dumps(runs)}


@pytest.fixture(scope="module")
def planned():
    logging.getLogger("eaoa").setLevel(logging.ERROR)
    cases = {"gen-0016-ahn-suburb": ["eaoa", "flyover"], "gen-0085-paper-1": ["eaoa", "flyover"],
             "gen-0010-ahn-suburb": ["eaoa", "basic"],
             "gen-5758-ahn-suburb": ["eaoa", "basic", "eaoa-energy"]}
    out = {}
    for name, methods in cases.items():
        sc = load_scenario(DATA / f"{name}.yaml")
        out[name] = (sc, compare(sc, methods))
    return out


def test_flyover_sees_more_by_its_wider_footprint_only(planned):
    """gen-0016: flyover climbs to 31 m (H 12.4 m) and sees 5.9 pp more than EAOA; seen with
    the footprint it has at H, its path sees 0.2 pp more (under `DEFICIT_PP`): the deficit is
    the metric's z/H footprint (SPEC §7), not EAOA missing ground."""
    sc, cmp = planned["gen-0016-ahn-suburb"]
    eaoa, fly = cmp.outcomes["eaoa"], cmp.outcomes["flyover"]
    H = sc.uav.altitude
    assert fly.result.path.points[:, 2].max() > 2 * H
    deficit = 100 * (fly.summary()["coverage"] - eaoa.summary()["coverage"])
    assert deficit > 5.0
    pts = fly.result.path.points.copy()
    pts[:, 2] = np.minimum(pts[:, 2], H)  # the same path, the camera's footprint kept at H's
    held = coverage_report(FlightPath(pts, fly.result.path.kinds), sc, cmp.coverage.grid).rate
    assert held < eaoa.summary()["coverage"] + DEFICIT_PP / 100
    assert deficit_causes(_row(eaoa), _row(fly)) == ["higher_footprint"]


def test_the_summary_names_a_cheaper_2d_step_that_leaves_cells_unseen():
    """The cause as the summary reads it from a row's runs (the notes the walk writes)."""
    seen = {"cells": [[4, 0]], "shape": "direct", "lateral_m": 0.0, "altitude_m": 10.0,
            "notes": []}
    aside = {**seen, "lateral_m": 9.97,
             "notes": [CHEAPER_2D_NOTE, "cells [(4, 0)] not seen: the bypass passes them more "
                       "than half a cell aside"]}
    mine = {"coverage": 0.9, "runs": json.dumps([aside])}
    theirs = {"coverage": 0.95, "runs": json.dumps([seen])}
    assert deficit_causes(mine, theirs) == ["cheaper_2d_unseen"]


def test_a_cheaper_2d_step_never_costs_coverage(planned):
    """gen-0085: EAOA's window over a box (a climb) was replaced by a 9.97 m step aside because
    that was cheaper, and the box's cell (4, 0) was then passed unseen. The step aside is now
    taken only when it leaves no more of the run's cells unseen (coverage first, SPEC §18):
    the climb is kept and the cell seen."""
    _, cmp = planned["gen-0085-paper-1"]
    eaoa = cmp.outcomes["eaoa"]
    for run in eaoa.result.runs:
        notes = " ".join(run.notes)
        assert not (CHEAPER_2D_NOTE in notes and " not seen: " in notes), run.cells
    assert (4, 0) not in eaoa.result.uncovered_cells
    (run,) = [r for r in eaoa.result.runs if (4, 0) in r.cells]
    assert CHEAPER_2D_NOTE not in " ".join(run.notes)


def test_a_blocked_transition_beyond_the_run_does_not_force_the_2d_route(planned):
    """gen-0010: EAOA's window over the 30 m box is free (14.1 m), but the phase-1 transition
    from the run's last cell to the next sweep line crosses a palm's crown, outside the run,
    and A″ stands outside the fence. Every 3-D shape failed on its leg to that transition, and
    the 2-D route round the box passed its cells (7..9, 2) unseen: EAOA 89.9 % against
    `basic`'s 95.9 %. The bypass is now flown over the box and `mend` routes the leg round the
    palm (`eaoa.planners.detour.bypass_run`)."""
    from eaoa.check import check_flight

    sc, cmp = planned["gen-0010-ahn-suburb"]
    eaoa, basic = cmp.outcomes["eaoa"], cmp.outcomes["basic"]
    # the transition after the run's last cell crosses the palm 'ob5', no obstacle of the run
    pts, cells = cmp.coverage.path.points, list(map(tuple, cmp.coverage.cells))
    last = int(np.asarray(cmp.coverage.cell_vertex)[cells.index((9, 2))])
    palm = next(o for o in sc.obstacles if o.name == "ob5")
    assert np.min(palm.distance(np.linspace(pts[last], pts[last + 1], 200))) < sc.uav.clearance
    (run,) = [r for r in eaoa.result.runs if r.cells == ((6, 2), (7, 2), (8, 2), (9, 2))]
    assert "ob5" not in {o.name for o in run.obstacles}
    box = next(o for o in sc.obstacles if o.name == "ob1")
    assert str(run.shape) != "route-2d" and run.altitude_m >= box.bounds()[5] + sc.uav.clearance
    assert eaoa.result.uncovered_cells == ()
    assert eaoa.summary()["coverage"] >= basic.summary()["coverage"]
    assert check_flight(sc, eaoa.flight.path, eaoa.flight.home[:2]) == []


def test_the_largest_deficit_of_the_wide_run_is_the_papers_window_aside(planned):
    """gen-5758 (the 10 000-scene run's largest deficit: 29.5 pp behind `basic`, 32.7 pp
    behind `flyover`): a field of about a dozen cells, where EAOA's nearest free window (the
    paper's rule) passes a whole column of cells more than half a cell aside, beside a 79 m
    box along it. EAOA says which cells in its warning, the summary names the cause, and
    `eaoa-energy` (coverage first, SPEC §18) sees at least what `basic` sees."""
    _, cmp = planned["gen-5758-ahn-suburb"]
    eaoa, basic = cmp.outcomes["eaoa"], cmp.outcomes["basic"]
    cov = {m: o.summary()["coverage"] for m, o in cmp.outcomes.items()}
    assert 100 * (cov["basic"] - cov["eaoa"]) > 25.0
    assert any("left uncovered" in w and "more than half a cell aside" in w
               for w in eaoa.result.warnings)
    assert "window_aside_unseen" in deficit_causes(_row(eaoa), _row(basic))
    assert cov["eaoa-energy"] >= cov["basic"] - 1e-9
