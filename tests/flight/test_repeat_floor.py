"""The repeat floor (`eaoa.flight.validate.repeat_floor`): each flight predicted by the mean of
its repeats, the error no model of the mission can be expected to beat."""

from __future__ import annotations

import csv
import json
from collections import defaultdict
from dataclasses import replace

import numpy as np
import pytest

from eaoa.flight.calibrate import load_case, summary
from eaoa.flight.validate import conditions, repeat_floor

from .flight_data import CMU, SHARED, needs_shared, run


def _case(n: str):
    return load_case(str(CMU / "logs" / f"{n}.csv"))


def test_a_flight_and_its_copy_predict_each_other_exactly_and_a_lone_one_is_left_out():
    a = _case("12")
    copy = replace(a, name="12-again")
    lone = _case("98")  # another speed and payload
    got = repeat_floor([a, copy, lone])
    assert [r.name for r in got] == ["12", "12-again"]
    for r in got:
        assert r.time_s == r.time_meas_s and r.energy_kj == r.energy_meas_kj


def test_repeats_must_fly_the_same_route():
    a = _case("12")
    t = a.mission.table.copy()
    t[:, 4:6] *= 1.2  # the same conditions over a route 20 % longer
    other = replace(a, name="longer", mission=replace(a.mission, table=t))
    assert conditions(other) == conditions(a)
    assert repeat_floor([a, other]) == []


def test_the_floor_is_in_the_grouped_validation(capsys, tmp_path):
    out = tmp_path / "fitted.yaml"
    code, stdout, err = run(capsys, "calibrate", str(CMU / "logs" / "12.csv"), str(CMU / "logs" / "98.csv"),
                            "--vehicle", "m100", "--out", str(out), "--json", "--cv", "group")
    assert code == 0, err
    assert json.loads(stdout)["repeat_floor"] == {"flights": 0}  # no repeat among these two


@needs_shared
def test_the_m100_floor_is_that_of_the_table_of_flights():
    """Over the 56 CMU flights, the floor measured on the logs' windows is the one the data
    set's own table gives: each flight's deviation from its configuration's mean, scaled to
    estimate the spread about the true mean (|x - mean of all n| * sqrt(n / (n - 1)))."""
    with (SHARED / "cmu-m100" / "flights.csv").open(newline="") as fh:
        rows = list(csv.DictReader(fh))
    cases = [load_case(str(SHARED / "cmu-m100" / "logs" / f"{r['flight']}.csv")) for r in rows]
    got = summary(repeat_floor(cases))
    by = defaultdict(list)
    for r in rows:
        by[(r["speed_mps"], r["payload_kg"], r["altitude_m"])].append(float(r["energy_kj"]))
    err = [abs(np.mean(es) - e) / e * np.sqrt(len(es) / (len(es) - 1)) * 100
           for es in by.values() if len(es) > 1 for e in es]
    assert got["energy_median_pct"] == pytest.approx(np.median(err), abs=0.1)
    assert got["energy_p90_pct"] == pytest.approx(np.percentile(err, 90), abs=0.2)
